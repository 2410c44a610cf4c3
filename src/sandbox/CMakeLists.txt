bench_mpi_module(sandbox SOURCES sandbox.cpp helper.cpp run_child.cpp process_tree.cpp
    memory_cgroup.cpp sandboxed_runs.cpp
    DEPENDS bench_mpi_records bench_mpi_matrix bench_mpi_wire)
# Only the helper's side runs planners.
target_link_libraries(bench_mpi_sandbox PRIVATE bench_mpi_run)
