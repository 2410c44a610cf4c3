set(CMAKE_POSITION_INDEPENDENT_CODE ON)

configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/bench_mpi/version.hpp @ONLY)

# bench_mpi_module(<name> SOURCES ... DEPENDS ...): one static library per module, whose
# public face is include/bench_mpi/<name>.hpp.
function(bench_mpi_module name)
    cmake_parse_arguments(M "" "" "SOURCES;DEPENDS" ${ARGN})
    add_library(bench_mpi_${name} STATIC ${M_SOURCES})
    target_include_directories(bench_mpi_${name} PUBLIC
        ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
    target_link_libraries(bench_mpi_${name} PUBLIC ${M_DEPENDS} PRIVATE bench_mpi_warnings)
endfunction()

# Bottom to top: each module depends only on modules listed before it.
add_subdirectory(records)
add_subdirectory(statistics)
add_subdirectory(comparison)
add_subdirectory(sqlite)
add_subdirectory(wire)
add_subdirectory(config)
add_subdirectory(matrix)
add_subdirectory(geometry)
add_subdirectory(problem)
add_subdirectory(planners)
add_subdirectory(run)
add_subdirectory(sandbox)
add_subdirectory(mpi)
add_subdirectory(results)
add_subdirectory(ompl_log)
add_subdirectory(merge)
add_subdirectory(study)
add_subdirectory(suite)
add_subdirectory(report)
add_subdirectory(recorder)
add_subdirectory(cli)
add_subdirectory(apps)
