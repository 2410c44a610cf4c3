#pragma once
// The SpaceInformation settings a Problem has right after construction, which prepare()
// restores before applying a context. Internal to the problem module.

#include <optional>

#include "bench_mpi/problem.hpp"

namespace bench_mpi {

namespace problem {
// A control problem's propagation settings (spec 9.1).
struct ControlDefaults {
    double propagationStepSize;
    unsigned minControlDuration, maxControlDuration;
};
}  // namespace problem

struct Problem::Defaults {
    double longestValidSegmentFraction;
    unsigned validSegmentCountFactor;
    std::optional<problem::ControlDefaults> control = std::nullopt;
    // Whether a context has changed the SpaceInformation since. A run in a freshly forked
    // process then skips restoring and setting up again, which would only dirty shared pages.
    bool changed = false;
};

}  // namespace bench_mpi
