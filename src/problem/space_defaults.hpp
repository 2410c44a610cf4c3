#pragma once
// The SpaceInformation settings a Problem has right after construction, which prepare()
// restores before applying a context. Internal to the problem module.

#include "bench_mpi/problem.hpp"

namespace bench_mpi {

struct Problem::Defaults {
    double longestValidSegmentFraction;
    unsigned validSegmentCountFactor;
};

}  // namespace bench_mpi
