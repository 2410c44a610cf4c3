#include "process_tree.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace bench_mpi::sandbox {
namespace {

// Direct children of a process, from every thread's /proc children list.
std::vector<pid_t> childrenOf(pid_t pid) {
    std::vector<pid_t> children;
    std::error_code error;
    const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
    for (const auto& task : std::filesystem::directory_iterator(tasks, error)) {
        std::ifstream list(task.path() / "children");
        pid_t child = 0;
        while (list >> child) children.push_back(child);
    }
    return children;
}

}  // namespace

std::uint64_t residentBytes(pid_t pid) {
    std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
    std::uint64_t pages = 0, resident = 0;
    if (!(statm >> pages >> resident)) return 0;
    return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::uint64_t dataSegmentBytes(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string key;
    std::uint64_t kilobytes = 0;
    while (status >> key) {
        if (key == "VmData:") {
            status >> kilobytes;
            return kilobytes * 1024;
        }
        status.ignore(1 << 20, '\n');
    }
    return 0;
}

std::uint64_t treeResidentBytes(pid_t root, std::uint64_t inheritedBytes) {
    std::uint64_t total = 0;
    std::vector<pid_t> pending{root};
    while (!pending.empty()) {
        const pid_t pid = pending.back();
        pending.pop_back();
        const std::uint64_t resident = residentBytes(pid);
        if (resident > inheritedBytes) total += resident - inheritedBytes;
        for (pid_t child : childrenOf(pid)) pending.push_back(child);
    }
    return total;
}

void killProcessGroup(pid_t group) { ::kill(-group, SIGKILL); }

void killAndReapOrphans() {
    for (pid_t child : childrenOf(getpid())) {
        ::kill(child, SIGKILL);
        waitpid(child, nullptr, 0);
    }
}

}  // namespace bench_mpi::sandbox
