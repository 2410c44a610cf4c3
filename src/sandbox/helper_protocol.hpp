#pragma once
// Frames between a worker and its sandbox helper.

namespace bench_mpi::sandbox {

// The descriptors a helper finds its pipes on.
constexpr int kHelperTaskFd = 3;
constexpr int kHelperResultFd = 4;

enum class HelperMessage : int {
    Job = 1,            // worker -> helper: JobSource, once, first
    Task = 2,           // worker -> helper: Task
    Result = 3,         // helper -> worker: RunRecord
    JobFailure = 4,     // helper -> worker: std::string; the job cannot run here (a mesh missing)
    HelperFailure = 5,  // helper -> worker: std::string; this helper cannot go on (fork failed)
};

}  // namespace bench_mpi::sandbox
