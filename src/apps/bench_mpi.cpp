#include "bench_mpi/cli.hpp"

int main(int argc, char** argv) { return bench_mpi::benchMpiMain(argc, argv); }
