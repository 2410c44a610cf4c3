#pragma once
// What the sandbox helper needs to know about, and do to, the processes a run leaves.

#include <sys/types.h>

#include <cstdint>

namespace bench_mpi::sandbox {

// Resident set of one process (bytes); 0 if it is gone.
std::uint64_t residentBytes(pid_t pid);
// Its data segment as the kernel counts it for RLIMIT_DATA (bytes).
std::uint64_t dataSegmentBytes(pid_t pid);

// What a run holds in memory beyond what it inherited: over the process and every
// descendant, the resident set above `inheritedBytes` (each forked one shares the inherited
// pages copy-on-write, so they are subtracted for each).
std::uint64_t treeResidentBytes(pid_t root, std::uint64_t inheritedBytes);

// SIGKILL to the whole process group (threads and the processes it started).
void killProcessGroup(pid_t group);

// Kills and reaps every remaining child of this process: descendants of runs that left their
// process group are adopted by the helper (a child subreaper) when their parent dies.
void killAndReapOrphans();

}  // namespace bench_mpi::sandbox
