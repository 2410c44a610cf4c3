# A worked example of a planner plugin: a library holding an ordinary OMPL planner and the entry
# point of bench_mpi/plugin.hpp. bench_mpi's own build builds it; in a project of your own (or
# from PREFIX/share/bench_mpi/jobs/plugin) it builds against an installed bench_mpi:
#     cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build
cmake_minimum_required(VERSION 3.22)
project(straight_line_planner LANGUAGES CXX)

if(NOT TARGET bench_mpi::plugin)  # inside bench_mpi's build, the package is the project itself
    find_package(bench_mpi 0.2 REQUIRED)
endif()
bench_mpi_add_plugin(straight_line_planner straight_line_planner.cpp straight_line_plugin.cpp)
