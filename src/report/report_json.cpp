#include "report_json.hpp"

namespace bench_mpi::report {

namespace {

std::optional<double> lowOf(const std::optional<Interval>& interval) {
    return interval ? std::optional<double>(interval->low) : std::nullopt;
}
std::optional<double> highOf(const std::optional<Interval>& interval) {
    return interval ? std::optional<double>(interval->high) : std::nullopt;
}

void writeCount(JsonWriter& json, const std::optional<std::uint64_t>& count) {
    if (count)
        json.value(*count);
    else
        json.null();
}

void writeCounts(JsonWriter& json,
                 const std::vector<std::pair<std::string, std::uint64_t>>& counts) {
    json.beginArray();
    for (const auto& [label, count] : counts)
        json.beginArray().value(label).value(count).endArray();
    json.endArray();
}

// The keys every summary has.
template <class Summary>
void writeRunsOf(JsonWriter& json, const Summary& summary) {
    json.key("runs").value(summary.runs).key("present").value(summary.present);
    json.key("missing").value(summary.missing);
}

void writeSummary(JsonWriter& json, const NumberSummary& summary) {
    json.beginObject();
    writeRunsOf(json, summary);
    json.key("box");
    if (const auto& box = summary.box) {
        json.beginObject().key("low").value(box->low).key("q1").value(box->q1);
        json.key("median").value(box->median).key("q3").value(box->q3);
        json.key("high").value(box->high).endObject();
    } else {
        json.null();
    }
    const auto& mean = summary.mean;
    json.key("mean").beginObject();
    json.key("value").value(mean ? std::optional<double>(mean->mean) : std::nullopt);
    json.key("low").value(lowOf(mean ? mean->interval : std::nullopt));
    json.key("high").value(highOf(mean ? mean->interval : std::nullopt)).endObject();
    json.key("outliers").plotted(summary.outliers);
    json.key("outlierCount").value(summary.outlierCount);
    json.key("ecdf").beginObject().key("x").plotted(summary.ecdfX);
    json.key("p").plotted(summary.ecdfP).endObject();
    json.endObject();
}

void writeSummary(JsonWriter& json, const CountSummary& summary) {
    json.beginObject();
    writeRunsOf(json, summary);
    json.key("counts");
    writeCounts(json, summary.counts);
    json.endObject();
}

void writeSummaries(JsonWriter& json, const std::vector<Summary>& summaries) {
    json.beginArray();
    for (const Summary& summary : summaries)
        std::visit([&](const auto& s) { writeSummary(json, s); }, summary);
    json.endArray();
}

void writeAttribute(JsonWriter& json, const AttributeSection& section) {
    const Attribute& attribute = section.attribute;
    json.beginObject();
    json.key("column").value(attribute.column).key("label").value(attribute.label);
    json.key("unit").value(attribute.unit);
    json.key("kind").value(attribute.numeric() ? "numbers" : "counts");
    if (!section.simplified.empty()) json.key("simplified").value(section.simplified);
    json.key("aggregate");
    writeSummaries(json, section.aggregate);
    json.key("separate").beginArray();
    for (const AttributeSection::Row& row : section.separate) {
        json.beginObject().key("label").value(row.label).key("planners");
        writeSummaries(json, row.planners);
        json.endObject();
    }
    json.endArray().endObject();
}

void writeSuccess(JsonWriter& json, const SuccessRow& row) {
    json.beginObject();
    json.key("runs").value(row.runs).key("solved").value(row.solved);
    json.key("successLow").value(lowOf(row.successInterval));
    json.key("successHigh").value(highOf(row.successInterval));
    const auto& median = row.medianTime;
    json.key("medianTime").value(median ? std::optional<double>(median->median) : std::nullopt);
    json.key("medianTimeLow").value(lowOf(median ? median->interval : std::nullopt));
    json.key("medianTimeHigh").value(highOf(median ? median->interval : std::nullopt));
    json.key("endings");
    writeCounts(json, row.endings);
    json.key("finalCost").value(row.finalCost);
    json.key("refusedPaths");
    writeCount(json, row.refusedPaths);
    json.endObject();
}

void writeSolvedCurve(JsonWriter& json, const SolvedCurve& curve) {
    json.beginObject().key("t").plotted(curve.t).key("p").plotted(curve.p);
    json.key("low").plotted(curve.low).key("high").plotted(curve.high).endObject();
}

void writeValueTest(JsonWriter& json, const char* name, const std::optional<ValueChange>& change) {
    json.key(name);
    if (!change || !change->test) {
        json.null();
        return;
    }
    json.beginObject().key("p").value(change->test->pValue);
    json.key("pHolm").value(change->adjustedPValue).key("a12").value(change->a12);
    json.key("effect").value(effectSizeName(effectSizeOfA12(change->a12)));
    json.key("method").value(methodName(change->test->method)).endObject();
}

void writePairTest(JsonWriter& json, const PairTest& pair) {
    json.beginObject().key("a").value(std::uint64_t{pair.a}).key("b").value(std::uint64_t{pair.b});
    writeValueTest(json, "time", pair.change.time);
    writeValueTest(json, "cost", pair.change.finalCost);
    json.key("success");
    if (const auto& success = pair.change.success)
        json.beginObject()
            .key("p")
            .value(success->pValue)
            .key("pHolm")
            .value(success->adjustedPValue)
            .endObject();
    else
        json.null();
    json.endObject();
}

void writeProgress(JsonWriter& json, const ProgressSection& section) {
    json.beginObject();
    json.key("column").value(section.attribute.column).key("label").value(section.attribute.label);
    json.key("planners").beginArray();
    for (const ProgressCurve& curve : section.planners) {
        json.beginObject().key("t").plotted(curve.t).key("mean").plotted(curve.mean);
        json.key("low").plotted(curve.low).key("high").plotted(curve.high).key("n").values(curve.n);
        json.key("sampleT").plotted(curve.sampleT).key("sampleV").plotted(curve.sampleV);
        json.key("countT").values(curve.countT).key("count").values(curve.count).endObject();
    }
    json.endArray().endObject();
}

void writeSweep(JsonWriter& json, const SweepSection& sweep) {
    json.beginObject();
    json.key("source").value(sweep.source == SweepSource::PlannerName ? "planner" : "parameter");
    json.key("key").value(sweep.key).key("label").value(sweep.label);
    json.key("pooledOver").beginArray();
    for (const std::string& label : sweep.pooledOver) json.value(label);
    json.endArray();
    json.key("lines").beginArray();
    for (const SweepSection::Line& line : sweep.lines) {
        json.beginObject().key("name").value(line.name).key("points").beginArray();
        for (const SweepPointStats& point : line.points) {
            json.beginObject().key("x").value(point.x).key("runs").value(point.runs);
            json.key("solved").value(point.solved).key("withSolved").value(point.withSolved);
            json.key("successLow").value(lowOf(point.successInterval));
            json.key("successHigh").value(highOf(point.successInterval));
            json.key("medians").beginArray();
            for (const auto& median : point.medians) {
                if (!median) {
                    json.null();
                    continue;
                }
                json.beginArray().value(median->estimate.median);
                json.value(lowOf(median->estimate.interval));
                json.value(highOf(median->estimate.interval));
                json.value(median->values).endArray();
            }
            json.endArray().endObject();
        }
        json.endArray().endObject();
    }
    json.endArray().endObject();
}

void writeReduced(JsonWriter& json, const GroupModel& group) {
    json.key("reduced");
    if (!group.reduced) {
        json.null();
        return;
    }
    const Detail& detail = *group.reduced;
    json.beginObject().key("experiments").value(std::uint64_t{group.sharedBy});
    json.key("curvePoints").value(std::uint64_t{detail.curvePoints});
    json.key("outliers").value(std::uint64_t{detail.outliers});
    json.key("progressBins").value(std::uint64_t{detail.progressBins});
    json.key("progressSamples").value(std::uint64_t{detail.progressSamples});
    json.key("attributes").beginArray();
    for (const std::string& column : detail.attributes) json.value(column);
    json.endArray().endObject();
}

void writeGroup(JsonWriter& json, const GroupModel& group) {
    json.beginObject();
    json.key("experiment").value(group.group.experiment);
    json.key("version").value(group.group.version);
    writeReduced(json, group);
    json.key("planners").beginArray();
    for (const std::string& planner : group.planners) json.value(planner);
    json.endArray();
    json.key("separate").value(group.group.rows.size() > 1);
    json.key("time").value(group.timeColumn);
    json.key("attributes").beginArray();
    for (const AttributeSection& section : group.attributes) writeAttribute(json, section);
    json.endArray().key("success").beginArray();
    for (const SuccessRow& row : group.success) writeSuccess(json, row);
    json.endArray().key("survival").beginArray();
    for (const SolvedCurve& curve : group.survival) writeSolvedCurve(json, curve);
    json.endArray().key("comparisons").beginArray();
    for (const PairTest& pair : group.comparisons) writePairTest(json, pair);
    json.endArray().key("progress").beginArray();
    for (const ProgressSection& section : group.progress) writeProgress(json, section);
    json.endArray().key("sweeps").beginArray();
    for (const SweepSection& sweep : group.sweeps) writeSweep(json, sweep);
    json.endArray().key("nodes").beginArray();
    for (const NodeSection& node : group.nodes) {
        json.beginObject().key("node").value(node.node).key("planners").beginArray();
        for (const NumberSummary& summary : node.planners) writeSummary(json, summary);
        json.endArray().endObject();
    }
    json.endArray().endObject();
}

void writeCurve(JsonWriter& json, const FractionCurve& curve) {
    json.beginObject().key("x").plotted(curve.x).key("y").plotted(curve.y).endObject();
}

void writeIndices(JsonWriter& json, const std::vector<std::size_t>& indices) {
    json.beginArray();
    for (const std::size_t i : indices) json.value(std::uint64_t{i});
    json.endArray();
}

void writeSuitePlanner(JsonWriter& json, const SuitePlannerModel& planner) {
    json.beginObject().key("name").value(planner.name);
    json.key("runs").value(planner.runs).key("solved").value(planner.solved);
    json.key("successLow").value(lowOf(planner.success));
    json.key("successHigh").value(highOf(planner.success));
    json.key("refusedPaths");
    writeCount(json, planner.refusedPaths);
    json.key("par10").value(planner.par10).key("averageRank").value(planner.averageRank);
    json.key("profileAtTaus").values(planner.profileAtTaus);
    json.key("profile");
    writeCurve(json, planner.profile);
    json.key("trials").value(planner.trials).key("solvedBy");
    writeCurve(json, planner.solvedBy);
    json.key("targetTrials").value(planner.targetTrials).key("targetsReachedBy");
    if (planner.targetsReachedBy)
        writeCurve(json, *planner.targetsReachedBy);
    else
        json.null();
    json.key("anytimeCost").plotted(planner.anytimeCost).endObject();
}

void writeSuitePair(JsonWriter& json, const SuitePair& pair) {
    const PairedChange& change = pair.change;
    json.beginObject().key("base").value(std::uint64_t{pair.base});
    json.key("candidate").value(std::uint64_t{pair.candidate});
    json.key("problems").value(std::uint64_t{change.problems});
    json.key("better").value(change.better).key("worse").value(change.worse);
    json.key("tied").value(change.tied);
    json.key("p").value(change.test ? std::optional<double>(change.test->pValue) : std::nullopt);
    json.key("pHolm").value(change.adjustedPValue);
    json.key("verdict").value(verdictName(change.verdict)).endObject();
}

void writeSuite(JsonWriter& json, const SuiteModel& suite) {
    json.beginObject().key("name").value(suite.name);
    json.key("version").value(suite.version).key("cost").value(suite.costLabel);
    json.key("problems").beginArray();
    for (const std::string& problem : suite.problems) json.value(problem);
    json.endArray();
    json.key("rankedProblems").value(std::uint64_t{suite.rankedProblems});
    json.key("unsolvedByAll").value(std::uint64_t{suite.unsolvedByAll});
    json.key("planners").beginArray();
    for (const SuitePlannerModel& planner : suite.planners) writeSuitePlanner(json, planner);
    json.endArray().key("friedman");
    if (suite.friedman)
        json.beginObject()
            .key("statistic")
            .value(suite.friedman->statistic)
            .key("p")
            .value(suite.friedman->pValue)
            .endObject();
    else
        json.null();
    json.key("criticalDifference").value(suite.criticalDifference);
    json.key("alpha").value(suite.alpha).key("rankOrder");
    writeIndices(json, suite.rankOrder);
    json.key("cliques").beginArray();
    for (const auto& [first, last] : suite.cliques)
        json.beginArray().value(std::uint64_t{first}).value(std::uint64_t{last}).endArray();
    json.endArray().key("hardestFirst");
    writeIndices(json, suite.hardestFirst);
    // Per problem and planner: runs, solved, the median time of the solved runs.
    json.key("cells").beginArray();
    for (const std::vector<SuiteCell>& problem : suite.cells) {
        json.beginArray();
        for (const SuiteCell& cell : problem)
            json.beginArray()
                .value(cell.runs)
                .value(cell.solved)
                .value(cell.medianSolvedTime)
                .endArray();
        json.endArray();
    }
    json.endArray();
    json.key("taus").values(kProfileTaus).key("targets").values(suite.targets);
    json.key("anytimeTimes").plotted(suite.anytimeTimes);
    json.key("pairs").beginArray();
    for (const SuitePair& pair : suite.pairs) writeSuitePair(json, pair);
    json.endArray().endObject();
}

void writeSetup(JsonWriter& json, const SetupModel& setup) {
    json.beginObject().key("experiments").beginArray();
    for (const SetupModel::ExperimentRow& row : setup.experiments) {
        const Experiment& e = row.experiment;
        json.beginObject().key("database").value(std::uint64_t{row.database});
        json.key("name").value(e.name).key("version").value(e.version);
        json.key("timeLimit").value(e.timeLimit).key("memoryLimit").value(e.memoryLimit);
        json.key("runCount").value(e.runCount).key("seed").value(e.seed);
        json.key("date").value(e.date).key("hostname").value(e.hostname);
        json.key("totalTime").value(e.totalTime).key("parameters").value(row.parameters);
        json.key("setup").value(e.setup).endObject();
    }
    json.endArray().key("planners").beginArray();
    for (const SetupModel::PlannerRow& row : setup.planners) {
        json.beginObject().key("database").value(std::uint64_t{row.database});
        json.key("name").value(row.name).key("settings").value(row.settings).endObject();
    }
    json.endArray().key("nodes").beginArray();
    for (const SetupModel::NodeRow& row : setup.nodes) {
        const Node& node = row.node;
        json.beginObject().key("database").value(std::uint64_t{row.database});
        json.key("hostname").value(node.hostname).key("cpuModel").value(node.cpuModel);
        json.key("cores").value(node.cores).key("memoryBytes").value(node.memoryBytes);
        json.key("os").value(node.os).key("schedulerJobId").value(node.schedulerJobId);
        json.key("isolation").value(node.isolation).endObject();
    }
    json.endArray().key("abnormal").beginArray();
    for (std::size_t d = 0; d < setup.abnormalTotals.size(); ++d) {
        json.beginObject().key("database").value(std::uint64_t{d});
        json.key("total").value(setup.abnormalTotals[d]).key("runs").beginArray();
        for (const SetupModel::AbnormalRow& row : setup.abnormal) {
            if (row.database != d) continue;
            json.beginObject().key("runId").value(row.run.runId);
            json.key("experiment").value(row.experiment).key("planner").value(row.planner);
            json.key("ending").value(row.run.ending).key("status").value(row.run.status);
            json.key("console").value(row.run.console).endObject();
        }
        json.endArray().endObject();
    }
    json.endArray().endObject();
}

}  // namespace

void writeReportData(JsonWriter& json, const ReportModel& model) {
    json.beginObject();
    json.key("created").value(model.created);
    json.key("databases").beginArray();
    for (const DatabaseModel& database : model.databases) {
        json.beginObject().key("file").value(database.file).key("runs").value(database.runs);
        json.key("state").value(database.state).endObject();
    }
    json.endArray().key("versions").beginArray();
    for (const std::string& version : model.versions) json.value(version);
    json.endArray().key("groups").beginArray();
    for (const GroupModel& group : model.groups) writeGroup(json, group);
    json.endArray().key("suites").beginArray();
    for (const SuiteModel& suite : model.suites) writeSuite(json, suite);
    json.endArray().key("setup");
    writeSetup(json, model.setup);
    json.endObject();
}

}  // namespace bench_mpi::report
