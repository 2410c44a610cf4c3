// The report's model: a study's runs passed over once, its groups, and each group's sections.

#include "report_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace bench_mpi::report {

namespace {

// The times between a run's samples measured for the sampling interval, at most.
constexpr std::size_t kIntervalsMeasured = 10000;

std::uint64_t countOfValue(const Distribution& distribution, std::int64_t value) {
    for (const ValueCount& count : distribution.counts)
        if (count.value == value) return count.count;
    return 0;
}

bool isShown(const Detail& detail, const std::string& column) {
    return detail.attributes.empty() ||
           std::find(detail.attributes.begin(), detail.attributes.end(), column) !=
               detail.attributes.end();
}

// "param=value, ..." of an experiments row, or its id when it has no parameters.
std::string rowLabel(const Study& study, std::size_t row) {
    const Experiment& experiment = study.experiments()[row];
    std::string label;
    for (std::size_t p = 0; p < experiment.parameters.size(); ++p) {
        if (!label.empty()) label += ", ";
        label +=
            study.experimentParameters()[p].label + "=" + experiment.parameters[p].value_or("NULL");
    }
    return label.empty() ? "#" + std::to_string(experiment.id) : label;
}

// A planner's runs as compare reads them: the runs with a `solved` value, the times, the
// finite best costs.
PlannerSample sampleOf(const StudyRuns& runs, const Group& group, std::size_t planner) {
    PlannerSample sample;
    if (const auto solved = runs.attributeIndex("solved")) {
        const Distribution& values = runs.distributionOf(group.rows, planner, *solved);
        sample.runs = runs.runsOf(planner, group.rows) - values.missing;
        sample.solved = countOfValue(values, 1);
    }
    if (const auto time = runs.attributeIndex(runs.timeColumn()))
        sample.times = runs.distributionOf(group.rows, planner, *time).values;
    if (const auto cost = runs.attributeIndex("best_cost"))
        for (const double value : runs.distributionOf(group.rows, planner, *cost).values)
            if (std::isfinite(value)) sample.finalCosts.push_back(value);
    return sample;
}

// refusedPaths of the study's planner of that name (plannerConfigs.name), as a suite names it.
std::optional<std::uint64_t> refusedPathsOf(const StudyRuns& runs,
                                            const std::vector<std::size_t>& rows,
                                            const std::string& planner) {
    const std::vector<Planner>& planners = runs.study().planners();
    for (std::size_t p = 0; p < planners.size(); ++p)
        if (planners[p].name == planner) return refusedPaths(runs, rows, p);
    return std::nullopt;
}

}  // namespace

// ---- StudyRuns ----

StudyRuns::StudyRuns(const Study& study) : study_(study) {
    std::vector<std::string> columns;
    for (const Attribute& attribute : study.runAttributes()) {
        if (attribute.kind == AttributeKind::Text) continue;
        columns.push_back(attribute.column);
        attributes_.push_back(attribute);
    }
    for (RunGroup& group : study.runGroups(columns)) {
        runs_ += group.runs;
        runGroups_.emplace(std::make_pair(group.experiment, group.planner), std::move(group));
    }
    if (const Attribute* time = study.timeAttribute()) {
        timeColumn_ = time->column;
        for (RunTimes& times : study.runTimes())
            runTimes_.emplace(std::make_pair(times.experiment, times.planner),
                              std::move(times.runs));
        // Without a node table the runs do not say where they ran: no pass for nothing.
        if (!study.nodes().empty()) nodeTimes_ = study.byNode(timeColumn_);
    }
    readProgress();
}

// One pass for every numeric progress column; a run's samples come one after another, so the
// buckets of the last sample's experiments row and planner are kept.
void StudyRuns::readProgress() {
    std::vector<std::string> columns;
    for (const Attribute& attribute : study_.progressAttributes()) {
        if (!attribute.numeric()) continue;
        columns.push_back(attribute.column);
        progress_.push_back({attribute, {}, 0});
    }
    if (columns.empty()) return;
    struct Cursor {
        ProgressSamples* samples = nullptr;
        std::int64_t lastRun = -1;
        std::int64_t lastSecond = -1;
        double lastTime = 0;
    };
    std::vector<std::map<std::pair<std::size_t, std::size_t>, Cursor>> cursors(progress_.size());
    std::vector<Cursor*> current(progress_.size(), nullptr);
    std::vector<std::vector<double>> intervals(progress_.size());
    std::pair<std::size_t, std::size_t> currentKey{SIZE_MAX, SIZE_MAX};
    study_.forEachProgressSample(columns, [&](const ProgressSample& sample) {
        const std::pair key{sample.experiment, sample.planner};
        if (key != currentKey) {
            currentKey = key;
            std::fill(current.begin(), current.end(), nullptr);
        }
        for (std::size_t a = 0; a < progress_.size(); ++a) {
            if (!sample.values[a]) continue;
            if (!current[a]) {
                current[a] = &cursors[a][key];
                if (!current[a]->samples) current[a]->samples = &progress_[a].samples[key];
            }
            Cursor& cursor = *current[a];
            cursor.samples->samples.emplace_back(static_cast<float>(sample.time),
                                                 static_cast<float>(*sample.values[a]));
            if (sample.runId == cursor.lastRun && intervals[a].size() < kIntervalsMeasured)
                intervals[a].push_back(sample.time - cursor.lastTime);
            cursor.lastTime = sample.time;
            const auto second = static_cast<std::int64_t>(std::floor(sample.time));
            if (sample.runId == cursor.lastRun && second == cursor.lastSecond) continue;
            cursor.lastRun = sample.runId;
            cursor.lastSecond = second;
            if (second < 0) continue;
            std::vector<std::uint64_t>& perSecond = cursor.samples->runsPerSecond;
            if (perSecond.size() <= static_cast<std::size_t>(second))
                perSecond.resize(static_cast<std::size_t>(second) + 1);
            ++perSecond[static_cast<std::size_t>(second)];
        }
    });
    for (std::size_t a = 0; a < progress_.size(); ++a) {
        std::sort(intervals[a].begin(), intervals[a].end());
        if (!intervals[a].empty())
            progress_[a].samplingInterval = quantileOfSorted(intervals[a], 0.5);
    }
}

std::optional<std::size_t> StudyRuns::attributeIndex(const std::string& column) const {
    for (std::size_t a = 0; a < attributes_.size(); ++a)
        if (attributes_[a].column == column) return a;
    return std::nullopt;
}

const RunGroup* StudyRuns::runGroup(std::size_t row, std::size_t planner) const {
    const auto found = runGroups_.find({row, planner});
    return found == runGroups_.end() ? nullptr : &found->second;
}

std::uint64_t StudyRuns::runsOf(std::size_t planner, const std::vector<std::size_t>& rows) const {
    std::uint64_t runs = 0;
    for (const std::size_t row : rows)
        if (const RunGroup* group = runGroup(row, planner)) runs += group->runs;
    return runs;
}

const Distribution& StudyRuns::distributionOf(const std::vector<std::size_t>& rows,
                                              std::size_t planner, std::size_t attribute) const {
    static const Distribution none;
    std::vector<const Distribution*> parts;
    for (const std::size_t row : rows)
        if (const RunGroup* group = runGroup(row, planner))
            parts.push_back(&group->attributes[attribute]);
    if (parts.empty()) return none;
    if (parts.size() == 1) return *parts.front();
    const auto key = std::make_tuple(rows, planner, attribute);
    auto found = pooled_.find(key);
    if (found == pooled_.end()) found = pooled_.emplace(key, pooledDistribution(parts)).first;
    return found->second;
}

std::vector<SurvivalObservation> StudyRuns::timesOf(const std::vector<std::size_t>& rows,
                                                    std::size_t planner) const {
    std::vector<SurvivalObservation> observations;
    for (const std::size_t row : rows) {
        const auto found = runTimes_.find({row, planner});
        if (found == runTimes_.end()) continue;
        for (const RunTime& run : found->second) observations.push_back({run.time, run.solved});
    }
    return observations;
}

// ---- groups ----

std::vector<Group> groupsOf(const StudyRuns& runs,
                            const std::function<std::string(const Experiment&)>& versionLabel) {
    const Study& study = runs.study();
    std::vector<Group> groups;
    std::map<std::pair<std::string, std::string>, std::size_t> groupOf;
    const auto addToGroup = [&](const std::string& name, const std::string& version,
                                std::size_t row) {
        auto found = groupOf.find({name, version});
        if (found == groupOf.end()) {
            found = groupOf.emplace(std::make_pair(name, version), groups.size()).first;
            groups.push_back({name, version, {}, {}});
        }
        groups[found->second].rows.push_back(row);
    };
    // A base name of one experiment only would repeat that experiment's group.
    std::map<std::pair<std::string, std::string>, std::size_t> rowsOfBase;
    for (const Experiment& experiment : study.experiments())
        if (experiment.baseName != experiment.name)
            ++rowsOfBase[{experiment.baseName, versionLabel(experiment)}];
    for (std::size_t row = 0; row < study.experiments().size(); ++row) {
        const Experiment& experiment = study.experiments()[row];
        const std::string version = versionLabel(experiment);
        if (experiment.baseName != experiment.name &&
            rowsOfBase[{experiment.baseName, version}] > 1)
            addToGroup(experiment.baseName, version, row);
        addToGroup(experiment.name, version, row);
    }
    for (Group& group : groups)
        for (std::size_t planner = 0; planner < study.planners().size(); ++planner)
            if (std::any_of(group.rows.begin(), group.rows.end(), [&](std::size_t row) {
                    return runs.runGroup(row, planner) != nullptr;
                }))
                group.planners.push_back(planner);
    groups.erase(std::remove_if(groups.begin(), groups.end(),
                                [](const Group& group) { return group.planners.empty(); }),
                 groups.end());
    return groups;
}

// ---- sections ----

std::vector<AttributeSection> attributeSections(const StudyRuns& runs, const Group& group,
                                                const Detail& detail) {
    std::vector<AttributeSection> sections;
    for (std::size_t a = 0; a < runs.attributes().size(); ++a) {
        const Attribute& attribute = runs.attributes()[a];
        if (!isShown(detail, attribute.column)) continue;
        AttributeSection section{attribute, "", {}, {}};
        if (runs.attributeIndex("simplified_" + attribute.column) &&
            isShown(detail, "simplified_" + attribute.column))
            section.simplified = "simplified_" + attribute.column;
        for (const std::size_t planner : group.planners)
            section.aggregate.push_back(summaryOf(attribute, runs.runsOf(planner, group.rows),
                                                  runs.distributionOf(group.rows, planner, a),
                                                  detail));
        if (group.rows.size() > 1)
            for (const std::size_t row : group.rows) {
                AttributeSection::Row separate{rowLabel(runs.study(), row), {}};
                for (const std::size_t planner : group.planners)
                    separate.planners.push_back(summaryOf(attribute, runs.runsOf(planner, {row}),
                                                          runs.distributionOf({row}, planner, a),
                                                          detail));
                section.separate.push_back(std::move(separate));
            }
        sections.push_back(std::move(section));
    }
    return sections;
}

std::vector<SuccessRow> successRows(const StudyRuns& runs, const Group& group) {
    const auto solved = runs.attributeIndex("solved");
    const auto time = runs.attributeIndex(runs.timeColumn());
    const auto cost = runs.attributeIndex("best_cost");
    std::vector<SuccessRow> rows;
    for (const std::size_t planner : group.planners) {
        SuccessRow row;
        row.runs = runs.runsOf(planner, group.rows);
        if (solved) row.solved = countOfValue(runs.distributionOf(group.rows, planner, *solved), 1);
        row.successInterval = wilsonInterval(row.solved, row.runs);
        if (time)
            row.medianTime =
                medianWithInterval(runs.distributionOf(group.rows, planner, *time).values);
        // How the runs ended, summed over the rows.
        for (const std::string& label : runs.study().endings()) {
            std::uint64_t count = 0;
            for (const std::size_t r : group.rows)
                if (const RunGroup* runGroup = runs.runGroup(r, planner))
                    for (const ValueCount& ending : runGroup->endings)
                        if (ending.label == label) count += ending.count;
            if (count > 0) row.endings.emplace_back(label, count);
        }
        if (cost)
            if (const auto median =
                    medianWithInterval(runs.distributionOf(group.rows, planner, *cost).values))
                row.finalCost = median->median;
        row.refusedPaths = refusedPaths(runs, group.rows, planner);
        rows.push_back(std::move(row));
    }
    return rows;
}

std::optional<std::uint64_t> refusedPaths(const StudyRuns& runs,
                                          const std::vector<std::size_t>& rows,
                                          std::size_t planner) {
    const auto correct = runs.attributeIndex("correct_solution");
    if (!correct) return std::nullopt;
    return countOfValue(runs.distributionOf(rows, planner, *correct), 0);
}

std::vector<SolvedCurve> solvedCurves(const StudyRuns& runs, const Group& group,
                                      const Detail& detail) {
    std::vector<SolvedCurve> curves;
    for (const std::size_t planner : group.planners)
        curves.push_back(solvedCurve(runs.timesOf(group.rows, planner), detail));
    return curves;
}

std::vector<PairTest> pairTests(const StudyRuns& runs, const Group& group) {
    std::vector<PlannerSample> samples;
    for (const std::size_t planner : group.planners)
        samples.push_back(sampleOf(runs, group, planner));
    std::vector<PairTest> pairs;
    std::vector<MatchedPlanner> matched;
    for (std::size_t a = 0; a < group.planners.size(); ++a)
        for (std::size_t b = a + 1; b < group.planners.size(); ++b) {
            pairs.push_back({a, b, {}});
            // One experiment for all: Holm's correction runs over the group's pairs.
            matched.push_back({group.experiment, "", samples[b], samples[a]});
        }
    std::vector<PlannerChange> changes = comparePlanners(matched);
    for (std::size_t k = 0; k < pairs.size(); ++k) pairs[k].change = std::move(changes[k]);
    return pairs;
}

std::vector<ProgressSection> progressSections(const StudyRuns& runs, const Group& group,
                                              const Detail& detail) {
    std::vector<ProgressSection> sections;
    for (const StudyRuns::Progress& progress : runs.progress()) {
        if (!isShown(detail, progress.attribute.column)) continue;
        // Each planner's samples over the group's rows.
        std::vector<ProgressSamples> ofPlanners(group.planners.size());
        double end = 0;
        bool any = false;
        for (std::size_t i = 0; i < group.planners.size(); ++i)
            for (const std::size_t row : group.rows) {
                const auto found = progress.samples.find({row, group.planners[i]});
                if (found == progress.samples.end()) continue;
                any = true;
                ProgressSamples& pooled = ofPlanners[i];
                const ProgressSamples& part = found->second;
                pooled.samples.insert(pooled.samples.end(), part.samples.begin(),
                                      part.samples.end());
                if (pooled.runsPerSecond.size() < part.runsPerSecond.size())
                    pooled.runsPerSecond.resize(part.runsPerSecond.size());
                for (std::size_t second = 0; second < part.runsPerSecond.size(); ++second)
                    pooled.runsPerSecond[second] += part.runsPerSecond[second];
                for (const auto& sample : part.samples)
                    end = std::max(end, static_cast<double>(sample.first));
            }
        if (!any) continue;
        const double width = progressBinWidth(end, progress.samplingInterval, detail);
        ProgressSection section{progress.attribute, {}};
        for (const ProgressSamples& samples : ofPlanners)
            section.planners.push_back(progressCurve(samples, end, width, detail));
        sections.push_back(std::move(section));
    }
    return sections;
}

std::vector<SweepSection> sweepSections(const StudyRuns& runs, const Group& group,
                                        const Detail& detail) {
    std::vector<const RunGroup*> runGroups;
    for (const std::size_t row : group.rows)
        for (const std::size_t planner : group.planners)
            if (const RunGroup* runGroup = runs.runGroup(row, planner))
                runGroups.push_back(runGroup);
    const auto solved = runs.attributeIndex("solved");
    std::vector<SweepSection> sections;
    for (const StudySweep& sweep : runs.study().sweeps(group.rows, runGroups)) {
        SweepSection section{sweep.source, sweep.key, sweep.label, sweep.pooledOver, {}};
        for (const SweepLine& line : sweep.lines) {
            SweepSection::Line shown{line.name, {}};
            for (const SweepPoint& point : line.points) {
                SweepPointStats stats;
                stats.x = point.value;
                stats.runs = point.runs;
                if (solved) {
                    for (const ValueCount& count : point.attributes[*solved].counts)
                        stats.withSolved += count.count;
                    stats.solved = countOfValue(point.attributes[*solved], 1);
                }
                stats.successInterval = wilsonInterval(stats.solved, stats.withSolved);
                for (std::size_t a = 0; a < runs.attributes().size(); ++a) {
                    if (!isShown(detail, runs.attributes()[a].column)) continue;
                    const std::vector<double>& values = point.attributes[a].values;
                    std::optional<MedianEstimate> median;
                    if (runs.attributes()[a].numeric()) median = medianWithInterval(values);
                    if (median)
                        stats.medians.push_back(SweepPointStats::Median{*median, values.size()});
                    else
                        stats.medians.push_back(std::nullopt);
                }
                shown.points.push_back(std::move(stats));
            }
            section.lines.push_back(std::move(shown));
        }
        sections.push_back(std::move(section));
    }
    return sections;
}

std::vector<NodeSection> nodeSections(const StudyRuns& runs, const Group& group,
                                      const Detail& detail) {
    std::map<std::int64_t, std::map<std::size_t, std::vector<const Distribution*>>> byNode;
    for (const NodeDistribution& part : runs.nodeTimes()) {
        if (!part.nodeId) continue;
        if (std::find(group.rows.begin(), group.rows.end(), part.experiment) == group.rows.end())
            continue;
        byNode[*part.nodeId][part.planner].push_back(&part.values);
    }
    std::map<std::string, int> seen;
    for (const Node& node : runs.study().nodes()) ++seen[node.hostname];
    std::map<std::int64_t, std::string> hostnames;
    for (const Node& node : runs.study().nodes())
        hostnames[node.id] = seen[node.hostname] > 1
                                 ? node.hostname + " #" + std::to_string(node.id)
                                 : node.hostname;
    std::vector<NodeSection> sections;
    for (const auto& [nodeId, planners] : byNode) {
        const auto host = hostnames.find(nodeId);
        NodeSection section{
            host == hostnames.end() ? "node " + std::to_string(nodeId) : host->second, {}};
        for (const std::size_t planner : group.planners) {
            const auto parts = planners.find(planner);
            const Distribution values =
                parts == planners.end() ? Distribution{} : pooledDistribution(parts->second);
            section.planners.push_back(
                numberSummary(values.values.size() + values.missing, values, detail));
        }
        sections.push_back(std::move(section));
    }
    return sections;
}

GroupModel groupModel(const StudyRuns& runs, const Group& group, const Detail& detail) {
    GroupModel model;
    model.group = group;
    for (const std::size_t planner : group.planners)
        model.planners.push_back(runs.study().planners()[planner].displayName);
    model.timeColumn = runs.timeColumn();
    model.attributes = attributeSections(runs, group, detail);
    model.success = successRows(runs, group);
    model.survival = solvedCurves(runs, group, detail);
    model.comparisons = pairTests(runs, group);
    model.progress = progressSections(runs, group, detail);
    model.sweeps = sweepSections(runs, group, detail);
    model.nodes = nodeSections(runs, group, detail);
    return model;
}

// ---- the page ----

SetupModel setupModel(const std::vector<Study>& studies) {
    SetupModel setup;
    for (std::size_t d = 0; d < studies.size(); ++d) {
        const Study& study = studies[d];
        for (const Experiment& experiment : study.experiments()) {
            std::string parameters;
            for (std::size_t p = 0; p < experiment.parameters.size(); ++p)
                parameters += (p ? ", " : "") + study.experimentParameters()[p].label + "=" +
                              experiment.parameters[p].value_or("NULL");
            setup.experiments.push_back({d, experiment, parameters});
        }
        for (const Planner& planner : study.planners())
            for (const PlannerConfig& config : planner.configs)
                setup.planners.push_back({d, planner.name, config.settings});
        for (const Node& node : study.nodes()) setup.nodes.push_back({d, node});
        const AbnormalRuns abnormal = study.abnormalRuns(kAbnormalRunsShown);
        setup.abnormalTotals.push_back(abnormal.total);
        for (const AbnormalRun& run : abnormal.first)
            setup.abnormal.push_back({d, study.experiments()[run.experiment].name,
                                      study.planners()[run.planner].displayName, run});
    }
    return setup;
}

ReportModel reportModel(const std::vector<Study>& studies, const std::string& created) {
    ReportModel model;
    model.created = created;
    std::map<std::string, std::set<std::size_t>> databasesOfVersion;
    for (std::size_t d = 0; d < studies.size(); ++d)
        for (const Experiment& e : studies[d].experiments())
            databasesOfVersion[e.version].insert(d);
    std::set<std::string, decltype(&naturalLess)> versions(&naturalLess);
    const Detail detail;
    for (std::size_t d = 0; d < studies.size(); ++d) {
        const Study& study = studies[d];
        const StudyRuns runs(study);
        const auto label = [&](const Experiment& e) {
            const std::string version = e.version.empty() ? "unknown version" : e.version;
            const std::string name = databasesOfVersion[e.version].size() > 1
                                         ? version + " (" + study.file().filename().string() + ")"
                                         : version;
            versions.insert(name);
            return name;
        };
        const std::vector<Group> groups = groupsOf(runs, label);
        std::size_t cells = 0, ofOne = 0;
        for (const Group& group : groups)
            if (group.rows.size() == 1) {
                cells += group.planners.size();
                ++ofOne;
            }
        const Detail ofExperiment = experimentDetail(cells, runs.timeColumn());
        for (const Group& group : groups) {
            if (group.rows.size() > 1 || cells <= kFullDetailCells) {
                model.groups.push_back(groupModel(runs, group, detail));
                continue;
            }
            GroupModel reduced = groupModel(runs, group, ofExperiment);
            reduced.reduced = ofExperiment;
            reduced.sharedBy = ofOne;
            model.groups.push_back(std::move(reduced));
        }
        const std::vector<SuiteMembers> members = suitesOf(study);
        if (!members.empty() && study.timeAttribute()) {
            const std::vector<Suite> suites = readSuites(study, members);
            for (std::size_t s = 0; s < suites.size(); ++s) {
                SuiteModel suite = suiteModel(suites[s], detail);
                for (std::size_t p = 0; p < suite.planners.size(); ++p)
                    suite.planners[p].refusedPaths =
                        refusedPathsOf(runs, members[s].experiments, suites[s].planners[p].name);
                if (studies.size() > 1) suite.name += " (" + study.file().filename().string() + ")";
                suite.version = label(study.experiments()[members[s].experiments.front()]);
                model.suites.push_back(std::move(suite));
            }
        }
        std::string state;
        for (const auto& [key, value] : study.jobValues())
            if (key == "state") state = value;
        model.databases.push_back({study.file().string(), runs.runs(), state});
    }
    model.versions.assign(versions.begin(), versions.end());
    model.setup = setupModel(studies);
    return model;
}

}  // namespace bench_mpi::report
