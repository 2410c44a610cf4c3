#include "sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "cfg_text.hpp"
#include "setting_values.hpp"

namespace bench_mpi::config {
namespace {

constexpr std::string_view kOpening = "sweep(";
constexpr std::string_view kForms =
    " (write a list sweep(a, b, c) or a range sweep(START .. END step STEP))";

[[noreturn]] void throwMalformed(const Setting& setting, const std::string& what) {
    throw JobError(setting.where, quotedSetting(setting) + ": " + what);
}

// The `..` of a range: one that is not a folder of a path ("../a.dae", "a/..").
std::string::size_type rangeDots(std::string_view text) {
    for (auto at = text.find(".."); at != std::string_view::npos; at = text.find("..", at + 2)) {
        const bool inPath =
            (at > 0 && text[at - 1] == '/') || (at + 2 < text.size() && text[at + 2] == '/');
        if (!inPath) return at;
    }
    return std::string_view::npos;
}

// The decimals a number (as numberText accepts it) states: "0.05" 2, "5e-3" 3, "2.5e1" 0. At
// most 400: past a double's 324, more would add only zeros.
int decimalsOf(std::string_view number) {
    constexpr long kMost = 400;
    const auto exponentAt = number.find_first_of("eE");
    long exponent = 0;
    if (exponentAt != std::string_view::npos) {
        std::string_view text = number.substr(exponentAt + 1);
        if (!text.empty() && text.front() == '+') text.remove_prefix(1);
        // An exponent past a long's range (the mantissa is then 0) states as many as it can.
        if (std::from_chars(text.data(), text.data() + text.size(), exponent).ec != std::errc())
            exponent = text.front() == '-' ? -kMost : kMost;
    }
    const std::string_view mantissa = number.substr(0, exponentAt);
    const auto point = mantissa.find('.');
    const long fraction =
        point == std::string_view::npos ? 0 : static_cast<long>(mantissa.size() - point - 1);
    const long decimals = exponent >= 0 ? fraction - std::min(exponent, kMost)
                                        : fraction + std::min(-exponent, kMost);
    return static_cast<int>(std::clamp(decimals, 0L, kMost));
}

std::string withDecimals(double value, int decimals) {
    const int length = std::snprintf(nullptr, 0, "%.*f", decimals, value);
    std::string text(static_cast<std::size_t>(length) + 1, '\0');
    std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
    text.pop_back();
    if (text.find('.') != std::string::npos) {
        text.erase(text.find_last_not_of('0') + 1);
        if (text.back() == '.') text.pop_back();
    }
    // A value a rounding error put just below 0 is 0, not "-0".
    return text == "-0" ? "0" : text;
}

}  // namespace

bool isSweep(const Setting& setting) { return valueStartsWith(setting, kOpening); }

std::optional<Sweep> Sweep::of(const Setting& setting, std::optional<std::string> key) {
    if (!isSweep(setting)) return std::nullopt;
    Sweep sweep(setting, key ? std::move(*key) : setting.key);
    if (setting.value.back() != ')' || setting.value.size() == kOpening.size())
        throwMalformed(setting,
                       "sweep( is not closed by a ')' ending the value" + std::string(kForms));
    const std::string_view inside =
        trimmed(std::string_view(setting.value)
                    .substr(kOpening.size(), setting.value.size() - kOpening.size() - 1));
    if (inside.empty()) throwMalformed(setting, "the sweep is empty" + std::string(kForms));
    std::vector<std::string> items;
    for (std::string_view rest = inside;;) {
        const auto comma = rest.find(',');
        items.emplace_back(trimmed(rest.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    if (items.size() == 1 && rangeDots(items.front()) != std::string::npos)
        sweep.readRange(items.front());
    else
        sweep.readList(items);
    return sweep;
}

void Sweep::readList(const std::vector<std::string>& items) {
    std::set<std::string_view> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].empty()) {
            throwMalformed(setting_, "item " + std::to_string(i + 1) + " of the sweep is empty" +
                                         std::string(kForms));
        }
        if (!seen.insert(items[i]).second)
            throwMalformed(setting_, "'" + items[i] + "' is listed twice; each value once");
    }
    items_ = items;
    size_ = items.size();
}

void Sweep::readRange(const std::string& range) {
    const auto dots = rangeDots(range);
    const std::string startText(trimmed(std::string_view(range).substr(0, dots)));
    std::string_view rest = std::string_view(range).substr(dots + 2);
    const auto stepAt = rest.find("step");
    const std::string endText(trimmed(rest.substr(0, stepAt)));
    const std::optional<std::string> stepText =
        stepAt == std::string_view::npos
            ? std::nullopt
            : std::optional<std::string>(trimmed(rest.substr(stepAt + 4)));

    auto number = [&](const std::string& text, const char* what) {
        const std::optional<double> value = numberText(text);
        if (!value) {
            throwMalformed(setting_, std::string("the range's ") + what + " '" + text +
                                         "' is not a number" + std::string(kForms));
        }
        return *value;
    };
    start_ = number(startText, "start");
    const double end = number(endText, "end");
    decimals_ = std::max(decimalsOf(startText), decimalsOf(endText));
    if (stepText) {
        step_ = number(*stepText, "step");
        decimals_ = std::max(decimals_, decimalsOf(*stepText));
    } else if (integerText(startText) && integerText(endText)) {
        step_ = 1;
    } else {
        throwMalformed(setting_,
                       "a range without a step needs whole-number ends (its step is then 1); "
                       "give the step: sweep(START .. END step STEP)");
    }
    if (step_ == 0) throwMalformed(setting_, "the step of a range must not be 0");
    if (end != start_ && (end > start_) != (step_ > 0)) {
        throwMalformed(setting_, "the step " + withDecimals(step_, decimals_) +
                                     " leads away from " + endText +
                                     "; give a step with the sign of END - START");
    }
    const double steps = end == start_ ? 0 : (end - start_) / step_;
    const double whole = std::round(steps);
    if (std::abs(steps - whole) > 1e-9 * std::max(1.0, steps)) {
        throwMalformed(setting_,
                       "the step " + withDecimals(step_, decimals_) + " does not reach the end " +
                           endText + "; the nearest values are " +
                           withDecimals(start_ + std::floor(steps) * step_, decimals_) + " and " +
                           withDecimals(start_ + std::ceil(steps) * step_, decimals_));
    }
    // 2^64 as a double: a count from it on does not fit.
    size_ = whole >= 18446744073709551616.0 ? UINT64_MAX
                                            : saturatingSum(static_cast<std::uint64_t>(whole), 1);
}

std::vector<std::string> Sweep::values() const {
    if (!items_.empty()) return items_;
    std::vector<std::string> values;
    values.reserve(size_);
    for (std::uint64_t i = 0; i < size_; ++i)
        values.push_back(withDecimals(start_ + static_cast<double>(i) * step_, decimals_));
    return values;
}

std::vector<std::vector<SweptValue>> sweepCombinations(const std::vector<Sweep>& sweeps) {
    std::vector<std::vector<SweptValue>> combinations{{}};
    for (const Sweep& sweep : sweeps) {
        std::vector<std::vector<SweptValue>> longer;
        const std::vector<std::string> values = sweep.values();
        for (const auto& combination : combinations) {
            for (const std::string& value : values) {
                longer.push_back(combination);
                longer.back().push_back(SweptValue{sweep.key(), value, sweep.setting().where});
            }
        }
        combinations = std::move(longer);
    }
    return combinations;
}

std::uint64_t saturatingProduct(std::uint64_t a, std::uint64_t b) {
    std::uint64_t product = 0;
    return __builtin_mul_overflow(a, b, &product) ? UINT64_MAX : product;
}

std::uint64_t saturatingSum(std::uint64_t a, std::uint64_t b) {
    std::uint64_t sum = 0;
    return __builtin_add_overflow(a, b, &sum) ? UINT64_MAX : sum;
}

std::uint64_t combinationCount(const std::vector<Sweep>& sweeps) {
    std::uint64_t count = 1;
    for (const Sweep& sweep : sweeps) count = saturatingProduct(count, sweep.size());
    return count;
}

}  // namespace bench_mpi::config
