#pragma once
// A log file line by line, as ompl_benchmark_statistics reads it with Python's readline() in
// text mode: LF, CRLF and a lone CR each end a line and read as '\n'. The file is read in
// blocks, so memory does not grow with its size. Every line is checked to be UTF-8, as Python
// decodes it.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bench_mpi::ompl_log {

class LogLines {
  public:
    // Throws LogError if the file cannot be opened.
    explicit LogLines(const std::filesystem::path& file);

    // The next line, with its '\n' if it has one (the last line may not), valid until the
    // next call; false at the end of the file.
    bool next(std::string_view& line);
    // The next call of next() returns the line last returned again (one line only).
    void unread();

    // The number of the line last returned, from 1; after the end, of the line after the last.
    std::size_t lineNumber() const { return lineNumber_; }

    // Throws LogError("<file>:<line>: <what>") for the line last returned.
    [[noreturn]] void fail(const std::string& what) const;

  private:
    bool fill();  // reads the next block; false at the end of the file

    struct CloseFile {
        void operator()(std::FILE* file) const { std::fclose(file); }
    };
    std::filesystem::path file_;
    std::unique_ptr<std::FILE, CloseFile> stream_;
    std::vector<char> block_;
    std::size_t position_ = 0, size_ = 0;  // the unread part of block_
    bool afterCarriageReturn_ = false;     // a '\n' just after it belongs to the same break
    std::string line_;                     // a line that spans two blocks or ends in CR, as read
    std::string_view current_;             // the line last returned: in block_ or line_
    bool unread_ = false;
    bool atEnd_ = false;
    std::size_t lineNumber_ = 0;
};

}  // namespace bench_mpi::ompl_log
