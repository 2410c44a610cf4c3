// The passes: Study::solvedRuns over each source's runs, then its progress samples of best cost.

#include <algorithm>
#include <cmath>
#include <map>

#include "suite_data.hpp"

namespace bench_mpi {
namespace suite {
namespace {

// The cost column of a source: the time where none is chosen. Throws StudyError.
const Attribute& costAttribute(const Study& study, const SuiteOptions& options) {
    const Attribute* time = study.timeAttribute();
    if (!time) throw StudyError(study.file().string() + ": runs has no time column");
    if (options.costColumn.empty()) return *time;
    const Attribute* cost = study.runAttribute(options.costColumn);
    if (!cost || !cost->numeric())
        throw StudyError(study.file().string() + ": runs has no numeric column \"" +
                         options.costColumn + "\"");
    return *cost;
}

// The suite's problem of each of a source's rows, and its planner of each of the source's
// planners (all of them, in the study's order: those without runs in the suite go at the end).
class SourceIndex {
  public:
    SourceIndex(const SuiteSource& source, SuiteRuns& runs) {
        for (const std::size_t row : source.experiments) {
            const Experiment& experiment = source.study->experiments().at(row);
            const auto found =
                std::find(runs.problems.begin(), runs.problems.end(), experiment.name);
            const auto problem = static_cast<std::size_t>(found - runs.problems.begin());
            problemOfRow_[row] = problem;
            if (found == runs.problems.end()) {
                runs.problems.push_back(experiment.name);
                runs.timeLimits.push_back(0);
            }
            runs.timeLimits[problem] = std::max(runs.timeLimits[problem], experiment.timeLimit);
        }
        for (const Planner& planner : source.study->planners()) {
            auto& planners = runs.planners;
            const auto found = std::find_if(planners.begin(), planners.end(),
                                            [&](const auto& p) { return p.first == planner.name; });
            plannerOf_.push_back(static_cast<std::size_t>(found - planners.begin()));
            if (found == planners.end()) planners.emplace_back(planner.name, planner.displayName);
        }
        runs.cells.resize(runs.problems.size());
        for (auto& row : runs.cells) row.resize(runs.planners.size());
    }

    // SIZE_MAX for a row outside the suite.
    std::size_t problem(std::size_t row) const {
        const auto found = problemOfRow_.find(row);
        return found == problemOfRow_.end() ? SIZE_MAX : found->second;
    }
    std::size_t planner(std::size_t plannerIndex) const { return plannerOf_.at(plannerIndex); }

  private:
    std::map<std::size_t, std::size_t> problemOfRow_;
    std::vector<std::size_t> plannerOf_;
};

void append(std::vector<double>& to, const std::vector<double>& values) {
    to.insert(to.end(), values.begin(), values.end());
}

// A run's improvements as its samples arrive (by run, then time).
class ProgressReader {
  public:
    explicit ProgressReader(SuiteRuns& runs) : runs_(runs) {}

    void add(std::size_t problem, std::size_t planner, std::int64_t runId, double time,
             const std::optional<double>& cost) {
        CellRuns& cell = runs_.cells[problem][planner];
        cell.costProgress = cell.costProgress || cost.has_value();
        if (runId != runId_) {
            runId_ = runId;
            best_ = kUnsolved;
        }
        if (!cost || !std::isfinite(*cost) || *cost >= best_) return;
        if (best_ == kUnsolved) cell.runStarts.push_back(cell.improvements.size());
        best_ = *cost;
        cell.improvements.emplace_back(time, *cost);
    }

  private:
    SuiteRuns& runs_;
    std::int64_t runId_ = -1;
    double best_ = kUnsolved;
};

// Without the planners that have no run in the suite.
void removePlannersWithoutRuns(SuiteRuns& runs) {
    std::vector<std::size_t> kept;
    for (std::size_t s = 0; s < runs.planners.size(); ++s)
        if (std::any_of(runs.cells.begin(), runs.cells.end(),
                        [&](const auto& row) { return row[s].allRuns() > 0; }))
            kept.push_back(s);
    const auto keep = [&](auto& perPlanner) {
        std::decay_t<decltype(perPlanner)> result;
        for (const std::size_t s : kept) result.push_back(std::move(perPlanner[s]));
        perPlanner = std::move(result);
    };
    keep(runs.planners);
    for (auto& row : runs.cells) keep(row);
}

}  // namespace

double medianWithInfinities(const std::vector<double>& ascending, std::uint64_t infinite) {
    const std::size_t m = ascending.size() + infinite;
    if (m == 0) return kUnsolved;
    const auto at = [&](std::size_t i) { return i < ascending.size() ? ascending[i] : kUnsolved; };
    return m % 2 == 1 ? at(m / 2) : (at(m / 2 - 1) + at(m / 2)) / 2;
}

SuiteRuns readSuiteRuns(const std::vector<SuiteSource>& sources, const SuiteOptions& options) {
    SuiteRuns runs;
    for (const SuiteSource& source : sources) {
        const Study& study = *source.study;
        const Attribute& time = *study.timeAttribute();  // costAttribute checks it is there
        const Attribute& cost = costAttribute(study, options);
        const bool costIsTime = cost.column == time.column;
        if (runs.costLabel.empty()) runs.costLabel = cost.label;
        SourceIndex index(source, runs);
        std::vector<std::string> columns{time.column};
        if (!costIsTime) columns.push_back(cost.column);
        for (const SolvedRuns& group : study.solvedRuns(columns)) {
            const std::size_t problem = index.problem(group.experiment);
            if (problem == SIZE_MAX) continue;
            const std::size_t planner = index.planner(group.planner);
            CellRuns& cell = runs.cells[problem][planner];
            cell.solved += group.solved;
            cell.unsolved += group.unsolved;
            cell.unknown += group.unknown;
            append(cell.solvedTimes, group.ofSolved[0].values);
            const std::vector<double>& costs = group.ofSolved[costIsTime ? 0 : 1].values;
            // Ascending: the first is the least. A ratio to the best needs costs >= 0.
            if (!costs.empty() && costs.front() < 0)
                throw StudyError(study.file().string() + ": the cost \"" + cost.column +
                                 "\" has a negative value (" + std::to_string(costs.front()) +
                                 "); a problem's cost must be 0 or more");
            append(cell.solvedCosts, costs);
            for (const double t : group.ofSolved[0].values) cell.par10.addSolved(t);
            cell.par10.addUnsolved(study.experiments()[group.experiment].timeLimit, group.unsolved);
        }
        const auto& progress = study.progressAttributes();
        const bool hasBestCost =
            std::any_of(progress.begin(), progress.end(),
                        [](const Attribute& a) { return a.column == kBestCostColumn; });
        if (!hasBestCost) continue;
        ProgressReader reader(runs);
        study.forEachProgressSample({kBestCostColumn}, [&](const ProgressSample& sample) {
            const std::size_t problem = index.problem(sample.experiment);
            if (problem == SIZE_MAX) return;
            reader.add(problem, index.planner(sample.planner), sample.runId, sample.time,
                       sample.values.front());
        });
    }
    removePlannersWithoutRuns(runs);
    for (auto& row : runs.cells) {
        for (CellRuns& cell : row) {
            std::sort(cell.solvedTimes.begin(), cell.solvedTimes.end());
            std::sort(cell.solvedCosts.begin(), cell.solvedCosts.end());
        }
    }
    return runs;
}

SuiteRuns subsetOf(const SuiteRuns& runs, const std::vector<std::string>& problems) {
    SuiteRuns subset{runs.costLabel, {}, {}, runs.planners, {}};
    for (const std::string& problem : problems) {
        const auto found = std::find(runs.problems.begin(), runs.problems.end(), problem);
        if (found == runs.problems.end()) continue;
        const auto p = static_cast<std::size_t>(found - runs.problems.begin());
        subset.problems.push_back(problem);
        subset.timeLimits.push_back(runs.timeLimits[p]);
        subset.cells.push_back(runs.cells[p]);
    }
    removePlannersWithoutRuns(subset);
    return subset;
}

}  // namespace suite
}  // namespace bench_mpi
