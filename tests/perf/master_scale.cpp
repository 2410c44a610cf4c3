// How a job of many tasks starts: the time from building the task matrix to the first task
// handed out, and rank 0's peak resident set, for the real master, recorder and SQLite store.
//
//   perf_master_scale [TASKS]      (default 100000000: 4 experiments x 25 planners x runs)
//
// The worker is a stub transport: it says hello, takes the first batch of tasks and then
// reports that it failed, which ends the master (every worker failed).

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/recorder.hpp"
#include "protocol.hpp"

namespace {

using Clock = std::chrono::steady_clock;

constexpr unsigned kExperiments = 4;
constexpr unsigned kPlanners = 25;

class FirstBatchWorker : public bench_mpi::Transport {
  public:
    int rank() const override { return 0; }
    int workerCount() const override { return 1; }
    void send(int, bench_mpi::mpi::MessageKind kind, std::string) override {
        if (kind == bench_mpi::mpi::MessageKind::Tasks && !firstTask) firstTask = Clock::now();
    }
    std::optional<bench_mpi::mpi::Envelope> receive(std::chrono::milliseconds) override {
        if (!helloSent) {
            helloSent = true;
            return bench_mpi::mpi::Envelope{1, bench_mpi::mpi::MessageKind::Hello,
                                            bench_mpi::encode(bench_mpi::mpi::WorkerHello{})};
        }
        if (!firstTask) return std::nullopt;
        return bench_mpi::mpi::Envelope{
            1, bench_mpi::mpi::MessageKind::Failure,
            bench_mpi::encode(bench_mpi::mpi::WorkerFailure{"measured"})};
    }
    std::optional<Clock::time_point> firstTask;

  private:
    bool helloSent = false;
};

double peakResidentMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
    const unsigned long long tasks = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000000ull;
    const auto runs = static_cast<unsigned>(tasks / (kExperiments * kPlanners));
    bench_mpi::Job job;
    job.text = "synthetic";
    for (unsigned e = 0; e < kExperiments; ++e) {
        bench_mpi::ExperimentSpec experiment;
        experiment.problem.name = "experiment" + std::to_string(e);
        experiment.benchmark.runCount = runs;
        experiment.planners.resize(kPlanners);
        job.experiments.push_back(experiment);
    }
    const auto database = std::filesystem::temp_directory_path() /
                          ("perf_master_" + std::to_string(getpid()) + ".db");
    const bench_mpi::OutputFiles files{database, {}, "."};
    bench_mpi::JobRecorder recorder(job, files, bench_mpi::createJobStore(job, 1, database));
    for (unsigned e = 0; e < kExperiments; ++e) {
        bench_mpi::ExperimentSetupRecord setup;
        setup.experiment = e;
        for (unsigned p = 0; p < kPlanners; ++p)
            setup.planners.push_back({"geometric_P" + std::to_string(p), {}});
        recorder.recordSetup(setup);
    }
    const double residentBefore = peakResidentMegabytes();

    // What the master's side does from here to its first task handed out.
    const auto start = Clock::now();
    const bench_mpi::TaskMatrix matrix(job, 1, bench_mpi::TaskOrder::RoundRobin);
    bench_mpi::MasterOptions options;
    options.alreadyStored = recorder.storedTasks(matrix.size());
    FirstBatchWorker worker;
    try {
        bench_mpi::runMaster(worker, matrix, recorder, options);
    } catch (const bench_mpi::FarmError&) {
        // the stub's way to end the master
    }
    if (!worker.firstTask) {
        std::fprintf(stderr, "no task was handed out\n");
        return 1;
    }
    std::printf("tasks %llu (%u experiments x %u planners x %u runs)\n",
                static_cast<unsigned long long>(matrix.size()), kExperiments, kPlanners, runs);
    std::printf("time to first task handed out: %.3f s\n",
                std::chrono::duration<double>(*worker.firstTask - start).count());
    std::printf("peak resident set of the process: %.1f MB (%.1f MB before the matrix)\n",
                peakResidentMegabytes(), residentBefore);
    for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(database.string() + suffix);
    return 0;
}
