#pragma once
// What Study::open reads once (the small tables and the columns), shared by the scans over runs.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "../results/sqlite_statement.hpp"
#include "bench_mpi/study.hpp"

namespace bench_mpi {

namespace detail {

struct StudyData {
    struct Close {
        void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
    };

    std::filesystem::path file;
    std::unique_ptr<sqlite3, Close> db;
    // Declared after db: ended before the connection closes.
    std::optional<detail::ReadTransaction> snapshot;

    std::vector<Experiment> experiments;
    std::vector<Attribute> experimentParameters;
    std::vector<Planner> planners;
    std::vector<Attribute> runAttributes;
    std::vector<Attribute> progressAttributes;
    std::vector<Node> nodes;
    std::vector<std::pair<std::string, std::string>> jobValues;

    std::unordered_map<std::int64_t, std::size_t> experimentIndex;  // experiments.id -> index
    std::unordered_map<std::int64_t, std::size_t> plannerIndex;     // plannerConfigs.id -> index

    // How runs ended: labels, and the columns they are read from.
    std::vector<std::string> endings;
    const Attribute* termination = nullptr;   // runs.termination, if there is one
    const Attribute* status = nullptr;        // runs.status, if there is one
    std::size_t completedEnding = 0;          // index of "completed" in endings
    std::size_t crashEnding = 0;              // index of "crash" in endings
    std::size_t missingEnding = 0;            // index of "missing" in endings
    std::optional<std::int64_t> crashStatus;  // the status value labelled Crash

    sqlite3* connection() const { return db.get(); }
    const Attribute* runAttribute(const std::string& column) const;
    // The index into `endings` of a run with these termination and status values (as read).
    std::size_t endingOf(sqlite3_value* terminationValue, sqlite3_value* statusValue) const;
};

}  // namespace detail
}  // namespace bench_mpi
