bench_mpi_module(problem SOURCES problem.cpp prepare.cpp problem_geometry.cpp check.cpp
                     kinodynamic_systems.cpp
                 DEPENDS bench_mpi_config bench_mpi_geometry bench_mpi_ompl)
