#pragma once
// The bench_mpi command line: `bench_mpi [options] job.cfg`, `bench_mpi --dry-run job.cfg`,
// `bench_mpi check job.cfg [--path FILE]`, `bench_mpi import DB LOG...`, `bench_mpi merge DB
// OTHER.db...`, `bench_mpi summary DB [--experiment NAME]`, `bench_mpi compare BASE.db NEW.db`,
// `bench_mpi report DB... [-o FILE.html]`. Exit status: 0 success, 1 a check found invalid
// states, the run failed at run time, a database could not be read or written or compare found
// a significant regression, 2 a usage or job error (nothing was written), a malformed log
// (import keeps the logs before it) or a database compare cannot read, 3 the job was stopped
// by a signal before it was done (run it again with --resume to go on).

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_mpi/matrix.hpp"

namespace bench_mpi {

enum class Command {
    Run,
    DryRun,
    Check,
    ListPlanners,
    Help,
    Version,
    Import,
    Merge,
    Summary,
    Compare,
    Report
};

struct CommandLine {
    Command command = Command::Run;
    std::filesystem::path jobFile;
    std::optional<std::filesystem::path> outPrefix;  // --out PREFIX
    std::optional<std::filesystem::path> pathFile;   // check --path FILE
    // --order=roundrobin|ompl; unset: roundrobin, or ompl for a job with `batch = 1`.
    std::optional<TaskOrder> order;
    bool verbose = false;    // --verbose: OMPL's own messages too
    bool resume = false;     // --resume: go on with the job its database holds
    bool inProcess = false;  // --in-process: runs in the worker process, no hard limits
    // --allow-large-sweep: a job may expand past kDefaultMaxPlannerInstances planner instances.
    bool allowLargeSweep = false;
    // --plugin PATH, repeatable: planner plugins on top of the job's own, in the order given.
    // Made absolute when parsed, so that they mean the same on every rank.
    std::vector<std::filesystem::path> plugins;
    // import DB LOG... and merge DB OTHER.db...: the database and what goes into it;
    // compare BASE.db NEW.db: BASE.db, then NEW.db.
    std::filesystem::path database;
    std::vector<std::filesystem::path> inputs;
    // summary DB [--experiment NAME]: only the experiments of that name.
    std::optional<std::string> experiment;
    // summary DB --suite: the views over each problem set instead of the tables per experiment.
    bool suite = false;
    // summary --suite and compare --cost COLUMN: the run attribute of a problem's cost (the
    // median over its runs, unsolved infinite); the time without it.
    std::optional<std::string> costColumn;
    // report DB... [-o FILE.html]: the databases are the inputs; the page, if given.
    std::optional<std::filesystem::path> reportFile;
    // Help: the help of the command asked about (bench_mpi --help, bench_mpi check --help, ...).
    std::string helpText;
};

constexpr int kStoppedStatus = 3;

// A bad flag or argument; the message names it.
class UsageError : public std::runtime_error {
  public:
    UsageError(const std::string& message, std::string usage);
    // The usage line of the command concerned, and where its help is.
    const std::string& usage() const { return usage_; }

  private:
    std::string usage_;
};

// The arguments after the program name; throws UsageError.
CommandLine parseCommandLine(const std::vector<std::string>& arguments);
// bench_mpi --help: the commands and the top-level options.
std::string usageText();

// Runs the command; returns the process exit status. Prints errors itself.
int runCommand(const CommandLine& commandLine);

// parseCommandLine + runCommand, with usage errors reported: the whole of main().
int benchMpiMain(int argc, char** argv);

}  // namespace bench_mpi
