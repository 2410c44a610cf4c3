#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "bench_mpi/config.hpp"
#include "benchmark_section.hpp"
#include "cfg_text.hpp"
#include "planner_section.hpp"
#include "problem_section.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi {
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

ExperimentSpec readExperiment(const ExperimentSettings& settings,
                              const std::filesystem::path& jobFolder,
                              std::vector<std::string>& warnings) {
    ExperimentSpec experiment;
    experiment.where = settings.where;
    experiment.problem =
        readProblem(settings.problem, settings.problemMissingAt, jobFolder, warnings);
    experiment.benchmark = readBenchmark(settings.benchmark, settings.benchmarkMissingAt);
    experiment.planners =
        readPlanners(settings.planner, experiment.problem, settings.plannerMissingAt);
    checkObjectiveThresholds(experiment.problem, settings.problem, experiment.planners);
    return experiment;
}

// With several experiments, each needs a name, and no two may share one.
void checkExperimentNames(const std::vector<ExperimentSettings>& settings,
                          const std::vector<ExperimentSpec>& experiments) {
    if (experiments.size() < 2) return;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        const Setting* name = findSetting(settings[i].problem, "name");
        if (!name) {
            throw JobError(experiments[i].where,
                           "missing name in [problem]: a job with several experiments needs a "
                           "unique name for each");
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (experiments[j].problem.name == name->value) {
                throw JobError(name->where, quotedSetting(*name) +
                                                " is already the name of the experiment at line " +
                                                std::to_string(experiments[j].where.line) +
                                                "; experiment names must be unique within a job");
            }
        }
    }
}

// Task ids number every run of the job (experiments x planners x runs) and are stored as SQLite
// INTEGERs, so their count must stay within int64. (With run_count at most kMaxRunCount, only
// billions of planner instances could pass it: the check keeps the sum from wrapping.)
void checkTaskCount(const std::vector<ExperimentSettings>& settings,
                    const std::vector<ExperimentSpec>& experiments) {
    constexpr auto kMaxTasks = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    std::uint64_t tasks = 0;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        const std::uint64_t planners = experiments[i].planners.size();
        const std::uint64_t runs = experiments[i].benchmark.runCount;
        if (planners > (kMaxTasks - tasks) / runs) {
            const Setting& runCount = *findSetting(settings[i].benchmark, "run_count");
            throw JobError(runCount.where,
                           quotedSetting(runCount) + " for " + std::to_string(planners) +
                               " planner instances: the job would have more "
                               "than " +
                               std::to_string(kMaxTasks) + " tasks, more than task ids can number");
        }
        tasks += planners * runs;
    }
}

}  // namespace

Job parseJob(std::string_view text, const std::filesystem::path& file,
             const ParseOptions& /*options*/) {
    Job job;
    job.file = file;
    job.text = std::string(text);
    const std::string fileName = file.string();
    const std::filesystem::path jobFolder =
        file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();

    const Scopes scopes = collectScopes(readCfgSections(text, fileName));
    readJobLevelKeys(scopes.shared.benchmark, jobFolder, job);

    std::vector<ExperimentSettings> settings;
    if (scopes.experiments.empty()) settings.push_back(plainExperiment(scopes.shared, fileName));
    for (const Scope& own : scopes.experiments)
        settings.push_back(mergedExperiment(scopes.shared, own));
    for (const ExperimentSettings& experiment : settings)
        job.experiments.push_back(readExperiment(experiment, jobFolder, job.warnings));
    checkExperimentNames(settings, job.experiments);
    checkTaskCount(settings, job.experiments);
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
