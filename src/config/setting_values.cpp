#include "setting_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace bench_mpi::config {

std::string quotedSetting(const Setting& setting) {
    std::string value;
    for (const char c : setting.value) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            value += c;
            continue;
        }
        char escaped[5];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        value += escaped;
    }
    return setting.key + " = '" + value + "'";
}

bool valueStartsWith(const Setting& setting, std::string_view prefix) {
    return std::string_view(setting.value).substr(0, prefix.size()) == prefix;
}

std::optional<double> numberText(std::string_view text) {
    // from_chars ignores the locale; it rejects a leading '+', which stod accepts.
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value)) {
        return std::nullopt;
    }
    return value + 0.0;  // -0 is 0: no negative zero reaches a sign test or a log
}

std::optional<std::int64_t> integerText(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    const auto digits = text.substr(!text.empty() && text.front() == '-' ? 1 : 0);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos)
        return std::nullopt;
    std::int64_t value = 0;
    if (std::from_chars(text.data(), text.data() + text.size(), value).ec != std::errc())
        return std::nullopt;
    return value;
}

double numberValue(const Setting& setting) {
    const std::optional<double> value = numberText(setting.value);
    if (!value) throw JobError(setting.where, quotedSetting(setting) + " is not a number");
    return *value;
}

double positiveNumber(const Setting& setting) {
    const double value = numberValue(setting);
    if (!(value > 0))
        throw JobError(setting.where, quotedSetting(setting) + " must be greater than 0");
    return value;
}

double nonNegativeNumber(const Setting& setting) {
    const double value = numberValue(setting);
    if (value < 0) throw JobError(setting.where, quotedSetting(setting) + " must be 0 or more");
    return value;
}

double numberWithin(const Setting& setting, double low, LowEnd lowEnd, double high,
                    std::string_view unit) {
    const double value = numberValue(setting);
    const bool aboveLow = lowEnd == LowEnd::Included ? value >= low : value > low;
    if (!aboveLow || value > high) {
        std::ostringstream range;
        range.precision(15);
        range << (lowEnd == LowEnd::Included ? " must be from " : " must be greater than ") << low
              << (lowEnd == LowEnd::Included ? " to " : " and at most ") << high << ' ' << unit;
        throw JobError(setting.where, quotedSetting(setting) + range.str());
    }
    return value;
}

std::optional<std::uint64_t> decimalDigits(const Setting& setting) {
    const std::string& text = setting.value;
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return {};
    std::uint64_t value = 0;
    if (std::from_chars(text.data(), text.data() + text.size(), value).ec != std::errc()) return {};
    return value;
}

std::filesystem::path pathValue(const Setting& setting, const std::filesystem::path& folder) {
    if (setting.value.empty()) {
        throw JobError(setting.where, setting.key +
                                          " is empty; give a path (a relative one is taken from "
                                          "the job file's folder)");
    }
    const std::filesystem::path path(setting.value);
    return path.is_absolute() ? path : (folder / path).lexically_normal();
}

}  // namespace bench_mpi::config
