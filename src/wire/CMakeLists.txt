bench_mpi_module(wire SOURCES frames.cpp DEPENDS Boost::serialization)
