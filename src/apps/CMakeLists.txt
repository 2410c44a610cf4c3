add_executable(bench_mpi bench_mpi.cpp)
target_link_libraries(bench_mpi PRIVATE bench_mpi_cli bench_mpi_warnings)
set_target_properties(bench_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(BENCH_MPI_ODR_CHECK)
    # The program once more, linked with link-time optimization: GCC then compares every type of
    # one name across all the modules (-Wodr), so two modules that define one name differently
    # (the trap the module namespaces close, docs/code.md) fail the build. Linked without
    # optimization or debug information, which the check needs neither of, and never run.
    add_executable(bench_mpi_odr_check bench_mpi.cpp)
    target_link_libraries(bench_mpi_odr_check PRIVATE bench_mpi_cli bench_mpi_warnings)
    target_compile_options(bench_mpi_odr_check PRIVATE -flto=auto)
    target_link_options(bench_mpi_odr_check PRIVATE
        -flto=auto -O0 -g0 -Werror=odr -Werror=lto-type-mismatch)
endif()
