// The passes over runs and progress: SQL selects the columns, C++ buckets the values by
// experiment and planner as the rows stream by, so memory holds numbers, never rows.

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>

#include "bench_mpi/study.hpp"
#include "study_data.hpp"

namespace bench_mpi {
namespace study {
namespace {

using sqlite::quotedIdentifier;
using sqlite::Statement;

// The values of one attribute in one bucket, as they arrive.
class Accumulator {
  public:
    explicit Accumulator(const Attribute& attribute) : attribute_(&attribute) {}

    void add(const Statement& row, int column) {
        const int type = row.columnType(column);
        if (type != SQLITE_INTEGER && type != SQLITE_FLOAT) {
            ++missing_;  // NULL, or text in a typed column (ompl_benchmark_statistics' "-inf")
            return;
        }
        if (attribute_->numeric()) {
            values_.push_back(row.columnDouble(column));
            return;
        }
        if (attribute_->kind != AttributeKind::Boolean && attribute_->kind != AttributeKind::Enum) {
            ++missing_;  // a text attribute: nothing to aggregate
            return;
        }
        const double value = row.columnDouble(column);
        if (type == SQLITE_FLOAT && value != std::floor(value)) {
            ++missing_;
            return;
        }
        ++counts_[type == SQLITE_INTEGER ? row.columnInt(column)
                                         : static_cast<std::int64_t>(value)];
    }

    Distribution finish() {
        Distribution distribution;
        distribution.missing = missing_;
        std::sort(values_.begin(), values_.end());
        distribution.values = std::move(values_);
        for (const auto& [value, count] : counts_)
            distribution.counts.push_back({value, labelOf(value), count});
        return distribution;
    }

  private:
    std::string labelOf(std::int64_t value) const {
        if (attribute_->kind == AttributeKind::Boolean && (value == 0 || value == 1))
            return value ? "true" : "false";
        const auto& labels = attribute_->enumLabels;
        if (value >= 0 && static_cast<std::size_t>(value) < labels.size() &&
            !labels[static_cast<std::size_t>(value)].empty())
            return labels[static_cast<std::size_t>(value)];
        return std::to_string(value);
    }

    const Attribute* attribute_;
    std::uint64_t missing_ = 0;
    std::vector<double> values_;
    std::map<std::int64_t, std::uint64_t> counts_;
};

// Finds the (experiment, planner) of each row's ids; runs are stored in long stretches of
// one experiment and planner, so the last answer is kept.
class GroupFinder {
  public:
    explicit GroupFinder(const StudyData& data) : data_(data) {}

    // False for a run whose experiment or planner configuration is not in the database.
    bool find(std::int64_t experimentId, std::int64_t plannerId) {
        if (experimentId == lastExperimentId_ && plannerId == lastPlannerId_) return lastFound_;
        lastExperimentId_ = experimentId;
        lastPlannerId_ = plannerId;
        const auto experiment = data_.experimentIndex.find(experimentId);
        const auto planner = data_.plannerIndex.find(plannerId);
        lastFound_ =
            experiment != data_.experimentIndex.end() && planner != data_.plannerIndex.end();
        if (lastFound_) group_ = {experiment->second, planner->second};
        return lastFound_;
    }
    std::size_t experiment() const { return group_.first; }
    std::size_t planner() const { return group_.second; }

  private:
    const StudyData& data_;
    std::int64_t lastExperimentId_ = 0, lastPlannerId_ = 0;
    bool lastFound_ = false;
    std::pair<std::size_t, std::size_t> group_;
};

const Attribute& runAttributeOrThrow(const StudyData& data, const std::string& column) {
    const Attribute* attribute = data.runAttribute(column);
    if (!attribute)
        throw StudyError(data.file.string() + ": runs has no column \"" + column + "\"");
    return *attribute;
}

// The select-list entry of an optional runs column.
std::string columnOrNull(const Attribute* attribute) {
    return attribute ? quotedIdentifier(attribute->column) : "NULL";
}

// One bucket per (experiment, planner) that rows name, made by `make` when first met; runs
// come in long stretches of one group, so the last bucket is kept.
template <class Bucket>
class GroupBuckets {
  public:
    GroupBuckets(const StudyData& data, std::function<Bucket()> make)
        : finder_(data), make_(std::move(make)) {}

    // nullptr for a run whose experiment or planner configuration is not in the database.
    Bucket* find(std::int64_t experimentId, std::int64_t plannerId) {
        if (!finder_.find(experimentId, plannerId)) return nullptr;
        const std::pair key{finder_.experiment(), finder_.planner()};
        if (key != lastKey_) {
            lastKey_ = key;
            auto found = buckets_.find(key);
            if (found == buckets_.end()) found = buckets_.emplace(key, make_()).first;
            last_ = &found->second;
        }
        return last_;
    }
    // By (experiment, planner), ascending.
    std::map<std::pair<std::size_t, std::size_t>, Bucket>& all() { return buckets_; }

  private:
    GroupFinder finder_;
    std::function<Bucket()> make_;
    std::map<std::pair<std::size_t, std::size_t>, Bucket> buckets_;
    std::pair<std::size_t, std::size_t> lastKey_{SIZE_MAX, SIZE_MAX};
    Bucket* last_ = nullptr;
};

// An accumulator of each attribute.
std::vector<Accumulator> accumulatorsOf(const std::vector<const Attribute*>& attributes) {
    std::vector<Accumulator> accumulators;
    for (const Attribute* attribute : attributes) accumulators.emplace_back(*attribute);
    return accumulators;
}

struct GroupAccumulators {
    std::uint64_t runs = 0;
    std::vector<std::uint64_t> endings;
    std::vector<Accumulator> attributes;
};

}  // namespace
}  // namespace study

Distribution pooledDistribution(const std::vector<const Distribution*>& parts) {
    if (parts.size() == 1) return *parts.front();
    Distribution all;
    for (const Distribution* part : parts) {
        all.missing += part->missing;
        all.values.insert(all.values.end(), part->values.begin(), part->values.end());
        for (const ValueCount& count : part->counts) {
            auto same = std::find_if(all.counts.begin(), all.counts.end(),
                                     [&](const ValueCount& c) { return c.value == count.value; });
            if (same == all.counts.end())
                all.counts.push_back(count);
            else
                same->count += count.count;
        }
    }
    std::sort(all.values.begin(), all.values.end());
    std::sort(all.counts.begin(), all.counts.end(),
              [](const ValueCount& a, const ValueCount& b) { return a.value < b.value; });
    return all;
}

std::vector<RunGroup> Study::runGroups(const std::vector<std::string>& attributeColumns) const {
    const study::StudyData& data = *data_;
    std::vector<const Attribute*> attributes;
    std::string sql = "SELECT experimentid, plannerid, " + study::columnOrNull(data.termination) +
                      ", " + study::columnOrNull(data.status);
    for (const std::string& column : attributeColumns) {
        attributes.push_back(&study::runAttributeOrThrow(data, column));
        sql += ", " + sqlite::quotedIdentifier(column);
    }
    sqlite::Statement rows(data.connection(), sql + " FROM runs");

    study::GroupBuckets<study::GroupAccumulators> groups(data, [&] {
        return study::GroupAccumulators{0, std::vector<std::uint64_t>(data.endings.size(), 0),
                                        study::accumulatorsOf(attributes)};
    });
    while (rows.step()) {
        study::GroupAccumulators* group = groups.find(rows.columnInt(0), rows.columnInt(1));
        if (!group) continue;
        ++group->runs;
        ++group->endings[data.endingOf(data.termination ? rows.columnValue(2) : nullptr,
                                       data.status ? rows.columnValue(3) : nullptr)];
        for (std::size_t i = 0; i < attributes.size(); ++i)
            group->attributes[i].add(rows, static_cast<int>(4 + i));
    }

    std::vector<RunGroup> result;
    for (auto& [key, accumulated] : groups.all()) {
        RunGroup runGroup;
        runGroup.experiment = key.first;
        runGroup.planner = key.second;
        runGroup.runs = accumulated.runs;
        for (std::size_t i = 0; i < data.endings.size(); ++i)
            if (accumulated.endings[i] > 0)
                runGroup.endings.push_back(
                    {static_cast<std::int64_t>(i), data.endings[i], accumulated.endings[i]});
        for (study::Accumulator& attribute : accumulated.attributes)
            runGroup.attributes.push_back(attribute.finish());
        result.push_back(std::move(runGroup));
    }
    return result;
}

std::vector<SolvedRuns> Study::solvedRuns(const std::vector<std::string>& attributeColumns) const {
    const study::StudyData& data = *data_;
    std::vector<const Attribute*> attributes;
    std::string sql =
        "SELECT experimentid, plannerid, " + study::columnOrNull(data.runAttribute("solved"));
    for (const std::string& column : attributeColumns) {
        attributes.push_back(&study::runAttributeOrThrow(data, column));
        sql += ", " + sqlite::quotedIdentifier(column);
    }
    sqlite::Statement rows(data.connection(), sql + " FROM runs");
    struct Counts {
        std::uint64_t solved = 0, unsolved = 0, unknown = 0;
        std::vector<study::Accumulator> ofSolved;
    };
    study::GroupBuckets<Counts> groups(data, [&] {
        return Counts{0, 0, 0, study::accumulatorsOf(attributes)};
    });
    while (rows.step()) {
        Counts* group = groups.find(rows.columnInt(0), rows.columnInt(1));
        if (!group) continue;
        Counts& counts = *group;
        const int type = rows.columnType(2);
        if (type != SQLITE_INTEGER && type != SQLITE_FLOAT) {
            ++counts.unknown;
        } else if (rows.columnDouble(2) != 1) {
            ++counts.unsolved;
        } else {
            ++counts.solved;
            for (std::size_t i = 0; i < attributes.size(); ++i)
                counts.ofSolved[i].add(rows, static_cast<int>(3 + i));
        }
    }
    std::vector<SolvedRuns> result;
    for (auto& [key, counts] : groups.all()) {
        SolvedRuns runs{key.first, key.second, counts.solved, counts.unsolved, counts.unknown, {}};
        for (study::Accumulator& values : counts.ofSolved) runs.ofSolved.push_back(values.finish());
        result.push_back(std::move(runs));
    }
    return result;
}

std::vector<NodeDistribution> Study::byNode(const std::string& attributeColumn) const {
    const study::StudyData& data = *data_;
    const Attribute& attribute = study::runAttributeOrThrow(data, attributeColumn);
    const Attribute* node = data.runAttribute("node_id");
    sqlite::Statement rows(data.connection(),
                           "SELECT experimentid, plannerid, " + study::columnOrNull(node) + ", " +
                               sqlite::quotedIdentifier(attributeColumn) + " FROM runs");
    // Key: experiment, planner, whether there is a node, its id.
    std::map<std::tuple<std::size_t, std::size_t, bool, std::int64_t>, study::Accumulator> buckets;
    study::GroupFinder finder(data);
    while (rows.step()) {
        if (!finder.find(rows.columnInt(0), rows.columnInt(1))) continue;
        const bool hasNode = rows.columnType(2) == SQLITE_INTEGER;
        const auto key = std::tuple{finder.experiment(), finder.planner(), hasNode,
                                    hasNode ? rows.columnInt(2) : 0};
        buckets.try_emplace(key, attribute).first->second.add(rows, 3);
    }
    std::vector<NodeDistribution> result;
    for (auto& [key, bucket] : buckets) {
        const auto& [experiment, planner, hasNode, nodeId] = key;
        result.push_back(
            {experiment, planner, hasNode ? std::optional(nodeId) : std::nullopt, bucket.finish()});
    }
    return result;
}

std::vector<RunTimes> Study::runTimes() const {
    const study::StudyData& data = *data_;
    const Attribute* time = timeAttribute();
    if (!time) return {};
    sqlite::Statement rows(data.connection(), "SELECT experimentid, plannerid, " +
                                                  sqlite::quotedIdentifier(time->column) + ", " +
                                                  study::columnOrNull(data.runAttribute("solved")) +
                                                  " FROM runs ORDER BY id");
    std::map<std::pair<std::size_t, std::size_t>, std::vector<RunTime>> groups;
    study::GroupFinder finder(data);
    while (rows.step()) {
        if (!finder.find(rows.columnInt(0), rows.columnInt(1))) continue;
        const int type = rows.columnType(2);
        if (type != SQLITE_INTEGER && type != SQLITE_FLOAT) continue;
        groups[{finder.experiment(), finder.planner()}].push_back(
            {rows.columnDouble(2), rows.columnType(3) != SQLITE_NULL && rows.columnInt(3) == 1});
    }
    std::vector<RunTimes> result;
    for (auto& [key, runs] : groups) result.push_back({key.first, key.second, std::move(runs)});
    return result;
}

void Study::forEachProgressSample(const std::vector<std::string>& attributeColumns,
                                  const std::function<void(const ProgressSample&)>& visit) const {
    const study::StudyData& data = *data_;
    std::string columns;
    for (const std::string& column : attributeColumns) {
        const bool known =
            std::any_of(data.progressAttributes.begin(), data.progressAttributes.end(),
                        [&](const Attribute& attribute) { return attribute.column == column; });
        if (!known)
            throw StudyError(data.file.string() + ": progress has no column \"" + column + "\"");
        columns += ", progress." + sqlite::quotedIdentifier(column);
    }
    // progress's primary key (runid, time) gives the order; each run is found by its rowid.
    sqlite::Statement rows(
        data.connection(),
        "SELECT progress.runid, progress.time, runs.experimentid, runs.plannerid" + columns +
            " FROM progress JOIN runs ON runs.id = progress.runid ORDER BY "
            "progress.runid, progress.time");
    study::GroupFinder finder(data);
    ProgressSample sample;
    sample.values.resize(attributeColumns.size());
    while (rows.step()) {
        if (!finder.find(rows.columnInt(2), rows.columnInt(3))) continue;
        sample.experiment = finder.experiment();
        sample.planner = finder.planner();
        sample.runId = rows.columnInt(0);
        sample.time = rows.columnDouble(1);
        for (std::size_t i = 0; i < attributeColumns.size(); ++i) {
            const int column = static_cast<int>(4 + i);
            const int type = rows.columnType(column);
            sample.values[i] = type == SQLITE_INTEGER || type == SQLITE_FLOAT
                                   ? std::optional(rows.columnDouble(column))
                                   : std::nullopt;
        }
        visit(sample);
    }
}

AbnormalRuns Study::abnormalRuns(std::size_t limit) const {
    const study::StudyData& data = *data_;
    AbnormalRuns result;
    if (!data.termination && !data.status) return result;
    const Attribute* node = data.runAttribute("node_id");
    const bool hasConsole = data.hasConsole;
    // SQL picks the candidates (anything not completed), endingOf decides as runGroups does.
    std::vector<std::string> conditions;
    if (data.termination)
        conditions.push_back("(termination IS NOT NULL AND termination IS NOT " +
                             std::to_string(data.completedEnding) + ")");
    if (data.status && data.crashStatus)
        conditions.push_back("(" + std::string(data.termination ? "termination IS NULL AND " : "") +
                             "status = " + std::to_string(*data.crashStatus) + ")");
    std::string sql =
        "SELECT runs.id, experimentid, plannerid, " + study::columnOrNull(data.termination) + ", " +
        study::columnOrNull(data.status) + ", " + study::columnOrNull(node) + ", " +
        (hasConsole ? "bench_console.output" : "NULL") + " FROM runs" +
        (hasConsole ? " LEFT JOIN bench_console ON bench_console.runid = runs.id" : "") + " WHERE ";
    for (std::size_t i = 0; i < conditions.size(); ++i) sql += (i ? " OR " : "") + conditions[i];
    sqlite::Statement rows(data.connection(), sql + " ORDER BY runs.id");
    study::GroupFinder finder(data);
    while (rows.step()) {
        if (!finder.find(rows.columnInt(1), rows.columnInt(2))) continue;
        const std::size_t ending = data.endingOf(data.termination ? rows.columnValue(3) : nullptr,
                                                 data.status ? rows.columnValue(4) : nullptr);
        if (ending == data.completedEnding || ending == data.unrecordedEnding) continue;
        ++result.total;
        if (result.first.size() >= limit) continue;
        AbnormalRun run;
        run.runId = rows.columnInt(0);
        run.experiment = finder.experiment();
        run.planner = finder.planner();
        run.ending = data.endings[ending];
        if (rows.columnType(4) == SQLITE_INTEGER) {
            const std::int64_t status = rows.columnInt(4);
            const auto& labels = data.status->enumLabels;
            run.status = status >= 0 && static_cast<std::size_t>(status) < labels.size()
                             ? labels[static_cast<std::size_t>(status)]
                             : std::to_string(status);
        }
        if (rows.columnType(5) == SQLITE_INTEGER) run.nodeId = rows.columnInt(5);
        run.console = rows.columnText(6);
        result.first.push_back(std::move(run));
    }
    return result;
}

}  // namespace bench_mpi
