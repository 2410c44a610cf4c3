// bench_mpi summary DB [--experiment NAME], also printed at the end of every job: per
// experiment and planner, the runs, how many solved (with the Wilson 95% interval), the median
// time (with its distribution-free 95% interval), how the runs ended and, for optimizing
// planners, the best cost at the end.

#include <iostream>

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
enum SummaryColumn { kSolved, kTime, kTotalTime, kCost };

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
    std::string ended;
    for (const ValueCount& ending : group.endings)
        ended += (ended.empty() ? "" : ", ") + std::to_string(ending.count) + " " + ending.label;
    row.push_back(ended);
    return row;
}

}  // namespace

void printStudySummary(const Study& study, std::ostream& out,
                       const std::optional<std::string>& experimentName) {
    // The attributes to read, where the database has them: MoveIt's logs have total_time
    // instead of time, only optimizing planners record a best cost.
    std::vector<std::string> attributes;
    std::vector<std::optional<std::size_t>> columns;
    for (const Attribute* attribute :
         {study.runAttribute("solved"), study.runAttribute("time"),
          study.runAttribute("total_time"), study.runAttribute("best_cost")}) {
        columns.push_back(attribute ? std::optional(attributes.size()) : std::nullopt);
        if (attribute) attributes.push_back(attribute->column);
    }
    const std::vector<RunGroup> groups = study.runGroups(attributes);
    for (std::size_t e = 0; e < study.experiments().size(); ++e) {
        const Experiment& experiment = study.experiments()[e];
        if (experimentName && experiment.name != *experimentName) continue;
        std::vector<const RunGroup*> ofExperiment;
        std::uint64_t runs = 0;
        bool withCost = false;
        for (const RunGroup& group : groups) {
            if (group.experiment != e) continue;
            ofExperiment.push_back(&group);
            runs += group.runs;
            withCost =
                withCost || (columns[kCost] && !group.attributes[*columns[kCost]].values.empty());
        }
        out << "experiment " << experiment.name << " (" << experiment.version << ", "
            << experiment.date << "): " << runs << " runs, time limit "
            << number(experiment.timeLimit) << " s\n";
        std::vector<std::vector<std::string>> rows{
            {"planner", "runs", "solved", "solved 95%", "median time", "time 95%"}};
        if (withCost) rows[0].insert(rows[0].end(), {"best cost", "cost 95%"});
        rows[0].push_back("how runs ended");
        for (const RunGroup* group : ofExperiment)
            rows.push_back(plannerRow(study, *group, columns, withCost));
        printTable(rows, ColumnAlignment::kInnerToRight, out);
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
                std::any_of(experiments.begin(), experiments.end(),
                            [&](const Experiment& e) { return e.name == *commandLine.experiment; });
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
