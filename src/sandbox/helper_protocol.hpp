#pragma once
// Frames between a worker and its sandbox helper.

namespace bench_mpi::sandbox {

// The descriptors a helper finds its pipes on.
constexpr int kHelperTaskFd = 3;
constexpr int kHelperResultFd = 4;

enum class HelperMessage : int {
    Job = 1,      // worker -> helper: JobSource, once, first
    Task = 2,     // worker -> helper: Task
    Result = 3,   // helper -> worker: RunRecord
    Failure = 4,  // helper -> worker: std::string; the helper cannot go on
};

}  // namespace bench_mpi::sandbox
