#include "progress_line.hpp"

#include <cstdio>
#include <string>

namespace bench_mpi::cli {
namespace {

std::string duration(double seconds) {
    const auto s = static_cast<long long>(seconds + 0.5);
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, s / 60 % 60);
    else if (s >= 60)
        std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%llds", s);
    return text;
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool terminal, std::uint64_t total,
                           std::chrono::seconds batchInterval)
    : out_(out), terminal_(terminal), total_(total), batchInterval_(batchInterval) {}

void ProgressLine::runFinished(bool failed) {
    ++done_;
    if (failed) ++failed_;
    const auto now = std::chrono::steady_clock::now();
    const auto interval =
        terminal_ ? std::chrono::milliseconds(200)
                  : std::chrono::duration_cast<std::chrono::milliseconds>(batchInterval_);
    if (now - lastPrint_ >= interval) {
        lastPrint_ = now;
        print(false);
    }
}

void ProgressLine::finish() { print(true); }

void ProgressLine::print(bool final) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? done_ / elapsed : 0;
    char line[200];
    std::snprintf(line, sizeof line, "%llu/%llu runs (%.1f%%), %llu not solved, %.2f runs/s",
                  static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_),
                  total_ ? 100.0 * done_ / total_ : 100.0, static_cast<unsigned long long>(failed_),
                  rate);
    std::string text = line;
    if (final)
        text += ", " + duration(elapsed) + " in all";
    else if (rate > 0)
        text += ", about " + duration((total_ - done_) / rate) + " left";
    if (terminal_)
        out_ << "\r\033[K" << text << (final ? "\n" : "") << std::flush;
    else
        out_ << text << std::endl;
}

}  // namespace bench_mpi::cli
