#include <dirent.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <iostream>

#include <ompl/util/Console.h>

#include "bench_mpi/run.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/wire.hpp"
#include "helper_protocol.hpp"
#include "run_child.hpp"

namespace bench_mpi {
namespace {

// The helper keeps only its two pipes and the standard streams: whatever else it inherited
// (MPI's sockets, say) must not reach the runs.
void closeInheritedDescriptors(int keepA, int keepB) {
    std::vector<int> open;
    if (DIR* fds = opendir("/proc/self/fd")) {
        while (dirent* entry = readdir(fds)) {
            const int fd = std::atoi(entry->d_name);
            if (fd > STDERR_FILENO && fd != keepA && fd != keepB && fd != dirfd(fds))
                open.push_back(fd);
        }
        closedir(fds);
    }
    for (int fd : open) close(fd);
}

}  // namespace

int runSandboxHelper() {
    const int taskFd = sandbox::kHelperTaskFd;
    const int resultFd = sandbox::kHelperResultFd;
    closeInheritedDescriptors(taskFd, resultFd);
    // The helper lives and dies with its worker, and signals sent to the worker's process
    // group (a terminal's Ctrl-C, say) are the master's to act on, not the helper's.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    setpgid(0, 0);
    // Descendants that a run leaves behind come to the helper when the run dies, to be ended.
    prctl(PR_SET_CHILD_SUBREAPER, 1);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // a run's warnings end up in its console tail
    try {
        const auto jobFrame = readFrame(taskFd);
        if (!jobFrame || jobFrame->kind != static_cast<int>(sandbox::HelperMessage::Job))
            throw std::runtime_error("the sandbox helper expected the job first");
        const JobSource source = decode<JobSource>(jobFrame->payload);
        const Job job = parseJob(source.text, source.file);
        const PlannerRegistry registry =
            plannerRegistryFor(job, {source.plugins.begin(), source.plugins.end()});
        TaskRunner runner(job, registry);
        sandbox::IsolatedRuns runs;
        while (const auto frame = readFrame(taskFd)) {
            const Task task = decode<Task>(frame->payload);
            RunRecord record;
            try {
                record = runs.run(runner, task);
            } catch (const JobError& e) {  // e.g. a mesh missing on this node
                writeFrame(resultFd, static_cast<int>(sandbox::HelperMessage::Failure),
                           encode(std::string(e.what())));
                return 1;
            }
            writeFrame(resultFd, static_cast<int>(sandbox::HelperMessage::Result), encode(record));
        }
        return 0;
    } catch (const std::exception& e) {
        try {
            writeFrame(resultFd, static_cast<int>(sandbox::HelperMessage::Failure),
                       encode(std::string(e.what())));
        } catch (...) {
        }
        return 1;
    }
}

}  // namespace bench_mpi
