#pragma once
// Reading a setting's value as a number. Errors quote the line: "start.x = 'abc' is not a number".

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

// The whole value as a finite double in the classic locale ("1e-6", "+2.5"; not "nan", "1x").
double numberValue(const Setting& setting);
// The same reading of a text; nothing when it is not a number.
std::optional<double> numberText(std::string_view text);

// numberValue, which must be greater than 0.
double positiveNumber(const Setting& setting);

// Whether a range's lower end belongs to it: grace may be 0, a time limit may not.
enum class LowEnd { Included, Excluded };

// numberValue within [low, high] (or (low, high]); the message states the range in `unit`.
double numberWithin(const Setting& setting, double low, LowEnd lowEnd, double high,
                    std::string_view unit);
// numberValue, which must be 0 or more.
double nonNegativeNumber(const Setting& setting);

// A text that is a whole number in decimal digits with an optional sign ("-12", "+3"), within
// int64; nothing otherwise.
std::optional<std::int64_t> integerText(std::string_view text);

// The value as plain decimal digits ("0042"), or nothing when it is not or does not fit.
std::optional<std::uint64_t> decimalDigits(const Setting& setting);

// The value as a path: as written if absolute, else against `folder` (lexically normalised).
// An empty value is an error.
std::filesystem::path pathValue(const Setting& setting, const std::filesystem::path& folder);

// OMPL.app's prefix match of values (objective, save_paths): "length_x" matches "length".
bool valueStartsWith(const Setting& setting, std::string_view prefix);

// "key = 'value'": how messages quote a setting (control characters as \xNN, so that a
// message stays one printable line).
std::string quotedSetting(const Setting& setting);

}  // namespace bench_mpi::config
