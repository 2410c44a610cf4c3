#pragma once
// Databases of OMPL's schema written from SQL, for the report's tests: the model's unit tests
// and the cases of the page's data contract (report_data_cases.cpp).

#include <filesystem>
#include <string>

namespace bench_mpi::test {

// The tables: experiments (the twelve fixed columns, then `parameters`, "world TEXT, ..."),
// plannerConfigs, enums, runs (id, experimentid, plannerid, then `runColumns`) and progress
// (runid, time, then `progressColumns`; none if empty).
std::string omplTables(const std::string& parameters, const std::string& runColumns,
                       const std::string& progressColumns = "");

// A new database at `file` made by `sql`; returns `file`.
std::filesystem::path writeDatabase(const std::filesystem::path& file, const std::string& sql);

// A study with something in every section: a problem sweep (maze_passage=1, =2, =4 under the
// base name maze) with a numeric parameter, a planner sweep (RRT range=2, range=4), RRTstar
// with progress samples, PRM, an experiment without runs; booleans (correct_solution: RRT range=4's
// first run of each experiment refused), enums (status,
// termination), numbers with outliers and NULLs, a simplified value, a text column; two nodes
// of one hostname; runs that did not end normally, with their console; bench_job's state.
std::filesystem::path writeRichStudy(const std::filesystem::path& file);

// A study as an imported log makes it: one experiment of version `version`, no termination, no
// nodes, no progress; RRTConnect and KPIECE1.
std::filesystem::path writePlainStudy(const std::filesystem::path& file,
                                      const std::string& version);

// A problem set as a study of many experiments has it: `problems` experiments "problem01", ...
// (no base name: the suite of all experiments), each with `planners` planners (P1, P2, ...) of
// `runs` runs with solved, time, best_cost and solution_length, the harder problems less often
// solved.
std::filesystem::path writeProblemSet(const std::filesystem::path& file, int problems, int planners,
                                      int runs);

}  // namespace bench_mpi::test
