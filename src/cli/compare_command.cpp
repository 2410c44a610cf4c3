#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "bench_mpi/comparison.hpp"
#include "bench_mpi/study.hpp"
#include "bench_mpi/suite.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bench_mpi::cli {
namespace {

// A run's final cost: its run property best_cost (OMPL copies the last value of the progress
// property into the run), or for a planner that has none (AnytimePathShortening, some imported
// logs) the last finite value of its progress samples.
constexpr const char* kCostColumn = "best_cost";

using PlannerKey = std::pair<std::string, std::string>;  // experiment name, planner name

// Every experiment and planner of a study by name (experiments of one name pooled), in the
// order the study lists its runs.
struct StudySamples {
    std::vector<PlannerKey> order;
    std::map<PlannerKey, PlannerSample> samples;
    std::map<std::string, std::string> displayNames;  // planner name -> without geometric_
};

void appendFinite(std::vector<double>& to, const std::vector<double>& values) {
    std::copy_if(values.begin(), values.end(), std::back_inserter(to),
                 [](double value) { return std::isfinite(value); });
}

// Each run's last finite progress value of kCostColumn, by experiment and planner.
std::map<PlannerKey, std::vector<double>> progressFinalCosts(const Study& study) {
    std::map<PlannerKey, std::vector<double>> costs;
    const auto& progress = study.progressAttributes();
    if (std::none_of(progress.begin(), progress.end(),
                     [](const Attribute& a) { return a.column == kCostColumn; })) {
        return costs;
    }
    // Samples come by run, then time: a run's final cost is known when the next run starts.
    std::optional<ProgressSample> last;  // the run's last sample with a finite value
    const auto finishRun = [&] {
        if (last) {
            costs[{study.experiments()[last->experiment].name,
                   study.planners()[last->planner].name}]
                .push_back(*last->values.front());
        }
        last.reset();
    };
    std::int64_t runId = -1;
    study.forEachProgressSample({kCostColumn}, [&](const ProgressSample& sample) {
        if (sample.runId != runId) {
            finishRun();
            runId = sample.runId;
        }
        if (sample.values.front() && std::isfinite(*sample.values.front())) {
            last = sample;
        }
    });
    finishRun();
    return costs;
}

StudySamples readSamples(const Study& study) {
    std::vector<std::string> columns;
    const Attribute* solved = study.runAttribute("solved");
    const Attribute* time = study.timeAttribute();
    const Attribute* cost = study.runAttribute(kCostColumn);
    for (const Attribute* attribute : {solved, time, cost}) {
        if (attribute != nullptr) {
            columns.push_back(attribute->column);
        }
    }
    StudySamples read;
    for (const RunGroup& group : study.runGroups(columns)) {
        const Planner& planner = study.planners()[group.planner];
        const PlannerKey key{study.experiments()[group.experiment].name, planner.name};
        const auto [where, added] = read.samples.try_emplace(key);
        PlannerSample& sample = where->second;
        if (added) {
            read.order.push_back(key);
            read.displayNames[planner.name] = planner.displayName;
        }
        auto attribute = group.attributes.begin();
        if (solved != nullptr) {
            // A run without a value is left out, as summary leaves it out.
            sample.runs += group.runs - attribute->missing;
            std::uint64_t yes = 0;
            for (const ValueCount& count : (attribute++)->counts) {
                yes += count.value == 1 ? count.count : 0;
            }
            sample.solved = sample.solved.value_or(0) + yes;
        }
        if (time != nullptr) {
            const std::vector<double>& times = (attribute++)->values;
            sample.times.insert(sample.times.end(), times.begin(), times.end());
        }
        if (cost != nullptr) {
            appendFinite(sample.finalCosts, attribute->values);
        }
    }
    for (auto& [key, costs] : progressFinalCosts(study)) {
        const auto sample = read.samples.find(key);
        if (sample != read.samples.end() && sample->second.finalCosts.empty()) {
            sample->second.finalCosts = std::move(costs);
        }
    }
    return read;
}

std::string pValue(double p) { return formatted("%.3g", p); }

std::string successText(std::uint64_t solved, std::uint64_t runs,
                        const std::optional<Interval>& interval) {
    std::string text = std::to_string(solved) + "/" + std::to_string(runs) + " " +
                       percent(static_cast<double>(solved) / static_cast<double>(runs));
    if (interval) {
        text += " [" + percent(interval->low) + ", " + percent(interval->high) + "]";
    }
    return text;
}

std::string medianText(const std::optional<MedianEstimate>& median) {
    if (!median) {
        return "-";
    }
    std::string text = number(median->median);
    if (median->interval) {
        text += " [" + number(median->interval->low) + ", " + number(median->interval->high) + "]";
    }
    return text;
}

void addValueRow(TableRows& table, const std::string& planner, const std::string& measure,
                 const ValueChange& change) {
    std::string ratio = "-";
    if (change.base && change.candidate && change.base->median != 0) {
        ratio = "x" + number(change.candidate->median / change.base->median);
    }
    std::string test = "-";
    std::string p = "-";
    std::string adjusted = "-";
    if (change.test) {
        test = "A12 " + number(change.a12) + " " + effectSizeName(effectSizeOfA12(change.a12)) +
               ", U " + methodName(change.test->method);
        p = pValue(change.test->pValue);
        adjusted = pValue(change.adjustedPValue);
    }
    table.push_back({planner, measure, medianText(change.base), medianText(change.candidate), ratio,
                     test, p, adjusted, verdictName(change.verdict)});
}

void printChanges(const std::vector<PlannerChange>& changes,
                  const std::map<std::string, std::string>& displayNames) {
    std::map<std::string, TableRows> tables;
    std::vector<std::string> experiments;
    for (const PlannerChange& change : changes) {
        auto [where, added] = tables.try_emplace(change.experiment);
        TableRows& table = where->second;
        if (added) {
            experiments.push_back(change.experiment);
            table.push_back(
                {"planner", "measure", "base", "new", "change", "test", "p", "Holm p", ""});
        }
        const std::string& planner = displayNames.at(change.planner);
        if (change.success) {
            const SuccessChange& s = *change.success;
            const double points =
                100 *
                (static_cast<double>(s.candidateSolved) / static_cast<double>(s.candidateRuns) -
                 static_cast<double>(s.baseSolved) / static_cast<double>(s.baseRuns));
            table.push_back({planner, "solved",
                             successText(s.baseSolved, s.baseRuns, s.baseInterval),
                             successText(s.candidateSolved, s.candidateRuns, s.candidateInterval),
                             formatted("%+.1f pt", points), "Fisher", pValue(s.pValue),
                             pValue(s.adjustedPValue), verdictName(s.verdict)});
        }
        addValueRow(table, change.success ? "" : planner, "median time", change.time);
        if (change.finalCost) {
            addValueRow(table, "", "final cost", *change.finalCost);
        }
    }
    for (const std::string& experiment : experiments) {
        std::cout << "\nexperiment " << experiment << "\n";
        printTable(tables.at(experiment), ColumnAlignment::kLeft, std::cout);
    }
}

void printUnmatched(const std::string& file, const StudySamples& samples,
                    const StudySamples& other) {
    for (const PlannerKey& key : samples.order) {
        if (other.samples.count(key) == 0) {
            std::cout << "only in " << file << ": experiment " << key.first << ", planner "
                      << samples.displayNames.at(key.second) << "\n";
        }
    }
}

// Over this many problems in common or more, the verdict is the suite's: below it Wilcoxon's
// exact test cannot reach p < 0.05 (its smallest p is 2 / 2^n), so the verdict stays per
// experiment.
constexpr std::size_t kFewestProblemsForSuiteVerdict = 6;

// The rows of a study whose experiment names are in `names`.
std::vector<std::size_t> rowsNamed(const Study& study, const std::set<std::string>& names) {
    std::vector<std::size_t> rows;
    for (std::size_t row = 0; row < study.experiments().size(); ++row)
        if (names.count(study.experiments()[row].name)) rows.push_back(row);
    return rows;
}

std::set<std::string> experimentNames(const Study& study) {
    std::set<std::string> names;
    for (const Experiment& experiment : study.experiments()) names.insert(experiment.name);
    return names;
}

// Each planner of both suites, its costs on the problems both ran, paired.
struct SuiteChanges {
    std::vector<std::string> planners;  // labels
    std::vector<double> medianRatios;   // over the problems both solved: new / base
    std::vector<PairedChange> changes;
};

SuiteChanges compareSuites(const Suite& base, const Suite& candidate) {
    SuiteChanges result;
    std::vector<PairedSamples> family;
    for (std::size_t s = 0; s < base.planners.size(); ++s) {
        const auto match = std::find_if(
            candidate.planners.begin(), candidate.planners.end(),
            [&](const SuitePlanner& planner) { return planner.name == base.planners[s].name; });
        if (match == candidate.planners.end()) continue;
        const auto t = static_cast<std::size_t>(match - candidate.planners.begin());
        PairedSamples samples;
        std::vector<double> ratios;
        for (std::size_t p = 0; p < base.problems.size(); ++p) {
            const auto q =
                std::find(candidate.problems.begin(), candidate.problems.end(), base.problems[p]);
            if (q == candidate.problems.end()) continue;
            const SuiteCell& before = base.cells[p][s];
            const SuiteCell& after =
                candidate.cells[static_cast<std::size_t>(q - candidate.problems.begin())][t];
            if (before.runs == 0 || after.runs == 0) continue;
            samples.base.push_back(before.cost);
            samples.candidate.push_back(after.cost);
            if (std::isfinite(before.cost) && std::isfinite(after.cost) && before.cost > 0)
                ratios.push_back(after.cost / before.cost);
        }
        std::sort(ratios.begin(), ratios.end());
        result.planners.push_back(base.planners[s].label);
        result.medianRatios.push_back(ratios.empty() ? std::nan("")
                                                     : quantileOfSorted(ratios, 0.5));
        family.push_back(std::move(samples));
    }
    result.changes = comparePaired(family);
    return result;
}

void printSuiteChanges(const SuiteChanges& suite, const std::string& costLabel,
                       std::size_t problems) {
    std::cout << "\nover the " << problems << " experiments in common (a suite), per planner: "
              << "Wilcoxon's signed-rank test\nof new - base per problem, a problem's cost the "
              << "median " << costLabel << " over its runs (an unsolved\nrun infinite), "
              << "Holm over the planners\n";
    TableRows table{{"planner", "problems", "new better", "worse", "tied", "median new/base", "p",
                     "Holm p", ""}};
    for (std::size_t i = 0; i < suite.planners.size(); ++i) {
        const PairedChange& change = suite.changes[i];
        table.push_back(
            {suite.planners[i], std::to_string(change.problems), std::to_string(change.better),
             std::to_string(change.worse), std::to_string(change.tied),
             std::isnan(suite.medianRatios[i]) ? "-" : "x" + number(suite.medianRatios[i]),
             change.test ? pValue(change.test->pValue) : "-", pValue(change.adjustedPValue),
             verdictName(change.verdict)});
    }
    printTable(table, ColumnAlignment::kLeft, std::cout);
}

}  // namespace

int compareStudies(const CommandLine& commandLine) {
    const std::filesystem::path& baseFile = commandLine.database;
    const std::filesystem::path& newFile = commandLine.inputs.at(0);
    std::optional<Study> baseStudy, newStudy;
    StudySamples base;
    StudySamples candidate;
    try {
        baseStudy = Study::open(baseFile);
        newStudy = Study::open(newFile);
        base = readSamples(*baseStudy);
        candidate = readSamples(*newStudy);
    } catch (const StudyError& e) {
        std::cerr << "bench_mpi compare: " << e.what() << "\n";
        return 2;
    }
    SuiteOptions suiteOptions;
    if (commandLine.costColumn) {
        for (const Study* study : {&*baseStudy, &*newStudy}) {
            const Attribute* cost = study->runAttribute(*commandLine.costColumn);
            if (!cost || !cost->numeric()) {
                std::cerr << "bench_mpi compare: --cost " << *commandLine.costColumn << ": "
                          << study->file().string()
                          << " has no numeric run attribute of that name\n";
                return 2;
            }
        }
        suiteOptions.costColumn = *commandLine.costColumn;
    }
    std::vector<MatchedPlanner> pairs;
    for (const PlannerKey& key : base.order) {
        const auto match = candidate.samples.find(key);
        if (match != candidate.samples.end()) {
            pairs.push_back({key.first, key.second, base.samples.at(key), match->second});
        }
    }
    std::cout << "bench_mpi compare: base " << baseFile.string() << ", new " << newFile.string()
              << "\n";
    printUnmatched(baseFile.string(), base, candidate);
    printUnmatched(newFile.string(), candidate, base);
    if (pairs.empty()) {
        std::cerr << "bench_mpi compare: no experiment and planner of the same names in both "
                     "databases\n";
        return 2;
    }
    base.displayNames.insert(candidate.displayNames.begin(), candidate.displayNames.end());
    const std::vector<PlannerChange> changes = comparePlanners(pairs);
    printChanges(changes, base.displayNames);
    std::cout << "\nHolm-corrected per experiment and measure. WORSE or better: Holm p < 0.05,"
                 " and for\ntimes and costs an effect of at least small (|A12 - 0.5| >= 0.06;"
                 " A12 of new against base).\n";
    bool regression = anyRegression(changes);

    std::set<std::string> common;
    const std::set<std::string> newNames = experimentNames(*newStudy);
    for (const std::string& name : experimentNames(*baseStudy))
        if (newNames.count(name)) common.insert(name);
    if (common.size() >= 2) {
        SuiteChanges suite;
        std::string costLabel;
        try {
            const Suite before =
                readSuite("base", {{&*baseStudy, rowsNamed(*baseStudy, common)}}, suiteOptions);
            const Suite after =
                readSuite("new", {{&*newStudy, rowsNamed(*newStudy, common)}}, suiteOptions);
            suite = compareSuites(before, after);
            costLabel = before.costLabel;
        } catch (const StudyError& e) {
            std::cerr << "bench_mpi compare: " << e.what() << "\n";
            return 2;
        }
        printSuiteChanges(suite, costLabel, common.size());
        if (common.size() >= kFewestProblemsForSuiteVerdict) {
            regression = anyRegression(suite.changes);
            std::cout << "The verdict is the suite's (" << kFewestProblemsForSuiteVerdict
                      << " or more experiments in common): the marks per experiment\nabove do "
                         "not set the exit status.\n";
        } else {
            std::cout << "Fewer than " << kFewestProblemsForSuiteVerdict
                      << " experiments in common: too few for a verdict over the set (an exact "
                         "Wilcoxon p is at least 2 / 2^n); the verdict is per experiment.\n";
        }
    }
    std::cout << (regression ? "A significant regression: exit status 1.\n"
                             : "No significant regression.\n");
    return regression ? 1 : 0;
}

}  // namespace bench_mpi::cli
