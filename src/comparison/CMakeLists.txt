bench_mpi_module(
    comparison SOURCES compare_planners.cpp paired_comparison.cpp DEPENDS bench_mpi_statistics)
