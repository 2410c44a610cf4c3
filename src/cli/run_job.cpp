#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <thread>
#include <utility>

#include <ompl/util/Console.h>

#include "bench_mpi/mpi.hpp"
#include "bench_mpi/recorder.hpp"
#include "bench_mpi/run.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/version.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"
#include "progress_line.hpp"
#include "stop_signals.hpp"

namespace bench_mpi::cli {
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
            return createJobStore(job, seed, files.database);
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

// A batch runs the runs of one planner instance in a row (docs/sandbox.md#batch-mode).
TaskOrder handOutOrder(const CommandLine& commandLine, const Job& job) {
    if (commandLine.order) return *commandLine.order;
    const bool batch = std::any_of(job.experiments.begin(), job.experiments.end(),
                                   [](const ExperimentSpec& e) { return e.benchmark.batch; });
    return batch ? TaskOrder::Ompl : TaskOrder::RoundRobin;
}

bool exactlySolved(const RunRecord& run) {
    const auto solved = run.properties.find("solved BOOLEAN");
    return solved != run.properties.end() && solved->second == "1";
}

// How a worker runs the tasks of the job it is sent: each in a sandbox (the default), or in
// its own process (--in-process).
TaskExecutor executorFor(const JobSource& source, bool inProcess) {
    if (inProcess)
        return [runs = std::make_shared<InProcessRuns>(source)](const Task& task) {
            return runs->run(task);
        };
    return [runs = std::make_shared<SandboxedRuns>(source)](const Task& task) {
        return runs->run(task);
    };
}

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

// After the summary table, on the same stream (stdout): mpirun forwards stdout and stderr each
// on its own, so lines on stderr would land inside the table.
void printSummary(const std::vector<ExperimentSummary>& experiments, const MasterReport& report,
                  bool masterHasItsOwnProcess, const OutputFiles& files) {
    char line[512];
    for (const ExperimentSummary& experiment : experiments) {
        std::snprintf(line, sizeof line,
                      "experiment %s: %llu runs in %.1f s, %.1f s of planning summed\n",
                      experiment.name.c_str(), static_cast<unsigned long long>(experiment.runs),
                      experiment.wallSeconds, experiment.computeSeconds);
        std::cout << line;
    }
    const double cpu = masterHasItsOwnProcess ? report.processCpuSeconds : report.threadCpuSeconds;
    std::snprintf(line, sizeof line, "master: %.2f s CPU in %.1f s (%.2f%% of a core)%s\n", cpu,
                  report.wallSeconds, report.wallSeconds > 0 ? 100 * cpu / report.wallSeconds : 0.0,
                  report.rejectedResults ? ", some results rejected (see warnings)" : "");
    std::cout << line << "database: " << files.database.string() << "\n";
    for (const auto& log : files.logs) std::cout << "log: " << log.string() << "\n";
    std::cout.flush();
}

// A job that passed its checks, with its store open and its recorder made.
struct OpenedJob {
    std::unique_ptr<PreparedJob> prepared;
    OutputFiles files;
    std::uint64_t seed = 0;
    std::optional<JobRecorder> recorder;
};

// Throws JobError for the job or a store that is not the job's.
void openJob(const CommandLine& commandLine, OpenedJob& opened) {
    opened.prepared = prepareJob(commandLine);
    const Job& job = opened.prepared->job;
    opened.files = outputFilesFor(job, commandLine.outPrefix);
    ResultStore store = openStore(opened.files, job, commandLine.resume, opened.seed);
    try {
        opened.recorder.emplace(job, opened.files, std::move(store));
    } catch (const StoreError& e) {
        throw JobError({}, e.what());
    }
}

struct MasterOutcome {
    int status = 0;
    bool workersBusy = false;  // stopped with runs in flight: the workers must be ended
};

// Farms the tasks of an opened job out through a transport, with a progress line, and says
// how it went: done, stopped by a signal, or stopped by a failure of the job itself.
class Farm {
  public:
    Farm(Transport& transport, const CommandLine& commandLine, OpenedJob& opened)
        : transport_(transport),
          commandLine_(commandLine),
          opened_(opened),
          recorder_(*opened.recorder),
          matrix_(opened.prepared->job, opened.seed,
                  handOutOrder(commandLine, opened.prepared->job)) {
        options_.start = sourceOf(opened.prepared->job, commandLine);
        options_.alreadyStored = recorder_.storedTasks(matrix_.size());
        storedBefore_ = options_.alreadyStored.count;
        const std::uint64_t toRun = matrix_.size() - storedBefore_;
        if (storedBefore_ > 0)
            std::cerr << "resuming: " << storedBefore_ << " of " << matrix_.size()
                      << " runs are stored already\n";
        std::cerr << toRun << " runs on " << transport.workerCount() << " worker"
                  << (transport.workerCount() == 1 ? "" : "s") << "\n";
        progress_.emplace(std::cerr, isatty(STDERR_FILENO), toRun);
        options_.onRunStored = [this](const Task&, const RunRecord& run) {
            progress_->runFinished(!exactlySolved(run));
        };
        stopSignals_.emplace();
        options_.stopRequested = [this] { return stopSignals_->received(); };
    }

    MasterOutcome run(bool ownProcess) {
        std::vector<ExperimentSummary> summaries;
        try {
            recorder_.setJobState("running");
            report_ = runMaster(transport_, matrix_, recorder_, options_);
            finishProgress();
            if (!report_.storeFailure.empty()) return stopOnFailure(report_.storeFailure);
            if (report_.stopped)
                recorder_.markStopped("stopped by signal " +
                                      std::to_string(stopSignals_->signal()));
            summaries = recorder_.finish();
            // Complete only once the logs are written: a job killed while writing them resumes.
            if (!report_.stopped) recorder_.setJobState("complete");
        } catch (const std::exception& e) {
            return stopOnFailure(e.what());
        }
        printJobSummary(opened_.files.database);
        printSummary(summaries, report_, ownProcess, opened_.files);
        if (!report_.stopped) return {0, false};
        std::cerr << "bench_mpi: stopped by signal " << stopSignals_->signal() << ": "
                  << storedNow() << " of " << matrix_.size() << " runs are stored ("
                  << report_.runsInFlight
                  << " in flight were dropped); the logs hold what is done. To go on:\n  "
                  << resumeCommand(commandLine_) << "\n";
        return {kStoppedStatus, report_.runsInFlight > 0};
    }

  private:
    std::uint64_t storedNow() const { return storedBefore_ + report_.runsStored; }

    void finishProgress() {
        if (!std::exchange(progressFinished_, true)) progress_->finish();
    }

    // A failure of the job itself (the disk is full, every worker failed) stops it: what is
    // stored stays, the job is marked stopped with the reason (if the disk still takes that),
    // and --resume goes on once the cause is gone.
    MasterOutcome stopOnFailure(const std::string& reason) {
        finishProgress();
        std::cerr << "bench_mpi: " << reason << "\n";
        try {
            recorder_.markStopped(reason);
        } catch (const std::exception& e) {
            std::cerr << "bench_mpi: the job could not be marked stopped either: " << e.what()
                      << "\n";
        }
        std::cerr << "bench_mpi: stopped: " << storedNow() << " of " << matrix_.size()
                  << " runs are stored. Once the cause is gone, go on with:\n  "
                  << resumeCommand(commandLine_) << "\n";
        return {1, report_.runsInFlight > 0};
    }

    Transport& transport_;
    const CommandLine& commandLine_;
    OpenedJob& opened_;
    JobRecorder& recorder_;
    const TaskMatrix matrix_;
    MasterOptions options_;
    std::uint64_t storedBefore_ = 0;
    std::optional<ProgressLine> progress_;
    std::optional<StopSignals> stopSignals_;  // from the moment the runs are announced
    bool progressFinished_ = false;
    MasterReport report_;
};

// The master's side: checks the job, opens its store, then farms the tasks out through
// `transport`. `startLocalWorker` (when there is no mpirun) starts the one worker thread once
// the job has been checked.
MasterOutcome runMasterSide(Transport& transport, const CommandLine& commandLine, bool ownProcess,
                            const std::function<void(PreparedJob&)>& startLocalWorker) {
    OpenedJob opened;
    try {
        openJob(commandLine, opened);
    } catch (const JobError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        if (!startLocalWorker) sendWorkersHome(transport);  // a local worker is not started yet
        return {2, false};
    }
    const Job& job = opened.prepared->job;
    if (!job.seed)
        std::cerr << "seed " << opened.seed << " (add `seed = " << opened.seed
                  << "` to [benchmark] to repeat these runs)\n";
    for (const ExperimentSetupRecord& setup : opened.prepared->setups)
        opened.recorder->recordSetup(setup);
    Farm farm(transport, commandLine, opened);
    if (startLocalWorker) startLocalWorker(*opened.prepared);
    return farm.run(ownProcess);
}

// With mpirun: rank 0 is the master, the others workers. Nothing if there is no worker rank
// (`mpirun -n 1`), for the caller to run the job locally.
std::optional<int> runOverMpi(const CommandLine& commandLine, const NodeRecord& node) {
    MpiTransport transport(nullptr, nullptr);
    if (transport.rank() != 0) {
        ignoreStopSignals();  // the master decides when to stop
        runWorker(transport, node, [&](const JobSource& source) {
            return executorFor(source, commandLine.inProcess);
        });
        return 0;
    }
    if (transport.workerCount() == 0) return std::nullopt;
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

// Without mpirun: the master here, and one worker in a thread of this process. With
// --in-process it runs on the problems the master built to check the job.
int runLocally(const CommandLine& commandLine, const NodeRecord& node) {
    LocalLink link;
    std::thread worker;
    auto stopWorker = [&] {
        if (!worker.joinable()) return;
        link.stopWorker();
        worker.join();
    };
    auto startWorker = [&](PreparedJob& prepared) {
        TaskRunner* runner = prepared.runner.get();
        worker = std::thread([&link, &node, &commandLine, runner] {
            runWorker(link.worker(), node, [&](const JobSource& source) -> TaskExecutor {
                if (commandLine.inProcess)
                    return [runner](const Task& task) { return runner->run(task); };
                return executorFor(source, false);
            });
        });
    };
    try {
        const MasterOutcome outcome = runMasterSide(link.master(), commandLine, false, startWorker);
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

}  // namespace

int runJob(const CommandLine& commandLine) {
    // Before MPI_Init: it runs lscpu through popen, the isolation probe starts a process, and
    // Open MPI warns about fork after init.
    NodeRecord node = describeLocalNode();
    node.isolation = commandLine.inProcess ? "in process" : isolationName(sandboxIsolation());
    // Planners' own messages would drown the progress line.
    if (!commandLine.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    if (launchedByMpi())
        if (const std::optional<int> status = runOverMpi(commandLine, node)) return *status;
    return runLocally(commandLine, node);  // also `mpirun -n 1`: no worker rank
}

}  // namespace bench_mpi::cli
