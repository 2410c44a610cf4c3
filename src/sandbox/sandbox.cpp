#include "bench_mpi/sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bench_mpi/wire.hpp"
#include "helper_protocol.hpp"
#include "memory_cgroup.hpp"
#include "process_tree.hpp"
#include "run_child.hpp"

extern char** environ;

namespace bench_mpi::sandbox {
namespace {

// What a helper that stalled did not do.
std::string notAnsweredWithin(double seconds) {
    return "the sandbox helper did not answer within " + formatReal(seconds) + " s";
}

// A descriptor numbered above the ones the helper's are dup2()ed to, so that dup2 always
// makes a fresh copy (which drops close-on-exec).
int aboveHelperDescriptors(int fd) {
    const int moved = fcntl(fd, F_DUPFD_CLOEXEC, 10);
    close(fd);
    return moved;
}

// What the child of clone() does, all of it prepared beforehand: it shares the worker's
// memory until it calls execve, so it may make system calls and nothing else.
struct NamespaceLaunch {
    const char* program = nullptr;  // nullptr: a probe, which ends once its /proc is mounted
    char** argv = nullptr;
    char** environment = nullptr;
    int taskFd = -1, resultFd = -1;
    int error = 0;  // errno of the step that failed, written by the child
};

// The first process of a new PID namespace and mount namespace: it mounts a /proc of its
// own, so that the pids the helper reads there are those of its namespace.
int launchInNamespace(void* argument) {
    NamespaceLaunch& launch = *static_cast<NamespaceLaunch*>(argument);
    // Private first: the new /proc must not propagate to the system's mounts.
    if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, nullptr) != 0) {
        launch.error = errno;
        _exit(127);
    }
    if (!launch.program) _exit(0);
    if (dup2(launch.taskFd, kHelperTaskFd) < 0 || dup2(launch.resultFd, kHelperResultFd) < 0) {
        launch.error = errno;
        _exit(127);
    }
    execve(launch.program, launch.argv, launch.environment);
    launch.error = errno;
    _exit(127);
}

// Starts `launch` as PID 1 of new PID and mount namespaces; -1 if the kernel does not allow
// it (no privilege, no namespaces) or the child could not get its /proc.
pid_t cloneIntoNamespace(NamespaceLaunch& launch) {
    std::vector<char> stack(64 * 1024);
    // Every signal blocked meanwhile: no handler of the worker may run in the child, which
    // shares its memory. The helper unblocks them as it starts.
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    const pid_t pid = clone(launchInNamespace, stack.data() + stack.size(),
                            CLONE_NEWPID | CLONE_NEWNS | CLONE_VM | CLONE_VFORK | SIGCHLD, &launch);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (pid > 0 && launch.error != 0) {
        waitpid(pid, nullptr, 0);
        return -1;
    }
    return pid;
}

bool pidNamespacesWork() {
    NamespaceLaunch probe;
    const pid_t pid = cloneIntoNamespace(probe);
    if (pid < 0) return false;
    int status = 0;
    return waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Writes a frame to the helper. A helper that is gone makes it an error (EPIPE), never the
// worker's death: SIGPIPE is blocked in this thread for the write, and one it raised is taken
// before the signal is unblocked.
void writeToHelper(int fd, HelperMessage kind, const std::string& payload) {
    sigset_t pipeSignal, old;
    sigemptyset(&pipeSignal);
    sigaddset(&pipeSignal, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipeSignal, &old);
    std::optional<std::runtime_error> failed;
    try {
        writeFrame(fd, static_cast<int>(kind), payload);
    } catch (const std::runtime_error& e) {
        failed = e;
        const timespec now{0, 0};
        sigtimedwait(&pipeSignal, nullptr, &now);
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (failed) throw *failed;
}

// A job error the helper met (a mesh missing on this node): the worker's failure, not the
// helper's, so it goes past the attempts' handling to the worker.
class HelperJobFailure : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// What a helper's answer says: the task's record, or why it is none.
struct HelperAnswer {
    std::optional<RunRecord> record;
    std::string failure;
    bool helperEnded = false;  // its failure was its last word
};

// Throws HelperJobFailure for a job error the helper met; throws on a malformed payload.
HelperAnswer decodeAnswer(const Frame& frame, const Task& task) {
    switch (static_cast<HelperMessage>(frame.kind)) {
        case HelperMessage::JobFailure:
            throw HelperJobFailure(decode<std::string>(frame.payload));
        case HelperMessage::HelperFailure:
            return {
                std::nullopt,
                "the sandbox helper could not run it (" + decode<std::string>(frame.payload) + ")",
                true};
        case HelperMessage::Result: {
            RunRecord record = decode<RunRecord>(frame.payload);
            if (record.taskId != task.id)
                return {std::nullopt,
                        "the sandbox helper answered for task " + std::to_string(record.taskId) +
                            ", not " + std::to_string(task.id),
                        false};
            return {std::move(record), {}, false};
        }
        default:
            return {std::nullopt,
                    "the sandbox helper answered with a frame of unknown kind " +
                        std::to_string(frame.kind),
                    false};
    }
}

HelperAnswer answerIn(const Frame& frame, const Task& task) {
    try {
        return decodeAnswer(frame, task);
    } catch (const HelperJobFailure&) {
        throw;
    } catch (const std::exception& e) {
        return {std::nullopt,
                "the sandbox helper's answer was malformed (" + std::string(e.what()) + ")", false};
    }
}

// poll()'s answer for `fd` becoming readable within `seconds` (interruptions retried): 0 if
// it did not.
int pollReadable(int fd, double seconds) {
    pollfd readable{fd, POLLIN, 0};
    int ready;
    do ready = poll(&readable, 1, static_cast<int>(seconds * 1000));
    while (ready < 0 && errno == EINTR);
    return ready;
}

constexpr double kHelperEndSeconds = 10;

// Whether the child ends (and is reaped) within `seconds`, and its wait status.
bool endsWithin(pid_t child, double seconds, int& status) {
    const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, child, 0));
    if (pidfd < 0) return false;
    const int ready = pollReadable(pidfd, seconds);
    close(pidfd);
    return ready > 0 && waitpid(child, &status, WNOHANG) == child;
}

std::string describeExit(int status) {
    if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
    return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace
}  // namespace bench_mpi::sandbox

namespace bench_mpi {

std::string isolationName(const SandboxIsolation& isolation) {
    std::string name =
        isolation.processes == ProcessIsolation::PidNamespace ? "pid namespace" : "subreaper";
    if (isolation.memory == MemoryCap::CgroupV1) name += ", cgroup v1 memory";
    if (isolation.memory == MemoryCap::CgroupV2) name += ", cgroup v2 memory";
    return name;
}

SandboxIsolation sandboxIsolation() {
    SandboxIsolation isolation;
    if (const char* off = std::getenv(kNoPidNamespaceVariable); !off || !*off) {
        static const bool namespaces = sandbox::pidNamespacesWork();
        if (namespaces) isolation.processes = ProcessIsolation::PidNamespace;
    }
    if (!sandbox::cgroupsDisabled()) {
        static const std::optional<sandbox::CgroupVersion> cgroups = [] {
            const auto found = sandbox::RunCgroups::find();
            return found ? std::optional(found->version()) : std::nullopt;
        }();
        if (cgroups)
            isolation.memory =
                *cgroups == sandbox::CgroupVersion::V1 ? MemoryCap::CgroupV1 : MemoryCap::CgroupV2;
    }
    return isolation;
}

}  // namespace bench_mpi

namespace bench_mpi::sandbox {

// Starts the worker's helper, hands it tasks, and replaces it when it fails.
class HelperSupervisor {
  public:
    HelperSupervisor(const std::string& program, const JobSource& job);
    ~HelperSupervisor();
    HelperSupervisor(const HelperSupervisor&) = delete;
    HelperSupervisor& operator=(const HelperSupervisor&) = delete;

    RunRecord run(const Task& task, double answerWithinSeconds);

  private:
    struct Helper {
        pid_t pid = -1;
        int taskFd = -1;    // write end
        int resultFd = -1;  // read end
    };
    struct Attempt {                      // one try of a task on a helper
        std::optional<RunRecord> record;  // its answer, or else
        bool stalled = false;             // it gave none in time,
        std::string failure;              // what went wrong (the helper has been replaced)
    };
    void startHelper();
    void endHelper();
    Attempt runOnHelper(const Task& task, double answerWithinSeconds);
    // Replaces the helper after `what` went wrong with it; if it `hasEnded` (or is ending),
    // it is reaped first and how it ended is added to `what`.
    Attempt replaceFailedHelper(const std::string& what, bool hasEnded);
    void replaceHelper();  // kills the helper (and its run) and starts a new one
    void reapAbandoned();  // those of the killed helpers that have died
    // Ends this process's children that are not its helpers: as a subreaper it adopts what
    // the runs of a dead helper left. Reaps those that have died, or, if `untilNoneIsLeft`,
    // waits for each and goes on until there is none.
    void endOrphans(bool untilNoneIsLeft);
    // Empties and removes the runs' memory cgroups of its killed helpers (the next helper's
    // next run does it too, for those that had died by then).
    void removeAbandonedRunCgroups();

    std::string program_;
    JobSource job_;
    SandboxIsolation isolation_;
    std::string cgroupParent_;  // where its helpers make runs' cgroups; empty: none
    Helper helper_;
    std::vector<int> abandoned_;  // pids of helpers killed for not answering
};

HelperSupervisor::HelperSupervisor(const std::string& program, const JobSource& job)
    : program_(program), job_(job), isolation_(sandboxIsolation()) {
    // What a dead helper's runs leave is adopted here, to be ended (a PID namespace's
    // processes die with its helper).
    if (isolation_.processes == ProcessIsolation::Subreaper) prctl(PR_SET_CHILD_SUBREAPER, 1);
    if (isolation_.memory != MemoryCap::Watchdog)
        if (const auto cgroups = RunCgroups::find()) cgroupParent_ = cgroups->parent().string();
    startHelper();
}

void HelperSupervisor::removeAbandonedRunCgroups() {
    if (!cgroupParent_.empty()) sandbox::removeAbandonedRunCgroups(cgroupParent_);
}

void HelperSupervisor::startHelper() {
    helper_ = Helper{};
    int tasks[2], results[2];
    if (pipe2(tasks, O_CLOEXEC) != 0 || pipe2(results, O_CLOEXEC) != 0) throw systemError("pipe");
    const int helperTasks = aboveHelperDescriptors(tasks[0]);
    const int helperResults = aboveHelperDescriptors(results[1]);
    std::string argument = kSandboxHelperArgument;
    char* argv[] = {const_cast<char*>(program_.c_str()), argument.data(), nullptr};
    // Every symbol bound when the helper starts: with lazy binding each run's process would
    // look up (and copy the pages of) every function it calls for the first time.
    std::string bindNow = "LD_BIND_NOW=1";
    std::vector<char*> environment{bindNow.data()};
    for (char** variable = environ; *variable; ++variable) environment.push_back(*variable);
    environment.push_back(nullptr);
    int failed = 0;
    if (isolation_.processes == ProcessIsolation::PidNamespace) {
        NamespaceLaunch launch{program_.c_str(), argv, environment.data(), helperTasks,
                               helperResults};
        helper_.pid = cloneIntoNamespace(launch);
        if (helper_.pid < 0) isolation_.processes = ProcessIsolation::Subreaper;
    }
    if (isolation_.processes == ProcessIsolation::Subreaper) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, helperTasks, kHelperTaskFd);
        posix_spawn_file_actions_adddup2(&actions, helperResults, kHelperResultFd);
        failed = posix_spawn(&helper_.pid, program_.c_str(), &actions, nullptr, argv,
                             environment.data());
        posix_spawn_file_actions_destroy(&actions);
    }
    close(helperTasks);
    close(helperResults);
    helper_.taskFd = tasks[1];
    helper_.resultFd = results[0];
    if (failed != 0) {
        errno = failed;
        throw systemError("cannot start the sandbox helper " + program_);
    }
    writeToHelper(helper_.taskFd, HelperMessage::Job, encode(job_));
}

void HelperSupervisor::endHelper() {
    close(helper_.taskFd);  // the helper ends at the end of its task pipe
    close(helper_.resultFd);
    if (helper_.pid > 0) waitpid(helper_.pid, nullptr, 0);
}

HelperSupervisor::~HelperSupervisor() {
    endHelper();
    reapAbandoned();
    endOrphans(true);
    removeAbandonedRunCgroups();
}

void HelperSupervisor::endOrphans(bool untilNoneIsLeft) {
    if (isolation_.processes != ProcessIsolation::Subreaper) return;  // none: see the constructor
    bool found = true;
    while (found) {
        found = false;
        for (const pid_t child : childrenOf(getpid())) {
            if (child == helper_.pid ||
                std::find(abandoned_.begin(), abandoned_.end(), child) != abandoned_.end())
                continue;
            found = true;
            kill(child, SIGKILL);
            waitpid(child, nullptr, untilNoneIsLeft ? 0 : WNOHANG);
        }
        found = found && untilNoneIsLeft;
    }
}

void HelperSupervisor::reapAbandoned() {
    std::vector<pid_t> left;
    for (const pid_t pid : abandoned_)
        if (waitpid(pid, nullptr, WNOHANG) == 0) left.push_back(pid);
    abandoned_ = std::move(left);
}

HelperSupervisor::Attempt HelperSupervisor::runOnHelper(const Task& task,
                                                        double answerWithinSeconds) {
    try {
        writeToHelper(helper_.taskFd, HelperMessage::Task, encode(task));
    } catch (const std::runtime_error& e) {
        return replaceFailedHelper(
            "the sandbox helper could not be given the task (" + std::string(e.what()) + ")", true);
    }
    if (pollReadable(helper_.resultFd, answerWithinSeconds) == 0) {
        Attempt stalled = replaceFailedHelper(notAnsweredWithin(answerWithinSeconds), false);
        stalled.stalled = true;
        return stalled;
    }
    std::optional<Frame> frame;
    try {
        frame = readFrame(helper_.resultFd, kResultFrameLimit);
    } catch (const std::exception& e) {
        return replaceFailedHelper(
            "the sandbox helper's answer could not be read (" + std::string(e.what()) + ")", false);
    }
    if (!frame) return replaceFailedHelper("the sandbox helper ended before it answered", true);
    HelperAnswer answer = answerIn(*frame, task);
    if (!answer.record) return replaceFailedHelper(answer.failure, answer.helperEnded);
    return Attempt{std::move(answer.record), false, {}};
}

HelperSupervisor::Attempt HelperSupervisor::replaceFailedHelper(const std::string& what,
                                                                bool hasEnded) {
    std::string told = what;
    // Gone or going (the pipe's end, or its own last word): its status says how it ended.
    // Waited for a while only: a process stuck in the kernel can take long to end.
    int status = 0;
    if (hasEnded && endsWithin(helper_.pid, kHelperEndSeconds, status)) {
        told += "; it " + describeExit(status);
        helper_.pid = -1;
    }
    replaceHelper();
    Attempt attempt;
    attempt.failure = told;
    return attempt;
}

void HelperSupervisor::replaceHelper() {
    // Its run goes with it: the run's process dies with its helper (PR_SET_PDEATHSIG), and in
    // a PID namespace everything in it dies with the helper, its init.
    // It is not waited for: a process stuck in the kernel can take long to die of SIGKILL.
    if (helper_.pid > 0) {
        kill(helper_.pid, SIGKILL);
        abandoned_.push_back(helper_.pid);
    }
    close(helper_.taskFd);
    close(helper_.resultFd);
    startHelper();
}

RunRecord HelperSupervisor::run(const Task& task, double answerWithinSeconds) {
    reapAbandoned();
    endOrphans(false);
    Attempt first = runOnHelper(task, answerWithinSeconds);
    if (first.record) return *first.record;
    // A helper that fails once is far likelier the machine's doing (a process stuck in the
    // kernel, a fork refused) than the planner's, and a result recorded for it would be a
    // made-up one: the run starts again, with its seed, on the new helper.
    const std::string firstAttempt =
        "bench_mpi: " + first.failure +
        "; it was killed with this run and replaced, and the run was started again\n";
    const auto start = std::chrono::steady_clock::now();
    Attempt second = runOnHelper(task, answerWithinSeconds);
    if (second.record) {
        second.record->consoleTail = firstAttempt + second.record->consoleTail;
        return *second.record;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (first.stalled && second.stalled)
        return unfinishedRun(
            task.id, task.seed, Termination::HardTimeout, seconds,
            "bench_mpi: " + notAnsweredWithin(answerWithinSeconds) +
                " (time_limit + grace + margin), twice: each time it was killed with this run "
                "and replaced\n");
    return unfinishedRun(task.id, task.seed, Termination::SandboxFailure, seconds,
                         "bench_mpi: the sandbox helper failed twice on this run, and "
                         "each time it was replaced. First: " +
                             first.failure + ". Then: " + second.failure + ".\n");
}

}  // namespace bench_mpi::sandbox

namespace bench_mpi {

Sandbox::Sandbox(const std::string& program, const JobSource& job)
    : helpers_(std::make_unique<sandbox::HelperSupervisor>(program, job)) {}

Sandbox::~Sandbox() = default;

RunRecord Sandbox::run(const Task& task, double answerWithinSeconds) {
    return helpers_->run(task, answerWithinSeconds);
}

}  // namespace bench_mpi
