#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "bench_mpi/ompl_log.hpp"
#include "bench_mpi/recorder.hpp"
#include "bench_mpi/version.hpp"

namespace bench_mpi {
namespace {

// OMPL's time::as_string: local time, "%F %T".
std::string localTimeNow() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    std::ostringstream text;
    text << std::put_time(&local, "%F %T");
    return text.str();
}

// Writes through a temporary file and a rename, so a file is either complete or absent. A
// failure removes the temporary file (a full disk needs its room back) and throws StoreError.
void writeFileAtomically(const std::filesystem::path& file,
                         const std::function<void(std::ostream&)>& write) {
    const auto temporary = file.string() + ".partial";
    auto fail = [&](const std::string& why) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw StoreError("cannot write " + file.string() + ": " + why);
    };
    {
        std::ofstream out(temporary);
        if (!out) fail(std::strerror(errno));
        try {
            write(out);
        } catch (const StoreError& e) {
            fail(e.what());
        }
        out.close();
        if (!out) fail(std::strerror(errno));
    }
    std::error_code error;
    std::filesystem::rename(temporary, file, error);
    if (error) fail(error.message());
}

// bench_job's key for the best path of a planner instance (save_paths = best): its value is
// "<cost> <run index>", the cost in the shortest text that reads back exactly.
std::string bestPathKey(std::size_t experiment, std::size_t planner) {
    return "best path " + std::to_string(experiment) + " " + std::to_string(planner);
}

// The experiment's parameters as its row's properties.
std::vector<ExperimentProperty> propertiesOf(const ExperimentSpec& spec) {
    std::vector<ExperimentProperty> properties;
    for (const ExperimentParameter& parameter : spec.parameters)
        properties.push_back({parameter.name, parameter.type, parameter.value});
    return properties;
}

// "a = 1, b = 2", or "none".
std::string listed(const std::vector<ExperimentProperty>& properties) {
    std::string list;
    for (const ExperimentProperty& property : properties)
        list +=
            (list.empty() ? "" : ", ") + property.name + " = " + property.value.value_or("NULL");
    return list.empty() ? "none" : list;
}

// The store's failures in the farm's terms (mpi.hpp): a run refused for what it holds, or a
// store that cannot go on.
template <class Store>
void asSinkCall(const Store& store) {
    try {
        store();
    } catch (const RecordError& e) {
        throw RunRefused(e.what());
    } catch (const StoreError& e) {
        throw SinkError(e.what());
    }
}

}  // namespace

OutputFiles outputFilesFor(const Job& job, const std::optional<std::filesystem::path>& prefix) {
    const std::filesystem::path base =
        prefix ? *prefix : job.outputDir / job.file.filename().replace_extension();
    OutputFiles files;
    files.database = base.string() + ".db";
    files.pathsDir = base.parent_path().empty() ? "." : base.parent_path();
    for (const ExperimentSpec& experiment : job.experiments) {
        files.logs.push_back(job.experiments.size() == 1
                                 ? base.string() + ".log"
                                 : base.string() + "." + experiment.problem.name + ".log");
    }
    return files;
}

JobRecorder::JobRecorder(const Job& job, std::uint64_t jobSeed, OutputFiles files,
                         ResultStore store)
    : job_(job), files_(std::move(files)), store_(std::move(store)) {
    const std::vector<StoredExperiment> stored = store_.experiments();
    if (!stored.empty()) {
        adopt(stored);
        return;
    }
    const std::string date = localTimeNow();
    for (const ExperimentSpec& spec : job.experiments) {
        ExperimentState state;
        state.row.name = spec.problem.name;
        state.row.timeLimit = spec.benchmark.timeLimit;
        state.row.memoryLimit = spec.benchmark.memLimit;
        state.row.runCount = spec.benchmark.runCount;
        state.row.version = std::string("OMPL ") + BENCH_MPI_OMPL_VERSION;
        state.row.date = date;
        state.row.seed = std::to_string(jobSeed);
        state.row.properties = propertiesOf(spec);
        state.id = store_.addExperiment(state.row);
        experiments_.push_back(std::move(state));
    }
    store_.setJobValue("bench_mpi version", BENCH_MPI_VERSION);
    store_.setJobValue("job file", job.file.string());
    store_.setJobValue("job text", job.text);
    store_.setJobValue("seed", std::to_string(jobSeed));
}

void JobRecorder::adopt(const std::vector<StoredExperiment>& stored) {
    if (stored.size() != job_.experiments.size())
        throw StoreError(store_.file().string() + " holds " + std::to_string(stored.size()) +
                         " experiments, the job " + std::to_string(job_.experiments.size()));
    for (std::size_t e = 0; e < stored.size(); ++e) {
        if (stored[e].row.name != job_.experiments[e].problem.name)
            throw StoreError(store_.file().string() + " holds experiment '" + stored[e].row.name +
                             "' where the job has '" + job_.experiments[e].problem.name + "'");
        const auto parameters = propertiesOf(job_.experiments[e]);
        const auto differing = store_.propertiesDifferingFrom(stored[e].id, parameters);
        if (!differing.empty()) {
            std::string names;
            for (const auto& name : differing) names += (names.empty() ? "" : ", ") + name;
            throw StoreError(store_.file().string() + " holds experiment '" + stored[e].row.name +
                             "' with parameters " + listed(stored[e].row.properties) +
                             " where the job has " + listed(parameters) + " (they differ in " +
                             names + ")");
        }
        ExperimentState state;
        state.id = stored[e].id;
        state.row = stored[e].row;
        // Time spent before this resume; NaN where no session stored its time.
        if (!std::isnan(stored[e].row.totalTime)) state.earlierSeconds = stored[e].row.totalTime;
        for (const ExperimentNode& node : store_.nodesOfExperiment(state.id))
            state.nodeIds.insert(node.id);
        for (std::size_t p = 0; p < job_.experiments[e].planners.size(); ++p) {
            const auto best = store_.jobValue(bestPathKey(e, p));
            if (!best) continue;
            std::istringstream text(*best);
            BestPath path;
            if (!(text >> path.cost >> path.run))
                throw StoreError(store_.file().string() + ": bench_job's '" + bestPathKey(e, p) +
                                 "' is '" + *best + "', not '<cost> <run>'");
            state.bestPaths[static_cast<std::uint32_t>(p)] = path;
        }
        experiments_.push_back(std::move(state));
    }
}

StoredTasks JobRecorder::storedTasks(std::uint64_t taskCount) const {
    StoredTasks stored;
    stored.byId.assign(taskCount, false);
    store_.forEachStoredTaskId([&](std::uint64_t id) {
        if (id >= taskCount || stored.byId[id]) return;
        stored.byId[id] = true;
        ++stored.count;
    });
    return stored;
}

void JobRecorder::setJobState(const std::string& state) {
    store_.setJobValue("state", state);
    store_.eraseJobValue("stop reason");
}

void JobRecorder::markStopped(const std::string& reason) {
    store_.releaseDiskReserve();
    store_.setJobValue("state", "stopped");
    store_.setJobValue("stop reason", reason);
    storeTotalTimes();
}

void JobRecorder::recordWorker(int rank, long pid, const NodeRecord& node) {
    asSinkCall([&] {
        const std::int64_t nodeId = store_.nodeId(node);
        store_.addWorker(rank, nodeId, pid);
        nodeIdsByRank_[rank] = nodeId;
    });
}

void JobRecorder::describeNodes(ExperimentState& experiment) {
    // ompl_benchmark_statistics keeps one word of "Running on": the hosts joined by commas.
    // From the store, so that a resumed experiment names the nodes of earlier sessions too.
    std::string hosts, cpuInfo;
    for (const ExperimentNode& node : store_.nodesOfExperiment(experiment.id)) {
        hosts += (hosts.empty() ? "" : ",") + node.hostname;
        // With several nodes, each one's lscpu text under a header, as `head` labels files.
        if (experiment.nodeIds.size() > 1) cpuInfo += "==> " + node.hostname + " <==\n";
        cpuInfo += node.cpuInfo;
    }
    experiment.row.hostname = hosts;
    experiment.row.cpuInfo = cpuInfo;
    store_.updateExperiment(experiment.id, experiment.row);
}

void JobRecorder::recordSetup(const ExperimentSetupRecord& setup) {
    ExperimentState& experiment = experiments_.at(setup.experiment);
    if (!experiment.plannerIds.empty()) return;  // recorded already
    experiment.row.setup = setup.setupText;
    store_.updateExperiment(experiment.id, experiment.row);
    for (const PlannerRecord& planner : setup.planners) {
        experiment.plannerIds.push_back(store_.plannerConfigId(planner));
        experiment.plannerNames.push_back(planner.name);
    }
}

void JobRecorder::taskStarted(const Task& task) {
    ExperimentState& experiment = experiments_.at(task.experiment);
    if (!experiment.firstStart) experiment.firstStart = std::chrono::steady_clock::now();
}

void JobRecorder::recordRun(const Task& task, RunRecord run, int rank) {
    asSinkCall([&] { storeRun(task, std::move(run), rank); });
}

void JobRecorder::storeRun(const Task& task, RunRecord run, int rank) {
    ExperimentState& experiment = experiments_.at(task.experiment);
    if (experiment.plannerIds.empty())
        throw std::logic_error("a run arrived before its experiment's setup");
    const std::int64_t nodeId = nodeIdsByRank_.at(rank);
    // The path first: a run whose path could not be written is not stored, so a resume runs
    // it again.
    if (!run.pathText.empty()) writePath(task, run, experiment);
    run.properties["worker rank INTEGER"] = std::to_string(rank);
    run.properties["node id INTEGER"] = std::to_string(nodeId);
    store_.addRun(experiment.id, experiment.plannerIds.at(task.planner), run);
    if (experiment.nodeIds.insert(nodeId).second) describeNodes(experiment);
    experiment.lastEnd = std::chrono::steady_clock::now();
    ++experiment.runs;
    const auto time = run.properties.find("time REAL");
    if (time != run.properties.end())
        experiment.computeSeconds += std::strtod(time->second.c_str(), nullptr);
}

std::filesystem::path JobRecorder::pathFile(const ExperimentState& experiment,
                                            std::uint32_t planner, std::uint32_t run) const {
    // OMPL.app's names: <experiment>_<planner log name>_<run>.path
    return files_.pathsDir / (experiment.row.name + "_" + experiment.plannerNames.at(planner) +
                              "_" + std::to_string(run) + ".path");
}

void JobRecorder::writePath(const Task& task, const RunRecord& run, ExperimentState& experiment) {
    const bool bestOnly =
        job_.experiments.at(task.experiment).benchmark.savePaths == SavePaths::Best;
    const auto best = experiment.bestPaths.find(task.planner);
    const bool hadBest = best != experiment.bestPaths.end();
    if (bestOnly && hadBest && !(run.pathCost < best->second.cost)) return;
    writeFileAtomically(pathFile(experiment, task.planner, task.run),
                        [&](std::ostream& out) { out << run.pathText; });
    if (!bestOnly) return;
    char cost[64];
    const auto costEnd = std::to_chars(cost, cost + sizeof cost, run.pathCost).ptr;
    store_.setJobValue(bestPathKey(task.experiment, task.planner),
                       std::string(cost, costEnd) + " " + std::to_string(task.run));
    // The earlier best goes once the new one is recorded (a stale file is harmless).
    if (hadBest && best->second.run != task.run) {
        std::error_code ignored;
        std::filesystem::remove(pathFile(experiment, task.planner, best->second.run), ignored);
    }
    experiment.bestPaths[task.planner] = {run.pathCost, task.run};
}

double JobRecorder::ExperimentState::sessionSeconds() const {
    if (!firstStart || !lastEnd) return 0;
    return std::chrono::duration<double>(*lastEnd - *firstStart).count();
}

void JobRecorder::storeTotalTimes() {
    for (ExperimentState& experiment : experiments_) {
        experiment.row.totalTime = experiment.earlierSeconds + experiment.sessionSeconds();
        store_.updateExperiment(experiment.id, experiment.row);
    }
}

std::vector<ExperimentSummary> JobRecorder::finish() {
    storeTotalTimes();
    std::vector<ExperimentSummary> summaries;
    for (const ExperimentState& experiment : experiments_)
        summaries.push_back({experiment.row.name, experiment.runs, experiment.sessionSeconds(),
                             experiment.computeSeconds});
    store_.rebuildViews();
    for (std::size_t e = 0; e < experiments_.size(); ++e) {
        writeFileAtomically(files_.logs.at(e),
                            [&](std::ostream& out) { writeLog(store_, experiments_[e].id, out); });
    }
    return summaries;
}

}  // namespace bench_mpi
