// Linked into the test programs of the sanitizer build only.

extern "C" {

// Full stacks for allocations, so that the suppressions below can match OMPL's frames
// (Debian's libompl is built without frame pointers). Segfaults and aborts stay signals: the
// sandbox tests check that a crashing run dies of its signal.
const char* __asan_default_options() {
    return "fast_unwind_on_malloc=0:handle_segv=0:handle_abort=0";
}

// Leaks inside OMPL 1.5.2 itself, each seen in the planner tests. They are OMPL's, not
// bench_mpi's; with one process per run they end with the run.
const char* __lsan_default_suppressions() {
    return
        // SST::monteCarloProp allocates states it never frees.
        "leak:ompl::geometric::SST::monteCarloProp\n"
        // The control SST's witnesses: states and controls it never frees.
        "leak:ompl::control::SST::findClosestWitness\n"
        // LazyLBTRRT's goal motions.
        "leak:ompl::geometric::LazyLBTRRT::createGoalMotion\n"
        // LazyPRM and LazyPRMstar clone states in solve() and lose some.
        "leak:ompl::geometric::LazyPRM::solve\n"
        // SORRTstar's ordered informed sampler keeps its batch.
        "leak:ompl::base::OrderedInfSampler::createBatch\n"
        // QRRT (MultiQuotient) clones states in getPlannerData and never frees them.
        "leak:ompl::geometric::MultiQuotient\n";
}
}
