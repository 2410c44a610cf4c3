bench_mpi_module(mpi SOURCES messages.cpp local_link.cpp mpi_transport.cpp master.cpp worker.cpp
    DEPENDS bench_mpi_records bench_mpi_matrix bench_mpi_recorder)
target_link_libraries(bench_mpi_mpi PRIVATE MPI::MPI_CXX Boost::serialization)
