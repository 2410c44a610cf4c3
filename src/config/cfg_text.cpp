#include "cfg_text.hpp"

#include <algorithm>

#include "setting_list.hpp"

namespace bench_mpi::config {
namespace {

const KeyList kKnownSections = {"[problem]", "[benchmark]", "[planner]", "[experiment]"};

// The characters Boost.Program_options trims around lines, keys and values.
constexpr std::string_view kBlank = " \t\r\n";

}  // namespace

std::string_view trimmed(std::string_view text) {
    const auto first = text.find_first_not_of(kBlank);
    if (first == std::string_view::npos) return {};
    return text.substr(first, text.find_last_not_of(kBlank) - first + 1);
}

std::string lowerCase(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
        return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    });
    return lower;
}

std::vector<CfgSection> readCfgSections(std::string_view text, const std::string& file) {
    std::vector<CfgSection> sections;
    int lineNumber = 0;
    while (!text.empty()) {
        const auto end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        ++lineNumber;
        const SourceLocation where{file, lineNumber};

        line = trimmed(line.substr(0, line.find('#')));
        if (line.empty()) continue;
        if (line.front() == '[' && line.back() == ']') {
            // Not trimmed inside the brackets: OMPL.app would not recognise `[ problem ]`.
            const std::string section = lowerCase(line);
            if (!contains(kKnownSections, section)) {
                throw JobError(where, "unknown section " + std::string(line) +
                                          "; known sections: " + joinedList(kKnownSections));
            }
            sections.push_back(CfgSection{section.substr(1, section.size() - 2), where, {}});
            continue;
        }
        const auto equals = line.find('=');
        if (equals == std::string_view::npos) {
            throw JobError(where, "'" + std::string(line) +
                                      "' is neither a [section] line nor a 'key = value' line");
        }
        const std::string_view key = trimmed(line.substr(0, equals));
        if (key.empty()) throw JobError(where, "'" + std::string(line) + "' has no key before '='");
        if (sections.empty()) {
            throw JobError(where, "'" + std::string(key) +
                                      "' comes before any section; put it under " +
                                      std::string(kKeySections));
        }
        sections.back().settings.push_back(
            Setting{std::string(key), std::string(trimmed(line.substr(equals + 1))), where});
    }
    return sections;
}

}  // namespace bench_mpi::config
