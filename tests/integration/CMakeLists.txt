# Tests that run the bench_mpi program (and OMPL's own tools) end to end.

# Compares a bench_mpi database with what ompl_benchmark_statistics makes of its logs.
add_executable(ompl_roundtrip_check ompl_roundtrip_check.cpp)
target_link_libraries(ompl_roundtrip_check PRIVATE SQLite::SQLite3 bench_mpi_warnings)

# bench_mpi_script_test(<name> <script> [args...]): a bash script under tests/integration,
# labelled "integration"; exit 77 means skipped.
function(bench_mpi_script_test name script)
    add_test(NAME integration.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
    set_tests_properties(integration.${name} PROPERTIES
        LABELS integration SKIP_RETURN_CODE 77 ENVIRONMENT "${BENCH_MPI_TEST_ENV}")
endfunction()

bench_mpi_script_test(cli_errors cli_errors.sh)
bench_mpi_script_test(dry_run dry_run.sh)
bench_mpi_script_test(sweep_job sweep_job.sh)
bench_mpi_script_test(compare_cli compare_cli.sh)
bench_mpi_script_test(suite_cli suite_cli.sh)
bench_mpi_script_test(quick2d_roundtrip job_roundtrip.sh quick2d.cfg 30)
bench_mpi_script_test(window3d_roundtrip job_roundtrip.sh window3d.cfg 15)
bench_mpi_script_test(multi_experiment_roundtrip job_roundtrip.sh multi.cfg 30)
bench_mpi_script_test(optimizing_roundtrip job_roundtrip.sh optimizing2d.cfg 12)
bench_mpi_script_test(ompl_order_roundtrip job_roundtrip.sh quick2d.cfg 30 --order=ompl)
# Control runs through the MPI farm and the sandbox, as geometric ones.
bench_mpi_script_test(kinodynamic_roundtrip job_roundtrip.sh kinodynamic.cfg 32 --ranks 3)
bench_mpi_script_test(progress_rows progress_rows.sh)
# Robots (docs/robots.md): the project's own arm end to end.
bench_mpi_script_test(robot_job robot_job.sh)
bench_mpi_script_test(robot_errors robot_errors.sh)
bench_mpi_script_test(robot_panda robot_panda.sh)
bench_mpi_script_test(robot_sets robot_sets.sh)
# cluster/build-ompl.sh and the source helpers refuse bad input (no OMPL is built).
bench_mpi_script_test(build_ompl_args build_ompl_args.sh)
bench_mpi_script_test(check_omplapp_paths check_omplapp_paths.sh)
bench_mpi_script_test(omplapp_rrtconnect omplapp_rrtconnect.sh)
bench_mpi_script_test(mpi_farm mpi_farm.sh)
set_tests_properties(integration.mpi_farm PROPERTIES RUN_SERIAL TRUE)
# They check what their own jobs left (lib.sh's marked), not the machine's processes.
bench_mpi_script_test(fault_injection fault_injection.sh)
bench_mpi_script_test(hostile_planners hostile_planners.sh)
bench_mpi_script_test(hostile_planners_subreaper hostile_planners.sh subreaper)
# Their memory bombs and escaping daemons take hundreds of MB each, and the runs' memory cgroups
# they check for leftovers are made where every test's runs make theirs.
set_tests_properties(integration.fault_injection integration.hostile_planners
    integration.hostile_planners_subreaper PROPERTIES RUN_SERIAL TRUE)
bench_mpi_script_test(kill_resume kill_resume.sh)
bench_mpi_script_test(stop_and_resume stop_and_resume.sh)
bench_mpi_script_test(worker_loss worker_loss.sh)
bench_mpi_script_test(resume_guards resume_guards.sh)
bench_mpi_script_test(store_failures store_failures.sh)
bench_mpi_script_test(worker_directory worker_directory.sh)
# They count sandbox processes and Open MPI's leftovers of the whole machine.
set_tests_properties(integration.kill_resume integration.stop_and_resume integration.worker_loss
    integration.store_failures PROPERTIES RUN_SERIAL TRUE)

# Writes logs with OMPL's own Benchmark class, for the importer's tests.
add_executable(ompl_benchmark_log ompl_benchmark_log.cpp)
if(BENCH_MPI_SANITIZE)
    target_sources(ompl_benchmark_log PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizer/sanitizer_defaults.cpp)
endif()
target_link_libraries(ompl_benchmark_log PRIVATE bench_mpi_ompl bench_mpi_warnings)
if(TARGET ompl_log_test)
    target_compile_definitions(ompl_log_test PRIVATE
        BENCH_MPI_OMPL_BENCHMARK_LOG="$<TARGET_FILE:ompl_benchmark_log>")
    add_dependencies(ompl_log_test ompl_benchmark_log)
endif()
bench_mpi_script_test(import_merge_cli import_merge_cli.sh)
bench_mpi_script_test(summary_cli summary_cli.sh)
set_property(TEST integration.import_merge_cli APPEND PROPERTY ENVIRONMENT
    "OMPL_BENCHMARK_LOG=$<TARGET_FILE:ompl_benchmark_log>")

# bench_mpi report's pages in headless Chromium; screenshots go to the build folder.
bench_mpi_script_test(report_pages report_pages.sh ${PROJECT_BINARY_DIR}/report_screenshots)

# Cluster tests: a real Slurm started by the test (cluster/slurm/bench_mpi.sbatch under
# slurmctld + slurmd) and three hosts made of network namespaces. They need root, start
# daemons and count processes of the whole machine, so nothing else may run beside them.
bench_mpi_script_test(slurm_cluster slurm_cluster.sh)
bench_mpi_script_test(multi_host multi_host.sh)
set_tests_properties(integration.slurm_cluster integration.multi_host
    PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS "integration;cluster")
