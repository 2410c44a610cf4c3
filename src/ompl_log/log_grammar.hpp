#pragma once
// The lines of an OMPL 1.5.2 log (spec 1.2), described once for the writer and the reader. The
// writer writes a line as `before`, its value, `after`; the reader recognises it as
// ompl_benchmark_statistics does, by the words the script checks at fixed positions
// (readLogValue: a negative position counts from the end), and names it in its messages as
// `shown`. Lines with no expected words are read by position alone (the script takes the first
// word of a count line as it comes).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "bench_mpi/results.hpp"

namespace bench_mpi::ompl_log {

struct ExpectedWord {
    int index;
    std::string_view word;
};

struct LogLine {
    std::string_view before;  // written before the value
    std::string_view after;   // written after it, up to the line break
    std::string_view shown;   // the line in the reader's messages
    std::array<ExpectedWord, 3> expected{};
    std::size_t expectedCount = 0;

    const ExpectedWord* begin() const { return expected.data(); }
    const ExpectedWord* end() const { return expected.data() + expectedCount; }
};

namespace line {

// The experiment's header, in the log's order.
inline constexpr LogLine version{"OMPL version ", "", "'OMPL version <v>'", {{{1, "version"}}}, 1};
inline constexpr LogLine experiment{
    "Experiment ", "", "'Experiment <name>'", {{{0, "Experiment"}}}, 1};
inline constexpr LogLine experimentProperties{"",
                                              " experiment properties",
                                              "'<n> experiment properties'",
                                              {{{-2, "experiment"}, {-1, "properties"}}},
                                              2};
inline constexpr LogLine host{"Running on ", "", "'Running on <host>'", {{{0, "Running"}}}, 1};
// The script checks only that the line starts with the word's letters.
inline constexpr LogLine date{"Starting at ", "", "'Starting at <date>'", {}, 0};
inline constexpr std::string_view datePrefix = "Starting";
// MoveIt's line where OMPL's setup block is (read, never written).
inline constexpr LogLine goal{
    "Goal name ", "", "MoveIt's 'Goal name <name>'", {{{0, "Goal"}, {1, "name"}}}, 2};
inline constexpr LogLine seed{
    "", " is the random seed", "'<seed> is the random seed'", {{{-2, "random"}, {-1, "seed"}}}, 2};
inline constexpr LogLine timeLimit{"",
                                   " seconds per run",
                                   "'<t> seconds per run'",
                                   {{{-3, "seconds"}, {-2, "per"}, {-1, "run"}}},
                                   3};
inline constexpr LogLine memoryLimit{
    "", " MB per run", "'<m> MB per run'", {{{-3, "MB"}, {-2, "per"}, {-1, "run"}}}, 3};
inline constexpr LogLine runCount{"",
                                  " runs per planner",
                                  "'<n> runs per planner'",
                                  {{{-3, "runs"}, {-2, "per"}, {-1, "planner"}}},
                                  3};
inline constexpr LogLine totalTime{"",
                                   " seconds spent to collect the data",
                                   "'<t> seconds spent to collect the data'",
                                   {{{-3, "collect"}, {-2, "the"}, {-1, "data"}}},
                                   3};
inline constexpr LogLine enumCount{"", " enum type", "'<n> enum type'", {{{-2, "enum"}}}, 1};
inline constexpr LogLine plannerCount{"", " planners", "'<n> planners'", {{{-1, "planners"}}}, 1};

// A planner block: its name on a line of its own, then these counts, each followed by as many
// lines; progress properties and their lines only for a planner that has any.
inline constexpr LogLine commonProperties{"", " common properties", "'<n> common properties'"};
inline constexpr LogLine runProperties{"", " properties for each run",
                                       "'<n> properties for each run'"};
inline constexpr LogLine runs{"", " runs", "'<n> runs'"};
inline constexpr LogLine progressProperties{"", " progress properties for each run",
                                            "'<n> progress properties for each run'"};
inline constexpr std::string_view plannerEnd = ".";

// The setup and CPU blocks: a line starting with blockStart, the text, a line starting with
// blockEnd.
inline constexpr std::string_view blockStart = "<<<|";
inline constexpr std::string_view blockEnd = "|>>>";

// What ends each value of a run line, of a progress sample and each sample of a progress line.
inline constexpr std::string_view runValueEnd = "; ";
inline constexpr std::string_view progressValueEnd = ",";
inline constexpr std::string_view progressSampleEnd = ";";
// An enum line: the enum's name, then its values' descriptions, each after this.
inline constexpr std::string_view enumSeparator = "|";
// An experiment property line: "<name> <TYPE> = <value>".
inline constexpr std::string_view propertyValue = " = ";

}  // namespace line

// An experiment property line as the script reads it: split at the first " = " (the value ends
// at a second one), the left part split on single spaces, its last word the type and the others
// concatenated without separator (the column), every '-' then made '_'. Throws
// std::invalid_argument for a line without " = ", without a name, or whose type is not a column
// type.
ExperimentProperty experimentProperty(std::string_view line);
// The line the writer writes for a column of the experiments table and its value.
std::string experimentPropertyLine(const std::string& column, const std::string& type,
                                   const std::string& value);

}  // namespace bench_mpi::ompl_log
