#include <filesystem>
#include <stdexcept>

#include "bench_mpi/sandbox.hpp"

namespace bench_mpi::sandbox {
namespace {

// This process's executable, the helper every Sandbox starts (/proc/self/exe).
std::string currentExecutable() {
    std::error_code error;
    const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error)
        throw std::runtime_error("cannot find this program's executable: " + error.message());
    return path.string();
}

// By experiment. Parsed before any helper starts: a job that does not parse on this node (a
// mesh missing here) fails the worker without one.
std::vector<double> answerWindows(const JobSource& job) {
    std::vector<double> seconds;
    for (const ExperimentSpec& experiment : parseJob(job.text, job.file).experiments) {
        const RunLimits limits = runLimits(experiment.benchmark);
        seconds.push_back(limits.hardTimeSeconds() + limits.measurementSeconds +
                          SandboxedRuns::kHelperMarginSeconds);
    }
    return seconds;
}

}  // namespace
}  // namespace bench_mpi::sandbox

namespace bench_mpi {

SandboxedRuns::SandboxedRuns(const JobSource& job)
    : answerWithinSeconds_(sandbox::answerWindows(job)),
      sandbox_(sandbox::currentExecutable(), job) {}

RunRecord SandboxedRuns::run(const Task& task) {
    return sandbox_.run(task, answerWithinSeconds_.at(task.experiment));
}

}  // namespace bench_mpi
