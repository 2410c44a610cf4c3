bench_mpi_module(cli SOURCES
    command_line.cpp run_command.cpp prepared_job.cpp run_job.cpp dry_run.cpp check_job.cpp
    progress_line.cpp stop_signals.cpp import_command.cpp merge_command.cpp summary_command.cpp
    suite_summary.cpp table.cpp
    compare_command.cpp report_command.cpp
    DEPENDS bench_mpi_run bench_mpi_sandbox bench_mpi_recorder bench_mpi_mpi bench_mpi_study
    bench_mpi_statistics bench_mpi_comparison bench_mpi_suite bench_mpi_ompl_log bench_mpi_merge
    bench_mpi_report)
# CLI11 is header-only and only command_line.cpp parses.
target_link_libraries(bench_mpi_cli PRIVATE CLI11::CLI11)
