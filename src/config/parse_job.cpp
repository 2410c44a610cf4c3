#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "bench_mpi/config.hpp"
#include "benchmark_section.hpp"
#include "cfg_text.hpp"
#include "experiment_parameters.hpp"
#include "planner_section.hpp"
#include "problem_section.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"
#include "sweep.hpp"

namespace bench_mpi::config {
namespace {

// The keys of the sections before the first [experiment] (the shared part), or of one
// [experiment]: [problem] and [benchmark] keys once each, [planner] lines in file order.
struct Scope {
    SourceLocation where;  // the [experiment] line
    std::vector<Setting> problem, benchmark, planner;
    std::optional<SourceLocation> problemHeader, benchmarkHeader, plannerHeader;
};

void collect(const CfgSection& section, bool inExperiment, Scope& scope) {
    const std::string inSection = "in [" + section.name + "]";
    for (Setting setting : section.settings) {
        if (section.name == "problem") {
            setting.key = problemKey(setting);
            addOnce(scope.problem, std::move(setting), inSection);
        } else if (section.name == "benchmark") {
            checkBenchmarkKey(setting, inExperiment);
            if (isRepeatableBenchmarkKey(setting))
                scope.benchmark.push_back(std::move(setting));
            else
                addOnce(scope.benchmark, std::move(setting), inSection);
        } else {
            // OMPL.app lower-cases every [planner] key (none is declared).
            setting.key = lowerCase(setting.key);
            scope.planner.push_back(std::move(setting));
        }
    }
    auto& header = section.name == "problem"     ? scope.problemHeader
                   : section.name == "benchmark" ? scope.benchmarkHeader
                                                 : scope.plannerHeader;
    if (!header) header = section.where;
}

struct Scopes {
    Scope shared;
    std::vector<Scope> experiments;
};

Scopes collectScopes(const std::vector<CfgSection>& sections) {
    Scopes scopes;
    for (const CfgSection& section : sections) {
        if (section.name == "experiment") {
            if (!section.settings.empty()) {
                const Setting& key = section.settings.front();
                throw JobError(key.where, "[experiment] holds no keys; put '" + key.key +
                                              "' under " + std::string(kKeySections) + " after it");
            }
            scopes.experiments.emplace_back().where = section.where;
            continue;
        }
        const bool inExperiment = !scopes.experiments.empty();
        collect(section, inExperiment, inExperiment ? scopes.experiments.back() : scopes.shared);
    }
    return scopes;
}

// One experiment's settings: the shared ones with its own on top.
struct ExperimentSettings {
    std::vector<Setting> problem, benchmark, planner;
    SourceLocation where;
    // Where a missing key is reported, per section.
    SourceLocation problemMissingAt, benchmarkMissingAt, plannerMissingAt;
};

// A file without [experiment]: missing keys are reported at their section's header.
ExperimentSettings plainExperiment(const Scope& only, const std::string& file) {
    const SourceLocation wholeFile{file, 0};
    ExperimentSettings experiment;
    experiment.problem = only.problem;
    experiment.benchmark = only.benchmark;
    experiment.planner = only.planner;
    experiment.where = only.problemHeader.value_or(SourceLocation{file, 1});
    experiment.problemMissingAt = only.problemHeader.value_or(wholeFile);
    experiment.benchmarkMissingAt = only.benchmarkHeader.value_or(wholeFile);
    experiment.plannerMissingAt = only.plannerHeader.value_or(wholeFile);
    return experiment;
}

// An [experiment]: its own [planner] replaces the shared one as a whole.
ExperimentSettings mergedExperiment(const Scope& shared, const Scope& own) {
    ExperimentSettings experiment;
    experiment.problem = overlay(shared.problem, own.problem);
    experiment.benchmark = overlay(shared.benchmark, own.benchmark);
    experiment.planner = own.plannerHeader ? own.planner : shared.planner;
    experiment.where = own.where;
    experiment.problemMissingAt = own.where;
    experiment.benchmarkMissingAt = own.where;
    experiment.plannerMissingAt = own.where;
    return experiment;
}

// One experiment as written, before its sweeps expand it.
struct DeclaredExperiment {
    ExperimentSettings settings;
    std::vector<Sweep> sweeps;  // of its [problem] keys, in their order
    BenchmarkSpec benchmark;
    DeclaredPlanners planners;

    // How many planner instances its expansion has (at most UINT64_MAX).
    std::uint64_t instanceCount() const {
        return saturatingProduct(combinationCount(sweeps), planners.instanceCount());
    }
};

std::vector<Sweep> problemSweeps(const std::vector<Setting>& problem) {
    std::vector<Sweep> sweeps;
    for (const Setting& setting : problem) {
        if (setting.key == "name" && isSweep(setting)) {
            throw JobError(setting.where, quotedSetting(setting) +
                                              ": the name cannot sweep (the experiments a sweep "
                                              "makes get its values appended to their name); " +
                                              std::string(kSweepsAllowed));
        }
        if (std::optional<Sweep> sweep = Sweep::of(setting)) sweeps.push_back(std::move(*sweep));
    }
    return sweeps;
}

DeclaredExperiment declaredExperiment(ExperimentSettings settings) {
    std::vector<Sweep> sweeps = problemSweeps(settings.problem);
    BenchmarkSpec benchmark = readBenchmark(settings.benchmark, settings.benchmarkMissingAt);
    DeclaredPlanners planners(settings.planner, settings.plannerMissingAt);
    return DeclaredExperiment{std::move(settings), std::move(sweeps), benchmark,
                              std::move(planners)};
}

std::string countText(std::uint64_t count) {
    return count == UINT64_MAX ? "at least " + std::to_string(count) : std::to_string(count);
}

// A typo in a sweep must not queue a billion runs: past the bound, the job is refused at its
// largest sweep before any instance is made.
void checkInstanceBound(const std::vector<DeclaredExperiment>& experiments, std::uint64_t bound) {
    std::uint64_t instances = 0;
    const Sweep* largest = nullptr;
    for (const DeclaredExperiment& experiment : experiments) {
        instances = saturatingSum(instances, experiment.instanceCount());
        std::vector<const Sweep*> sweeps{experiment.planners.largestSweep()};
        for (const Sweep& sweep : experiment.sweeps) sweeps.push_back(&sweep);
        for (const Sweep* sweep : sweeps)
            if (sweep && (!largest || sweep->size() > largest->size())) largest = sweep;
    }
    if (!largest || instances <= bound) return;
    throw JobError(largest->setting().where,
                   quotedSetting(largest->setting()) + " has " + countText(largest->size()) +
                       " values: with its sweeps the job would have " + countText(instances) +
                       " planner instances, more than the bound of " + std::to_string(bound) +
                       "; check the sweep, or run with --allow-large-sweep to confirm");
}

// Task ids number every run of the job (experiments x planners x runs) and are stored as SQLite
// INTEGERs, so their count must stay within int64. (With run_count at most kMaxRunCount, only
// billions of planner instances could pass it: the check keeps the sum from wrapping.) Counted
// before the sweeps expand.
void checkTaskCount(const std::vector<DeclaredExperiment>& experiments) {
    constexpr auto kMaxTasks = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    std::uint64_t tasks = 0;
    for (const DeclaredExperiment& experiment : experiments) {
        const std::uint64_t planners = experiment.instanceCount();
        const std::uint64_t runs = experiment.benchmark.runCount;
        if (planners > (kMaxTasks - tasks) / runs) {
            const Setting& runCount = *findSetting(experiment.settings.benchmark, "run_count");
            throw JobError(runCount.where, quotedSetting(runCount) + " for " + countText(planners) +
                                               " planner instances: the job would have more "
                                               "than " +
                                               std::to_string(kMaxTasks) +
                                               " tasks, more than task ids can number");
        }
        tasks += planners * runs;
    }
}

// The name of an experiment a sweep made: the declared name, then `_key=value` per swept key
// (a mesh by its file name), each character a name may not hold as '_'.
std::string sweptName(const std::string& declaredName, const std::vector<SweptValue>& swept) {
    std::string name = declaredName;
    for (const SweptValue& value : swept) {
        const std::string key =
            isParameterKey(value.key) ? value.key.substr(kParameterPrefix.size()) : value.key;
        const std::string text = value.key == "robot" || value.key == "world"
                                     ? std::filesystem::path(value.value).filename().string()
                                     : value.value;
        name += "_" + key + "=" + text;
    }
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !isExperimentNameCharacter(c); }, '_');
    if (name.size() > kMaxExperimentNameLength) {
        throw JobError(swept.front().where,
                       "the experiment name '" + name + "' that the sweeps make is " +
                           std::to_string(name.size()) +
                           " characters long; experiment names become file names, so they may "
                           "have at most " +
                           std::to_string(kMaxExperimentNameLength) +
                           " (give a shorter name, or shorter values)");
    }
    return name;
}

// The experiments a declared one expands into, one per combination of its sweeps' values,
// each read and checked as a plain experiment with those values.
void expand(const DeclaredExperiment& declared, std::uint32_t index,
            const std::filesystem::path& jobFolder, Job& job) {
    const ParameterColumns columns(declared.settings.problem, declared.sweeps);
    for (std::vector<SweptValue>& values : sweepCombinations(declared.sweeps)) {
        std::vector<Setting> problemSettings = declared.settings.problem;
        for (const SweptValue& value : values) {
            for (Setting& setting : problemSettings)
                if (setting.key == value.key) setting.value = value.value;
        }
        ExperimentSpec experiment;
        experiment.where = declared.settings.where;
        experiment.problem = readProblem(problemSettings, declared.settings.problemMissingAt,
                                         jobFolder, job.warnings);
        experiment.benchmark = declared.benchmark;
        experiment.planners = declared.planners.expanded(experiment.problem);
        checkObjectiveThresholds(experiment.problem, problemSettings, experiment.planners);
        experiment.declared = index;
        experiment.parameters = columns.valuesIn(problemSettings);
        if (!values.empty()) experiment.problem.name = sweptName(experiment.problem.name, values);
        experiment.swept = std::move(values);
        job.experiments.push_back(std::move(experiment));
    }
}

std::string describedExperiment(const ExperimentSpec& experiment) {
    std::string text = "the experiment at line " + std::to_string(experiment.where.line);
    for (std::size_t i = 0; i < experiment.swept.size(); ++i) {
        text += (i == 0 ? " with " : ", ") + experiment.swept[i].key + " = " +
                experiment.swept[i].value;
    }
    return text;
}

// With several experiments declared, each needs a name; no two experiments (those sweeps made
// included) may share one.
void checkExperimentNames(const std::vector<DeclaredExperiment>& declared,
                          const std::vector<ExperimentSpec>& experiments) {
    if (declared.size() > 1) {
        for (const DeclaredExperiment& experiment : declared) {
            if (!findSetting(experiment.settings.problem, "name")) {
                throw JobError(experiment.settings.where,
                               "missing name in [problem]: a job with several experiments needs "
                               "a unique name for each");
            }
        }
    }
    std::map<std::string_view, const ExperimentSpec*> byName;
    for (const ExperimentSpec& experiment : experiments) {
        const auto [earlier, added] = byName.emplace(experiment.problem.name, &experiment);
        if (added) continue;
        constexpr std::string_view kUnique = "; experiment names must be unique within a job";
        if (experiment.swept.empty()) {
            const Setting& name =
                *findSetting(declared[experiment.declared].settings.problem, "name");
            throw JobError(name.where, quotedSetting(name) + " is already the name of " +
                                           describedExperiment(*earlier->second) +
                                           std::string(kUnique));
        }
        throw JobError(experiment.swept.front().where,
                       "the sweeps make the experiment name '" + experiment.problem.name +
                           "' twice: for " + describedExperiment(experiment) + " and for " +
                           describedExperiment(*earlier->second) + std::string(kUnique));
    }
}

}  // namespace
}  // namespace bench_mpi::config

namespace bench_mpi {

Job parseJob(std::string_view text, const std::filesystem::path& file,
             const ParseOptions& options) {
    using namespace config;
    Job job;
    job.file = file;
    job.text = std::string(text);
    const std::string fileName = file.string();
    const std::filesystem::path jobFolder =
        file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();

    const Scopes scopes = collectScopes(readCfgSections(text, fileName));
    readJobLevelKeys(scopes.shared.benchmark, jobFolder, job);

    std::vector<DeclaredExperiment> declared;
    if (scopes.experiments.empty())
        declared.push_back(declaredExperiment(plainExperiment(scopes.shared, fileName)));
    for (const Scope& own : scopes.experiments)
        declared.push_back(declaredExperiment(mergedExperiment(scopes.shared, own)));
    checkInstanceBound(declared, options.maxPlannerInstances);
    checkTaskCount(declared);
    for (std::size_t i = 0; i < declared.size(); ++i)
        expand(declared[i], static_cast<std::uint32_t>(i), jobFolder, job);
    checkExperimentNames(declared, job.experiments);
    return job;
}

Job parseJobFile(const std::filesystem::path& file, const ParseOptions& options) {
    const SourceLocation wholeFile{file.string(), 0};
    // Opening a folder succeeds and reading it yields nothing, so it is caught here.
    std::error_code error;
    if (std::filesystem::is_directory(file, error))
        throw JobError(wholeFile, "cannot read job file: it is a folder");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw JobError(wholeFile, "cannot read job file: " + std::string(std::strerror(errno)));
    std::ostringstream text;
    text << in.rdbuf();
    return parseJob(text.str(), file, options);
}

}  // namespace bench_mpi
