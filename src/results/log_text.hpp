#pragma once
// The text rules of the OMPL 1.5.2 log, as ompl_benchmark_statistics reads it (spec 1.2, 1.7).
// The store applies them when it stores a value, so that the database already holds exactly
// what a log written from it will read back as: the log never has to alter a value.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi::detail {

// The characters Python's str.split() (no argument) splits on, ASCII part; the reader splits
// header lines and property names with it.
bool isLogWhitespace(char c);
std::vector<std::string> logWords(std::string_view text);
// Python's text.strip() (no argument): `text` without its leading and trailing whitespace.
std::string_view stripped(std::string_view text);
// The same into `words` (cleared first), as views of `text`: for the log reader's every line.
void logWords(std::string_view text, std::vector<std::string_view>& words);

// Python's text.split(separator) into `parts` (cleared first), as views of `text`: the reader
// splits run lines on "; ", progress lines on ';' and ',', enum lines on '|'.
void splitFields(std::string_view text, std::string_view separator,
                 std::vector<std::string_view>& parts);

// What the reader does with counts and limits: Python's int() (optional sign, decimal digits,
// '_' between digits) and float() (the same with a fraction and exponent, or inf, infinity and
// nan in any case). std::nullopt where Python raises ValueError, or for an int beyond 64 bits.
std::optional<std::int64_t> pythonInt(std::string_view text);
std::optional<double> pythonFloat(std::string_view text);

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

}  // namespace bench_mpi::detail
