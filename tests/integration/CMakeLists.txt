# Tests that run the bench_mpi program (and OMPL's own tools) end to end.
