bench_mpi_module(mpi SOURCES local_link.cpp mpi_transport.cpp master.cpp worker.cpp
    DEPENDS bench_mpi_records bench_mpi_matrix bench_mpi_recorder bench_mpi_wire bench_mpi_sandbox)
target_link_libraries(bench_mpi_mpi PRIVATE MPI::MPI_CXX)
