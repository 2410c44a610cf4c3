bench_mpi_module(study SOURCES study_open.cpp run_scans.cpp sweeps.cpp DEPENDS bench_mpi_sqlite)
