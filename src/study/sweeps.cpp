// Sweeps: the names that sweeps give experiments and planner instances, read back, and the
// run groups pooled per swept value.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "bench_mpi/study.hpp"
#include "study_data.hpp"

namespace bench_mpi {
namespace study {
namespace {

// A finite number written as the whole text ("2", "0.05", "1e-06"), else nullopt.
std::optional<double> numberOf(const std::string& text) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

// The groups of each line at each value, as they are found; then pooled.
class SweepPoints {
  public:
    void add(const std::string& line, std::size_t planner, double value, const RunGroup& group) {
        auto found = std::find_if(lines_.begin(), lines_.end(),
                                  [&](const Line& l) { return l.name == line; });
        if (found == lines_.end()) found = lines_.insert(lines_.end(), {line, planner, {}});
        found->firstPlanner = std::min(found->firstPlanner, planner);
        found->groups[value].push_back(&group);
        values_.insert(value);
    }

    std::size_t distinctValues() const { return values_.size(); }

    std::vector<SweepLine> lines() {
        std::stable_sort(lines_.begin(), lines_.end(), [](const Line& a, const Line& b) {
            return a.firstPlanner < b.firstPlanner;
        });
        std::vector<SweepLine> result;
        for (const Line& line : lines_) {
            SweepLine sweepLine{line.name, {}};
            for (const auto& [value, groups] : line.groups) {
                SweepPoint point{value, 0, {}};
                for (const RunGroup* group : groups) point.runs += group->runs;
                for (std::size_t a = 0; a < groups.front()->attributes.size(); ++a) {
                    std::vector<const Distribution*> parts;
                    for (const RunGroup* group : groups) parts.push_back(&group->attributes[a]);
                    point.attributes.push_back(pooledDistribution(parts));
                }
                sweepLine.points.push_back(std::move(point));
            }
            result.push_back(std::move(sweepLine));
        }
        return result;
    }

  private:
    struct Line {
        std::string name;
        std::size_t firstPlanner;
        std::map<double, std::vector<const RunGroup*>> groups;  // by value
    };
    std::vector<Line> lines_;
    std::set<double> values_;
};

}  // namespace

std::string sweepBaseName(const Experiment& experiment, const std::vector<Attribute>& parameters) {
    const std::string& name = experiment.name;
    for (std::size_t at = 1; at < name.size(); ++at) {
        if (name[at] != '_' && name[at] != ' ') continue;
        const std::size_t equals = name.find('=', at + 1);
        if (equals == std::string::npos) break;
        std::string key = name.substr(at + 1, equals - at - 1);
        std::replace(key.begin(), key.end(), '.', '_');
        for (std::size_t p = 0; p < parameters.size(); ++p)
            if (parameters[p].column == key && experiment.parameters[p]) return name.substr(0, at);
    }
    return name;
}

Planner plannerOfName(const std::string& name) {
    Planner planner{name, plannerDisplayName(name), {}, {}, {}};
    planner.sweepBase = planner.displayName;
    std::vector<std::string> words;
    for (std::size_t start = 0;;) {
        const std::size_t space = planner.displayName.find(' ', start);
        words.push_back(planner.displayName.substr(start, space - start));
        if (space == std::string::npos) break;
        start = space + 1;
    }
    if (words.size() < 2 || words.front().empty()) return planner;
    std::vector<std::pair<std::string, std::string>> values;
    for (std::size_t w = 1; w < words.size(); ++w) {
        const std::size_t equals = words[w].find('=');
        if (equals == std::string::npos || equals == 0 || equals + 1 == words[w].size())
            return planner;  // not a sweep's name: "RRT fast", "RRT =2"
        values.emplace_back(words[w].substr(0, equals), words[w].substr(equals + 1));
    }
    planner.sweepBase = words.front();
    planner.sweptValues = std::move(values);
    return planner;
}

}  // namespace study

std::vector<StudySweep> Study::sweeps(const std::vector<std::size_t>& rows,
                                      const std::vector<const RunGroup*>& groups) const {
    const study::StudyData& data = *data_;
    const std::set<std::size_t> chosen(rows.begin(), rows.end());
    std::vector<const RunGroup*> ofRows;
    for (const RunGroup* group : groups)
        if (chosen.count(group->experiment)) ofRows.push_back(group);
    std::vector<StudySweep> result;

    for (std::size_t p = 0; p < data.experimentParameters.size(); ++p) {
        const Attribute& parameter = data.experimentParameters[p];
        if (!parameter.numeric()) continue;
        std::map<std::size_t, double> valueOfRow;
        for (const std::size_t row : chosen)
            if (const auto& text = data.experiments[row].parameters[p])
                if (const auto value = study::numberOf(*text)) valueOfRow[row] = *value;
        study::SweepPoints points;
        for (const RunGroup* group : ofRows) {
            const auto value = valueOfRow.find(group->experiment);
            if (value != valueOfRow.end())
                points.add(data.planners[group->planner].displayName, group->planner, value->second,
                           *group);
        }
        if (points.distinctValues() < 2) continue;
        StudySweep sweep{
            SweepSource::ExperimentParameter, parameter.column, parameter.label, {}, {}};
        // Another parameter is pooled over when the rows of one value differ in it.
        for (std::size_t q = 0; q < data.experimentParameters.size(); ++q) {
            if (q == p) continue;
            std::map<double, std::set<std::optional<std::string>>> seen;
            for (const auto& [row, value] : valueOfRow)
                seen[value].insert(data.experiments[row].parameters[q]);
            if (std::any_of(seen.begin(), seen.end(),
                            [](const auto& entry) { return entry.second.size() > 1; }))
                sweep.pooledOver.push_back(data.experimentParameters[q].label);
        }
        sweep.lines = points.lines();
        result.push_back(std::move(sweep));
    }

    std::vector<std::size_t> planners;
    for (const RunGroup* group : ofRows) planners.push_back(group->planner);
    std::sort(planners.begin(), planners.end());
    std::vector<std::string> keys;
    for (const std::size_t planner : planners)
        for (const auto& [key, value] : data.planners[planner].sweptValues)
            if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    for (const std::string& key : keys) {
        study::SweepPoints points;
        for (const RunGroup* group : ofRows) {
            const Planner& planner = data.planners[group->planner];
            std::optional<double> value;
            std::string line = planner.sweepBase;
            for (const auto& [otherKey, text] : planner.sweptValues)
                if (otherKey == key)
                    value = study::numberOf(text);
                else
                    line += " " + otherKey + "=" + text;
            if (value) points.add(line, group->planner, *value, *group);
        }
        if (points.distinctValues() < 2) continue;
        result.push_back({SweepSource::PlannerName, key, key, {}, points.lines()});
    }
    return result;
}

}  // namespace bench_mpi
