bench_mpi_module(ompl_log SOURCES log_writer.cpp log_import.cpp log_grammar.cpp log_lines.cpp insert_thread.cpp
    DEPENDS bench_mpi_results)
# The store's tables and value rules (src/results/*.hpp), which the log's rows go through.
target_include_directories(bench_mpi_ompl_log PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_mpi_ompl_log PRIVATE Threads::Threads)
