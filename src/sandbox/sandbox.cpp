#include "bench_mpi/sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bench_mpi/wire.hpp"
#include "helper_protocol.hpp"
#include "run_child.hpp"

extern char** environ;

namespace bench_mpi {
namespace {

std::runtime_error systemError(const std::string& what) {
    return std::runtime_error(what + ": " + std::strerror(errno));
}

// A descriptor numbered above the ones the helper's are dup2()ed to, so that dup2 always
// makes a fresh copy (which drops close-on-exec).
int aboveHelperDescriptors(int fd) {
    const int moved = fcntl(fd, F_DUPFD_CLOEXEC, 10);
    close(fd);
    return moved;
}

}  // namespace

std::string currentExecutable() {
    std::error_code error;
    const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error)
        throw std::runtime_error("cannot find this program's executable: " + error.message());
    return path.string();
}

struct Sandbox::Helper {
    pid_t pid = -1;
    int taskFd = -1;    // write end
    int resultFd = -1;  // read end
};

Sandbox::Sandbox(const std::string& program, const JobSource& job) : program_(program), job_(job) {
    startHelper();
}

void Sandbox::startHelper() {
    helper_ = std::make_unique<Helper>();
    int tasks[2], results[2];
    if (pipe2(tasks, O_CLOEXEC) != 0 || pipe2(results, O_CLOEXEC) != 0) throw systemError("pipe");
    const int helperTasks = aboveHelperDescriptors(tasks[0]);
    const int helperResults = aboveHelperDescriptors(results[1]);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, helperTasks, sandbox::kHelperTaskFd);
    posix_spawn_file_actions_adddup2(&actions, helperResults, sandbox::kHelperResultFd);
    std::string argument = kSandboxHelperArgument;
    char* argv[] = {const_cast<char*>(program_.c_str()), argument.data(), nullptr};
    // Every symbol bound when the helper starts: with lazy binding each run's process would
    // look up (and copy the pages of) every function it calls for the first time.
    std::string bindNow = "LD_BIND_NOW=1";
    std::vector<char*> environment{bindNow.data()};
    for (char** variable = environ; *variable; ++variable) environment.push_back(*variable);
    environment.push_back(nullptr);
    const int failed =
        posix_spawn(&helper_->pid, program_.c_str(), &actions, nullptr, argv, environment.data());
    posix_spawn_file_actions_destroy(&actions);
    close(helperTasks);
    close(helperResults);
    helper_->taskFd = tasks[1];
    helper_->resultFd = results[0];
    if (failed != 0) {
        errno = failed;
        throw systemError("cannot start the sandbox helper " + program_);
    }
    writeFrame(helper_->taskFd, static_cast<int>(sandbox::HelperMessage::Job), encode(job_));
}

void Sandbox::endHelper() {
    close(helper_->taskFd);  // the helper ends at the end of its task pipe
    close(helper_->resultFd);
    if (helper_->pid > 0) waitpid(helper_->pid, nullptr, 0);
}

Sandbox::~Sandbox() {
    endHelper();
    reapAbandoned();
}

void Sandbox::reapAbandoned() {
    std::vector<pid_t> left;
    for (const pid_t pid : abandoned_)
        if (waitpid(pid, nullptr, WNOHANG) == 0) left.push_back(pid);
    abandoned_ = std::move(left);
}

std::optional<RunRecord> Sandbox::runOnHelper(const Task& task, double answerWithinSeconds) {
    writeFrame(helper_->taskFd, static_cast<int>(sandbox::HelperMessage::Task), encode(task));
    pollfd result{helper_->resultFd, POLLIN, 0};
    int ready;
    do ready = poll(&result, 1, static_cast<int>(answerWithinSeconds * 1000));
    while (ready < 0 && errno == EINTR);
    if (ready == 0) {
        replaceHelper();
        return std::nullopt;
    }
    const auto frame = readFrame(helper_->resultFd);
    if (!frame) throw std::runtime_error("the sandbox helper ended unexpectedly");
    if (frame->kind == static_cast<int>(sandbox::HelperMessage::Failure))
        throw std::runtime_error(decode<std::string>(frame->payload));
    return decode<RunRecord>(frame->payload);
}

void Sandbox::replaceHelper() {
    // Its run goes with it: the run's process dies with its helper (PR_SET_PDEATHSIG).
    // It is not waited for: a process stuck in the kernel can take long to die of SIGKILL.
    kill(helper_->pid, SIGKILL);
    close(helper_->taskFd);
    close(helper_->resultFd);
    abandoned_.push_back(helper_->pid);
    startHelper();
}

RunRecord Sandbox::run(const Task& task, double answerWithinSeconds) {
    reapAbandoned();
    if (auto record = runOnHelper(task, answerWithinSeconds)) return *record;
    // A helper that stalls once is far likelier the machine's doing (a process stuck in the
    // kernel) than the planner's, and a timeout recorded for it would be a made-up result:
    // the run starts again, with its seed, on the new helper.
    const std::string firstAttempt = "bench_mpi: the sandbox helper did not answer within " +
                                     formatReal(answerWithinSeconds) +
                                     " s; it was killed with this run and replaced, and the run "
                                     "was started again\n";
    const auto start = std::chrono::steady_clock::now();
    if (auto record = runOnHelper(task, answerWithinSeconds)) {
        record->consoleTail = firstAttempt + record->consoleTail;
        return *record;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return sandbox::wedgedHelperRecord(task, seconds, answerWithinSeconds);
}

}  // namespace bench_mpi
