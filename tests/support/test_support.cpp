#include "test_support.hpp"

#include <cstdlib>
#include <fstream>
#include <random>

namespace bench_mpi::test {

std::filesystem::path sourceDir() {
    const char* dir = std::getenv("BENCH_MPI_SOURCE_DIR");
    return dir ? dir : BENCH_MPI_SOURCE_DIR_DEFAULT;
}

std::optional<std::filesystem::path> omplappProblems() {
    const char* dir = std::getenv("BENCH_MPI_OMPLAPP_PROBLEMS");
    if (!dir) dir = BENCH_MPI_OMPLAPP_PROBLEMS_DEFAULT;
    if (!dir || !std::filesystem::is_directory(std::filesystem::path(dir) / "3D")) return {};
    return std::filesystem::path(dir);
}

std::optional<std::filesystem::path> mbmPanda() {
    const char* dir = std::getenv("BENCH_MPI_MBM_PANDA");
    if (!dir) dir = BENCH_MPI_MBM_PANDA_DEFAULT;
    if (!dir || !std::filesystem::is_regular_file(std::filesystem::path(dir) / "panda.urdf"))
        return {};
    return std::filesystem::path(dir);
}

ScratchDir::ScratchDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("bench_mpi_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

std::filesystem::path ScratchDir::write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
}

}  // namespace bench_mpi::test
