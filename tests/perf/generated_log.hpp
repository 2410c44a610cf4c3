#pragma once
// A log as OMPL 1.5.2 writes it, for the benchmark programs: RUNS runs over four planners, 25
// run properties, progress samples for the two optimizing planners (10 per run), a third of the
// runs unsolved. The same RUNS give the same log.

#include <cstddef>
#include <filesystem>

namespace bench_mpi::perf {

void writeGeneratedLog(const std::filesystem::path& file, std::size_t runs);

}  // namespace bench_mpi::perf
