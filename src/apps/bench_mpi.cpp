#include <iostream>

#include "bench_mpi/cli.hpp"

// Whatever reaches main gets a message and exit status 1 (a failure at run time), never
// std::terminate and its core file.
int main(int argc, char** argv) {
    try {
        return bench_mpi::benchMpiMain(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
    } catch (...) {
        std::cerr << "bench_mpi: failed with an exception of unknown type\n";
    }
    return 1;
}
