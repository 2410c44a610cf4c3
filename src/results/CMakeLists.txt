bench_mpi_module(results SOURCES result_store.cpp
    DEPENDS bench_mpi_records)
target_link_libraries(bench_mpi_results PRIVATE SQLite::SQLite3)
