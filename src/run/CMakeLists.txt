bench_mpi_module(run SOURCES run_planner.cpp task_runner.cpp
    DEPENDS bench_mpi_records bench_mpi_matrix bench_mpi_problem bench_mpi_planners)
