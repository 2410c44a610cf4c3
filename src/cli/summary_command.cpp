// bench_mpi summary DB [--experiment NAME], also printed at the end of every job: per
// experiment and planner, the runs, how many solved (with the Wilson 95% interval), the median
// time (with its distribution-free 95% interval), for optimizing planners the best cost at the
// end, where the database records `correct solution` the runs whose path the check refused, and
// how the runs ended.

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "bench_mpi/statistics.hpp"
#include "bench_mpi/study.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace bench_mpi::cli {

namespace {

std::string interval(const std::optional<Interval>& bounds, std::string (*format)(double)) {
    if (!bounds) return "-";
    return "[" + format(bounds->low) + ", " + format(bounds->high) + "]";
}

std::uint64_t countOf(const Distribution& distribution, std::int64_t value) {
    for (const ValueCount& count : distribution.counts)
        if (count.value == value) return count.count;
    return 0;
}

// Column indexes of the attributes runGroups reads for the summary.
enum SummaryColumn { kSolved, kTime, kTotalTime, kCost, kCorrect };

std::vector<std::string> plannerRow(const Study& study, const RunGroup& group,
                                    const std::vector<std::optional<std::size_t>>& columns,
                                    bool withCost) {
    std::vector<std::string> row{study.planners()[group.planner].displayName,
                                 std::to_string(group.runs)};
    if (columns[kSolved]) {
        const Distribution& solved = group.attributes[*columns[kSolved]];
        const std::uint64_t yes = countOf(solved, 1);
        const std::uint64_t known = group.runs - solved.missing;
        row.push_back(std::to_string(yes) +
                      (known ? " (" + percent(double(yes) / known) + ")" : ""));
        row.push_back(interval(wilsonInterval(yes, known), percent));
    } else {
        row.insert(row.end(), {"-", "-"});
    }
    const auto median = [](const std::optional<std::size_t>& column, const RunGroup& runs) {
        return column ? medianWithInterval(runs.attributes[*column].values) : std::nullopt;
    };
    // A merged database may hold MoveIt's runs (total_time) beside OMPL's (time).
    const bool hasTime = columns[kTime] && group.attributes[*columns[kTime]].values.size() > 0;
    const auto time = median(hasTime ? columns[kTime] : columns[kTotalTime], group);
    row.push_back(time ? number(time->median) : "-");
    row.push_back(time ? interval(time->interval, number) : "-");
    if (withCost) {
        const auto cost = median(columns[kCost], group);
        const std::size_t costs = cost ? group.attributes[*columns[kCost]].values.size() : 0;
        row.push_back(cost ? number(cost->median) + " (" + std::to_string(costs) + " of " +
                                 std::to_string(group.runs) + ")"
                           : "-");
        row.push_back(cost ? interval(cost->interval, number) : "-");
    }
    if (columns[kCorrect])
        row.push_back(std::to_string(countOf(group.attributes[*columns[kCorrect]], 0)));
    std::string ended;
    for (const ValueCount& ending : group.endings)
        ended += (ended.empty() ? "" : ", ") + std::to_string(ending.count) + " " + ending.label;
    row.push_back(ended);
    return row;
}

}  // namespace

namespace {

// The run groups of several experiments, pooled per planner (in the order planners first appear).
std::vector<RunGroup> pooledByPlanner(const std::vector<const RunGroup*>& groups) {
    std::vector<RunGroup> pooled;
    std::vector<std::vector<const RunGroup*>> parts;
    for (const RunGroup* group : groups) {
        auto found = std::find_if(pooled.begin(), pooled.end(),
                                  [&](const RunGroup& p) { return p.planner == group->planner; });
        if (found == pooled.end()) {
            pooled.push_back({group->experiment, group->planner, 0, {}, {}});
            parts.emplace_back();
            found = pooled.end() - 1;
        }
        parts[found - pooled.begin()].push_back(group);
    }
    for (std::size_t p = 0; p < pooled.size(); ++p) {
        RunGroup& into = pooled[p];
        for (const RunGroup* group : parts[p]) {
            into.runs += group->runs;
            for (const ValueCount& ending : group->endings) {
                auto same =
                    std::find_if(into.endings.begin(), into.endings.end(),
                                 [&](const ValueCount& e) { return e.value == ending.value; });
                if (same == into.endings.end())
                    into.endings.push_back(ending);
                else
                    same->count += ending.count;
            }
        }
        std::sort(into.endings.begin(), into.endings.end(),
                  [](const ValueCount& a, const ValueCount& b) { return a.value < b.value; });
        for (std::size_t a = 0; a < parts[p].front()->attributes.size(); ++a) {
            std::vector<const Distribution*> attribute;
            for (const RunGroup* group : parts[p]) attribute.push_back(&group->attributes[a]);
            into.attributes.push_back(pooledDistribution(attribute));
        }
    }
    return pooled;
}

// A group of experiments of one base name larger than this shows only its pooled table (a robot
// problem set has hundreds); `--experiment NAME` shows one of them.
constexpr std::size_t kMaxExperimentsShownOfAGroup = 10;

}  // namespace

void printStudySummary(const Study& study, std::ostream& out,
                       const std::optional<std::string>& experimentName) {
    // The attributes to read, where the database has them: MoveIt's logs have total_time
    // instead of time, only optimizing planners record a best cost.
    std::vector<std::string> attributes;
    std::vector<std::optional<std::size_t>> columns;
    for (const Attribute* attribute :
         {study.runAttribute("solved"), study.runAttribute("time"),
          study.runAttribute("total_time"), study.runAttribute("best_cost"),
          study.runAttribute("correct_solution")}) {
        columns.push_back(attribute ? std::optional(attributes.size()) : std::nullopt);
        if (attribute) attributes.push_back(attribute->column);
    }
    const std::vector<RunGroup> groups = study.runGroups(attributes);
    const std::vector<Experiment>& experiments = study.experiments();
    // "HEADING: N runs, time limit T s" and a line per planner.
    const auto printGroups = [&](const std::string& heading, const std::string& timeLimit,
                                 const std::vector<const RunGroup*>& planners) {
        std::uint64_t runs = 0;
        bool withCost = false;
        for (const RunGroup* group : planners) {
            runs += group->runs;
            withCost =
                withCost || (columns[kCost] && !group->attributes[*columns[kCost]].values.empty());
        }
        out << heading << ": " << runs << " runs, time limit " << timeLimit << " s\n";
        std::vector<std::vector<std::string>> rows{
            {"planner", "runs", "solved", "solved 95%", "median time", "time 95%"}};
        if (withCost) rows[0].insert(rows[0].end(), {"best cost", "cost 95%"});
        if (columns[kCorrect]) rows[0].push_back("paths refused");
        rows[0].push_back("how runs ended");
        for (const RunGroup* group : planners)
            rows.push_back(plannerRow(study, *group, columns, withCost));
        printTable(rows, ColumnAlignment::kInnerToRight, out);
    };
    const auto ofExperiments = [&](const std::vector<std::size_t>& rows) {
        std::vector<const RunGroup*> of;
        for (const RunGroup& group : groups)
            if (std::find(rows.begin(), rows.end(), group.experiment) != rows.end())
                of.push_back(&group);
        return of;
    };

    // The experiments of each base name that several share (a sweep's, a problem set's).
    std::map<std::string, std::vector<std::size_t>> ofBase;
    for (std::size_t e = 0; e < experiments.size(); ++e)
        if (experiments[e].baseName != experiments[e].name)
            ofBase[experiments[e].baseName].push_back(e);
    for (std::size_t e = 0; e < experiments.size(); ++e) {
        const Experiment& experiment = experiments[e];
        const auto base = ofBase.find(experiment.baseName);
        const bool grouped = base != ofBase.end() && base->second.size() > 1;
        if (grouped && base->second.front() == e &&
            (!experimentName || *experimentName == experiment.baseName)) {
            const std::vector<std::size_t>& rows = base->second;
            std::vector<RunGroup> pooled = pooledByPlanner(ofExperiments(rows));
            std::vector<const RunGroup*> planners;
            for (const RunGroup& group : pooled) planners.push_back(&group);
            std::set<double> limits;
            for (const std::size_t row : rows) limits.insert(experiments[row].timeLimit);
            printGroups("experiments " + experiment.baseName + " (" + std::to_string(rows.size()) +
                            " pooled, " + experiments[rows.front()].name + " to " +
                            experiments[rows.back()].name + ")",
                        number(*limits.begin()) +
                            (limits.size() > 1 ? " to " + number(*limits.rbegin()) : ""),
                        planners);
            if (!experimentName && rows.size() > kMaxExperimentsShownOfAGroup)
                out << "  (each experiment's own table: bench_mpi summary DB --experiment NAME)\n";
        }
        if (experimentName && experiment.name != *experimentName) continue;
        if (!experimentName && grouped && base->second.size() > kMaxExperimentsShownOfAGroup)
            continue;
        printGroups("experiment " + experiment.name + " (" + experiment.version + ", " +
                        experiment.date + ")",
                    number(experiment.timeLimit), ofExperiments({e}));
    }
}

void printJobSummary(const std::filesystem::path& database) {
    try {
        printStudySummary(Study::open(database), std::cout, std::nullopt);
    } catch (const std::exception& e) {
        std::cerr << "bench_mpi: warning: no summary: " << e.what() << "\n";
    }
}

namespace {

// --cost COLUMN: a numeric run attribute; false (and a message) if it is not one.
bool costColumnIsUsable(const Study& study, const std::string& column) {
    const Attribute* attribute = study.runAttribute(column);
    if (attribute && attribute->numeric()) return true;
    std::string numeric;
    for (const Attribute& a : study.runAttributes())
        if (a.numeric()) numeric += (numeric.empty() ? "" : ", ") + a.column;
    std::cerr << "bench_mpi: --cost " << column << ": " << study.file().string()
              << " has no numeric run attribute of that name (it has " << numeric << ")\n";
    return false;
}

int summarizeSuites(const Study& study, const CommandLine& commandLine) {
    SuiteOptions options;
    if (commandLine.costColumn) {
        if (!costColumnIsUsable(study, *commandLine.costColumn)) return 2;
        options.costColumn = *commandLine.costColumn;
    }
    const std::vector<SuiteMembers> suites = suitesOf(study);
    if (suites.empty()) {
        std::cerr << "bench_mpi: summary --suite: " << study.file().string()
                  << " has experiments of one name only; a suite is two or more (a problem "
                     "sweep's, a problem set's, or any two experiments)\n";
        return 2;
    }
    std::vector<Suite> read;
    try {
        read = readSuites(study, suites, options);
    } catch (const StudyError& e) {
        std::cerr << "bench_mpi: summary --suite: " << e.what() << "\n";
        return 2;
    }
    bool first = true;
    for (const Suite& suite : read) {
        std::cout << (first ? "" : "\n");
        first = false;
        printSuiteSummary(suite, std::cout);
    }
    return 0;
}

}  // namespace

int summarizeStudy(const CommandLine& commandLine) {
    try {
        const Study study = Study::open(commandLine.database);
        if (commandLine.suite) return summarizeSuites(study, commandLine);
        if (commandLine.experiment) {
            const auto& experiments = study.experiments();
            const bool found =
                std::any_of(experiments.begin(), experiments.end(), [&](const Experiment& e) {
                    return e.name == *commandLine.experiment ||
                           (e.baseName != e.name && e.baseName == *commandLine.experiment);
                });
            if (!found) {
                std::string names;
                for (const Experiment& e : experiments)
                    names += (names.empty() ? "" : ", ") + e.name;
                std::cerr << "bench_mpi: --experiment " << *commandLine.experiment << ": "
                          << commandLine.database.string() << " has no such experiment (it has "
                          << (names.empty() ? "none" : names) << ")\n";
                return 2;
            }
        }
        printStudySummary(study, std::cout, commandLine.experiment);
        return 0;
    } catch (const StudyError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace bench_mpi::cli
