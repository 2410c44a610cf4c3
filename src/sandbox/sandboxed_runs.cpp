#include <filesystem>
#include <stdexcept>

#include "bench_mpi/sandbox.hpp"

namespace bench_mpi {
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
        const BenchmarkSpec& limits = experiment.benchmark;
        seconds.push_back(limits.timeLimit + limits.grace + limits.measurementLimit +
                          SandboxedRuns::kHelperMarginSeconds);
    }
    return seconds;
}

}  // namespace

SandboxedRuns::SandboxedRuns(const JobSource& job)
    : answerWithinSeconds_(answerWindows(job)), sandbox_(currentExecutable(), job) {}

RunRecord SandboxedRuns::run(const Task& task) {
    return sandbox_.run(task, answerWithinSeconds_.at(task.experiment));
}

}  // namespace bench_mpi
