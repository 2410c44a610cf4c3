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

namespace bench_mpi::sandbox {
namespace {

void answer(sandbox::HelperMessage kind, const std::string& payload) {
    writeFrame(sandbox::kHelperResultFd, static_cast<int>(kind), payload);
}

// The helper keeps only its two pipes and the standard streams, no signal mask, and dies with
// its worker.
void detachFromWorker() {
    // Whatever else it inherited (MPI's sockets, say) must not reach the runs.
    static_assert(sandbox::kHelperResultFd == sandbox::kHelperTaskFd + 1);
    close_range(sandbox::kHelperResultFd + 1, ~0U, 0);
    // Started with every signal blocked from a PID namespace's clone (see sandbox.cpp); its
    // runs get no mask from the worker either way.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    // The helper lives and dies with its worker, and signals sent to the worker's process
    // group (a terminal's Ctrl-C, say) are the master's to act on, not the helper's.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    setpgid(0, 0);
    // Not dumpable: a run of another user than root cannot open the helper's pipes through
    // /proc/<helper>/fd.
    prctl(PR_SET_DUMPABLE, 0);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // a run's warnings end up in its console tail
}

// The first frame on the task pipe: the job.
JobSource readJob() {
    const auto frame = readFrame(sandbox::kHelperTaskFd, kControlFrameLimit);
    if (!frame || frame->kind != static_cast<int>(sandbox::HelperMessage::Job))
        throw std::runtime_error("the sandbox helper expected the job first");
    return decode<JobSource>(frame->payload);
}

// Each task until the task pipe closes (0), or until one fails (1, after saying how).
int answerTasks(TaskRunner& runner) {
    sandbox::IsolatedRuns runs;
    while (const auto frame = readFrame(sandbox::kHelperTaskFd, kControlFrameLimit)) {
        const Task task = decode<Task>(frame->payload);
        RunRecord record;
        try {
            record = runs.run(runner, task);
        } catch (const JobError& e) {  // e.g. a mesh missing on this node: the worker's
            answer(sandbox::HelperMessage::JobFailure, encode(std::string(e.what())));
            return 1;
        } catch (const std::exception& e) {  // e.g. fork failed: this helper's alone
            answer(sandbox::HelperMessage::HelperFailure, encode(std::string(e.what())));
            return 1;
        }
        answer(sandbox::HelperMessage::Result, encode(record));
    }
    return 0;
}

}  // namespace
}  // namespace bench_mpi::sandbox

namespace bench_mpi {

int runSandboxHelper() {
    sandbox::detachFromWorker();
    try {
        InProcessRuns job(sandbox::readJob());
        return sandbox::answerTasks(job.runner());
    } catch (const std::exception& e) {
        try {
            sandbox::answer(sandbox::HelperMessage::JobFailure, encode(std::string(e.what())));
        } catch (...) {
        }
        return 1;
    }
}

}  // namespace bench_mpi
