#pragma once
// What Study::open reads once (the small tables and the columns), shared by the scans over runs.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_mpi/sqlite.hpp"
#include "bench_mpi/study.hpp"

namespace bench_mpi {

namespace study {

struct StudyData {
    std::filesystem::path file;
    std::optional<sqlite::Database> db;
    // Declared after db: ended before the connection closes.
    std::optional<sqlite::ReadTransaction> snapshot;

    std::vector<Experiment> experiments;
    std::vector<Attribute> experimentParameters;
    std::vector<Planner> planners;
    std::vector<Attribute> runAttributes;
    std::vector<Attribute> progressAttributes;
    std::vector<Node> nodes;
    std::vector<std::pair<std::string, std::string>> jobValues;
    bool hasConsole = false;  // bench_console, the console tails of abnormal runs

    std::unordered_map<std::int64_t, std::size_t> experimentIndex;  // experiments.id -> index
    std::unordered_map<std::int64_t, std::size_t> plannerIndex;     // plannerConfigs.id -> index

    // How runs ended: labels, and the columns they are read from.
    std::vector<std::string> endings;
    const Attribute* termination = nullptr;   // runs.termination, if there is one
    const Attribute* status = nullptr;        // runs.status, if there is one
    std::size_t completedEnding = 0;          // index of "completed" in endings
    std::size_t crashEnding = 0;              // index of "crash" in endings
    std::size_t unrecordedEnding = 0;         // index of "not recorded" in endings
    std::optional<std::int64_t> crashStatus;  // the status value labelled Crash

    sqlite3* connection() const { return db->handle(); }
    const Attribute* runAttribute(const std::string& column) const;
    // The index into `endings` of a run with these termination and status values (as read).
    std::size_t endingOf(sqlite3_value* terminationValue, sqlite3_value* statusValue) const;
};

// Experiment::baseName of a row whose parameters are read (sweeps.cpp).
std::string sweepBaseName(const Experiment& experiment, const std::vector<Attribute>& parameters);
// A Planner of that plannerConfigs.name, without configurations: its display name and the
// values of a planner sweep's name (sweeps.cpp).
Planner plannerOfName(const std::string& name);

}  // namespace study
}  // namespace bench_mpi
