#include "setting_list.hpp"

#include <algorithm>

#include "cfg_text.hpp"

namespace bench_mpi::config {

bool contains(const KeyList& keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

const Setting* findSetting(const std::vector<Setting>& settings, std::string_view key) {
    const auto it = std::find_if(settings.begin(), settings.end(),
                                 [&](const Setting& s) { return s.key == key; });
    return it == settings.end() ? nullptr : &*it;
}

void throwRepeated(const Setting& earlier, const Setting& again, std::string_view scope) {
    throw JobError(again.where, again.key + " is already set at line " +
                                    std::to_string(earlier.where.line) + " " + std::string(scope) +
                                    "; each key may be given only once");
}

void addOnce(std::vector<Setting>& settings, Setting setting, std::string_view scope) {
    if (const Setting* earlier = findSetting(settings, setting.key))
        throwRepeated(*earlier, setting, scope);
    settings.push_back(std::move(setting));
}

std::vector<Setting> overlay(const std::vector<Setting>& base, const std::vector<Setting>& top) {
    std::vector<Setting> merged;
    for (const Setting& s : base) {
        const Setting* replacement = findSetting(top, s.key);
        merged.push_back(replacement ? *replacement : s);
    }
    for (const Setting& s : top) {
        if (!findSetting(base, s.key)) merged.push_back(s);
    }
    return merged;
}

void rejectMiscasedKey(const Setting& setting, const KeyList& declared) {
    const std::string lower = lowerCase(setting.key);
    for (const std::string_view key : declared) {
        if (key != setting.key && lowerCase(key) == lower) {
            throw JobError(setting.where, setting.key +
                                              ": keys are case-sensitive: did you mean '" +
                                              std::string(key) + "'?");
        }
    }
}

}  // namespace bench_mpi::config
