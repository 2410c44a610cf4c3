#pragma once
// The one place where a value becomes a stored value, whatever its way in: a run a worker sent
// (ResultStore), a log's line (ompl_log) or another database's row (merge). The rules are what
// ompl_benchmark_statistics makes of a log's text (spec 1.2, 1.7), applied when a value is
// stored, so that the database already holds what a log written from it reads back as: the
// log never has to alter a value, and a store, its log and the script's database agree.

#include <optional>
#include <string>
#include <string_view>

#include "bench_mpi/records.hpp"
#include "bench_mpi/results.hpp"
#include "bench_mpi/sqlite.hpp"

namespace bench_mpi::results {

// A run value as stored: std::nullopt for what the reader turns into NULL ("", "nan", "inf").
// Run values are separated by "; ", so a ';' before a space becomes ','; line breaks become
// spaces. The result is `value` itself, or (only if it had to change) a view of `rewritten`.
std::optional<std::string_view> storedRunValue(std::string_view value, std::string& rewritten);

// A progress value as stored: NULL as for runs; ',' and ';' separate progress values and
// samples, so they become spaces, as do line breaks. The result as for storedRunValue.
std::optional<std::string_view> storedProgressValue(std::string_view value, std::string& rewritten);

// A field the reader takes as the last word of its line (experiment name, hostname) or the first
// (seed): each run of whitespace becomes one '_', and an empty field becomes `placeholder`.
std::string oneWordField(const std::string& text, const std::string& placeholder);

// A field the reader takes as a whole line (planner name, common property keys and values):
// line breaks become spaces.
std::string oneLineField(std::string_view text);

// The date of "Starting at <date>": the reader joins its words with single spaces.
std::string dateField(const std::string& text);

// The text of a <<<| ... |>>> block (setup, cpuinfo): CR and CRLF become LF (Python reads the
// log in text mode), a line starting with "|>>>" gets a leading space (it would end the block),
// and non-empty text ends with a newline (else "|>>>" would not start a line).
std::string blockField(const std::string& text);

// An experiment property's value as the reader reads back its "name TYPE = value" line (spec
// 1.2, 1.7): line breaks become spaces; the reader strips the line and ends the value before a
// " = " in it, so the value ends there, without trailing whitespace; nullopt (NULL) for a value
// that leaves nothing, which the log cannot carry.
std::optional<std::string> experimentPropertyField(const std::optional<std::string>& value);

// The experiments row as the store keeps it: each field as the log's reader reads it back (a
// missing CPU text as the empty block the log writes).
ExperimentRow storedExperiment(const ExperimentRow& row);

// The planner configuration as the store keeps it: a line break would split the name or a
// common property across log lines.
PlannerRecord storedPlanner(const PlannerRecord& planner);

// Column `column` of another database's `row`, bound as parameter `index` of `insert` as the
// store stores a value of a run (storedRunValue) or of a progress sample (storedProgressValue):
// a text goes through `rule`; a number, a blob or NULL is copied as it is.
using StoredText = std::optional<std::string_view> (*)(std::string_view value,
                                                       std::string& rewritten);
void bindStored(sqlite::Statement& insert, int index, const sqlite::Statement& row, int column,
                StoredText rule);

}  // namespace bench_mpi::results
