#include "benchmark_section.hpp"

#include <algorithm>
#include <limits>

#include "setting_list.hpp"
#include "setting_values.hpp"
#include "sweep.hpp"

namespace bench_mpi::config {
namespace {

const KeyList kRequiredKeys = {"time_limit", "mem_limit", "run_count"};
const KeyList kJobLevelKeys = {"seed", "output", "plugin"};
const KeyList kBenchmarkKeys = {"time_limit", "mem_limit",         "run_count", "output",
                                "save_paths", "simplify",          "seed",      "progress_interval",
                                "grace",      "measurement_limit", "plugin",    "batch"};

// time_limit + grace + measurement_limit and the sandbox's margins (well under an hour), in
// milliseconds, must fit poll()'s int timeout.
static_assert((3 * kMaxSeconds + 3600) * 1000 < std::numeric_limits<int>::max());
constexpr std::string_view kSecondsUnit = "seconds (a week)";

double readSeconds(const Setting& setting, LowEnd lowEnd) {
    return numberWithin(setting, 0, lowEnd, kMaxSeconds, kSecondsUnit);
}

unsigned readRunCount(const Setting& setting) {
    const auto count = decimalDigits(setting);
    if (count == 0u) {
        throw JobError(setting.where, quotedSetting(setting) +
                                          ": OMPL's \"as many runs as fit in time_limit\" mode is "
                                          "not supported; give the number of runs (1 or more)");
    }
    if (!count || *count > kMaxRunCount) {
        throw JobError(setting.where, quotedSetting(setting) +
                                          " must be a number of runs from 1 to " +
                                          std::to_string(kMaxRunCount) +
                                          ", in decimal digits (each run of a planner gets a "
                                          "seed of its own)");
    }
    return static_cast<unsigned>(*count);
}

SavePaths readSavePaths(const Setting& setting) {
    if (valueStartsWith(setting, "all")) return SavePaths::All;
    if (valueStartsWith(setting, "shortest") || valueStartsWith(setting, "best"))
        return SavePaths::Best;
    throw JobError(setting.where, quotedSetting(setting) +
                                      " must start with all (save every solution path), or "
                                      "shortest or best (save each planner's best path)");
}

// What boost::lexical_cast<bool> accepts, as OMPL.app reads it: 0 or 1, after any zeros.
// `choices` says what each means, for the message.
bool readZeroOrOne(const Setting& setting, const std::string& choices) {
    const std::string& text = setting.value;
    const bool valid = !text.empty() && text.find_first_not_of('0') >= text.size() - 1 &&
                       (text.back() == '0' || text.back() == '1');
    if (!valid) throw JobError(setting.where, quotedSetting(setting) + " must be " + choices);
    return text.back() == '1';
}

std::uint64_t readSeed(const Setting& setting) {
    constexpr auto kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    const auto seed = decimalDigits(setting);
    if (!seed || *seed == 0 || *seed > kMaxSeed) {
        throw JobError(setting.where, quotedSetting(setting) +
                                          " must be a whole number from 1 to " +
                                          std::to_string(kMaxSeed) + ", in decimal digits");
    }
    return *seed;
}

}  // namespace

void checkBenchmarkKey(const Setting& setting, bool inExperiment) {
    if (isSweep(setting)) {
        throw JobError(setting.where, quotedSetting(setting) + ": " + std::string(kSweepsAllowed) +
                                          ", not in [benchmark]");
    }
    if (!contains(kBenchmarkKeys, setting.key)) {
        rejectMiscasedKey(setting, kBenchmarkKeys);
        throw JobError(setting.where,
                       "unknown key '" + setting.key +
                           "' in [benchmark]; known keys: " + joinedList(kBenchmarkKeys));
    }
    if (inExperiment && contains(kJobLevelKeys, setting.key)) {
        throw JobError(setting.where, setting.key +
                                          " applies to the whole job: give it in the [benchmark] "
                                          "before the first [experiment]");
    }
}

bool isRepeatableBenchmarkKey(const Setting& setting) { return setting.key == "plugin"; }

BenchmarkSpec readBenchmark(const std::vector<Setting>& settings, const SourceLocation& missingAt) {
    KeyList missing;
    for (const auto key : kRequiredKeys) {
        if (!findSetting(settings, key)) missing.push_back(key);
    }
    if (!missing.empty()) {
        throw JobError(missingAt, "missing " + joinedList(missing) +
                                      " in [benchmark] (time_limit, mem_limit and run_count are "
                                      "required)");
    }
    BenchmarkSpec benchmark;
    benchmark.timeLimit = readSeconds(*findSetting(settings, "time_limit"), LowEnd::Excluded);
    benchmark.memLimit = numberWithin(*findSetting(settings, "mem_limit"), 0, LowEnd::Excluded,
                                      kMaxMemLimitMb, "MB (2^40)");
    benchmark.runCount = readRunCount(*findSetting(settings, "run_count"));
    if (const Setting* s = findSetting(settings, "save_paths"))
        benchmark.savePaths = readSavePaths(*s);
    if (const Setting* s = findSetting(settings, "simplify"))
        benchmark.simplify = readZeroOrOne(*s, "0 (keep the path as found) or 1 (simplify it)");
    if (const Setting* s = findSetting(settings, "batch"))
        benchmark.batch = readZeroOrOne(
            *s, "0 (a process per run) or 1 (a planner instance's runs in one process)");
    if (const Setting* s = findSetting(settings, "progress_interval"))
        benchmark.progressInterval =
            numberWithin(*s, kMinProgressInterval, LowEnd::Included, kMaxSeconds, kSecondsUnit);
    if (const Setting* s = findSetting(settings, "grace"))
        benchmark.grace = readSeconds(*s, LowEnd::Included);
    benchmark.measurementLimit = std::max(10.0, benchmark.timeLimit);
    if (const Setting* s = findSetting(settings, "measurement_limit"))
        benchmark.measurementLimit = readSeconds(*s, LowEnd::Excluded);
    return benchmark;
}

void readJobLevelKeys(const std::vector<Setting>& settings, const std::filesystem::path& jobFolder,
                      Job& job) {
    if (const Setting* seed = findSetting(settings, "seed")) job.seed = readSeed(*seed);
    const Setting* output = findSetting(settings, "output");
    job.outputDir = output ? pathValue(*output, jobFolder) : jobFolder;
    for (const Setting& setting : settings) {
        if (setting.key == "plugin")
            job.plugins.push_back({pathValue(setting, jobFolder), setting.value, setting.where});
    }
}

}  // namespace bench_mpi::config

namespace bench_mpi {

RunLimits runLimits(const BenchmarkSpec& benchmark) {
    RunLimits limits;
    limits.timeSeconds = benchmark.timeLimit;
    limits.graceSeconds = benchmark.grace;
    limits.measurementSeconds = benchmark.measurementLimit;
    limits.memoryBytes = static_cast<std::uint64_t>(benchmark.memLimit * 1024 * 1024);
    return limits;
}

}  // namespace bench_mpi
