#pragma once
// Shared by the test programs: where the test data lives, and scratch folders.

#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace bench_mpi::test {

// The project's source folder (or BENCH_MPI_SOURCE_DIR).
std::filesystem::path sourceDir();

// OMPL.app's resources folder, if present (the CMake cache variable, or the environment
// variable BENCH_MPI_OMPLAPP_PROBLEMS).
std::optional<std::filesystem::path> omplappProblems();

// MotionBenchMaker's Panda folder (panda.urdf, panda.srdf, problems/), if present (the CMake
// cache variable, or the environment variable BENCH_MPI_MBM_PANDA).
std::optional<std::filesystem::path> mbmPanda();

// A fresh empty folder under the system temp folder, removed when the object dies.
class ScratchDir {
  public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    // Writes `text` to path()/name and returns the file's path.
    std::filesystem::path write(const std::string& name, const std::string& text) const;

  private:
    std::filesystem::path path_;
};

// The keys of a map (of run properties, say), to compare as a set.
template <class Map>
std::set<std::string> keysOf(const Map& map) {
    std::set<std::string> keys;
    for (const auto& [key, value] : map) keys.insert(key);
    return keys;
}

}  // namespace bench_mpi::test

// Skips the current test when the Panda's problems are not available.
#define BENCH_MPI_REQUIRE_MBM_PANDA(var)                                           \
    auto var##_opt = ::bench_mpi::test::mbmPanda();                                \
    if (!var##_opt) GTEST_SKIP() << "MotionBenchMaker Panda folder not available"; \
    const std::filesystem::path var = *var##_opt

// Skips the current test when OMPL.app's problems are not available.
#define BENCH_MPI_REQUIRE_OMPLAPP(var)                                        \
    auto var##_opt = ::bench_mpi::test::omplappProblems();                    \
    if (!var##_opt) GTEST_SKIP() << "OMPL.app problems folder not available"; \
    const std::filesystem::path var = *var##_opt
