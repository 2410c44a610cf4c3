bench_mpi_module(planners SOURCES planner_registry.cpp
    DEPENDS bench_mpi_config bench_mpi_ompl)
