# A plugin of planners that misbehave in every way a run's sandbox must contain (see
# fault_planners.cpp), and shared libraries that the plugin loader must refuse.
function(bench_mpi_test_plugin name source)
    add_library(${name} SHARED ${source})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(${name} PRIVATE bench_mpi_ompl bench_mpi_warnings)
endfunction()

bench_mpi_test_plugin(bench_mpi_fault_planners fault_planners.cpp)
# Some write bench_mpi's own frames (forged ones).
target_link_libraries(bench_mpi_fault_planners PRIVATE Boost::serialization)
# Its planners must misbehave for real: UBSan would stop the null write before it segfaults.
if(BENCH_MPI_SANITIZE)
    target_compile_options(bench_mpi_fault_planners PRIVATE -fno-sanitize=all)
endif()
bench_mpi_test_plugin(bench_mpi_not_a_plugin not_a_plugin.cpp)
bench_mpi_test_plugin(bench_mpi_misnamed_plugin misnamed_plugin.cpp)
bench_mpi_test_plugin(bench_mpi_future_plugin future_plugin.cpp)
bench_mpi_test_plugin(bench_mpi_other_ompl_plugin other_ompl_plugin.cpp)

# The plugin loader's tests load these and the worked example of jobs/plugin.
if(TARGET planners_test)
    target_compile_definitions(planners_test PRIVATE
        BENCH_MPI_EXAMPLE_PLUGIN="$<TARGET_FILE:straight_line_planner>"
        BENCH_MPI_FAULT_PLUGIN="$<TARGET_FILE:bench_mpi_fault_planners>"
        BENCH_MPI_NOT_A_PLUGIN="$<TARGET_FILE:bench_mpi_not_a_plugin>"
        BENCH_MPI_MISNAMED_PLUGIN="$<TARGET_FILE:bench_mpi_misnamed_plugin>"
        BENCH_MPI_FUTURE_PLUGIN="$<TARGET_FILE:bench_mpi_future_plugin>"
        BENCH_MPI_OTHER_OMPL_PLUGIN="$<TARGET_FILE:bench_mpi_other_ompl_plugin>")
    add_dependencies(planners_test straight_line_planner bench_mpi_fault_planners
        bench_mpi_not_a_plugin bench_mpi_misnamed_plugin bench_mpi_future_plugin
        bench_mpi_other_ompl_plugin)
endif()
