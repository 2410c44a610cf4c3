bench_mpi_module(geometry SOURCES mesh.cpp collision_scene.cpp
    DEPENDS Eigen3::Eigen)
target_link_libraries(bench_mpi_geometry PRIVATE assimp::assimp fcl)
