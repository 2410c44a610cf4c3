#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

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

// Writes through a temporary file and a rename, so a log is either complete or absent.
void writeFileAtomically(const std::filesystem::path& file,
                         const std::function<void(std::ostream&)>& write) {
    const auto temporary = file.string() + ".partial";
    {
        std::ofstream out(temporary);
        if (!out) throw StoreError("cannot write " + temporary);
        write(out);
        out.flush();
        if (!out) throw StoreError("cannot write " + temporary);
    }
    std::filesystem::rename(temporary, file);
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
        state.row.runCount = static_cast<int>(spec.benchmark.runCount);
        state.row.version = std::string("OMPL ") + BENCH_MPI_OMPL_VERSION;
        state.row.date = date;
        state.row.seed = std::to_string(jobSeed);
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
        ExperimentState state;
        state.id = stored[e].id;
        state.row = stored[e].row;
        state.earlierSeconds = stored[e].row.totalTime;  // time spent before this resume
        for (const ExperimentNode& node : store_.nodesOfExperiment(state.id))
            state.nodeIds.insert(node.id);
        experiments_.push_back(std::move(state));
    }
}

std::vector<std::uint64_t> JobRecorder::storedTaskIds() const { return store_.storedTaskIds(); }

void JobRecorder::setJobState(const std::string& state) { store_.setJobValue("state", state); }

void JobRecorder::recordWorker(int rank, long pid, const NodeRecord& node) {
    const std::int64_t nodeId = store_.nodeId(node);
    store_.addWorker(rank, nodeId, pid);
    nodeIdsByRank_[rank] = nodeId;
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
    if (!experiment.plannerIds.empty()) return;  // every worker describes; the first one counts
    experiment.row.setup = setup.setupText;
    store_.updateExperiment(experiment.id, experiment.row);
    for (const PlannerRecord& planner : setup.planners) {
        experiment.plannerIds.push_back(store_.plannerConfigId(planner));
        experiment.plannerNames.push_back(planner.name);
    }
}

bool JobRecorder::hasSetup(std::uint32_t experiment) const {
    return !experiments_.at(experiment).plannerIds.empty();
}

void JobRecorder::taskStarted(const Task& task) {
    ExperimentState& experiment = experiments_.at(task.experiment);
    if (!experiment.firstStart) experiment.firstStart = std::chrono::steady_clock::now();
}

void JobRecorder::recordRun(const Task& task, RunRecord run, int rank) {
    ExperimentState& experiment = experiments_.at(task.experiment);
    if (experiment.plannerIds.empty())
        throw std::logic_error("a run arrived before its experiment's setup");
    const std::int64_t nodeId = nodeIdsByRank_.at(rank);
    run.properties["worker rank INTEGER"] = std::to_string(rank);
    run.properties["node id INTEGER"] = std::to_string(nodeId);
    store_.addRun(experiment.id, experiment.plannerIds.at(task.planner), run);
    if (experiment.nodeIds.insert(nodeId).second) describeNodes(experiment);
    experiment.lastEnd = std::chrono::steady_clock::now();
    ++experiment.runs;
    const auto time = run.properties.find("time REAL");
    if (time != run.properties.end())
        experiment.computeSeconds += std::strtod(time->second.c_str(), nullptr);
    if (!run.pathText.empty()) writePath(task, run, experiment);
}

void JobRecorder::writePath(const Task& task, const RunRecord& run, ExperimentState& experiment) {
    // OMPL.app's names: <experiment>_<planner log name>_<run>.path
    const auto pathFile =
        files_.pathsDir / (experiment.row.name + "_" + experiment.plannerNames.at(task.planner) +
                           "_" + std::to_string(task.run) + ".path");
    if (job_.experiments.at(task.experiment).benchmark.savePaths == SavePaths::Best) {
        auto best = experiment.bestPaths.find(task.planner);
        if (best != experiment.bestPaths.end()) {
            if (!(run.pathCost < best->second.first)) return;
            std::filesystem::remove(best->second.second);
        }
        experiment.bestPaths[task.planner] = {run.pathCost, pathFile};
    }
    writeFileAtomically(pathFile, [&](std::ostream& out) { out << run.pathText; });
}

std::vector<ExperimentSummary> JobRecorder::finish() {
    std::vector<ExperimentSummary> summaries;
    for (ExperimentState& experiment : experiments_) {
        if (experiment.firstStart && experiment.lastEnd) {
            experiment.row.totalTime =
                std::chrono::duration<double>(*experiment.lastEnd - *experiment.firstStart).count();
        }
        store_.updateExperiment(experiment.id, experiment.row);
        summaries.push_back({experiment.row.name, experiment.runs, experiment.row.totalTime,
                             experiment.computeSeconds});
    }
    store_.rebuildViews();
    for (std::size_t e = 0; e < experiments_.size(); ++e) {
        writeFileAtomically(files_.logs.at(e),
                            [&](std::ostream& out) { store_.writeLog(experiments_[e].id, out); });
    }
    return summaries;
}

}  // namespace bench_mpi
