#pragma once
// [benchmark] (spec 4.3): limits and counts per experiment, plus the job-level keys `seed`,
// `output` and `plugin`.

#include <filesystem>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

// Checks a [benchmark] key where it is written: it must be declared, and the job-level ones
// may not be given inside an [experiment].
void checkBenchmarkKey(const Setting& setting, bool inExperiment);

// Whether a key may be given more than once in a scope: `plugin`, one line per library.
bool isRepeatableBenchmarkKey(const Setting& setting);

// One experiment's [benchmark] settings (each key once, shared ones merged); job-level keys
// are skipped. A missing required key is reported at `missingAt`.
BenchmarkSpec readBenchmark(const std::vector<Setting>& settings, const SourceLocation& missingAt);

// Job::seed, Job::outputDir and Job::plugins from the job-level [benchmark] settings.
void readJobLevelKeys(const std::vector<Setting>& settings, const std::filesystem::path& jobFolder,
                      Job& job);

}  // namespace bench_mpi::config
