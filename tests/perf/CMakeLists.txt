# Benchmark programs that print numbers; not run by ctest.
