# Benchmark programs that print numbers; not run by ctest.

add_executable(perf_validity_checks validity_checks.cpp)
target_link_libraries(perf_validity_checks PRIVATE bench_mpi_problem bench_mpi_warnings)
target_compile_definitions(perf_validity_checks PRIVATE
    BENCH_MPI_OMPLAPP_PROBLEMS_DEFAULT="${BENCH_MPI_OMPLAPP_PROBLEMS}")

add_executable(perf_time_limit_overshoot time_limit_overshoot.cpp)
target_link_libraries(perf_time_limit_overshoot PRIVATE bench_mpi_run bench_mpi_test_problems
    bench_mpi_warnings)

add_executable(perf_farm_overhead farm_overhead.cpp)
target_link_libraries(perf_farm_overhead PRIVATE bench_mpi_recorder bench_mpi_warnings)

add_executable(perf_isolation_overhead isolation_overhead.cpp)
target_link_libraries(perf_isolation_overhead PRIVATE bench_mpi_run bench_mpi_sandbox
    bench_mpi_test_support bench_mpi_warnings)

add_library(bench_mpi_generated_log STATIC generated_log.cpp)
target_link_libraries(bench_mpi_generated_log PUBLIC bench_mpi_records bench_mpi_warnings)

add_executable(perf_import_speed import_speed.cpp)
target_link_libraries(perf_import_speed PRIVATE bench_mpi_ompl_log bench_mpi_generated_log
    bench_mpi_warnings)

add_executable(perf_log_write_speed log_write_speed.cpp)
target_link_libraries(perf_log_write_speed PRIVATE bench_mpi_ompl_log bench_mpi_generated_log
    bench_mpi_warnings)

add_executable(perf_master_scale master_scale.cpp)
target_link_libraries(perf_master_scale PRIVATE bench_mpi_recorder bench_mpi_wire bench_mpi_warnings)
# Its stub worker speaks the farm's protocol.
target_include_directories(perf_master_scale PRIVATE ${PROJECT_SOURCE_DIR}/src/mpi)

add_executable(perf_report_speed report_speed.cpp)
target_link_libraries(perf_report_speed PRIVATE bench_mpi_report bench_mpi_ompl_log
    bench_mpi_generated_log bench_mpi_warnings)

add_executable(perf_cgroup_overhead cgroup_overhead.cpp)
target_include_directories(perf_cgroup_overhead PRIVATE ${PROJECT_SOURCE_DIR}/src/sandbox)
target_link_libraries(perf_cgroup_overhead PRIVATE bench_mpi_sandbox bench_mpi_warnings)

add_executable(perf_study_read_speed study_read_speed.cpp)
target_link_libraries(perf_study_read_speed PRIVATE bench_mpi_study bench_mpi_ompl_log
    bench_mpi_generated_log bench_mpi_warnings)

add_executable(perf_robot_checks robot_checks.cpp)
target_link_libraries(perf_robot_checks PRIVATE bench_mpi_run bench_mpi_config bench_mpi_warnings)
target_compile_definitions(perf_robot_checks PRIVATE
    BENCH_MPI_MBM_PANDA_DEFAULT="${BENCH_MPI_MBM_PANDA}")
