bench_mpi_module(config SOURCES parse_job.cpp)
