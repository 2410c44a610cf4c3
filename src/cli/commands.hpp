#pragma once
// The commands of the bench_mpi program; each returns the exit status (see cli.hpp).

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "bench_mpi/cli.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/study.hpp"
#include "bench_mpi/suite.hpp"

namespace bench_mpi::cli {

int runJob(const CommandLine& commandLine);
int printDryRun(const CommandLine& commandLine);
int checkJob(const CommandLine& commandLine);
// bench_mpi import DB LOG...: adds OMPL logs to the database (import_command.cpp).
int importLogs(const CommandLine& commandLine);
// bench_mpi merge DB OTHER.db...: adds other databases to it (merge_command.cpp).
int mergeDatabases(const CommandLine& commandLine);
// bench_mpi compare BASE.db NEW.db: what changed significantly (compare_command.cpp).
int compareStudies(const CommandLine& commandLine);
// bench_mpi report DB... [-o FILE.html]: one HTML page of the databases (report_command.cpp).
int writeReportPage(const CommandLine& commandLine);

// bench_mpi summary DB [--experiment NAME | --suite [--cost COLUMN]] (summary_command.cpp).
int summarizeStudy(const CommandLine& commandLine);
// At the end of a job, the summary of its database on stdout; a database that cannot be read
// is a warning (the job's results are stored all the same).
void printJobSummary(const std::filesystem::path& database);
// The summary's tables, of every experiment or those of that name.
void printStudySummary(const Study& study, std::ostream& out,
                       const std::optional<std::string>& experimentName);

// summary --suite: one suite's views as tables (suite_summary.cpp).
void printSuiteSummary(const Suite& suite, std::ostream& out);

// The database of import and merge: opened if it exists, else created with bench_mpi's schema.
ResultStore openOrCreateStore(const std::filesystem::path& database);

}  // namespace bench_mpi::cli
