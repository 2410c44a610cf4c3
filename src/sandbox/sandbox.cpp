#include "bench_mpi/sandbox.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "bench_mpi/wire.hpp"
#include "helper_protocol.hpp"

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

Sandbox::Sandbox(const std::string& program, const JobSource& job)
    : helper_(std::make_unique<Helper>()) {
    int tasks[2], results[2];
    if (pipe2(tasks, O_CLOEXEC) != 0 || pipe2(results, O_CLOEXEC) != 0) throw systemError("pipe");
    const int helperTasks = aboveHelperDescriptors(tasks[0]);
    const int helperResults = aboveHelperDescriptors(results[1]);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, helperTasks, sandbox::kHelperTaskFd);
    posix_spawn_file_actions_adddup2(&actions, helperResults, sandbox::kHelperResultFd);
    std::string argument = kSandboxHelperArgument;
    char* argv[] = {const_cast<char*>(program.c_str()), argument.data(), nullptr};
    // Every symbol bound when the helper starts: with lazy binding each run's process would
    // look up (and copy the pages of) every function it calls for the first time.
    std::string bindNow = "LD_BIND_NOW=1";
    std::vector<char*> environment{bindNow.data()};
    for (char** variable = environ; *variable; ++variable) environment.push_back(*variable);
    environment.push_back(nullptr);
    const int failed =
        posix_spawn(&helper_->pid, program.c_str(), &actions, nullptr, argv, environment.data());
    posix_spawn_file_actions_destroy(&actions);
    close(helperTasks);
    close(helperResults);
    helper_->taskFd = tasks[1];
    helper_->resultFd = results[0];
    if (failed != 0) {
        errno = failed;
        throw systemError("cannot start the sandbox helper " + program);
    }
    writeFrame(helper_->taskFd, static_cast<int>(sandbox::HelperMessage::Job), encode(job));
}

Sandbox::~Sandbox() {
    close(helper_->taskFd);  // the helper ends at the end of its task pipe
    close(helper_->resultFd);
    if (helper_->pid > 0) waitpid(helper_->pid, nullptr, 0);
}

RunRecord Sandbox::run(const Task& task) {
    writeFrame(helper_->taskFd, static_cast<int>(sandbox::HelperMessage::Task), encode(task));
    const auto frame = readFrame(helper_->resultFd);
    if (!frame) throw std::runtime_error("the sandbox helper ended unexpectedly");
    if (frame->kind == static_cast<int>(sandbox::HelperMessage::Failure))
        throw std::runtime_error(decode<std::string>(frame->payload));
    return decode<RunRecord>(frame->payload);
}

}  // namespace bench_mpi
