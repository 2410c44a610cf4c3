// What the task farm itself costs: the real master, transport, recorder and SQLite store, with
// workers whose "planner" is a busy loop of a fixed length, so nothing but the farm varies.
// Run it under mpirun (rank 0 the master); tests/perf/farm_benchmark.sh runs it with 1, 2, 4
// and 8 workers and prints the table.
//
//   mpirun -n W+1 perf_farm_overhead RUNS RUN_MICROSECONDS
//
// The master prints one line: workers, runs, run length, wall time, throughput, mean per-run
// overhead (workers x wall - summed run time, over runs), parallel efficiency (summed run time
// / (workers x wall)) and the master's CPU share. Each worker prints "wait <seconds>" to
// stderr: the median gap between two of its runs.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/recorder.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// A run: spin for a fixed time, then report properties shaped like a real run's. The gaps
// between runs go to `waits`, which outlives the executor (runWorker destroys it).
class SpinExecutor {
  public:
    SpinExecutor(double seconds, std::vector<double>& waits) : seconds_(seconds), waits_(waits) {}
    bench_mpi::RunRecord operator()(const bench_mpi::Task& task) {
        const auto start = Clock::now();
        if (last_) waits_.push_back(std::chrono::duration<double>(start - *last_).count());
        while (std::chrono::duration<double>(Clock::now() - start).count() < seconds_) {
        }
        bench_mpi::RunRecord run;
        run.taskId = task.id;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        run.properties = {{"time REAL", bench_mpi::formatReal(elapsed)},
                          {"memory REAL", "12.5"},
                          {"status ENUM", "6"},
                          {"solved BOOLEAN", "1"},
                          {"graph states INTEGER", "120"},
                          {"graph motions INTEGER", "119"},
                          {"solution length REAL", "10.2541"},
                          {"task id INTEGER", std::to_string(task.id)},
                          {"run seed INTEGER", std::to_string(task.seed)}};
        last_ = Clock::now();
        return run;
    }

  private:
    const double seconds_;
    std::optional<Clock::time_point> last_;
    std::vector<double>& waits_;
};

bench_mpi::Job syntheticJob(unsigned runs) {
    bench_mpi::Job job;
    job.file = "synthetic.cfg";
    bench_mpi::ExperimentSpec experiment;
    experiment.problem.name = "synthetic";
    experiment.benchmark.timeLimit = 10;
    experiment.benchmark.memLimit = 1000;
    experiment.benchmark.runCount = runs;
    experiment.planners.resize(1);
    job.experiments.push_back(experiment);
    return job;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: mpirun -n W+1 %s RUNS RUN_MICROSECONDS\n", argv[0]);
        return 2;
    }
    const unsigned runs = static_cast<unsigned>(std::atoi(argv[1]));
    const double runSeconds = std::atof(argv[2]) / 1e6;
    const bench_mpi::NodeRecord node = bench_mpi::describeLocalNode();
    bench_mpi::MpiTransport transport(&argc, &argv);

    if (transport.rank() != 0) {
        std::vector<double> waits;
        bench_mpi::runWorker(transport, node, [&](const bench_mpi::JobSource&) {
            return bench_mpi::TaskExecutor(SpinExecutor(runSeconds, waits));
        });
        std::fprintf(stderr, "wait %g\n", median(waits));
        return 0;
    }

    const bench_mpi::Job job = syntheticJob(runs);
    const auto database =
        std::filesystem::temp_directory_path() / ("perf_farm_" + std::to_string(getpid()) + ".db");
    const bench_mpi::OutputFiles files{database, {database.string() + ".log"}, "."};
    bench_mpi::JobRecorder recorder(job, files, bench_mpi::createJobStore(job, 1, database));
    bench_mpi::ExperimentSetupRecord setup;
    setup.setupText = "synthetic\n";
    setup.planners.push_back({"geometric_Spin", {{"spin", std::to_string(runSeconds)}}});
    recorder.recordSetup(setup);
    const bench_mpi::TaskMatrix matrix(job, 1, bench_mpi::TaskOrder::RoundRobin);

    double summedRunSeconds = 0;
    bench_mpi::MasterOptions options;
    options.onRunStored = [&](const bench_mpi::Task&, const bench_mpi::RunRecord& run) {
        summedRunSeconds += std::stod(run.properties.at("time REAL"));
    };
    const auto report = bench_mpi::runMaster(transport, matrix, recorder, options);
    const int workers = transport.workerCount();
    const double busy = workers * report.wallSeconds;
    std::printf("%7d %8u %9.0f %9.3f %12.0f %14.1f %11.1f%% %10.2f%%\n", workers, runs,
                runSeconds * 1e6, report.wallSeconds, runs / report.wallSeconds,
                (busy - summedRunSeconds) / runs * 1e6, 100 * summedRunSeconds / busy,
                100 * report.processCpuSeconds / report.wallSeconds);
    std::fflush(stdout);
    for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(database.string() + suffix);
    return 0;
}
