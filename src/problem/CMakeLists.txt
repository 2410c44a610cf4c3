bench_mpi_module(problem SOURCES problem.cpp prepare.cpp problem_geometry.cpp check.cpp
                     kinodynamic_systems.cpp joint_space.cpp
                 DEPENDS bench_mpi_config bench_mpi_geometry bench_mpi_robot bench_mpi_ompl)
