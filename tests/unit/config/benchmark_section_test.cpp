// [benchmark]: limits, run count, paths, simplification, and the job-level seed, output and
// plugins.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bench_mpi/matrix.hpp"
#include "job_text.hpp"

namespace bench_mpi::test {
namespace {

const std::string kAt = "/jobs/study/job.cfg:";

TEST(Benchmark, ReadsLimitsAndRunCount) {
    const BenchmarkSpec benchmark =
        parseBenchmark("time_limit = 8.5\nmem_limit = 4096.0\nrun_count = 50\n");
    EXPECT_EQ(benchmark.timeLimit, 8.5);
    EXPECT_EQ(benchmark.memLimit, 4096);
    EXPECT_EQ(benchmark.runCount, 50u);
}

TEST(Benchmark, HasOmplDefaults) {
    const BenchmarkSpec benchmark = parseBenchmark("");
    EXPECT_EQ(benchmark.savePaths, SavePaths::None);
    EXPECT_TRUE(benchmark.simplify);
    EXPECT_EQ(benchmark.progressInterval, 0.05);
}

TEST(Benchmark, NamesTheMissingRequiredKeysAtTheSectionLine) {
    EXPECT_EQ(parseError(benchmarkJob("", {"time_limit", "run_count"})),
              kAt +
                  "9: missing time_limit, run_count in [benchmark] (time_limit, mem_limit and "
                  "run_count are required)");
}

TEST(Benchmark, NamesTheMissingKeysForTheWholeFileWithoutTheSection) {
    EXPECT_EQ(parseError(kProblem + kPlanner),
              "/jobs/study/job.cfg: missing time_limit, mem_limit, run_count in [benchmark] "
              "(time_limit, mem_limit and run_count are required)");
}

TEST(Benchmark, NeedsPositiveLimits) {
    EXPECT_EQ(parseError(benchmarkJob("time_limit = 0\n")),
              kAt +
                  "10: time_limit = '0' must be greater than 0 and at most 604800 seconds (a "
                  "week)");
    EXPECT_EQ(parseError(benchmarkJob("time_limit = 1s\n")),
              kAt + "10: time_limit = '1s' is not a number");
    EXPECT_EQ(parseError(benchmarkJob("mem_limit = -1\n")),
              kAt +
                  "10: mem_limit = '-1' must be greater than 0 and at most 1099511627776 MB "
                  "(2^40)");
}

// Past these bounds a conversion downstream would overflow: seconds as poll()'s int
// milliseconds, MB as 64-bit bytes.
TEST(Benchmark, BoundsLimitsWhereTheirConversionsStillFit) {
    const BenchmarkSpec largest = parseBenchmark(
        "time_limit = 604800\nmem_limit = 1099511627776\ngrace = 604800\n"
        "measurement_limit = 604800\nprogress_interval = 604800\n");
    EXPECT_EQ(largest.timeLimit, kMaxSeconds);
    EXPECT_EQ(largest.memLimit, kMaxMemLimitMb);
    EXPECT_EQ(largest.grace, kMaxSeconds);
    EXPECT_EQ(largest.measurementLimit, kMaxSeconds);
    EXPECT_EQ(largest.progressInterval, kMaxSeconds);
    EXPECT_EQ(parseError(benchmarkJob("time_limit = 604800.5\n")),
              kAt +
                  "10: time_limit = '604800.5' must be greater than 0 and at most 604800 "
                  "seconds (a week)");
    EXPECT_EQ(parseError(benchmarkJob("mem_limit = 1.2e12\n")),
              kAt +
                  "10: mem_limit = '1.2e12' must be greater than 0 and at most 1099511627776 "
                  "MB (2^40)");
}

TEST(Benchmark, RejectsInfinityNanHexAndOutOfRangeNumbers) {
    for (const std::string key :
         {"time_limit", "mem_limit", "grace", "measurement_limit", "progress_interval"}) {
        for (const std::string value :
             {"inf", "-inf", "infinity", "nan", "-nan", "nan(1)", "0x10", "0x1p3", "1e400", "1e"}) {
            EXPECT_EQ(parseError(benchmarkJob(key + " = " + value + "\n")),
                      kAt + "10: " + key + " = '" + value + "' is not a number")
                << key << " = " << value;
        }
    }
}

TEST(Benchmark, ReadsNegativeZeroAsZero) {
    const BenchmarkSpec benchmark = parseBenchmark("grace = -0\n");
    EXPECT_EQ(benchmark.grace, 0.0);
    EXPECT_FALSE(std::signbit(benchmark.grace));
    EXPECT_EQ(parseError(benchmarkJob("time_limit = -0.0\n")),
              kAt +
                  "10: time_limit = '-0.0' must be greater than 0 and at most 604800 seconds "
                  "(a week)");
}

TEST(Benchmark, QuotesControlCharactersInValuesAsEscapes) {
    EXPECT_EQ(parseError(benchmarkJob("time_limit = 1\x01\n")),
              kAt + "10: time_limit = '1\\x01' is not a number");
    EXPECT_EQ(parseError(benchmarkJob(std::string("mem_limit = 5") + '\0' + "\n")),
              kAt + "10: mem_limit = '5\\x00' is not a number");
}

// One planner instance's runs must never share a seed (matrix.hpp), and the recorder keeps the
// run count as an int.
static_assert(kMaxRunCount == kMaxRunSeed);
static_assert(kMaxRunCount <= static_cast<unsigned>(std::numeric_limits<int>::max()));

TEST(RunCount, IsAPlainDecimalCount) {
    EXPECT_EQ(parseBenchmark("run_count = 007\n").runCount, 7u);
    EXPECT_EQ(parseBenchmark("run_count = 2147483562\n").runCount, 2147483562u);
    for (const std::string value :
         {"2.5", "-1", "+3", "1e3", "ten", "", "0x10", "2147483563", "4294967296"}) {
        EXPECT_EQ(parseError(benchmarkJob("run_count = " + value + "\n")),
                  kAt + "10: run_count = '" + value +
                      "' must be a number of runs from 1 to 2147483562, in decimal digits (each "
                      "run of a planner gets a seed of its own)")
            << value;
    }
}

TEST(RunCount, RejectsOmplsRunsThatFitInTheTimeLimitMode) {
    EXPECT_EQ(parseError(benchmarkJob("run_count = 0\n")),
              kAt +
                  "10: run_count = '0': OMPL's \"as many runs as fit in time_limit\" mode is "
                  "not supported; give the number of runs (1 or more)");
}

TEST(SavePaths, MatchesByPrefix) {
    EXPECT_EQ(parseBenchmark("save_paths = all\n").savePaths, SavePaths::All);
    EXPECT_EQ(parseBenchmark("save_paths = all_paths\n").savePaths, SavePaths::All);
    EXPECT_EQ(parseBenchmark("save_paths = shortest\n").savePaths, SavePaths::Best);
    EXPECT_EQ(parseBenchmark("save_paths = best\n").savePaths, SavePaths::Best);
    EXPECT_EQ(parseBenchmark("save_paths = bestpath\n").savePaths, SavePaths::Best);
}

TEST(SavePaths, RejectsOtherValues) {
    for (const std::string value : {"none", "ALL", "short", ""}) {
        EXPECT_EQ(parseError(benchmarkJob("save_paths = " + value + "\n")),
                  kAt + "10: save_paths = '" + value +
                      "' must start with all (save every solution path), or shortest or best "
                      "(save each planner's best path)");
    }
}

TEST(Simplify, AcceptsZeroOrOneAsBoostLexicalCastDoes) {
    EXPECT_FALSE(parseBenchmark("simplify = 0\n").simplify);
    EXPECT_TRUE(parseBenchmark("simplify = 1\n").simplify);
    EXPECT_TRUE(parseBenchmark("simplify = 001\n").simplify);
    EXPECT_FALSE(parseBenchmark("simplify = 00\n").simplify);
}

TEST(Simplify, RejectsWordsAndOtherNumbers) {
    for (const std::string value : {"true", "false", "2", "10", "-1", "1.0", ""}) {
        EXPECT_EQ(parseError(benchmarkJob("simplify = " + value + "\n")),
                  kAt + "10: simplify = '" + value +
                      "' must be 0 (keep the path as found) or 1 (simplify it)")
            << value;
    }
}

TEST(ProgressInterval, IsAtLeastAMillisecond) {
    EXPECT_EQ(parseBenchmark("progress_interval = 0.5\n").progressInterval, 0.5);
    EXPECT_EQ(parseBenchmark("progress_interval = 0.001\n").progressInterval, 0.001);
    for (const std::string value : {"0", "0.0009", "-1", "604801"}) {
        EXPECT_EQ(parseError(benchmarkJob("progress_interval = " + value + "\n")),
                  kAt + "10: progress_interval = '" + value +
                      "' must be from 0.001 to 604800 seconds (a week)")
            << value;
    }
}

TEST(ProgressInterval, MayExceedTheTimeLimit) {
    // The run then records no progress rows, as OMPL's Benchmark would.
    EXPECT_EQ(parseBenchmark("time_limit = 1\nprogress_interval = 5\n").progressInterval, 5);
}

TEST(Grace, IsSecondsOfZeroOrMoreDefaultingToOne) {
    EXPECT_EQ(parse(kValidJob).experiments[0].benchmark.grace, 1.0);
    EXPECT_EQ(parseBenchmark("grace = 0\n").grace, 0.0);
    EXPECT_EQ(parseBenchmark("grace = 2.5\n").grace, 2.5);
    for (const std::string value : {"-1", "604801"}) {
        EXPECT_EQ(parseError(benchmarkJob("grace = " + value + "\n")),
                  kAt + "10: grace = '" + value + "' must be from 0 to 604800 seconds (a week)")
            << value;
    }
}

TEST(MeasurementLimit, DefaultsToTheTimeLimitButAtLeastTenSeconds) {
    EXPECT_EQ(parseBenchmark("time_limit = 2\n").measurementLimit, 10.0);
    EXPECT_EQ(parseBenchmark("time_limit = 60\n").measurementLimit, 60.0);
    EXPECT_EQ(parseBenchmark("measurement_limit = 0.5\n").measurementLimit, 0.5);
}

TEST(MeasurementLimit, IsPositiveSecondsUpToAWeek) {
    for (const std::string value : {"0", "-2", "604801"}) {
        EXPECT_EQ(parseError(benchmarkJob("measurement_limit = " + value + "\n")),
                  kAt + "10: measurement_limit = '" + value +
                      "' must be greater than 0 and at most 604800 seconds (a week)")
            << value;
    }
}

TEST(Seed, IsAJobLevelPositive63BitInteger) {
    EXPECT_FALSE(parse(kValidJob).seed);
    EXPECT_EQ(parse(benchmarkJob("seed = 42\n")).seed, 42u);
    EXPECT_EQ(parse(benchmarkJob("seed = 9223372036854775807\n")).seed, 9223372036854775807u);
    for (const std::string value : {"0", "9223372036854775808", "-1", "1.0", "x", ""}) {
        EXPECT_EQ(parseError(benchmarkJob("seed = " + value + "\n")),
                  kAt + "10: seed = '" + value +
                      "' must be a whole number from 1 to 9223372036854775807, in decimal digits")
            << value;
    }
}

TEST(Output, DefaultsToTheJobFolder) {
    EXPECT_EQ(parse(kValidJob).outputDir, std::filesystem::path("/jobs/study"));
    EXPECT_EQ(parseJob(kValidJob, "job.cfg").outputDir, std::filesystem::path("."));
}

TEST(Output, ResolvesRelativeFoldersAgainstTheJobFolder) {
    EXPECT_EQ(parse(benchmarkJob("output = ../results/\n")).outputDir,
              std::filesystem::path("/jobs/results/"));
    EXPECT_EQ(parse(benchmarkJob("output = /scratch/out\n")).outputDir,
              std::filesystem::path("/scratch/out"));
    EXPECT_EQ(parseError(benchmarkJob("output =\n")),
              kAt +
                  "10: output is empty; give a path (a relative one is taken from the job "
                  "file's folder)");
}

TEST(Plugin, IsNoneByDefault) { EXPECT_TRUE(parse(kValidJob).plugins.empty()); }

TEST(Plugin, MayBeRepeatedAndKeepsFileOrder) {
    const Job job =
        parse(benchmarkJob("plugin = lib/libmine.so\nplugin = /opt/p/libtheirs.so\n"
                           "plugin = ../shared/./libold.so\n"));
    ASSERT_EQ(job.plugins.size(), 3u);
    EXPECT_EQ(job.plugins[0].path, std::filesystem::path("/jobs/study/lib/libmine.so"));
    EXPECT_EQ(job.plugins[0].asWritten, "lib/libmine.so");
    EXPECT_EQ(job.plugins[0].where.str(), kAt + "10");
    EXPECT_EQ(job.plugins[1].path, std::filesystem::path("/opt/p/libtheirs.so"));
    EXPECT_EQ(job.plugins[1].where.line, 11);
    EXPECT_EQ(job.plugins[2].path, std::filesystem::path("/jobs/shared/libold.so"));
    EXPECT_EQ(job.plugins[2].where.line, 12);
}

TEST(Plugin, ResolvesAgainstARelativeJobFolder) {
    const Job job = parseJob(benchmarkJob("plugin = build/libmine.so\n"), "jobs/job.cfg");
    ASSERT_EQ(job.plugins.size(), 1u);
    EXPECT_EQ(job.plugins[0].path, std::filesystem::path("jobs/build/libmine.so"));
}

TEST(Plugin, NeedsAPath) {
    EXPECT_EQ(parseError(benchmarkJob("plugin = a.so\nplugin =\n")),
              kAt +
                  "11: plugin is empty; give a path (a relative one is taken from the job "
                  "file's folder)");
}

TEST(BenchmarkKeys, RejectsUnknownKeysListingTheKnownOnes) {
    EXPECT_EQ(parseError(benchmarkJob("runs = 5\n")),
              kAt +
                  "10: unknown key 'runs' in [benchmark]; known keys: time_limit, mem_limit, "
                  "run_count, output, save_paths, simplify, seed, progress_interval, grace, "
                  "measurement_limit, plugin, batch");
    EXPECT_EQ(parseError(benchmarkJob("Time_Limit = 5\n")),
              kAt + "10: Time_Limit: keys are case-sensitive: did you mean 'time_limit'?");
}

TEST(BenchmarkKeys, MayAppearOnlyOnce) {
    EXPECT_EQ(parseError(benchmarkJob("run_count = 5\nrun_count = 6\n")),
              kAt +
                  "11: run_count is already set at line 10 in [benchmark]; each key may be "
                  "given only once");
}

}  // namespace
}  // namespace bench_mpi::test
