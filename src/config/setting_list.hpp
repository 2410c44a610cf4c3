#pragma once
// Lists of settings where each key appears once: a section's keys within one scope, a
// planner instance's parameters, a context.

#include <string>
#include <string_view>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

using KeyList = std::vector<std::string_view>;

bool contains(const KeyList& keys, std::string_view key);

const Setting* findSetting(const std::vector<Setting>& settings, std::string_view key);

// Appends `setting`; a key already in `settings` is an error naming the earlier line.
// `scope` ends the message: "in [problem]", "for this rrt instance".
void addOnce(std::vector<Setting>& settings, Setting setting, std::string_view scope);
[[noreturn]] void throwRepeated(const Setting& earlier, const Setting& again,
                                std::string_view scope);

// `base` with `top` on top: base's keys in their order (a key `top` also has takes top's
// setting), then top's other keys in their order.
std::vector<Setting> overlay(const std::vector<Setting>& base, const std::vector<Setting>& top);

// A key that is not declared but equals a declared one ignoring case is an error: keys are
// case-sensitive, and OMPL.app would silently treat it as a different key.
void rejectMiscasedKey(const Setting& setting, const KeyList& declared);

// "a, b, c": for messages listing keys or values.
template <class Words>
std::string joinedList(const Words& words) {
    std::string text;
    for (const auto& word : words) {
        text += text.empty() ? "" : ", ";
        text += word;
    }
    return text;
}

}  // namespace bench_mpi::config
