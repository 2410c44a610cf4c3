bench_mpi_module(mpi SOURCES local_link.cpp mpi_transport.cpp master.cpp worker.cpp local_node.cpp
    DEPENDS bench_mpi_records bench_mpi_matrix)
# The protocol (protocol.hpp) is the module's own: its messages are wire archives.
target_link_libraries(bench_mpi_mpi PRIVATE MPI::MPI_CXX bench_mpi_wire)
