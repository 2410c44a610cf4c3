#include "log_text.hpp"

namespace bench_mpi::detail {

namespace {

bool isLineBreak(char c) { return c == '\n' || c == '\r'; }

// The reader's NULL rule, for runs and progress alike.
bool readsAsNull(const std::string& value) {
    return value.empty() || value == "nan" || value == "inf";
}

}  // namespace

bool isLogWhitespace(char c) {
    return c == ' ' || (c >= '\t' && c <= '\r') || (c >= '\x1c' && c <= '\x1f');
}

std::vector<std::string> logWords(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    for (char c : text) {
        if (!isLogWhitespace(c)) {
            word += c;
        } else if (!word.empty()) {
            words.push_back(std::move(word));
            word.clear();
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    return words;
}

std::optional<std::string> storedRunValue(const std::string& value) {
    if (readsAsNull(value)) return std::nullopt;
    std::string text = oneLineField(value);
    for (std::size_t i = 0; i + 1 < text.size(); ++i)
        if (text[i] == ';' && text[i + 1] == ' ') text[i] = ',';
    return text;
}

std::optional<std::string> storedProgressValue(const std::string& value) {
    if (readsAsNull(value)) return std::nullopt;
    std::string text = value;
    for (char& c : text)
        if (c == ',' || c == ';' || isLineBreak(c)) c = ' ';
    return text;
}

std::string oneWordField(const std::string& text, const std::string& placeholder) {
    std::string word;
    for (const auto& part : logWords(text)) word += (word.empty() ? "" : "_") + part;
    return word.empty() ? placeholder : word;
}

std::string oneLineField(const std::string& text) {
    std::string line = text;
    for (char& c : line)
        if (isLineBreak(c)) c = ' ';
    return line;
}

std::string dateField(const std::string& text) {
    std::string date;
    for (const auto& word : logWords(text)) date += (date.empty() ? "" : " ") + word;
    return date;
}

std::string blockField(const std::string& text) {
    std::string block;
    bool lineStart = true;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\r') {
            if (i + 1 < text.size() && text[i + 1] == '\n') continue;
            c = '\n';
        }
        if (lineStart && text.compare(i, 4, "|>>>") == 0) block += ' ';
        block += c;
        lineStart = c == '\n';
    }
    if (!block.empty() && block.back() != '\n') block += '\n';
    return block;
}

}  // namespace bench_mpi::detail
