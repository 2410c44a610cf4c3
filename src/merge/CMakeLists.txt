bench_mpi_module(merge SOURCES database_merge.cpp DEPENDS bench_mpi_results)
# The store's tables and value rules (src/results/*.hpp), which the merged rows go through.
target_include_directories(bench_mpi_merge PRIVATE ${PROJECT_SOURCE_DIR}/src)
