#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <random>
#include <thread>

#include <ompl/util/Console.h>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/recorder.hpp"
#include "bench_mpi/sandbox.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"
#include "progress_line.hpp"

namespace bench_mpi {
namespace {

std::uint64_t chooseSeed() {
    std::random_device device;
    const std::uint64_t seed = (static_cast<std::uint64_t>(device()) << 31) ^ device();
    return seed == 0 ? 1 : seed;
}

// Output folders are created; a database that exists is refused before any run.
ResultStore createStore(const OutputFiles& files) {
    std::error_code error;
    for (const auto& folder : {files.database.parent_path(), files.pathsDir}) {
        if (!folder.empty()) std::filesystem::create_directories(folder, error);
        if (error)
            throw JobError(
                {}, "cannot create output folder " + folder.string() + ": " + error.message());
    }
    try {
        return ResultStore::create(files.database);
    } catch (const StoreError& e) {
        throw JobError({}, e.what());
    }
}

bool exactlySolved(const RunRecord& run) {
    const auto solved = run.properties.find("solved BOOLEAN");
    return solved != run.properties.end() && solved->second == "1";
}

// Runs tasks in this process (--in-process), on problems it has built.
class InProcessExecutor : public TaskExecutor {
  public:
    explicit InProcessExecutor(TaskRunner& runner) : runner_(runner) {}
    RunRecord run(const Task& task) override { return runner_.run(task); }

  private:
    TaskRunner& runner_;
};

// An MPI worker's own copy of the job (--in-process), parsed from what the master sent; each
// experiment's problem is built at its first task.
class WorkerJob : public TaskExecutor {
  public:
    explicit WorkerJob(const JobSource& source)
        : job_(parseJob(source.text, source.file)),
          registry_(plannerRegistryFor(job_, {source.plugins.begin(), source.plugins.end()})),
          runner_(job_, registry_) {}
    RunRecord run(const Task& task) override { return runner_.run(task); }

  private:
    Job job_;
    PlannerRegistry registry_;
    TaskRunner runner_;
};

// Every run in a process of its own (the default).
class SandboxExecutor : public TaskExecutor {
  public:
    explicit SandboxExecutor(const JobSource& source) : sandbox_(currentExecutable(), source) {}
    RunRecord run(const Task& task) override { return sandbox_.run(task); }

  private:
    Sandbox sandbox_;
};

JobSource sourceOf(const Job& job, const CommandLine& commandLine) {
    return JobSource{
        job.file.string(), job.text, {commandLine.plugins.begin(), commandLine.plugins.end()}};
}

void printSummary(const std::vector<ExperimentSummary>& experiments, const MasterReport& report,
                  bool masterHasItsOwnProcess, const OutputFiles& files) {
    for (const ExperimentSummary& experiment : experiments)
        std::fprintf(stderr, "experiment %s: %llu runs in %.1f s, %.1f s of planning summed\n",
                     experiment.name.c_str(), static_cast<unsigned long long>(experiment.runs),
                     experiment.wallSeconds, experiment.computeSeconds);
    const double cpu = masterHasItsOwnProcess ? report.processCpuSeconds : report.threadCpuSeconds;
    std::fprintf(stderr, "master: %.2f s CPU in %.1f s (%.2f%% of a core)%s\n", cpu,
                 report.wallSeconds, report.wallSeconds > 0 ? 100 * cpu / report.wallSeconds : 0.0,
                 report.rejectedResults ? ", some results rejected (see warnings)" : "");
    std::cerr << "database: " << files.database.string() << "\n";
    for (const auto& log : files.logs) std::cerr << "log: " << log.string() << "\n";
}

// The master's side: checks the job, creates the outputs, then farms the tasks out through
// `transport`. `startLocalWorker` (when there is no mpirun) starts the one worker thread once
// the job has been checked.
int runMasterSide(Transport& transport, const CommandLine& commandLine, bool ownProcess,
                  const std::function<void(PreparedJob&)>& startLocalWorker) {
    std::unique_ptr<PreparedJob> prepared;
    std::uint64_t seed = 0;
    OutputFiles files;
    std::optional<JobRecorder> recorder;
    try {
        prepared = prepareJob(commandLine.jobFile, commandLine.plugins);
        const Job& job = prepared->job;
        seed = job.seed ? *job.seed : chooseSeed();
        files = outputFilesFor(job, commandLine.outPrefix);
        recorder.emplace(job, seed, files, createStore(files));
    } catch (const JobError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        if (!startLocalWorker) sendWorkersHome(transport);  // a local worker is not started yet
        return 2;
    }
    const Job& job = prepared->job;
    if (!job.seed)
        std::cerr << "seed " << seed << " (add `seed = " << seed
                  << "` to [benchmark] to repeat these runs)\n";
    for (const ExperimentSetupRecord& setup : prepared->setups) recorder->recordSetup(setup);

    const TaskMatrix matrix(job, seed, commandLine.order);
    std::cerr << matrix.size() << " runs on " << transport.workerCount() << " worker"
              << (transport.workerCount() == 1 ? "" : "s") << "\n";
    ProgressLine progress(std::cerr, isatty(STDERR_FILENO), matrix.size());
    MasterOptions options;
    options.start = sourceOf(job, commandLine);
    options.onRunStored = [&](const Task&, const RunRecord& run) {
        progress.runFinished(!exactlySolved(run));
    };
    if (startLocalWorker) startLocalWorker(*prepared);
    const MasterReport report = runMaster(transport, matrix, *recorder, options);
    progress.finish();
    printSummary(recorder->finish(), report, ownProcess, files);
    return 0;
}

}  // namespace

int runJob(const CommandLine& commandLine) {
    // Before MPI_Init: it runs lscpu through popen, and Open MPI warns about fork after init.
    const NodeRecord node = describeLocalNode();
    // Planners' own messages would drown the progress line.
    if (!commandLine.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    if (launchedByMpi()) {
        MpiTransport transport(nullptr, nullptr);
        if (transport.rank() != 0) {
            runWorker(transport, node,
                      [&](const JobSource& source) -> std::unique_ptr<TaskExecutor> {
                          if (commandLine.inProcess) return std::make_unique<WorkerJob>(source);
                          return std::make_unique<SandboxExecutor>(source);
                      });
            return 0;
        }
        if (transport.workerCount() > 0) {
            try {
                return runMasterSide(transport, commandLine, true, {});
            } catch (const std::exception& e) {
                // Every run stored so far is committed; the workers cannot go on alone.
                std::cerr << "bench_mpi: " << e.what() << "\n";
                transport.abortAll(1);
            }
        }
        // `mpirun -n 1`: the master and one local worker, as without mpirun.
    }

    LocalLink link;
    std::thread worker;
    auto stopWorker = [&] {
        if (!worker.joinable()) return;
        link.master().send(1, MessageKind::Stop, {});
        worker.join();
    };
    try {
        const int status =
            runMasterSide(link.master(), commandLine, false, [&](PreparedJob& prepared) {
                TaskRunner* runner = prepared.runner.get();
                worker = std::thread([&link, &node, &commandLine, runner] {
                    runWorker(link.worker(), node,
                              [&](const JobSource& source) -> std::unique_ptr<TaskExecutor> {
                                  if (commandLine.inProcess)
                                      return std::make_unique<InProcessExecutor>(*runner);
                                  return std::make_unique<SandboxExecutor>(source);
                              });
                });
            });
        stopWorker();
        return status;
    } catch (...) {
        stopWorker();
        throw;
    }
}

}  // namespace bench_mpi
