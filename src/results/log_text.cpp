#include "log_text.hpp"

#include <algorithm>
#include <clocale>
#include <cstdlib>
#include <limits>

namespace bench_mpi::results {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Python's digitpart (digits, single '_' between two digits) at text[position], appended to
// `digits` without the '_'; returns how many characters it took.
std::size_t digitPart(std::string_view text, std::size_t position, std::string& digits) {
    const std::size_t start = position;
    while (position < text.size()) {
        if (isDigit(text[position])) {
            digits += text[position++];
        } else if (text[position] == '_' && position > start && position + 1 < text.size() &&
                   isDigit(text[position + 1])) {
            ++position;
        } else {
            break;
        }
    }
    return position - start;
}

bool equalsIgnoringCase(std::string_view text, std::string_view lowerCase) {
    if (text.size() != lowerCase.size()) return false;
    for (std::size_t i = 0; i < text.size(); ++i)
        if ((text[i] >= 'A' && text[i] <= 'Z' ? text[i] - 'A' + 'a' : text[i]) != lowerCase[i])
            return false;
    return true;
}

}  // namespace

bool isLogWhitespace(char c) {
    return c == ' ' || (c >= '\t' && c <= '\r') || (c >= '\x1c' && c <= '\x1f');
}

std::string_view stripped(std::string_view text) {
    while (!text.empty() && isLogWhitespace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isLogWhitespace(text.back())) text.remove_suffix(1);
    return text;
}

std::vector<std::string> logWords(std::string_view text) {
    std::vector<std::string_view> views;
    logWords(text, views);
    return std::vector<std::string>(views.begin(), views.end());
}

void logWords(std::string_view text, std::vector<std::string_view>& words) {
    words.clear();
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i < text.size() && !isLogWhitespace(text[i])) continue;
        if (i > start) words.push_back(text.substr(start, i - start));
        start = i + 1;
    }
}

void splitFields(std::string_view text, std::string_view separator,
                 std::vector<std::string_view>& parts) {
    // memchr for the separator's first character, then a compare of the rest where it is.
    parts.clear();
    const char first = separator[0];
    const std::string_view rest = separator.substr(1);
    std::size_t start = 0, from = 0;
    while (true) {
        const std::size_t at = text.find(first, from);
        if (at == std::string_view::npos || at + separator.size() > text.size()) break;
        if (text.compare(at + 1, rest.size(), rest) == 0) {
            parts.push_back(text.substr(start, at - start));
            start = from = at + separator.size();
        } else {
            from = at + 1;
        }
    }
    parts.push_back(text.substr(start));
}

std::optional<std::int64_t> pythonInt(std::string_view text) {
    text = stripped(text);
    std::size_t position = 0;
    const bool negative = !text.empty() && text[0] == '-';
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) ++position;
    std::string digits;
    if (digitPart(text, position, digits) != text.size() - position || digits.empty())
        return std::nullopt;
    // Accumulated negatively, so that the smallest int64 fits.
    std::int64_t value = 0;
    for (char digit : digits) {
        const int d = digit - '0';
        if (value < (std::numeric_limits<std::int64_t>::min() + d) / 10) return std::nullopt;
        value = value * 10 - d;
    }
    if (negative) return value;
    if (value == std::numeric_limits<std::int64_t>::min()) return std::nullopt;
    return -value;
}

std::optional<double> pythonFloat(std::string_view text) {
    text = stripped(text);
    std::string number;
    std::size_t position = 0;
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) number += text[position++];
    const auto word = text.substr(position);
    const double sign = number == "-" ? -1.0 : 1.0;
    if (equalsIgnoringCase(word, "inf") || equalsIgnoringCase(word, "infinity"))
        return sign * std::numeric_limits<double>::infinity();
    if (equalsIgnoringCase(word, "nan")) return std::numeric_limits<double>::quiet_NaN();

    std::size_t digits = digitPart(text, position, number);
    position += digits;
    if (position < text.size() && text[position] == '.') {
        number += text[position++];
        const auto fraction = digitPart(text, position, number);
        position += fraction;
        digits += fraction;
    }
    if (digits == 0) return std::nullopt;
    if (position < text.size() && (text[position] == 'e' || text[position] == 'E')) {
        number += text[position++];
        if (position < text.size() && (text[position] == '-' || text[position] == '+'))
            number += text[position++];
        const auto exponent = digitPart(text, position, number);
        if (exponent == 0) return std::nullopt;
        position += exponent;
    }
    if (position != text.size()) return std::nullopt;
    // The grammar is checked, so strtod reads all of it; in the C locale whatever the
    // program's, and out-of-range values become infinity or zero as Python makes them.
    static const locale_t cLocale = newlocale(LC_ALL_MASK, "C", locale_t{});
    return strtod_l(number.c_str(), nullptr, cLocale);
}

}  // namespace bench_mpi::results
