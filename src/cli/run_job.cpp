#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>
#include <utility>

#include <ompl/util/Console.h>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/recorder.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/version.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"
#include "progress_line.hpp"
#include "stop_signals.hpp"

namespace bench_mpi {
namespace {

std::uint64_t chooseSeed() {
    std::random_device device;
    const std::uint64_t seed = (static_cast<std::uint64_t>(device()) << 31) ^ device();
    return seed == 0 ? 1 : seed;
}

// What changed between the job a database was made for and the job given now, as the first
// lines that differ.
std::string jobChanges(const std::string& was, const std::string& now) {
    std::istringstream before(was), after(now);
    std::string lineBefore, lineAfter, changes;
    int line = 0, shown = 0, differing = 0;
    while (true) {
        const bool moreBefore = static_cast<bool>(std::getline(before, lineBefore));
        const bool moreAfter = static_cast<bool>(std::getline(after, lineAfter));
        if (!moreBefore && !moreAfter) break;
        ++line;
        if (moreBefore && moreAfter && lineBefore == lineAfter) continue;
        ++differing;
        if (shown++ < 3)
            changes += "\n  line " + std::to_string(line) + ": was '" +
                       (moreBefore ? lineBefore : "(end of file)") + "', now '" +
                       (moreAfter ? lineAfter : "(end of file)") + "'";
    }
    if (differing > shown) changes += "\n  (" + std::to_string(differing) + " lines differ)";
    return changes;
}

// The job's store: a new database, or (with --resume) the one this job began, which must
// hold exactly this job. A database that exists is never overwritten. Returns the seed to
// use: the job's, the one chosen when the job began, or a new one.
ResultStore openStore(const OutputFiles& files, const Job& job, bool resume, std::uint64_t& seed) {
    std::error_code error;
    for (const auto& folder : {files.database.parent_path(), files.pathsDir}) {
        if (!folder.empty()) std::filesystem::create_directories(folder, error);
        if (error)
            throw JobError(
                {}, "cannot create output folder " + folder.string() + ": " + error.message());
    }
    const std::string db = files.database.string();
    try {
        if (!std::filesystem::exists(files.database)) {
            seed = job.seed ? *job.seed : chooseSeed();
            return ResultStore::create(files.database);
        }
        if (!resume)
            throw JobError({}, "database " + db +
                                   " already exists; bench_mpi never overwrites a database: run "
                                   "with --resume to go on with the job it holds, or give --out");
        ResultStore store = ResultStore::open(files.database);
        const auto version = store.jobValue("bench_mpi version");
        if (version != std::string(BENCH_MPI_VERSION))
            throw JobError({}, db + " was written by bench_mpi " + version.value_or("(unknown)") +
                                   ", this is " + BENCH_MPI_VERSION +
                                   ": runs of two versions would not mix; use another --out");
        const auto text = store.jobValue("job text");
        if (text != job.text)
            throw JobError({job.file.string(), 0}, "this job changed since " + db +
                                                       " was begun, so it cannot be resumed" +
                                                       jobChanges(text.value_or(""), job.text));
        seed = std::stoull(store.jobValue("seed").value_or("0"));
        return store;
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
    explicit SandboxExecutor(const JobSource& source)
        : job_(parseJob(source.text, source.file)), sandbox_(currentExecutable(), source) {}
    RunRecord run(const Task& task) override {
        // The helper answers by time_limit + grace + measurement_limit; the margin covers
        // building a problem.
        const BenchmarkSpec& benchmark = job_.experiments.at(task.experiment).benchmark;
        return sandbox_.run(task, benchmark.timeLimit + benchmark.grace +
                                      benchmark.measurementLimit + kHelperMarginSeconds);
    }

  private:
    static constexpr double kHelperMarginSeconds = 30;
    Job job_;
    Sandbox sandbox_;
};

// The job file goes as an absolute path: ranks started in another working directory (PBS and
// LSF start them in the home folder) resolve meshes and plugins beside it all the same.
JobSource sourceOf(const Job& job, const CommandLine& commandLine) {
    return JobSource{std::filesystem::absolute(job.file).string(),
                     job.text,
                     {commandLine.plugins.begin(), commandLine.plugins.end()}};
}

std::string resumeCommand(const CommandLine& commandLine) {
    return "bench_mpi --resume" +
           (commandLine.outPrefix ? " --out " + commandLine.outPrefix->string() : "") + " " +
           commandLine.jobFile.string();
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

struct MasterOutcome {
    int status = 0;
    bool workersBusy = false;  // stopped with runs in flight: the workers must be ended
};

// The master's side: checks the job, opens its store, then farms the tasks out through
// `transport`. `startLocalWorker` (when there is no mpirun) starts the one worker thread once
// the job has been checked.
MasterOutcome runMasterSide(Transport& transport, const CommandLine& commandLine, bool ownProcess,
                            const std::function<void(PreparedJob&)>& startLocalWorker) {
    std::unique_ptr<PreparedJob> prepared;
    std::uint64_t seed = 0;
    OutputFiles files;
    std::optional<JobRecorder> recorder;
    try {
        prepared = prepareJob(commandLine.jobFile, commandLine.plugins);
        const Job& job = prepared->job;
        files = outputFilesFor(job, commandLine.outPrefix);
        ResultStore store = openStore(files, job, commandLine.resume, seed);
        try {
            recorder.emplace(job, seed, files, std::move(store));
        } catch (const StoreError& e) {
            throw JobError({}, e.what());
        }
    } catch (const JobError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        if (!startLocalWorker) sendWorkersHome(transport);  // a local worker is not started yet
        return {2, false};
    }
    const Job& job = prepared->job;
    if (!job.seed)
        std::cerr << "seed " << seed << " (add `seed = " << seed
                  << "` to [benchmark] to repeat these runs)\n";
    for (const ExperimentSetupRecord& setup : prepared->setups) recorder->recordSetup(setup);

    const TaskMatrix matrix(job, seed, commandLine.order);
    MasterOptions options;
    options.start = sourceOf(job, commandLine);
    options.alreadyStored = recorder->storedTasks(matrix.size());
    const std::uint64_t storedBefore = options.alreadyStored.count;
    const std::uint64_t toRun = matrix.size() - storedBefore;
    if (storedBefore > 0)
        std::cerr << "resuming: " << storedBefore << " of " << matrix.size()
                  << " runs are stored already\n";
    std::cerr << toRun << " runs on " << transport.workerCount() << " worker"
              << (transport.workerCount() == 1 ? "" : "s") << "\n";
    ProgressLine progress(std::cerr, isatty(STDERR_FILENO), toRun);
    options.onRunStored = [&](const Task&, const RunRecord& run) {
        progress.runFinished(!exactlySolved(run));
    };
    const StopSignals stopSignals;
    options.stopRequested = [&] { return stopSignals.received(); };
    if (startLocalWorker) startLocalWorker(*prepared);

    bool progressFinished = false;
    auto finishProgress = [&] {
        if (!std::exchange(progressFinished, true)) progress.finish();
    };
    MasterReport report;
    // A failure of the job itself (the disk is full, every worker failed) stops it: what is
    // stored stays, the job is marked stopped with the reason (if the disk still takes that),
    // and --resume goes on once the cause is gone.
    auto stopOnFailure = [&](const std::string& reason) -> MasterOutcome {
        finishProgress();
        std::cerr << "bench_mpi: " << reason << "\n";
        try {
            recorder->markStopped(reason);
        } catch (const std::exception& e) {
            std::cerr << "bench_mpi: the job could not be marked stopped either: " << e.what()
                      << "\n";
        }
        std::cerr << "bench_mpi: stopped: " << storedBefore + report.runsStored << " of "
                  << matrix.size() << " runs are stored. Once the cause is gone, go on with:\n  "
                  << resumeCommand(commandLine) << "\n";
        return {1, report.runsInFlight > 0};
    };
    std::vector<ExperimentSummary> summaries;
    try {
        recorder->setJobState("running");
        report = runMaster(transport, matrix, *recorder, options);
        finishProgress();
        if (!report.storeFailure.empty()) return stopOnFailure(report.storeFailure);
        if (report.stopped)
            recorder->markStopped("stopped by signal " + std::to_string(stopSignals.signal()));
        summaries = recorder->finish();
        // Complete only once the logs are written: a job killed while writing them resumes.
        if (!report.stopped) recorder->setJobState("complete");
    } catch (const std::exception& e) {
        return stopOnFailure(e.what());
    }
    printJobSummary(files.database);
    printSummary(summaries, report, ownProcess, files);
    if (!report.stopped) return {0, false};
    std::cerr << "bench_mpi: stopped by signal " << stopSignals.signal() << ": "
              << storedBefore + report.runsStored << " of " << matrix.size() << " runs are stored ("
              << report.runsInFlight
              << " in flight were dropped); the logs hold what is done. To go on:\n  "
              << resumeCommand(commandLine) << "\n";
    return {kStoppedStatus, report.runsInFlight > 0};
}

}  // namespace

int runJob(const CommandLine& commandLine) {
    // Before MPI_Init: it runs lscpu through popen, the isolation probe starts a process, and
    // Open MPI warns about fork after init.
    NodeRecord node = describeLocalNode();
    node.isolation = commandLine.inProcess ? "in process" : isolationName(sandboxIsolation());
    // Planners' own messages would drown the progress line.
    if (!commandLine.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

    if (launchedByMpi()) {
        MpiTransport transport(nullptr, nullptr);
        if (transport.rank() != 0) {
            ignoreStopSignals();  // the master decides when to stop
            runWorker(transport, node,
                      [&](const JobSource& source) -> std::unique_ptr<TaskExecutor> {
                          if (commandLine.inProcess) return std::make_unique<WorkerJob>(source);
                          return std::make_unique<SandboxExecutor>(source);
                      });
            return 0;
        }
        if (transport.workerCount() > 0) {
            try {
                const MasterOutcome outcome = runMasterSide(transport, commandLine, true, {});
                // Workers busy with runs would keep mpirun waiting; the data is committed.
                if (outcome.workersBusy) transport.abortAll(outcome.status);
                return outcome.status;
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
        const MasterOutcome outcome =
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
        if (outcome.workersBusy) {
            // The worker thread is inside a run; its helper and run die with this process
            // (they are sent SIGKILL when their parent goes). Everything stored is committed.
            std::cerr.flush();
            _exit(outcome.status);
        }
        stopWorker();
        return outcome.status;
    } catch (...) {
        stopWorker();
        throw;
    }
}

}  // namespace bench_mpi
