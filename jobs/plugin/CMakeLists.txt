# A worked example of a planner plugin: a shared library holding an ordinary OMPL planner and the
# entry point of bench_mpi/plugin.hpp. It links OMPL and nothing of bench_mpi's. In a project of
# your own: find_package(ompl), then the same three lines with ${OMPL_INCLUDE_DIRS} and
# ${OMPL_LIBRARIES} in place of bench_mpi_ompl, and bench_mpi's include folder for plugin.hpp.
add_library(straight_line_planner SHARED straight_line_planner.cpp straight_line_plugin.cpp)
target_include_directories(straight_line_planner PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(straight_line_planner PRIVATE bench_mpi_ompl bench_mpi_warnings)
