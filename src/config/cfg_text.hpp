#pragma once
// The lexical layer of a cfg file (Boost.Program_options' config-file syntax, spec 4.1):
// `[section]` lines and `key = value` lines, with comments and blank lines removed.

#include <string>
#include <string_view>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

// One `[section]` header and the `key = value` lines under it, keys as written.
struct CfgSection {
    std::string name;  // lower case, one of the known sections
    SourceLocation where;
    std::vector<Setting> settings;
};

// Splits job text into its sections, in file order. Throws JobError for a line that is
// neither a section nor `key = value`, an unknown section, or a key before any section.
std::vector<CfgSection> readCfgSections(std::string_view text, const std::string& file);

// Where keys belong, for messages about a misplaced key.
inline constexpr std::string_view kKeySections = "[problem], [benchmark] or [planner]";

// `text` without the blanks (spaces, tabs, line ends) around it, as keys and values are read.
std::string_view trimmed(std::string_view text);

// ASCII lower case: OMPL.app lower-cases the keys it does not declare.
std::string lowerCase(std::string_view text);

}  // namespace bench_mpi::config
