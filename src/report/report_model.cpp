#include "report_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench_mpi/statistics.hpp"

namespace bench_mpi::detail {

namespace {

// Bounds on what one plot gets, whatever the number of runs.
constexpr std::size_t kMaxOutliers = 100;
constexpr std::size_t kCurvePoints = 200;  // ECDF and Kaplan-Meier steps
constexpr std::size_t kProgressBins = 100;
constexpr std::size_t kProgressSamplesShown = 1000;
constexpr std::size_t kIntervalsMeasured = 10000;
constexpr std::size_t kAbnormalRunsShown = 20;
// The 0.975 quantile of the standard normal, for Greenwood's band.
constexpr double kNormalQuantile975 = 1.959963984540054;

// "OMPL 1.10.2" after "OMPL 1.9.0": runs of digits compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) &&
            std::isdigit(static_cast<unsigned char>(b[j]))) {
            std::size_t endA = i, endB = j;
            while (endA < a.size() && std::isdigit(static_cast<unsigned char>(a[endA]))) ++endA;
            while (endB < b.size() && std::isdigit(static_cast<unsigned char>(b[endB]))) ++endB;
            const std::string numberA = a.substr(i, endA - i), numberB = b.substr(j, endB - j);
            if (numberA.size() != numberB.size()) return numberA.size() < numberB.size();
            if (numberA != numberB) return numberA < numberB;
            i = endA;
            j = endB;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

// Indices 0..size-1, or about `count` of them evenly spread, the first and the last included.
std::vector<std::size_t> spreadIndices(std::size_t size, std::size_t count) {
    std::vector<std::size_t> indices;
    if (size <= count) {
        for (std::size_t i = 0; i < size; ++i) indices.push_back(i);
        return indices;
    }
    for (std::size_t k = 0; k < count; ++k) indices.push_back(k * (size - 1) / (count - 1));
    return indices;
}

std::uint64_t countOfValue(const Distribution& distribution, std::int64_t value) {
    for (const ValueCount& count : distribution.counts)
        if (count.value == value) return count.count;
    return 0;
}

void writeInterval(JsonWriter& json, const std::optional<Interval>& interval) {
    json.key("low").value(interval ? std::optional<double>(interval->low) : std::nullopt);
    json.key("high").value(interval ? std::optional<double>(interval->high) : std::nullopt);
}

// A numeric attribute's summary: counts, box, mean with its interval, outliers, ECDF.
void writeNumberSummary(JsonWriter& json, std::uint64_t runs, const Distribution& distribution) {
    const std::vector<double>& values = distribution.values;
    json.beginObject();
    json.key("runs").value(runs);
    json.key("present").value(std::uint64_t{values.size()});
    json.key("missing").value(distribution.missing);
    const auto box = boxStatistics(values);
    json.key("box");
    if (box) {
        json.beginObject();
        json.key("low").value(box->lowerWhisker).key("q1").value(box->firstQuartile);
        json.key("median").value(box->median).key("q3").value(box->thirdQuartile);
        json.key("high").value(box->upperWhisker);
        json.endObject();
    } else {
        json.null();
    }
    const auto mean = meanWithInterval(values);
    json.key("mean").beginObject();
    json.key("value").value(mean ? std::optional<double>(mean->mean) : std::nullopt);
    writeInterval(json, mean ? mean->interval : std::nullopt);
    json.endObject();
    json.key("outliers").beginArray();
    if (box)
        for (const std::size_t i : spreadIndices(box->outliers.size(), kMaxOutliers))
            json.value(box->outliers[i]);
    json.endArray();
    json.key("outlierCount").value(std::uint64_t{box ? box->outliers.size() : 0});
    // The ECDF at about kCurvePoints values: x(i) with the fraction of values <= x(i).
    std::vector<double> x, p;
    for (const std::size_t i : spreadIndices(values.size(), kCurvePoints)) {
        x.push_back(values[i]);
        p.push_back(static_cast<double>(i + 1) / static_cast<double>(values.size()));
    }
    json.key("ecdf").beginObject().key("x").values(x).key("p").values(p).endObject();
    json.endObject();
}

// A boolean or enum attribute's summary: how many runs had each value.
void writeCountSummary(JsonWriter& json, std::uint64_t runs, const Distribution& distribution) {
    std::uint64_t present = 0;
    json.beginObject();
    json.key("runs").value(runs);
    json.key("counts").beginArray();
    for (const ValueCount& count : distribution.counts) {
        present += count.count;
        json.beginArray().value(count.label).value(count.count).endArray();
    }
    json.endArray();
    json.key("present").value(present);
    json.key("missing").value(distribution.missing);
    json.endObject();
}

void writeSummary(JsonWriter& json, const Attribute& attribute, std::uint64_t runs,
                  const Distribution& distribution) {
    if (attribute.numeric())
        writeNumberSummary(json, runs, distribution);
    else
        writeCountSummary(json, runs, distribution);
}

// The experiments rows of one name and version label in one database: one choice on the page.
struct Group {
    std::string experiment;
    std::string version;
    std::vector<std::size_t> rows;      // indices into Study::experiments()
    std::vector<std::size_t> planners;  // indices into Study::planners(), in that order
};

// Writes the sections of one study's groups; the model of writeReportData.
class StudyModel {
  public:
    StudyModel(const Study& study,
               const std::function<std::string(const Experiment&)>& versionLabel);

    void writeGroups(JsonWriter& json) const;
    std::uint64_t runs() const { return runs_; }

  private:
    const RunGroup* runGroup(std::size_t experiment, std::size_t planner) const;
    std::uint64_t runsOf(std::size_t planner, const std::vector<std::size_t>& rows) const;
    // The attribute (index into columns_) pooled over the rows for one planner: the
    // RunGroup's own for one row, else pooled once and kept.
    const Distribution& distributionOf(const std::vector<std::size_t>& rows, std::size_t planner,
                                       std::size_t attribute) const;
    std::optional<std::size_t> columnIndex(const std::string& column) const;
    std::string rowLabel(std::size_t row) const;

    void writeAttributes(JsonWriter& json, const Group& group) const;
    void writeSuccess(JsonWriter& json, const Group& group) const;
    void writeSurvival(JsonWriter& json, const Group& group) const;
    void writeComparisons(JsonWriter& json, const Group& group) const;
    void writeProgress(JsonWriter& json, const Group& group) const;
    void writeSweeps(JsonWriter& json, const Group& group) const;
    void writeNodes(JsonWriter& json, const Group& group) const;

    const Study& study_;
    std::vector<Group> groups_;
    std::vector<std::string> columns_;  // the run attributes summarized (all but text)
    std::vector<const Attribute*> attributes_;
    std::map<std::pair<std::size_t, std::size_t>, RunGroup> runGroups_;
    std::map<std::pair<std::size_t, std::size_t>, std::vector<RunTime>> runTimes_;
    std::vector<NodeDistribution> nodeTimes_;
    std::string timeColumn_;  // time, or MoveIt's total_time; "" if there is neither
    // Key: the rows, the planner, the attribute.
    mutable std::map<std::tuple<std::vector<std::size_t>, std::size_t, std::size_t>, Distribution>
        pooled_;
    std::uint64_t runs_ = 0;

    // Progress, binned while the samples stream by: per progress attribute, group, planner.
    struct ProgressOfPlanner {
        std::vector<std::pair<float, float>> samples;  // (time, value)
        std::vector<std::uint64_t> runsPerSecond;      // runs with a value in [s, s+1)
        std::int64_t lastRun = -1;
        std::int64_t lastSecond = -1;
        double lastTime = 0;
    };
    struct ProgressOfAttribute {
        const Attribute* attribute;
        std::map<std::pair<std::size_t, std::size_t>, ProgressOfPlanner>
            planners;  // experiments row, planner
        // The time between a run's samples, from the first kIntervalsMeasured pairs.
        std::vector<double> intervals;
        double samplingInterval = 0;  // their median
    };
    std::vector<ProgressOfAttribute> progress_;
};

StudyModel::StudyModel(const Study& study,
                       const std::function<std::string(const Experiment&)>& versionLabel)
    : study_(study) {
    for (const Attribute& attribute : study.runAttributes()) {
        if (attribute.kind == AttributeKind::Text) continue;
        columns_.push_back(attribute.column);
        attributes_.push_back(&attribute);
    }
    for (RunGroup& group : study.runGroups(columns_)) {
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

    // A group per experiment name and version, and one per base name of a problem sweep's
    // experiments ("narrow" of "narrow_world=passage-1.5.obj", before them): a row can be in two.
    std::map<std::pair<std::string, std::string>, std::size_t> groupOf;
    const auto addToGroup = [&](const std::string& name, const std::string& version,
                                std::size_t row) {
        auto found = groupOf.find({name, version});
        if (found == groupOf.end()) {
            found = groupOf.emplace(std::make_pair(name, version), groups_.size()).first;
            groups_.push_back({name, version, {}, {}});
        }
        groups_[found->second].rows.push_back(row);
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
    for (Group& group : groups_)
        for (std::size_t planner = 0; planner < study.planners().size(); ++planner)
            if (std::any_of(group.rows.begin(), group.rows.end(),
                            [&](std::size_t row) { return runGroup(row, planner) != nullptr; }))
                group.planners.push_back(planner);
    // Groups without runs (an experiment announced, nothing stored yet) are not shown.
    groups_.erase(std::remove_if(groups_.begin(), groups_.end(),
                                 [](const Group& group) { return group.planners.empty(); }),
                  groups_.end());

    std::vector<std::string> progressColumns;
    for (const Attribute& attribute : study.progressAttributes()) {
        if (!attribute.numeric()) continue;
        progressColumns.push_back(attribute.column);
        progress_.push_back({&attribute, {}, {}, 0});
    }
    if (progressColumns.empty()) return;
    // One pass for every progress column; a run's samples come one after another, so the
    // buckets of the last sample's experiments row and planner are kept.
    std::vector<ProgressOfPlanner*> buckets(progress_.size(), nullptr);
    std::pair<std::size_t, std::size_t> bucketKey{SIZE_MAX, SIZE_MAX};
    study.forEachProgressSample(progressColumns, [&](const ProgressSample& sample) {
        const std::pair key{sample.experiment, sample.planner};
        if (key != bucketKey) {
            bucketKey = key;
            std::fill(buckets.begin(), buckets.end(), nullptr);
        }
        for (std::size_t a = 0; a < progress_.size(); ++a) {
            if (!sample.values[a]) continue;
            ProgressOfAttribute& progress = progress_[a];
            if (!buckets[a]) buckets[a] = &progress.planners[key];
            ProgressOfPlanner& planner = *buckets[a];
            planner.samples.emplace_back(static_cast<float>(sample.time),
                                         static_cast<float>(*sample.values[a]));
            if (sample.runId == planner.lastRun && progress.intervals.size() < kIntervalsMeasured)
                progress.intervals.push_back(sample.time - planner.lastTime);
            planner.lastTime = sample.time;
            const auto second = static_cast<std::int64_t>(std::floor(sample.time));
            if (sample.runId == planner.lastRun && second == planner.lastSecond) continue;
            planner.lastRun = sample.runId;
            planner.lastSecond = second;
            if (second < 0) continue;
            if (planner.runsPerSecond.size() <= static_cast<std::size_t>(second))
                planner.runsPerSecond.resize(static_cast<std::size_t>(second) + 1);
            ++planner.runsPerSecond[static_cast<std::size_t>(second)];
        }
    });
    for (ProgressOfAttribute& progress : progress_) {
        std::sort(progress.intervals.begin(), progress.intervals.end());
        if (!progress.intervals.empty())
            progress.samplingInterval = quantileOfSorted(progress.intervals, 0.5);
    }
}

const RunGroup* StudyModel::runGroup(std::size_t experiment, std::size_t planner) const {
    const auto found = runGroups_.find({experiment, planner});
    return found == runGroups_.end() ? nullptr : &found->second;
}

std::uint64_t StudyModel::runsOf(std::size_t planner, const std::vector<std::size_t>& rows) const {
    std::uint64_t runs = 0;
    for (const std::size_t row : rows)
        if (const RunGroup* group = runGroup(row, planner)) runs += group->runs;
    return runs;
}

const Distribution& StudyModel::distributionOf(const std::vector<std::size_t>& rows,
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

std::optional<std::size_t> StudyModel::columnIndex(const std::string& column) const {
    const auto found = std::find(columns_.begin(), columns_.end(), column);
    if (found == columns_.end()) return std::nullopt;
    return static_cast<std::size_t>(found - columns_.begin());
}

// "param=value, ..." of an experiments row, or its id when it has no parameters.
std::string StudyModel::rowLabel(std::size_t row) const {
    const Experiment& experiment = study_.experiments()[row];
    std::string label;
    for (std::size_t p = 0; p < experiment.parameters.size(); ++p) {
        if (!label.empty()) label += ", ";
        label += study_.experimentParameters()[p].label + "=" +
                 experiment.parameters[p].value_or("NULL");
    }
    return label.empty() ? "#" + std::to_string(experiment.id) : label;
}

void StudyModel::writeGroups(JsonWriter& json) const {
    for (std::size_t g = 0; g < groups_.size(); ++g) {
        const Group& group = groups_[g];
        json.beginObject();
        json.key("experiment").value(group.experiment);
        json.key("version").value(group.version);
        json.key("planners").beginArray();
        for (const std::size_t planner : group.planners)
            json.value(study_.planners()[planner].displayName);
        json.endArray();
        json.key("experimentIds").beginArray();
        for (const std::size_t row : group.rows) json.value(study_.experiments()[row].id);
        json.endArray();
        json.key("separate").value(group.rows.size() > 1);
        json.key("time").value(timeColumn_);
        writeAttributes(json, group);
        writeSuccess(json, group);
        writeSurvival(json, group);
        writeComparisons(json, group);
        writeProgress(json, group);
        writeSweeps(json, group);
        writeNodes(json, group);
        json.endObject();
    }
}

void StudyModel::writeAttributes(JsonWriter& json, const Group& group) const {
    json.key("attributes").beginArray();
    for (std::size_t a = 0; a < columns_.size(); ++a) {
        const Attribute& attribute = *attributes_[a];
        json.beginObject();
        json.key("column").value(attribute.column);
        json.key("label").value(attribute.label);
        json.key("unit").value(attribute.unit);
        json.key("kind").value(attribute.numeric() ? "numbers" : "counts");
        if (columnIndex("simplified_" + attribute.column))
            json.key("simplified").value("simplified_" + attribute.column);
        json.key("aggregate").beginArray();
        for (const std::size_t planner : group.planners)
            writeSummary(json, attribute, runsOf(planner, group.rows),
                         distributionOf(group.rows, planner, a));
        json.endArray();
        json.key("separate").beginArray();
        if (group.rows.size() > 1)
            for (const std::size_t row : group.rows) {
                json.beginObject().key("label").value(rowLabel(row));
                json.key("planners").beginArray();
                for (const std::size_t planner : group.planners)
                    writeSummary(json, attribute, runsOf(planner, {row}),
                                 distributionOf({row}, planner, a));
                json.endArray().endObject();
            }
        json.endArray();
        json.endObject();
    }
    json.endArray();
}

void StudyModel::writeSuccess(JsonWriter& json, const Group& group) const {
    const auto solved = columnIndex("solved");
    const auto time = columnIndex(timeColumn_);
    const auto cost = columnIndex("best_cost");
    json.key("success").beginArray();
    for (const std::size_t planner : group.planners) {
        const std::uint64_t runs = runsOf(planner, group.rows);
        json.beginObject();
        json.key("runs").value(runs);
        const std::uint64_t solvedRuns =
            solved ? countOfValue(distributionOf(group.rows, planner, *solved), 1) : 0;
        json.key("solved").value(solvedRuns);
        const auto rate = wilsonInterval(solvedRuns, runs);
        json.key("successLow").value(rate ? std::optional<double>(rate->low) : std::nullopt);
        json.key("successHigh").value(rate ? std::optional<double>(rate->high) : std::nullopt);
        const auto median =
            time ? medianWithInterval(distributionOf(group.rows, planner, *time).values)
                 : std::nullopt;
        const auto medianInterval = median ? median->interval : std::nullopt;
        json.key("medianTime").value(median ? std::optional<double>(median->median) : std::nullopt);
        json.key("medianTimeLow")
            .value(medianInterval ? std::optional<double>(medianInterval->low) : std::nullopt);
        json.key("medianTimeHigh")
            .value(medianInterval ? std::optional<double>(medianInterval->high) : std::nullopt);
        // How the runs ended, summed over the rows.
        std::vector<std::pair<std::string, std::uint64_t>> endings;
        for (const std::string& label : study_.endings()) endings.emplace_back(label, 0);
        for (const std::size_t row : group.rows)
            if (const RunGroup* runs = runGroup(row, planner))
                for (const ValueCount& ending : runs->endings)
                    for (auto& [label, count] : endings)
                        if (label == ending.label) count += ending.count;
        json.key("endings").beginArray();
        for (const auto& [label, count] : endings)
            if (count > 0) json.beginArray().value(label).value(count).endArray();
        json.endArray();
        const auto finalCost =
            cost ? medianWithInterval(distributionOf(group.rows, planner, *cost).values)
                 : std::nullopt;
        json.key("finalCost")
            .value(finalCost ? std::optional<double>(finalCost->median) : std::nullopt);
        json.endObject();
    }
    json.endArray();
}

// 1 - S(t), "probability solved by t", with Greenwood's 95% band, at about kCurvePoints steps.
void StudyModel::writeSurvival(JsonWriter& json, const Group& group) const {
    json.key("survival").beginArray();
    for (const std::size_t planner : group.planners) {
        std::vector<SurvivalObservation> observations;
        for (const std::size_t row : group.rows) {
            const auto found = runTimes_.find({row, planner});
            if (found == runTimes_.end()) continue;
            for (const RunTime& run : found->second) observations.push_back({run.time, run.solved});
        }
        double lastTime = 0;
        for (const SurvivalObservation& observation : observations)
            lastTime = std::max(lastTime, observation.time);
        const auto steps = kaplanMeier(std::move(observations));
        std::vector<double> t{0}, p{0}, low{0}, high{0};
        for (const std::size_t i : spreadIndices(steps.size(), kCurvePoints)) {
            const SurvivalStep& step = steps[i];
            const double halfWidth = kNormalQuantile975 * std::sqrt(step.greenwoodVariance);
            t.push_back(step.time);
            p.push_back(1 - step.survival);
            low.push_back(std::max(0.0, 1 - step.survival - halfWidth));
            high.push_back(std::min(1.0, 1 - step.survival + halfWidth));
        }
        // The curve goes on to the last run's end (censored runs: normally the time limit).
        if (lastTime > t.back()) {
            t.push_back(lastTime);
            p.push_back(p.back());
            low.push_back(low.back());
            high.push_back(high.back());
        }
        json.beginObject().key("t").values(t).key("p").values(p);
        json.key("low").values(low).key("high").values(high).endObject();
    }
    json.endArray();
}

void StudyModel::writeComparisons(JsonWriter& json, const Group& group) const {
    struct Test {
        double p = 1;
        double a12 = 0.5;
        std::string method;
    };
    struct Pair {
        std::size_t a, b;
        std::optional<Test> time, cost;
        double successP = 1;
    };
    static const std::vector<double> noValues;
    const auto values = [&](const std::optional<std::size_t>& column,
                            std::size_t planner) -> const std::vector<double>& {
        return column ? distributionOf(group.rows, planner, *column).values : noValues;
    };
    const auto test = [](const std::vector<double>& x,
                         const std::vector<double>& y) -> std::optional<Test> {
        if (x.empty() || y.empty()) return std::nullopt;
        const MannWhitneyResult u = mannWhitneyU(x, y);
        return Test{u.pValue, varghaDelaneyA12(x, y), methodName(u.method)};
    };
    const auto solved = columnIndex("solved");
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < group.planners.size(); ++i)
        for (std::size_t j = i + 1; j < group.planners.size(); ++j) {
            const std::size_t a = group.planners[i], b = group.planners[j];
            Pair pair{
                i, j,
                test(values(columnIndex(timeColumn_), a), values(columnIndex(timeColumn_), b)),
                test(values(columnIndex("best_cost"), a), values(columnIndex("best_cost"), b)), 1};
            if (solved) {
                const std::uint64_t runsA = runsOf(a, group.rows);
                const std::uint64_t runsB = runsOf(b, group.rows);
                const std::uint64_t solvedA =
                    countOfValue(distributionOf(group.rows, a, *solved), 1);
                const std::uint64_t solvedB =
                    countOfValue(distributionOf(group.rows, b, *solved), 1);
                pair.successP =
                    fisherExactTwoSided(solvedA, runsA - solvedA, solvedB, runsB - solvedB);
            }
            pairs.push_back(std::move(pair));
        }
    // Holm over the pairs of this experiment, each family (time, cost, success) on its own.
    const auto adjusted = [&](const std::function<std::optional<double>(const Pair&)>& pOf) {
        std::vector<double> ps;
        for (const Pair& pair : pairs)
            if (const auto p = pOf(pair)) ps.push_back(*p);
        const std::vector<double> holm = holmAdjusted(ps);
        std::vector<std::optional<double>> byPair;
        std::size_t next = 0;
        for (const Pair& pair : pairs)
            byPair.push_back(pOf(pair) ? std::optional<double>(holm[next++]) : std::nullopt);
        return byPair;
    };
    const auto timeHolm = adjusted([](const Pair& pair) {
        return pair.time ? std::optional<double>(pair.time->p) : std::nullopt;
    });
    const auto costHolm = adjusted([](const Pair& pair) {
        return pair.cost ? std::optional<double>(pair.cost->p) : std::nullopt;
    });
    const auto successHolm =
        adjusted([](const Pair& pair) { return std::optional<double>(pair.successP); });
    const auto writeTest = [&](const char* name, const std::optional<Test>& result,
                               const std::optional<double>& holm) {
        json.key(name);
        if (!result) {
            json.null();
            return;
        }
        json.beginObject().key("p").value(result->p).key("pHolm").value(holm);
        json.key("a12").value(result->a12);
        json.key("effect").value(effectSizeName(effectSizeOfA12(result->a12)));
        json.key("method").value(result->method).endObject();
    };
    json.key("comparisons").beginArray();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        json.beginObject().key("a").value(std::uint64_t{pairs[k].a});
        json.key("b").value(std::uint64_t{pairs[k].b});
        writeTest("time", pairs[k].time, timeHolm[k]);
        writeTest("cost", pairs[k].cost, costHolm[k]);
        json.key("success").beginObject().key("p").value(pairs[k].successP);
        json.key("pHolm").value(successHolm[k]).endObject();
        json.endObject();
    }
    json.endArray();
}

// Per progress attribute and planner: the mean of the samples in each time bin with its 95%
// interval, a bounded set of the samples, and runs per 1 s interval.
void StudyModel::writeProgress(JsonWriter& json, const Group& group) const {
    json.key("progress").beginArray();
    for (const ProgressOfAttribute& progress : progress_) {
        // Each planner's samples over the group's rows.
        std::vector<ProgressOfPlanner> ofPlanners(group.planners.size());
        float end = 0;
        bool any = false;
        for (std::size_t i = 0; i < group.planners.size(); ++i)
            for (const std::size_t row : group.rows) {
                const auto found = progress.planners.find({row, group.planners[i]});
                if (found == progress.planners.end()) continue;
                any = true;
                ProgressOfPlanner& pooled = ofPlanners[i];
                const ProgressOfPlanner& part = found->second;
                pooled.samples.insert(pooled.samples.end(), part.samples.begin(),
                                      part.samples.end());
                if (pooled.runsPerSecond.size() < part.runsPerSecond.size())
                    pooled.runsPerSecond.resize(part.runsPerSecond.size());
                for (std::size_t second = 0; second < part.runsPerSecond.size(); ++second)
                    pooled.runsPerSecond[second] += part.runsPerSecond[second];
                for (const auto& [time, value] : part.samples) end = std::max(end, time);
            }
        if (!any) continue;
        // Bins centred on multiples of the sampling interval, so that the samples of one tick
        // of every run fall into one bin; at most kProgressBins + 1 of them.
        const double width =
            end > 0 ? std::max(static_cast<double>(end) / kProgressBins, progress.samplingInterval)
                    : 1.0;
        const std::size_t binCount = static_cast<std::size_t>(std::lround(end / width)) + 1;
        json.beginObject();
        json.key("column").value(progress.attribute->column);
        json.key("label").value(progress.attribute->label);
        json.key("planners").beginArray();
        for (const ProgressOfPlanner& samples : ofPlanners) {
            std::vector<std::vector<double>> bins(binCount);
            for (const auto& [time, value] : samples.samples)
                bins[std::min(binCount - 1,
                              static_cast<std::size_t>(std::lround(std::max(0.0, time / width))))]
                    .push_back(value);
            std::vector<double> t, mean, low, high, n;
            for (std::size_t k = 0; k < binCount; ++k) {
                const auto estimate = meanWithInterval(bins[k]);
                if (!estimate) continue;
                t.push_back(static_cast<double>(k) * width);
                mean.push_back(estimate->mean);
                low.push_back(estimate->interval ? estimate->interval->low : estimate->mean);
                high.push_back(estimate->interval ? estimate->interval->high : estimate->mean);
                n.push_back(static_cast<double>(bins[k].size()));
            }
            std::vector<double> sampleT, sampleV;
            for (const std::size_t i :
                 spreadIndices(samples.samples.size(), kProgressSamplesShown)) {
                sampleT.push_back(samples.samples[i].first);
                sampleV.push_back(samples.samples[i].second);
            }
            std::vector<double> countT, count;
            for (std::size_t second = 0; second < samples.runsPerSecond.size(); ++second) {
                countT.push_back(static_cast<double>(second));
                count.push_back(static_cast<double>(samples.runsPerSecond[second]));
            }
            json.beginObject().key("t").values(t).key("mean").values(mean);
            json.key("low").values(low).key("high").values(high).key("n").values(n);
            json.key("sampleT").values(sampleT).key("sampleV").values(sampleV);
            json.key("countT").values(countT).key("count").values(count).endObject();
        }
        json.endArray().endObject();
    }
    json.endArray();
}

// Per value swept over the group's rows, each line's runs, success rate with its Wilson
// interval (of the runs with a `solved` value), and per attribute (as `attributes`: null for
// one that is not a number) [median, low, high, values present] with the median's interval.
void StudyModel::writeSweeps(JsonWriter& json, const Group& group) const {
    std::vector<const RunGroup*> runGroups;
    for (const std::size_t row : group.rows)
        for (const std::size_t planner : group.planners)
            if (const RunGroup* runs = runGroup(row, planner)) runGroups.push_back(runs);
    const auto solved = columnIndex("solved");
    json.key("sweeps").beginArray();
    for (const StudySweep& sweep : study_.sweeps(group.rows, runGroups)) {
        json.beginObject();
        json.key("source").value(sweep.source == SweepSource::PlannerName ? "planner"
                                                                          : "parameter");
        json.key("key").value(sweep.key).key("label").value(sweep.label);
        json.key("pooledOver").beginArray();
        for (const std::string& label : sweep.pooledOver) json.value(label);
        json.endArray();
        json.key("lines").beginArray();
        for (const SweepLine& line : sweep.lines) {
            json.beginObject().key("name").value(line.name).key("points").beginArray();
            for (const SweepPoint& point : line.points) {
                json.beginObject().key("x").value(point.value).key("runs").value(point.runs);
                std::uint64_t withSolved = 0, solvedRuns = 0;
                if (solved) {
                    for (const ValueCount& count : point.attributes[*solved].counts)
                        withSolved += count.count;
                    solvedRuns = countOfValue(point.attributes[*solved], 1);
                }
                json.key("solved").value(solvedRuns).key("withSolved").value(withSolved);
                const auto rate = wilsonInterval(solvedRuns, withSolved);
                json.key("successLow").value(rate ? std::optional(rate->low) : std::nullopt);
                json.key("successHigh").value(rate ? std::optional(rate->high) : std::nullopt);
                json.key("medians").beginArray();
                for (std::size_t a = 0; a < columns_.size(); ++a) {
                    const std::vector<double>& values = point.attributes[a].values;
                    const auto median =
                        attributes_[a]->numeric() ? medianWithInterval(values) : std::nullopt;
                    if (!median) {
                        json.null();
                        continue;
                    }
                    json.beginArray().value(median->median);
                    json.value(median->interval ? std::optional(median->interval->low)
                                                : std::nullopt);
                    json.value(median->interval ? std::optional(median->interval->high)
                                                : std::nullopt);
                    json.value(std::uint64_t{values.size()}).endArray();
                }
                json.endArray().endObject();
            }
            json.endArray().endObject();
        }
        json.endArray().endObject();
    }
    json.endArray();
}

// Time by node: per node of bench_nodes, each planner's box.
void StudyModel::writeNodes(JsonWriter& json, const Group& group) const {
    std::map<std::int64_t, std::map<std::size_t, std::vector<const Distribution*>>> byNode;
    for (const NodeDistribution& part : nodeTimes_) {
        if (!part.nodeId) continue;
        if (std::find(group.rows.begin(), group.rows.end(), part.experiment) == group.rows.end())
            continue;
        byNode[*part.nodeId][part.planner].push_back(&part.values);
    }
    std::map<std::int64_t, std::string> hostnames;
    std::map<std::string, int> seen;
    for (const Node& node : study_.nodes()) ++seen[node.hostname];
    for (const Node& node : study_.nodes())
        hostnames[node.id] = seen[node.hostname] > 1
                                 ? node.hostname + " #" + std::to_string(node.id)
                                 : node.hostname;
    json.key("nodes").beginArray();
    if (byNode.empty()) {
        json.endArray();
        return;
    }
    const Attribute& time = *study_.timeAttribute();
    for (const auto& [nodeId, planners] : byNode) {
        json.beginObject();
        const auto host = hostnames.find(nodeId);
        json.key("node").value(host == hostnames.end() ? "node " + std::to_string(nodeId)
                                                       : host->second);
        json.key("planners").beginArray();
        for (const std::size_t planner : group.planners) {
            const auto parts = planners.find(planner);
            const Distribution values =
                parts == planners.end() ? Distribution{} : pooledDistribution(parts->second);
            writeSummary(json, time, values.values.size() + values.missing, values);
        }
        json.endArray().endObject();
    }
    json.endArray();
}

void writeSetup(JsonWriter& json, const std::vector<Study>& studies) {
    json.key("setup").beginObject();
    json.key("experiments").beginArray();
    for (std::size_t d = 0; d < studies.size(); ++d)
        for (const Experiment& e : studies[d].experiments()) {
            std::string parameters;
            for (std::size_t p = 0; p < e.parameters.size(); ++p)
                parameters += (p ? ", " : "") + studies[d].experimentParameters()[p].label + "=" +
                              e.parameters[p].value_or("NULL");
            json.beginObject().key("database").value(std::uint64_t{d});
            json.key("name").value(e.name).key("version").value(e.version);
            json.key("timeLimit").value(e.timeLimit).key("memoryLimit").value(e.memoryLimit);
            json.key("runCount").value(e.runCount).key("seed").value(e.seed);
            json.key("date").value(e.date).key("hostname").value(e.hostname);
            json.key("totalTime").value(e.totalTime).key("parameters").value(parameters);
            json.key("setup").value(e.setup).endObject();
        }
    json.endArray();
    json.key("planners").beginArray();
    for (std::size_t d = 0; d < studies.size(); ++d)
        for (const Planner& planner : studies[d].planners())
            for (const PlannerConfig& config : planner.configs) {
                json.beginObject().key("database").value(std::uint64_t{d});
                json.key("name").value(planner.name).key("settings").value(config.settings);
                json.endObject();
            }
    json.endArray();
    json.key("nodes").beginArray();
    for (std::size_t d = 0; d < studies.size(); ++d)
        for (const Node& node : studies[d].nodes()) {
            json.beginObject().key("database").value(std::uint64_t{d});
            json.key("hostname").value(node.hostname).key("cpuModel").value(node.cpuModel);
            json.key("cores").value(node.cores).key("memoryBytes").value(node.memoryBytes);
            json.key("os").value(node.os).key("schedulerJobId").value(node.schedulerJobId);
            json.key("isolation").value(node.isolation).endObject();
        }
    json.endArray();
    json.key("abnormal").beginArray();
    for (std::size_t d = 0; d < studies.size(); ++d) {
        const Study& study = studies[d];
        const AbnormalRuns abnormal = study.abnormalRuns(kAbnormalRunsShown);
        json.beginObject().key("database").value(std::uint64_t{d});
        json.key("total").value(abnormal.total);
        json.key("runs").beginArray();
        for (const AbnormalRun& run : abnormal.first) {
            json.beginObject().key("runId").value(run.runId);
            json.key("experiment").value(study.experiments()[run.experiment].name);
            json.key("planner").value(study.planners()[run.planner].displayName);
            json.key("ending").value(run.ending).key("status").value(run.status);
            json.key("console").value(run.console).endObject();
        }
        json.endArray().endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace

std::uint64_t writeReportData(JsonWriter& json, const std::vector<Study>& studies,
                              const std::string& created) {
    // A version label names its database too when several databases have that version.
    std::map<std::string, std::set<std::size_t>> databasesOfVersion;
    for (std::size_t d = 0; d < studies.size(); ++d)
        for (const Experiment& e : studies[d].experiments())
            databasesOfVersion[e.version].insert(d);
    std::set<std::string, decltype(&naturalLess)> versions(&naturalLess);
    std::vector<StudyModel> models;
    for (std::size_t d = 0; d < studies.size(); ++d) {
        const auto label = [&](const Experiment& e) {
            const std::string version = e.version.empty() ? "unknown version" : e.version;
            const std::string name =
                databasesOfVersion[e.version].size() > 1
                    ? version + " (" + studies[d].file().filename().string() + ")"
                    : version;
            versions.insert(name);
            return name;
        };
        models.emplace_back(studies[d], label);
    }
    std::uint64_t runs = 0;
    json.beginObject();
    json.key("created").value(created);
    json.key("databases").beginArray();
    for (std::size_t d = 0; d < studies.size(); ++d) {
        std::string state;
        for (const auto& [key, value] : studies[d].jobValues())
            if (key == "state") state = value;
        json.beginObject().key("file").value(studies[d].file().string());
        json.key("runs").value(models[d].runs()).key("state").value(state).endObject();
        runs += models[d].runs();
    }
    json.endArray();
    json.key("versions").beginArray();
    for (const std::string& version : versions) json.value(version);
    json.endArray();
    json.key("groups").beginArray();
    for (const StudyModel& model : models) model.writeGroups(json);
    json.endArray();
    writeSetup(json, studies);
    json.endObject();
    return runs;
}

}  // namespace bench_mpi::detail
