#pragma once
// What the sandbox helper needs to know about, and do to, the processes of a run. The helper
// runs one run at a time and is a child subreaper (or the init of a PID namespace of its
// own), so every process below it belongs to the current run, whatever its process group or
// session: a process that leaves its parent is adopted by the helper, not by the system's
// init.

#include <sys/types.h>

#include <cstdint>
#include <vector>

namespace bench_mpi::sandbox {

// Direct children of a process, zombies included.
std::vector<pid_t> childrenOf(pid_t pid);

// Every process below this one (children, theirs, ...), zombies included.
std::vector<pid_t> descendants();

// What the run holds in memory beyond what it inherited: over every descendant, the
// resident set above `inheritedBytes` (each forked one shares the inherited pages
// copy-on-write, so they are subtracted for each).
std::uint64_t descendantsResidentBytes(std::uint64_t inheritedBytes);

// SIGKILL to every descendant but `spared` (0: none), by pid (a process group or session it
// left does not matter).
void killDescendants(pid_t spared = 0);

// Kills and reaps every descendant, pass after pass until none is left: a process forked
// while a pass was under way, or orphaned by it, is adopted here and ended by the next.
void killAndReapDescendants();

}  // namespace bench_mpi::sandbox
