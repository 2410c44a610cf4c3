#include "run_child.hpp"

#include <fcntl.h>
#include <linux/capability.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "bench_mpi/wire.hpp"
#include "process_tree.hpp"

namespace bench_mpi::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kConsoleTailBytes = 16 * 1024;
// How often the helper looks at a running child's memory and the clock: a bomb taking
// 1 GB/s gets about 5 MB past its cap.
constexpr auto kWatchInterval = std::chrono::milliseconds(5);
// How long pipes may stay open after the child is gone before the helper stops listening:
// its descendants are killed then, so only a process it handed them to elsewhere (over a
// socket, say) could hold them that long.
constexpr auto kDrainAfterExit = std::chrono::milliseconds(200);

// The descriptors a run's process finds its result pipe on, and in batch mode its task pipe.
constexpr int kRunResultFd = 3;
constexpr int kRunTaskFd = 4;

struct Pipe {
    int read = -1, write = -1;
};

Pipe makePipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw systemError("pipe");
    return {fds[0], fds[1]};
}

// The read end of a batch process's task pipe, and its result and output pipes' write ends.
struct RunPipes {
    int task = -1;  // -1: a process for one run, whose task it was forked with
    int result = -1, output = -1;
};

// A run's process holds its own pipes and nothing else the helper has: with the helper's
// pipes to its worker it could forge the helper's answers or take its tasks. Stdin reads
// /dev/null, stdout and stderr go to the output pipe, the result pipe is kRunResultFd (and
// a batch's task pipe kRunTaskFd).
void keepOnlyTheRunsDescriptors(RunPipes pipes) {
    // Above the numbers they go to first, wherever the helper's pipes happened to be.
    pipes.result = fcntl(pipes.result, F_DUPFD, kRunTaskFd + 1);
    pipes.output = fcntl(pipes.output, F_DUPFD, kRunTaskFd + 1);
    if (pipes.task >= 0) pipes.task = fcntl(pipes.task, F_DUPFD, kRunTaskFd + 1);
    const int nothing = open("/dev/null", O_RDONLY);
    dup2(nothing, STDIN_FILENO);
    dup2(pipes.output, STDOUT_FILENO);
    dup2(pipes.output, STDERR_FILENO);
    dup2(pipes.result, kRunResultFd);
    if (pipes.task >= 0) dup2(pipes.task, kRunTaskFd);
    close_range(pipes.task >= 0 ? kRunTaskFd + 1 : kRunResultFd + 1, ~0U, 0);
}

// A run as root could still reach the helper's pipes through /proc/<helper>/fd; without
// CAP_SYS_PTRACE it cannot open those of a process that is not dumpable (the helper is not).
void dropTracingCapability() {
    prctl(PR_CAPBSET_DROP, CAP_SYS_PTRACE);  // nor can it regain it by exec
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3]{};
    if (syscall(SYS_capget, &header, data) != 0) return;
    const std::uint32_t ptrace = ~(1u << (CAP_SYS_PTRACE % 32));
    auto& set = data[CAP_SYS_PTRACE / 32];
    set.effective &= ptrace;
    set.permitted &= ptrace;
    set.inheritable &= ptrace;
    syscall(SYS_capset, &header, data);
}

// The run's process cut off from the helper's: its own process group and descriptors, no
// tracing, the default crash signals. Returns the errno of joining its cgroup (0: joined).
int isolateRunProcess(const RunPipes& pipes, const RunCgroup* cgroup) {
    // Before anything is allocated: all of the run's memory is charged to its cgroup.
    const int joinError = cgroup ? cgroup->join() : 0;
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // a run never outlives its helper
    keepOnlyTheRunsDescriptors(pipes);
    dropTracingCapability();
    // A crash ends the run with its own signal: handlers the process inherited (Open MPI's
    // backtrace printer, a sanitizer's report) would turn it into an exit with a status.
    for (int crash : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(crash, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);  // the helper ignores it
    return joinError;
}

// The peak resident set of this process since it started or since resetPeak(), in bytes
// (VmHWM); getrusage's ru_maxrss keeps the peak of threads that have ended, which no reset
// clears.
std::uint64_t peakResidentBytes() {
    const std::string status = procFileText("/proc/self/status");
    const auto found = status.find("\nVmHWM:");
    unsigned long long kilobytes = 0;
    if (found == std::string::npos ||
        std::sscanf(status.c_str() + found + 7, "%llu", &kilobytes) != 1)
        return 0;
    return kilobytes * 1024;
}

// The peak starts again at what the process holds now: each run of a batch has its own.
void resetPeak() {
    const int fd = open("/proc/self/clear_refs", O_WRONLY | O_CLOEXEC);
    if (fd < 0) return;
    if (write(fd, "5", 1) != 1) {
    }
    close(fd);
}

double cpuSecondsNow() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return cpuSeconds(usage);
}

// Runs the task, streaming its progress samples and measurements to kRunResultFd as they come,
// then its record, with this process's peak memory and CPU time since the run began. False
// if something outside the planner's solve() failed (said in a Failed frame).
bool runStreaming(TaskRunner& runner, const Task& task, RunRequest request) {
    try {
        const double cpuAtStart = cpuSecondsNow();
        request.onProgressSample = [](const std::vector<std::string>& names,
                                      const std::vector<std::string>& values) {
            writeFrame(kRunResultFd, static_cast<int>(ChildMessage::ProgressSample),
                       encode(ProgressSample{names, values}));
        };
        request.onMeasured = [](const PropertyMap& properties) {
            writeFrame(kRunResultFd, static_cast<int>(ChildMessage::Measured), encode(properties));
        };
        RunRecord record = runPlanner(runner.problem(task.experiment), runner.registry(),
                                      runner.planner(task), request);
        record.progress.clear();  // already streamed
        record.properties["memory REAL"] = formatReal(peakResidentBytes() / (1024.0 * 1024.0));
        record.properties["cpu time REAL"] = formatReal(cpuSecondsNow() - cpuAtStart);
        writeFrame(kRunResultFd, static_cast<int>(ChildMessage::Final), encode(record));
        return true;
    } catch (...) {
        std::string what = "something that is not a std::exception was thrown";
        try {
            throw;
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        try {
            writeFrame(kRunResultFd, static_cast<int>(ChildMessage::Failed), encode(what));
        } catch (...) {
        }
        return false;
    }
}

// Ends a run's process: no destructors or atexit handlers of the helper's state.
[[noreturn]] void endRunProcess(int status) {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(status);
}

// The child: never returns. With a task pipe (batch mode) it runs every task that comes on
// it, until the pipe closes or a run fails outside solve().
[[noreturn]] void runChild(TaskRunner& runner, const Task& task, const RunRequest& request,
                           const RunPipes& pipes, const RunCgroup* cgroup) {
    if (const int joinError = isolateRunProcess(pipes, cgroup)) {
        errno = joinError;
        const std::string what =
            systemError("the run's process cannot join its memory cgroup").what();
        try {
            writeFrame(kRunResultFd, static_cast<int>(ChildMessage::Failed), encode(what));
        } catch (...) {
        }
        endRunProcess(1);
    }
    if (pipes.task < 0) endRunProcess(runStreaming(runner, task, request) ? 0 : 1);
    try {
        while (const auto frame = readFrame(kRunTaskFd, kControlFrameLimit)) {
            const Task next = decode<Task>(frame->payload);
            resetPeak();
            if (!runStreaming(runner, next, runner.request(next))) endRunProcess(1);
        }
    } catch (...) {
        endRunProcess(1);
    }
    endRunProcess(0);
}

// The last bytes a child printed.
class ConsoleTail {
  public:
    void append(const char* bytes, std::size_t size) {
        text_.append(bytes, size);
        if (text_.size() > 2 * kConsoleTailBytes) text_.erase(0, text_.size() - kConsoleTailBytes);
    }
    std::string text() const {
        return text_.size() > kConsoleTailBytes ? text_.substr(text_.size() - kConsoleTailBytes)
                                                : text_;
    }

  private:
    std::string text_;
};

// How a run's own record says it ended: one of the ends a run can see in itself (it returned,
// or solve() threw, out of memory or otherwise). Anything else is no record of ours.
Termination reportedTermination(const RunRecord& record) {
    const auto found = record.properties.find("termination ENUM");
    for (const Termination own :
         {Termination::Completed, Termination::MemoryLimit, Termination::Exception})
        if (found != record.properties.end() && found->second == enumText(own)) return own;
    throw FrameError("a record whose termination is not one a run reports");
}

// Everything the helper learns about one child.
struct Observation {
    std::optional<PropertyMap> measured;  // the latest, once solve() has returned
    std::optional<Clock::time_point> solveReturnedAt;
    std::optional<RunRecord> final;
    std::optional<std::string> failure;
    std::optional<std::string> malformed;  // what was wrong with bytes on the result pipe
    std::vector<std::string> progressNames;
    std::vector<std::vector<std::string>> progress;
    ConsoleTail console;
    std::optional<Termination> killedFor;
    std::optional<std::uint64_t> cgroupPeakBytes;  // its memory cgroup's, where it had one
    bool reaped = false;                           // wait4 has the child's status and rusage
    int waitStatus = 0;
    rusage usage{};
    double seconds = 0;    // fork (or the task, in a batch) to exit, as the helper saw it
    double cpuBefore = 0;  // a batch process's CPU seconds before this run

    void take(const Frame& frame) {
        switch (static_cast<ChildMessage>(frame.kind)) {
            case ChildMessage::ProgressSample: {
                auto sample = decode<ProgressSample>(frame.payload);
                progressNames = std::move(sample.names);
                progress.push_back(std::move(sample.values));
                break;
            }
            case ChildMessage::Measured:
                measured = decode<PropertyMap>(frame.payload);
                if (!solveReturnedAt) solveReturnedAt = Clock::now();
                break;
            case ChildMessage::Final: {
                RunRecord record = decode<RunRecord>(frame.payload);
                reportedTermination(record);  // checked before it counts as the record
                final = std::move(record);
                break;
            }
            case ChildMessage::Failed:
                failure = decode<std::string>(frame.payload);
                break;
            default:
                throw FrameError("a frame of unknown kind " + std::to_string(frame.kind));
        }
    }
};

// Reads what is there without blocking; false at end of file.
bool drain(int fd, const std::function<void(const char*, std::size_t)>& sink) {
    char buffer[65536];
    while (true) {
        const ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got > 0) {
            sink(buffer, static_cast<std::size_t>(got));
            continue;
        }
        if (got == 0) return false;
        if (errno == EINTR) continue;
        return errno == EAGAIN || errno == EWOULDBLOCK;
    }
}

Clock::time_point secondsAfter(Clock::time_point from, double seconds) {
    return from +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Watches the child until it has reported its whole record (it is then ended without waiting
// for its exit: tearing down an address space takes milliseconds) or is gone.
class ChildWatch {
  public:
    // `keepsRunning`: a batch's process, which waits for its next task once it has reported.
    ChildWatch(pid_t child, bool keepsRunning, const RunLimits& limits, int resultFd, int outputFd,
               std::size_t baselineRss, RunCgroup* cgroup, Observation& seen)
        : child_(child),
          keepsRunning_(keepsRunning),
          limits_(limits),
          resultFd_(resultFd),
          outputFd_(outputFd),
          baselineRss_(baselineRss),
          cgroup_(cgroup),
          seen_(seen) {}

    void run() {
        while (!seen_.final) {
            reapIfExited();
            // Gone: what it started goes with it (every pass, for those forked meanwhile), so
            // that pipes they hold close; take what is still in them.
            if (exitedAt_) killDescendants();
            if (exitedAt_ &&
                ((!resultOpen_ && !outputOpen_) || Clock::now() - *exitedAt_ > kDrainAfterExit))
                break;
            waitForBytes();
            if (!readResults()) break;
            readConsole();
            if (!exitedAt_) enforceLimits();
        }
        // It is done; its exit is reaped later. A batch's process goes on, what it started not.
        if (seen_.final) killDescendants(keepsRunning_ ? child_ : 0);
        if (cgroup_) noteCgroup();
    }

  private:
    void reapIfExited() {
        if (exitedAt_ || wait4(child_, &seen_.waitStatus, WNOHANG, &seen_.usage) != child_) return;
        seen_.reaped = true;
        exitedAt_ = Clock::now();
        seen_.seconds = std::chrono::duration<double>(*exitedAt_ - start_).count();
    }

    void waitForBytes() {
        pollfd fds[2];
        nfds_t count = 0;
        if (resultOpen_) fds[count++] = {resultFd_, POLLIN, 0};
        if (outputOpen_) fds[count++] = {outputFd_, POLLIN, 0};
        if (count > 0)
            poll(fds, count, static_cast<int>(kWatchInterval.count()));
        else
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }

    // False: stop watching (the run sent bytes that are no result after its record).
    bool readResults() {
        if (!resultOpen_) return true;
        try {
            resultOpen_ = drain(resultFd_, [&](const char* bytes, std::size_t size) {
                for (const Frame& frame : frames_.append(bytes, size)) seen_.take(frame);
            });
        } catch (const std::exception& e) {  // bytes no run of ours writes
            if (seen_.final) return false;   // what came after its record is ignored
            seen_.malformed = e.what();
            resultOpen_ = false;
            stop(Termination::MalformedResult);
        }
        return true;
    }

    void readConsole() {
        if (outputOpen_)
            outputOpen_ = drain(outputFd_, [&](const char* bytes, std::size_t size) {
                seen_.console.append(bytes, size);
            });
    }

    // Every kWatchInterval: the clock, the cgroup's OOM kills, the run's resident memory.
    void enforceLimits() {
        const auto now = Clock::now();
        if (now - lastLook_ < kWatchInterval) return;
        lastLook_ = now;
        if (now >= deadline())
            stop(seen_.solveReturnedAt ? Termination::MeasurementTimeout
                                       : Termination::HardTimeout);
        if (cgroup_) {
            cgroup_->sample();
            if (cgroup_->oomKilled()) stop(Termination::MemoryLimit);
        }
        // The backstop where a cgroup caps memory: a run as root can move its processes out.
        if (descendantsResidentBytes(baselineRss_) > limits_.memoryBytes)
            stop(Termination::MemoryLimit);
    }

    // solve() has until time_limit + grace; once it has returned, simplifying and measuring
    // have measurement_limit of their own.
    Clock::time_point deadline() const {
        return seen_.solveReturnedAt
                   ? secondsAfter(*seen_.solveReturnedAt, limits_.measurementSeconds)
                   : secondsAfter(start_, limits_.hardTimeSeconds());
    }

    void stop(Termination reason) {
        if (!seen_.killedFor) seen_.killedFor = reason;
        killDescendants();
    }

    void noteCgroup() {
        // The kernel killed a process of the run (the run's own, say) before the helper looked.
        if (!seen_.final && !seen_.killedFor && cgroup_->oomKilled())
            seen_.killedFor = Termination::MemoryLimit;
        cgroup_->sample();
        seen_.cgroupPeakBytes = cgroup_->peakBytes();
    }

    const pid_t child_;
    const bool keepsRunning_;
    const RunLimits& limits_;
    const int resultFd_, outputFd_;
    const std::size_t baselineRss_;
    RunCgroup* const cgroup_;
    Observation& seen_;
    const Clock::time_point start_ = Clock::now();
    Clock::time_point lastLook_ = start_;
    std::optional<Clock::time_point> exitedAt_;
    FrameReader frames_{kResultFrameLimit};
    bool resultOpen_ = true, outputOpen_ = true;
};

// What the run had reported of itself (its record, or what it had measured), with the task's
// id and seed and the progress it streamed.
RunRecord reportedRecord(const Task& task, Observation& seen) {
    RunRecord record;
    if (seen.final)
        record = std::move(*seen.final);
    else if (seen.measured)
        record.properties = *seen.measured;
    record.taskId = task.id;
    record.properties["task id INTEGER"] = std::to_string(task.id);
    record.properties["run seed INTEGER"] = std::to_string(task.seed);
    record.progressNames = seen.progressNames;
    record.progress = std::move(seen.progress);
    return record;
}

// What ended the run: the helper's kill, else the run's own record, else its exit.
Termination terminationOf(const Observation& seen, const RunRecord& record) {
    if (seen.killedFor) return *seen.killedFor;
    if (seen.final) return reportedTermination(record);
    if (WIFSIGNALED(seen.waitStatus)) return Termination::Signal;
    if (seen.failure) return Termination::Exception;
    return Termination::ExitWithoutResult;
}

void markTermination(PropertyMap& properties, Termination termination, const Observation& seen) {
    if (termination == Termination::Signal)
        properties["termination signal INTEGER"] = std::to_string(WTERMSIG(seen.waitStatus));
    // A run that sent bytes that are no result is a crash, whatever it said before.
    const bool solveReturned = seen.measured && termination != Termination::MalformedResult;
    if (termination != Termination::Completed && !seen.final)
        markUnfinished(properties, termination, solveReturned, seen.seconds);
    else
        properties["termination ENUM"] = enumText(termination);
}

// The run process's peak resident set and its CPU time: what it measured of itself at its
// end, or what wait4 reports of it when it did not get there. In a cgroup, the peak is the
// most its processes held at once, beyond what they share with the helper.
void markResourceUse(PropertyMap& properties, const Observation& seen) {
    if (!seen.final) {
        properties["memory REAL"] = formatReal(seen.usage.ru_maxrss / 1024.0);
        properties["cpu time REAL"] = formatReal(cpuSeconds(seen.usage) - seen.cpuBefore);
    }
    if (seen.cgroupPeakBytes)
        properties["memory REAL"] = formatReal(*seen.cgroupPeakBytes / (1024.0 * 1024.0));
}

// For a run that did not complete: what it printed last and what went wrong.
std::string whyItEnded(const Observation& seen) {
    std::string why = seen.console.text();
    if (seen.failure) why += "\nbench_mpi: " + *seen.failure + "\n";
    if (seen.malformed)
        why += "\nbench_mpi: the run's process sent a malformed result (" + *seen.malformed +
               "); it was killed\n";
    return why;
}

// One record from what was seen, with a truthful status and termination reason.
RunRecord recordOf(const Task& task, Observation& seen) {
    RunRecord record = reportedRecord(task, seen);
    const Termination termination = terminationOf(seen, record);
    markTermination(record.properties, termination, seen);
    markResourceUse(record.properties, seen);
    if (termination != Termination::Completed) record.consoleTail += whyItEnded(seen);
    return record;
}

// The CPU time a process has used so far (/proc/<pid>/stat's utime and stime); 0 if it is gone.
double processCpuSeconds(pid_t pid) {
    const std::string text = procFileText("/proc/" + std::to_string(pid) + "/stat");
    const auto afterName = text.rfind(')');
    if (afterName == std::string::npos) return 0;
    // After the name: state (the 3rd field of the line), then utime and stime (the 14th, 15th).
    unsigned long long user = 0, system = 0;
    if (std::sscanf(text.c_str() + afterName + 1,
                    " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &user, &system) != 2)
        return 0;
    return static_cast<double>(user + system) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace

// A run's process, forked from the helper, and the helper's (non-blocking) ends of its pipes.
struct RunProcess {
    pid_t pid;
    int taskFd;  // a batch's; -1 for a process of one run
    int resultFd, outputFd;
    std::uint64_t inheritedRss;
    std::uint32_t experiment, planner;  // a batch runs the tasks of one planner instance

    void closePipes() const {
        for (const int fd : {taskFd, resultFd, outputFd})
            if (fd >= 0) close(fd);
    }
};

namespace {

RunProcess forkRun(TaskRunner& runner, const Task& task, const RunRequest& request,
                   const RunCgroup* cgroup, bool batch) {
    const Pipe result = makePipe();
    const Pipe output = makePipe();
    const Pipe tasks = batch ? makePipe() : Pipe{};
    std::cout.flush();
    std::fflush(nullptr);  // nothing of the helper's buffers may be printed twice
    const pid_t child = fork();
    if (child < 0) throw systemError("fork");
    if (child == 0)
        runChild(runner, task, request, {tasks.read, result.write, output.write}, cgroup);
    setpgid(child, child);  // also here, so that a kill never races the child's own call
    // What the run inherited: the child's own resident set just after fork (the pages whose
    // mappings fork copied), not the helper's, which also holds file pages the child has not
    // mapped yet and would let a run take that much more than its cap.
    const std::uint64_t inheritedRss = residentBytes(child);
    for (const int end : {result.write, output.write, tasks.read})
        if (end >= 0) close(end);
    fcntl(result.read, F_SETFL, O_NONBLOCK);
    fcntl(output.read, F_SETFL, O_NONBLOCK);
    return {child,        tasks.write,     result.read, output.read,
            inheritedRss, task.experiment, task.planner};
}

}  // namespace

IsolatedRuns::IsolatedRuns() {
    // Whatever a run starts stays below this process, to be counted and ended with the run.
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    signal(SIGPIPE, SIG_IGN);
    if (!cgroupsDisabled()) cgroups_ = RunCgroups::find();
}

IsolatedRuns::~IsolatedRuns() { finish(); }

void IsolatedRuns::finish() {
    if (process_) process_->closePipes();  // a batch's process ends at the end of its tasks
    process_.reset();
    killAndReapDescendants();
    cgroup_.reset();  // emptied (of what a run as root moved in from elsewhere) and removed
}

bool IsolatedRuns::batchGoesOn(const Task& task) const {
    return process_ && process_->taskFd >= 0 && process_->experiment == task.experiment &&
           process_->planner == task.planner;
}

RunRecord IsolatedRuns::run(TaskRunner& runner, const Task& task) {
    const RunRequest request = runner.request(task);
    const bool batch = runner.job().experiments.at(task.experiment).benchmark.batch;
    Observation seen;
    if (batch && batchGoesOn(task)) {
        killDescendants(process_->pid);  // what its last run started
        if (cgroup_) cgroup_->resetPeak();
        seen.cpuBefore = processCpuSeconds(process_->pid);
        try {
            writeFrame(process_->taskFd, static_cast<int>(ChildMessage::Task), encode(task));
        } catch (const std::exception&) {  // it ended after its last run: a new one
            finish();
        }
    } else {
        finish();
    }
    if (!process_) {
        seen.cpuBefore = 0;
        runner.problem(task.experiment);  // built here, shared by every child
        if (cgroups_) cgroup_.emplace(cgroups_->create(request.limits.memoryBytes));
        process_ = std::make_unique<RunProcess>(
            forkRun(runner, task, request, cgroup_ ? &*cgroup_ : nullptr, batch));
        if (batch) writeFrame(process_->taskFd, static_cast<int>(ChildMessage::Task), encode(task));
    }
    ChildWatch(process_->pid, batch, request.limits, process_->resultFd, process_->outputFd,
               process_->inheritedRss, cgroup_ ? &*cgroup_ : nullptr, seen)
        .run();
    // A process of one run is reaped at the next run's start, once it has reported; a batch's
    // goes on after a record, and is replaced after anything else.
    if (seen.reaped || !seen.final || seen.killedFor || !batch) {
        const bool reaped = seen.reaped;
        if (!batch) {
            process_->closePipes();
            process_->resultFd = process_->outputFd = -1;
        }
        if (reaped || batch) finish();
    }
    return recordOf(task, seen);
}

}  // namespace bench_mpi::sandbox
