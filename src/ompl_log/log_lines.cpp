#include "log_lines.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "bench_mpi/ompl_log.hpp"

namespace bench_mpi::ompl_log {

namespace {

constexpr std::size_t blockSize = 1 << 20;

// As Python's strict UTF-8 decoder: no overlong forms, surrogates or code points past U+10FFFF.
bool isUtf8(std::string_view text) {
    std::size_t i = 0;
    // ASCII, eight bytes at a time: nearly every log is nothing else.
    for (std::uint64_t word; i + sizeof word <= text.size(); i += sizeof word) {
        std::memcpy(&word, text.data() + i, sizeof word);
        if (word & 0x8080808080808080u) break;
    }
    while (i < text.size()) {
        const auto lead = static_cast<unsigned char>(text[i]);
        if (lead < 0x80) {
            ++i;
            continue;
        }
        std::size_t length = 0;
        unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
        if (lead >= 0xC2 && lead <= 0xDF) {
            length = 2;
        } else if (lead >= 0xE0 && lead <= 0xEF) {
            length = 3;
            if (lead == 0xE0) low = 0xA0;
            if (lead == 0xED) high = 0x9F;
        } else if (lead >= 0xF0 && lead <= 0xF4) {
            length = 4;
            if (lead == 0xF0) low = 0x90;
            if (lead == 0xF4) high = 0x8F;
        } else {
            return false;
        }
        if (i + length > text.size()) return false;
        const auto second = static_cast<unsigned char>(text[i + 1]);
        if (second < low || second > high) return false;
        for (std::size_t k = 2; k < length; ++k)
            if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
        i += length;
    }
    return true;
}

}  // namespace

LogLines::LogLines(const std::filesystem::path& file)
    : file_(file), stream_(std::fopen(file.c_str(), "rb")), block_(blockSize) {
    if (!stream_) throw LogError(file.string() + ": cannot open the log: " + std::strerror(errno));
}

bool LogLines::fill() {
    position_ = 0;
    size_ = std::fread(block_.data(), 1, block_.size(), stream_.get());
    if (size_ == 0 && std::ferror(stream_.get()))
        throw LogError(file_.string() + ": cannot read the log: " + std::strerror(errno));
    return size_ > 0;
}

bool LogLines::next(std::string_view& line) {
    if (unread_) {
        unread_ = false;
        ++lineNumber_;
        line = current_;
        return true;
    }
    if (atEnd_) return false;
    line_.clear();
    current_ = {};
    for (bool ended = false; !ended;) {
        if (position_ == size_ && !fill()) break;
        if (afterCarriageReturn_) {
            afterCarriageReturn_ = false;
            if (block_[position_] == '\n') {
                ++position_;
                continue;
            }
        }
        const char* const start = block_.data() + position_;
        const char* const end = block_.data() + size_;
        const auto* stop = static_cast<const char*>(
            std::memchr(start, '\n', static_cast<std::size_t>(end - start)));
        if (!stop) stop = end;
        // A CR before the LF ends the line as well: a lone CR, or the CR of a CRLF.
        if (const void* carriageReturn =
                std::memchr(start, '\r', static_cast<std::size_t>(stop - start)))
            stop = static_cast<const char*>(carriageReturn);
        const auto length = static_cast<std::size_t>(stop - start);
        if (stop != end && *stop == '\n' && line_.empty()) {
            // The whole line, LF included, is in the block: no copy.
            current_ = std::string_view(start, length + 1);
            position_ += length + 1;
            break;
        }
        line_.append(start, length);
        position_ += length;
        if (stop != end) {
            afterCarriageReturn_ = *stop == '\r';
            ++position_;
            line_ += '\n';
            ended = true;
        }
    }
    ++lineNumber_;  // at the end: the number of the line that is missing
    if (current_.empty()) current_ = line_;
    if (current_.empty()) {
        atEnd_ = true;
        return false;
    }
    if (!isUtf8(current_))
        fail("the line is not UTF-8 text (ompl_benchmark_statistics cannot read it either)");
    line = current_;
    return true;
}

void LogLines::unread() {
    unread_ = true;
    --lineNumber_;
}

void LogLines::fail(const std::string& what) const {
    throw LogError(file_.string() + ":" + std::to_string(lineNumber_) + ": " + what);
}

}  // namespace bench_mpi::ompl_log
