bench_mpi_module(records SOURCES records.cpp)
