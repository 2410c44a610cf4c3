bench_mpi_module(robot SOURCES robot_files.cpp fcl_shapes.cpp robot_model.cpp srdf_file.cpp
                     yaml_file.cpp scene_file.cpp request_file.cpp collision_checker.cpp
                     robot_problem.cpp
                 DEPENDS bench_mpi_config bench_mpi_geometry Eigen3::Eigen)
target_include_directories(bench_mpi_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
    ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_mpi_robot PRIVATE ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES}
    tinyxml2::tinyxml2 yaml-cpp fcl)
