#pragma once
// A log as OMPL 1.5.2 writes it, for the benchmark programs: RUNS runs over four planners, 25
// run properties, progress samples for the two optimizing planners (10 per run), a third of the
// runs unsolved. The same RUNS give the same log.

#include <cstddef>
#include <filesystem>
#include <string>

namespace bench_mpi::perf {

// The experiment is named `experiment`; `seed` varies the values of one log to the next.
void writeGeneratedLog(const std::filesystem::path& file, std::size_t runs,
                       const std::string& experiment = "maze_se2", unsigned seed = 42);

// The command line of a program that works on a generated log: [RUNS] [--keep FOLDER]. The
// folder is FOLDER (created if missing, kept), or a fresh temporary one (removed when this goes).
class GeneratedLogWork {
  public:
    GeneratedLogWork(int argc, char** argv, const std::string& name);
    GeneratedLogWork(const GeneratedLogWork&) = delete;
    GeneratedLogWork& operator=(const GeneratedLogWork&) = delete;
    ~GeneratedLogWork();

    std::size_t runs = 1000000;
    std::filesystem::path folder;

  private:
    bool keep_ = false;
};

}  // namespace bench_mpi::perf
