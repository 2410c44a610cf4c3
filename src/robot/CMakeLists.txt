# VAMP's checker where VAMP was found (BENCH_MPI_VAMP, the top CMakeLists.txt); else its stand-in,
# which says how to get it.
if(BENCH_MPI_WITH_VAMP)
    set(vamp_source vamp_checker.cpp)
else()
    set(vamp_source vamp_absent.cpp)
endif()
bench_mpi_module(robot SOURCES robot_files.cpp fcl_shapes.cpp robot_model.cpp srdf_file.cpp
                     yaml_file.cpp scene_file.cpp request_file.cpp collision_checker.cpp
                     robot_problem.cpp ${vamp_source}
                 DEPENDS bench_mpi_config bench_mpi_geometry Eigen3::Eigen)
target_include_directories(bench_mpi_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
    ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_mpi_robot PRIVATE ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES}
    tinyxml2::tinyxml2 yaml-cpp fcl)
if(BENCH_MPI_WITH_VAMP)
    target_include_directories(bench_mpi_robot SYSTEM PRIVATE ${BENCH_MPI_VAMP_INCLUDE_DIR}
        ${BENCH_MPI_PDQSORT_INCLUDE_DIR})
    separate_arguments(vamp_flags UNIX_COMMAND "${BENCH_MPI_VAMP_FLAGS}")
    # Eigen aligns its types to the widest vectors the flags allow: the file shares the robot
    # module's Eigen-holding structs, so it keeps their layout (the other files' 16 bytes).
    # GCC 12 warns of its own AVX-512 intrinsics once VAMP's code inlines them.
    list(APPEND vamp_flags -DEIGEN_MAX_ALIGN_BYTES=16 -Wno-maybe-uninitialized)
    set_source_files_properties(vamp_checker.cpp PROPERTIES COMPILE_OPTIONS "${vamp_flags}")
endif()
