#pragma once
// The SpaceInformation settings a Problem has right after construction, which prepare()
// restores before applying a context. Internal to the problem module.

#include "bench_mpi/problem.hpp"

namespace bench_mpi {

struct Problem::Defaults {
    double longestValidSegmentFraction;
    unsigned validSegmentCountFactor;
    // Whether a context has changed the SpaceInformation since. A run in a freshly forked
    // process then skips restoring and setting up again, which would only dirty shared pages.
    bool changed = false;
};

}  // namespace bench_mpi
