// importLog: an OMPL log read line by line as readBenchmarkLog() of
// ompl_benchmark_statistics 1.5.2 reads it (spec 1.2-1.7), quirks included: optional lines that
// are put back when their words do not match, the experiment name and hostname as the last
// word of their lines, settings texts with their line breaks, run values split on "; " and the
// last piece dropped, '' / nan / inf as NULL, progress line j attached to run j of its planner
// block, the '.' after a progress section taken unchecked, everything after the announced
// planners ignored. Intended differences: identifiers are quoted, one transaction per log, a
// malformed log fails with its file and line (where the script raises, loops forever at the end
// of the file, or accepts a log cut short in its last progress section), counts must not be
// negative, an experiment property "id" is refused, and MoveIt's preamble is recognised by
// itself.

#include <sqlite3.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "bench_mpi/ompl_log.hpp"
#include "insert_thread.hpp"
#include "log_grammar.hpp"
#include "log_lines.hpp"
#include "results/log_text.hpp"
#include "results/property_column.hpp"
#include "results/run_rows.hpp"
#include "results/schema.hpp"
#include "results/store_access.hpp"

namespace bench_mpi::ompl_log {
namespace {

// The script's line[:-1] for a line it knows to end in a line break (the last may not).
std::string_view withoutLineBreak(std::string_view text) {
    if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
    return text;
}

// A line as a message quotes it.
std::string shown(std::string_view text) {
    text = withoutLineBreak(text);
    constexpr std::size_t longest = 80;
    return text.size() > longest ? std::string(text.substr(0, longest)) + "..." : std::string(text);
}

bool startsWith(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

// What a message calls a line of the planner block `of` names, or of its progress.
std::string shownOf(const LogLine& expected, const std::string& of) {
    return std::string(expected.shown) + of;
}

// Runs, or progress lines, the reader hands the insert thread at once: handing over costs a
// wake-up of the other thread, which must be rare next to the rows' work.
constexpr std::size_t rowsPerPost = 256;

// Rows read but not yet inserted: their values, prepared, with their texts copied out of the
// lines they were read from.
struct ValueBatch {
    std::string text;                         // the Text values' texts, one after the other
    std::vector<results::BoundValue> values;  // a Text value's text is set by seal()
    std::vector<std::size_t> textEnds;        // per Text value, where its text ends in `text`
    std::size_t rows = 0;

    bool empty() const { return rows == 0; }
    void add(const results::BoundValue& value) {
        values.push_back(value);
        if (value.kind != results::BoundValue::Kind::Text) return;
        text.append(value.text);
        textEnds.push_back(text.size());
    }
    // Points the Text values into `text`: once, when the batch no longer changes.
    void seal() {
        std::size_t begin = 0, next = 0;
        for (auto& value : values) {
            if (value.kind != results::BoundValue::Kind::Text) continue;
            const std::size_t end = textEnds[next++];
            value.text = std::string_view(text).substr(begin, end - begin);
            begin = end;
        }
    }
};

class LogImport {
  public:
    LogImport(results::StoreTables& tables, LogLines& lines) : tables_(tables), lines_(lines) {}

    ImportedLog read() {
        ExperimentRow preamble;  // the fields as the script computes them
        preamble.runCount = -1;  // without the line
        readExperimentHeader(preamble);
        readSetup(preamble);
        if (auto runCount = optionalWords(line::runCount,
                                          std::string(line::runCount.shown) + " or the total time"))
            preamble.runCount = integer((*runCount)[0], "the run count");
        preamble.totalTime = real(requiredWords(line::totalTime)[0], "the total time");
        readEnums();
        ImportedLog imported;
        imported.experimentName = preamble.name;
        imported.experimentId = insertExperiment(preamble);

        const auto planners = count(requiredWords(line::plannerCount)[0], "planners");
        for (std::int64_t planner = 1; planner <= planners; ++planner)
            imported.runs += readPlannerBlock(imported.experimentId, planner, planners);
        inserts_.idle();  // every row is in before the caller commits
        return imported;
    }

  private:
    // The line, or a failure saying what the end of the log lacks.
    std::string_view requiredLine(const std::string& what) {
        std::string_view line;
        if (!lines_.next(line)) lines_.fail("the log ends where it should have " + what);
        return line;
    }

    // readLogValue() of the script: the words of the next line if those at the expected
    // positions are the expected words (checked in order); else the line is put back. A line
    // too short for a position fails, as the script fails (IndexError).
    // `what` names the line and what else may stand there.
    std::optional<std::vector<std::string_view>> optionalWords(const LogLine& expected,
                                                               const std::string& what) {
        const auto text = requiredLine(what);
        results::logWords(text, words_);
        const auto size = static_cast<int>(words_.size());
        for (const auto& [index, word] : expected) {
            const int position = index < 0 ? size + index : index;
            if (position < 0 || position >= size)
                lines_.fail("expected " + what + ", found '" + shown(text) + "'");
            if (words_[static_cast<std::size_t>(position)] != word) {
                lines_.unread();
                return std::nullopt;
            }
        }
        return words_;
    }

    std::vector<std::string_view> requiredWords(const LogLine& expected) {
        const std::string what(expected.shown);
        auto words = optionalWords(expected, what);
        if (!words) {
            std::string_view text;
            lines_.next(text);  // the line put back, to name it
            lines_.fail("expected " + what + ", found '" + shown(text) + "'");
        }
        return *words;
    }

    // The first word of a line that starts with a count ("3 runs"), as int() reads it.
    std::int64_t countLine(const std::string& what) {
        const auto line = requiredLine(what);
        results::logWords(line, words_);
        if (words_.empty()) lines_.fail("expected " + what + ", found an empty line");
        return count(words_[0], what);
    }

    std::int64_t integer(std::string_view word, const std::string& what) {
        const auto value = results::pythonInt(word);
        if (!value) lines_.fail(what + " '" + std::string(word) + "' is not an integer");
        return *value;
    }

    std::int64_t count(std::string_view word, const std::string& what) {
        const auto value = integer(word, "the number of " + what);
        if (value < 0)
            lines_.fail("the number of " + what + " is " + std::to_string(value) +
                        "; a count cannot be negative");
        return value;
    }

    double real(std::string_view word, const std::string& what) {
        const auto value = results::pythonFloat(word);
        if (!value) lines_.fail(what + " '" + std::string(word) + "' is not a number");
        return *value;
    }

    // A <<<| ... |>>> block: everything between the line starting with "<<<|" and the first
    // line starting with "|>>>", line breaks included.
    std::string blockText(std::size_t openedAt) {
        std::string text;
        for (;;) {
            std::string_view next;
            if (!lines_.next(next))
                lines_.fail("no line starting with '" + std::string(line::blockEnd) +
                            "' closes the block opened at line " + std::to_string(openedAt));
            if (startsWith(next, line::blockEnd)) return text;
            text += next;
        }
    }

    void readExperimentHeader(ExperimentRow& preamble) {
        // "OMPL version 1.5.2": the first word and the last; Debian's 1.5.2 writes no version,
        // so its logs read as "OMPL version". Without the line, "OMPL 0.0.0" (for Planner Arena).
        if (auto words =
                optionalWords(line::version, std::string(line::version.shown) + " or 'Experiment'"))
            preamble.version = std::string(words->front()) + " " + std::string(words->back());
        else
            preamble.version = "OMPL 0.0.0";
        preamble.name = requiredWords(line::experiment).back();  // the last word

        if (auto words = optionalWords(line::experimentProperties,
                                       std::string(line::experimentProperties.shown) + " or " +
                                           std::string(line::host.shown))) {
            const auto properties = count((*words)[0], "experiment properties");
            for (std::int64_t i = 0; i < properties; ++i)
                addExperimentProperty(requiredLine("experiment property " + std::to_string(i + 1) +
                                                   " of " + std::to_string(properties)));
        }

        preamble.hostname = requiredWords(line::host).back();
        const std::string dateShown(line::date.shown);
        const auto started = requiredLine(dateShown);
        if (!startsWith(started, line::datePrefix))
            lines_.fail("expected " + dateShown + ", found '" + shown(started) + "'");
        results::logWords(started, words_);
        for (std::size_t i = 2; i < words_.size(); ++i)
            preamble.date += (i > 2 ? " " : "") + std::string(words_[i]);
    }

    void addExperimentProperty(std::string_view line) {
        ExperimentProperty property;
        try {
            property = experimentProperty(line);
        } catch (const std::invalid_argument& error) {
            lines_.fail(error.what());
        }
        const auto key = results::columnKey(property.name);
        if (key == "id") lines_.fail("an experiment property cannot be named id");
        // The script's INSERT names a fixed column twice, and SQLite keeps the first.
        const auto& fixed = results::experimentValueColumns();
        if (std::find(fixed.begin(), fixed.end(), key) != fixed.end()) return;
        const auto [spelling, isNew] = experimentPropertyKeys_.emplace(key, property.name);
        if (!isNew && spelling->second != property.name)
            lines_.fail("experiment properties " + spelling->second + " and " + property.name +
                        " name the same column");
        // A repeated name: the last value and type count, as in the script's dict.
        experimentProperties_[property.name] = std::move(property);
    }

    // OMPL's setup block, CPU block, seed and limits; or MoveIt's goal name and time limit.
    void readSetup(ExperimentRow& preamble) {
        const std::string opening =
            "'" + std::string(line::blockStart) + "' opening the setup block";
        const auto text = requiredLine(opening);
        if (!startsWith(text, line::blockStart)) {
            results::logWords(text, words_);
            if (words_.empty() || words_[0] != line::goal.expected[0].word)
                lines_.fail("expected " + opening + " (or " + std::string(line::goal.shown) +
                            "), found '" + shown(text) + "'");
            lines_.unread();
            preamble.setup = requiredWords(line::goal).back();
            preamble.seed = "0";
            preamble.timeLimit = timeLimit();
            return;  // MoveIt records no CPU and no memory limit: NULL and 0, as the script
        }
        preamble.setup = blockText(lines_.lineNumber());
        std::string_view cpuLine;
        if (lines_.next(cpuLine)) {
            if (startsWith(cpuLine, line::blockStart))
                preamble.cpuInfo = blockText(lines_.lineNumber());
            else
                lines_.unread();
        }
        preamble.seed = requiredWords(line::seed).front();
        preamble.timeLimit = timeLimit();
        preamble.memoryLimit = real(requiredWords(line::memoryLimit)[0], "the memory limit");
    }

    double timeLimit() { return real(requiredWords(line::timeLimit)[0], "the time limit"); }

    // Each enum's rows are inserted only if the database has no enum of that name yet.
    void readEnums() {
        const auto words =
            optionalWords(line::enumCount, std::string(line::enumCount.shown) + " or " +
                                               std::string(line::plannerCount.shown));
        if (!words) return;
        const auto enums = count((*words)[0], "enum types");
        for (std::int64_t i = 0; i < enums; ++i) {
            results::splitFields(
                withoutLineBreak(requiredLine("enum line " + std::to_string(i + 1))),
                line::enumSeparator, fields_);
            tables().addEnum(std::string(fields_[0]),
                             std::vector<std::string>(fields_.begin() + 1, fields_.end()));
        }
    }

    // The row, with the experiment properties, inserted as the live store inserts one.
    std::int64_t insertExperiment(ExperimentRow& preamble) {
        for (auto& entry : experimentProperties_) preamble.properties.push_back(entry.second);
        return tables().insertExperiment(preamble);
    }

    // Property lines "<name words> <TYPE>": the words joined by single spaces.
    results::PropertyList readProperties(results::PropertyList properties, std::int64_t count,
                                         const std::string& what) {
        for (std::int64_t i = 0; i < count; ++i) {
            const auto line =
                requiredLine(what + " " + std::to_string(i + 1) + " of " + std::to_string(count));
            results::logWords(line, words_);
            std::string name;
            for (const auto word : words_) name += (name.empty() ? "" : " ") + std::string(word);
            try {
                properties.add(name);
            } catch (const std::invalid_argument& error) {
                lines_.fail(error.what());
            }
        }
        return properties;
    }

    // One planner block; returns its number of runs.
    std::uint64_t readPlannerBlock(std::int64_t experimentId, std::int64_t planner,
                                   std::int64_t planners) {
        const std::string name(withoutLineBreak(requiredLine(
            "the name of planner " + std::to_string(planner) + " of " + std::to_string(planners))));
        const auto of = " of planner " + name;
        const auto plannerId = tables().findOrAddPlannerConfig(name, readCommonProperties(of));
        const auto runProperties =
            readProperties(results::PropertyList::forRuns(),
                           countLine(shownOf(line::runProperties, of)), "run property");
        const auto runs = countLine(shownOf(line::runs, of));
        const auto firstRunId = readRuns(experimentId, plannerId, runProperties, runs, of);
        readPlannerEnd(experimentId, plannerId, name, firstRunId, runs);
        return static_cast<std::uint64_t>(runs);
    }

    // The settings text: each common property line, line break included, then ';'.
    std::string readCommonProperties(const std::string& of) {
        const auto commonProperties = countLine(shownOf(line::commonProperties, of));
        std::string settings;
        for (std::int64_t i = 0; i < commonProperties; ++i) {
            settings += requiredLine("common property " + std::to_string(i + 1) + of);
            settings += ';';
        }
        return settings;
    }

    // The block's run lines; returns the runs.id of the first (0 if there is none).
    std::int64_t readRuns(std::int64_t experimentId, std::int64_t plannerId,
                          const results::PropertyList& properties, std::int64_t runs,
                          const std::string& of) {
        // The inserts run on inserts_'s thread, which may still hold these when a bad line
        // ends the import.
        const auto runRows =
            std::make_shared<results::RunRows>(tables(), experimentId, plannerId, properties);
        // Runs inserted one after another in one transaction get consecutive ids
        // (AUTOINCREMENT): run j of the block is firstRunId + j.
        const auto firstRunId = std::make_shared<std::int64_t>(0);
        ValueBatch batch;
        const auto postBatch = [&] {
            if (batch.empty()) return;
            inserts_.post(
                [runRows, firstRunId, batch = std::make_shared<ValueBatch>(std::move(batch))] {
                    batch->seal();
                    const auto id = runRows->insert(batch->rows, batch->values.data());
                    if (*firstRunId == 0) *firstRunId = id;
                });
            batch = ValueBatch();
        };
        for (std::int64_t run = 0; run < runs; ++run) {
            std::string_view text;  // (not requiredLine: no message to build for every run)
            if (!lines_.next(text))
                lines_.fail("the log ends where it should have run " + std::to_string(run + 1) +
                            " of " + std::to_string(runs) + of);
            results::splitFields(text, line::runValueEnd, fields_);
            fields_.pop_back();
            if (fields_.size() != properties.size())
                lines_.fail("run " + std::to_string(run + 1) + of + " has " +
                            std::to_string(fields_.size()) + " values for its " +
                            std::to_string(properties.size()) +
                            " properties (each value ends with '" + std::string(line::runValueEnd) +
                            "')");
            for (std::size_t i = 0; i < fields_.size(); ++i)
                batch.add(runRows->prepare(i, fields_[i], rewritten_));
            if (++batch.rows == rowsPerPost) postBatch();
        }
        postBatch();
        inserts_.idle();  // for firstRunId
        return *firstRunId;
    }

    // The '.' that ends the block, or the block's progress section and then the '.'.
    void readPlannerEnd(std::int64_t experimentId, std::int64_t plannerId, const std::string& name,
                        std::int64_t firstRunId, std::int64_t runs) {
        const auto ending = "'" + std::string(line::plannerEnd) + "' ending planner " + name;
        const auto end = results::stripped(requiredLine(ending));
        if (end == line::plannerEnd) return;
        const auto of = " of planner " + name;
        results::logWords(end, words_);
        if (words_.empty())
            lines_.fail("expected " + ending + " or its " +
                        std::string(line::progressProperties.shown) + ", found an empty line");
        const auto progressProperties =
            readProperties(results::PropertyList::forProgress(),
                           count(words_[0], "progress properties" + of), "progress property");
        readProgress(experimentId, plannerId, progressProperties, firstRunId, runs, of);
        requiredLine(ending);  // unchecked, as the script takes it
    }

    void readProgress(std::int64_t experimentId, std::int64_t plannerId,
                      const results::PropertyList& properties, std::int64_t firstRunId,
                      std::int64_t runs, const std::string& of) {
        const auto lines = countLine(std::string(line::runs.shown) + " of the progress" + of);
        const auto samples =
            std::make_shared<results::ProgressRows>(tables(), experimentId, plannerId, properties);
        // Lines read but not yet posted: their values, and each line's run id and samples.
        ValueBatch batch;
        std::vector<std::pair<std::int64_t, std::size_t>> batchLines;
        const auto postBatch = [&] {
            if (batchLines.empty()) return;
            inserts_.post([samples, batch = std::make_shared<ValueBatch>(std::move(batch)),
                           lines = std::move(batchLines), width = properties.size()] {
                batch->seal();
                std::size_t first = 0;
                for (const auto& [runId, count] : lines) {
                    samples->insert(runId, count, batch->values.data() + first);
                    first += count * width;
                }
            });
            batch = ValueBatch();
            batchLines.clear();
        };
        for (std::int64_t line = 0; line < lines; ++line) {
            std::string_view text;
            if (!lines_.next(text))
                lines_.fail("the log ends where it should have progress line " +
                            std::to_string(line + 1) + " of " + std::to_string(lines) + of);
            results::splitFields(text, line::progressSampleEnd, samples_);
            samples_.pop_back();
            // The script looks run j up only for a line with samples.
            if (!samples_.empty() && line >= runs)
                lines_.fail("progress line " + std::to_string(line + 1) + of +
                            " has no run: the planner has " + std::to_string(runs) + " runs");
            for (const auto sample : samples_) {
                results::splitFields(sample, line::progressValueEnd, fields_);
                fields_.pop_back();
                if (fields_.size() != properties.size())
                    lines_.fail("a progress sample" + of + " has " +
                                std::to_string(fields_.size()) + " values for its " +
                                std::to_string(properties.size()) +
                                " progress properties (each value ends with '" +
                                std::string(line::progressValueEnd) + "')");
                for (std::size_t i = 0; i < fields_.size(); ++i)
                    batch.add(samples->prepare(i, fields_[i], rewritten_));
            }
            batchLines.emplace_back(firstRunId + line, samples_.size());
            if (++batch.rows == rowsPerPost) postBatch();
        }
        postBatch();
    }

    // The store, once every insert posted has run: the reader's own use of the connection.
    results::StoreTables& tables() {
        inserts_.idle();
        return tables_;
    }

    results::StoreTables& tables_;
    LogLines& lines_;
    // By column name as the log spells it.
    std::map<std::string, ExperimentProperty> experimentProperties_;
    std::map<std::string, std::string> experimentPropertyKeys_;  // columnKey -> spelling
    // Reused for every line, so that reading allocates nothing per line.
    std::vector<std::string_view> words_, fields_, samples_;
    std::string rewritten_;  // a value that must change, until ValueBatch::add copies it
    InsertThread inserts_;   // last: it stops first, before what its inserts use
};

}  // namespace

namespace {

// Off while a log is imported: every row it inserts refers to a row it has just inserted or
// found, so the foreign keys hold by construction, and checking them costs a lookup per row.
// (SQLite ignores the pragma inside a transaction, hence outside it.)
class ForeignKeysOff {
  public:
    explicit ForeignKeysOff(sqlite3* db) : db_(db) {
        sqlite::execute(db, "PRAGMA foreign_keys=OFF");
    }
    ForeignKeysOff(const ForeignKeysOff&) = delete;
    ForeignKeysOff& operator=(const ForeignKeysOff&) = delete;
    ~ForeignKeysOff() { sqlite3_exec(db_, "PRAGMA foreign_keys=ON", nullptr, nullptr, nullptr); }

  private:
    sqlite3* db_;
};

}  // namespace

}  // namespace bench_mpi::ompl_log

namespace bench_mpi {

ImportedLog importLog(ResultStore& store, const std::filesystem::path& log) {
    using namespace ompl_log;
    LogLines lines(log);
    results::StoreTables& tables = results::StoreAccess::tables(store);
    const ForeignKeysOff foreignKeysOff(tables.db());
    return results::addInBulk(tables, [&] { return LogImport(tables, lines).read(); });
}

}  // namespace bench_mpi
