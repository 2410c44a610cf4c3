#pragma once
// The master's side of a job: where its outputs go, and turning arriving setup records and
// run records into database rows, path files and, at the end, OMPL logs: the farm's
// ResultSink (mpi.hpp) for a job. No OMPL here.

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
#include "bench_mpi/mpi.hpp"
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
    std::uint64_t runs = 0;     // in this session
    double wallSeconds = 0;     // this session's first task handed out to last result stored
    double computeSeconds = 0;  // the runs' own times, summed
};

// A new database for the job (ResultStore::create), which holds from its first moment the
// job's experiments rows (their setup text and planners come with recordSetup) and what a
// resume checks in bench_job (the job's text, the seed, the bench_mpi version): killed at any
// instant, a job leaves no database or one it resumes. Throws StoreError as create does.
ResultStore createJobStore(const Job& job, std::uint64_t jobSeed,
                           const std::filesystem::path& database);

class JobRecorder : public ResultSink {
  public:
    // Takes over the job's experiments rows in a store made by createJobStore (or reopened to
    // resume), with the time spent on them so far. Throws StoreError if the store's experiments
    // are not the job's.
    JobRecorder(const Job& job, OutputFiles files, ResultStore store);

    // The tasks already stored (in a job that resumes), for task ids below `taskCount`.
    StoredTasks storedTasks(std::uint64_t taskCount) const;
    // "running" or "complete", in bench_job's "state": what a batch script resubmits on.
    void setJobState(const std::string& state);
    // Marks the job "stopped", with `reason` in bench_job's "stop reason", and stores the
    // experiments' total times so far. It gives up the store's disk reserve first, so that it
    // succeeds on a disk that just filled; throws StoreError if it cannot.
    void markStopped(const std::string& reason);

    // A worker announced itself: its node gets a bench_nodes row (one per machine). Throws
    // SinkError if it cannot be written.
    void recordWorker(int rank, long pid, const NodeRecord& node) override;
    // An experiment's setup text and planner configurations, before its first run; recorded
    // once (a second setup of the same experiment changes nothing).
    void recordSetup(const ExperimentSetupRecord& setup);
    // Marks the moment a task is handed out: an experiment's total time runs from its first
    // task handed out to its last result stored.
    void taskStarted(const Task& task) override;
    // Writes the run's path file if asked for, then stores the run (committed before this
    // returns), naming the worker rank and node that ran it. The experiment's "Running on" host
    // and cpuinfo cover every node that ran one of its runs. With save_paths = best, the best
    // path of each planner instance is kept over every session of the job (bench_job holds its
    // cost). Throws RunRefused for a run the store refuses (RecordError), SinkError if the path
    // or the run cannot be written.
    void recordRun(const Task& task, RunRecord run, int rank) override;
    // Stores the experiments' total times (each the sum over every session of the job, from its
    // first task handed out to its last result stored) and the views, and writes every log.
    // Throws StoreError if one of them cannot be written.
    std::vector<ExperimentSummary> finish();

    const OutputFiles& files() const { return files_; }

  private:
    struct BestPath {
        double cost = 0;
        std::uint32_t run = 0;
    };
    struct ExperimentState {
        std::int64_t id = 0;
        ExperimentRow row;
        std::vector<std::int64_t> plannerIds;  // by planner index; empty until the setup arrives
        std::vector<std::string> plannerNames;
        std::optional<std::chrono::steady_clock::time_point> firstStart, lastEnd;
        std::map<std::uint32_t, BestPath> bestPaths;  // by planner index (save_paths = best)
        std::set<std::int64_t> nodeIds;               // that ran its runs
        std::uint64_t runs = 0;
        double computeSeconds = 0;
        double earlierSeconds = 0;      // total time of the sessions before a resume
        double sessionSeconds() const;  // first task handed out to last result stored, or 0
    };
    void describeNodes(ExperimentState& experiment);
    void storeRun(const Task& task, RunRecord run, int rank);  // recordRun, in the store's terms
    void adopt(const std::vector<StoredExperiment>& stored);

    void writePath(const Task& task, const RunRecord& run, ExperimentState& experiment);
    std::filesystem::path pathFile(const ExperimentState& experiment, std::uint32_t planner,
                                   std::uint32_t run) const;
    void storeTotalTimes();

    const Job& job_;
    OutputFiles files_;
    ResultStore store_;
    std::vector<ExperimentState> experiments_;
    std::map<int, std::int64_t> nodeIdsByRank_;  // bench_nodes ids
};

}  // namespace bench_mpi
