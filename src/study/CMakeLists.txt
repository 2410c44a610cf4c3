bench_mpi_module(study SOURCES study_open.cpp run_scans.cpp DEPENDS bench_mpi_results)
target_link_libraries(bench_mpi_study PRIVATE SQLite::SQLite3)
