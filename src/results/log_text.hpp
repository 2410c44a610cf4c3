#pragma once
// Python's text rules as ompl_benchmark_statistics 1.5.2 applies them to the log's lines (spec
// 1.2, 1.7): whitespace, words, strip, split, int() and float(). The log reader reads with them;
// the store maps property names and stores values with them (stored_values.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi::results {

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

}  // namespace bench_mpi::results
