bench_mpi_module(planners SOURCES planner_registry.cpp control_planners.cpp plugin_loader.cpp
    versioned_planners.cpp
    DEPENDS bench_mpi_config bench_mpi_ompl)
target_link_libraries(bench_mpi_planners PRIVATE ${CMAKE_DL_LIBS})
