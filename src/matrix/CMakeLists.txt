bench_mpi_module(matrix SOURCES task_matrix.cpp DEPENDS bench_mpi_config)
