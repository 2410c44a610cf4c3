#include "process_tree.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench_mpi/run.hpp"  // residentBytes

namespace bench_mpi::sandbox {

// From every thread's /proc children list.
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

std::vector<pid_t> descendants() {
    std::vector<pid_t> found = childrenOf(getpid());
    for (std::size_t next = 0; next < found.size(); ++next)
        for (const pid_t child : childrenOf(found[next])) found.push_back(child);
    return found;
}

std::uint64_t descendantsResidentBytes(std::uint64_t inheritedBytes) {
    std::uint64_t total = 0;
    for (const pid_t pid : descendants()) {
        const std::uint64_t resident = residentBytes(pid);
        if (resident > inheritedBytes) total += resident - inheritedBytes;
    }
    return total;
}

void killDescendants(pid_t spared) {
    for (const pid_t pid : descendants())
        if (pid != spared) ::kill(pid, SIGKILL);
}

void killAndReapDescendants() {
    while (true) {
        const std::vector<pid_t> alive = descendants();
        if (alive.empty()) break;
        for (const pid_t pid : alive) ::kill(pid, SIGKILL);
        // A child of this pass was killed and not yet reaped, so this returns; whatever it
        // orphaned is adopted here before it is reaped, and met by the next pass.
        waitpid(-1, nullptr, 0);
        while (waitpid(-1, nullptr, WNOHANG) > 0) {
        }
    }
}

}  // namespace bench_mpi::sandbox
