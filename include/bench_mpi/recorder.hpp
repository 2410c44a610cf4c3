#pragma once
// The master's side of a job: where its outputs go, and turning arriving setup records and
// run records into database rows, path files and, at the end, OMPL logs. No OMPL here.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench_mpi/config.hpp"
#include "bench_mpi/matrix.hpp"
#include "bench_mpi/records.hpp"
#include "bench_mpi/results.hpp"

namespace bench_mpi {

struct OutputFiles {
    std::filesystem::path database;
    std::vector<std::filesystem::path> logs;  // one per experiment (an OMPL log holds one)
    std::filesystem::path pathsDir;           // where save_paths writes .path files
};

// Where OMPL.app puts a job's results: <output dir>/<cfg name>.log, and the database beside
// it as .db; with --out PREFIX, PREFIX.log and PREFIX.db. A job with several experiments
// writes one log per experiment: <name>.<experiment>.log.
OutputFiles outputFilesFor(const Job& job, const std::optional<std::filesystem::path>& prefix);

struct ExperimentSummary {
    std::string name;
    std::uint64_t runs = 0;
    double wallSeconds = 0;     // first task handed out to last result stored
    double computeSeconds = 0;  // the runs' own times, summed
};

class JobRecorder {
  public:
    // Creates the experiments rows (their setup text arrives later, from a worker); or, when
    // the store already holds the job's (a job that resumes), takes them over, with the time
    // spent on them so far. Throws StoreError if the store's experiments are not the job's.
    JobRecorder(const Job& job, std::uint64_t jobSeed, OutputFiles files, ResultStore store);

    // The tasks already stored (all of them in a job that resumes).
    std::vector<std::uint64_t> storedTaskIds() const;
    // "running", "stopped" or "complete", in bench_job: what a batch script resubmits on.
    void setJobState(const std::string& state);

    // A worker announced itself: its node gets a bench_nodes row (one per machine).
    void recordWorker(int rank, long pid, const NodeRecord& node);
    void recordSetup(const ExperimentSetupRecord& setup);
    bool hasSetup(std::uint32_t experiment) const;
    // Marks the moment a task is handed out: an experiment's total time runs from its first
    // task handed out to its last result stored.
    void taskStarted(const Task& task);
    // Stores the run (committed before this returns), naming the worker rank and node that ran
    // it, and writes its path file if asked for. The experiment's "Running on" host and cpuinfo
    // cover every node that ran one of its runs.
    void recordRun(const Task& task, RunRecord run, int rank);
    // Stores the experiments' total times and the views, and writes every log.
    std::vector<ExperimentSummary> finish();

    const OutputFiles& files() const { return files_; }

  private:
    struct ExperimentState {
        std::int64_t id = 0;
        ExperimentRow row;
        std::vector<std::int64_t> plannerIds;  // by planner index; empty until the setup arrives
        std::vector<std::string> plannerNames;
        std::optional<std::chrono::steady_clock::time_point> firstStart, lastEnd;
        std::map<std::uint32_t, std::pair<double, std::filesystem::path>> bestPaths;
        std::set<std::int64_t> nodeIds;  // that ran its runs
        std::uint64_t runs = 0;
        double computeSeconds = 0;
        double earlierSeconds = 0;  // total time of the sessions before a resume
    };
    void describeNodes(ExperimentState& experiment);
    void adopt(const std::vector<StoredExperiment>& stored);

    void writePath(const Task& task, const RunRecord& run, ExperimentState& experiment);

    const Job& job_;
    OutputFiles files_;
    ResultStore store_;
    std::vector<ExperimentState> experiments_;
    std::map<int, std::int64_t> nodeIdsByRank_;  // bench_nodes ids
};

}  // namespace bench_mpi
