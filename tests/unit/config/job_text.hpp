#pragma once
// Shared by the config tests: jobs built around the lines a test is about, so that those lines
// have known line numbers, and a way to get the error a job gives.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "bench_mpi/config.hpp"

namespace bench_mpi::test {

inline const std::filesystem::path kJobFile = "/jobs/study/job.cfg";

// A valid SE2 experiment: [problem] lines 1-8, [benchmark] lines 9-12, [planner] lines 13-14.
inline const std::string kProblemKeys =
    "robot = robot.dae\n"
    "start.x = 1\n"
    "start.y = 2\n"
    "start.theta = 0\n"
    "goal.x = 3\n"
    "goal.y = 4\n"
    "goal.theta = 0.5\n";
inline const std::string kBenchmarkKeys =
    "time_limit = 2\n"
    "mem_limit = 100\n"
    "run_count = 3\n";
inline const std::string kProblem = "[problem]\n" + kProblemKeys;
inline const std::string kBenchmark = "[benchmark]\n" + kBenchmarkKeys;
inline const std::string kPlanner = "[planner]\nrrt =\n";
inline const std::string kValidJob = kProblem + kBenchmark + kPlanner;

// The 14 pose keys of a valid SE3 problem.
inline const std::string kSE3Pose =
    "start.x = 1\nstart.y = 2\nstart.z = 3\nstart.theta = 0.5\n"
    "start.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
    "goal.x = 4\ngoal.y = 5\ngoal.z = 6\ngoal.theta = 1.5\n"
    "goal.axis.x = 1\ngoal.axis.y = 0\ngoal.axis.z = 0\n";

// `lines`, then those lines of `defaults` whose key `lines` does not set and `omit` does not name.
inline std::string completed(const std::string& lines, const std::string& defaults,
                             const std::set<std::string>& omit) {
    auto keyOf = [](const std::string& line) { return line.substr(0, line.find_first_of(" =")); };
    std::set<std::string> given = omit;
    std::istringstream in(lines);
    for (std::string line; std::getline(in, line);) given.insert(keyOf(line));
    std::string text = lines;
    std::istringstream defaultLines(defaults);
    for (std::string line; std::getline(defaultLines, line);) {
        if (!given.count(keyOf(line))) text += line + "\n";
    }
    return text;
}

// A valid job whose [problem] (line 1) starts with `lines` (from line 2 on).
inline std::string problemJob(const std::string& lines, const std::set<std::string>& omit = {}) {
    return "[problem]\n" + completed(lines, kProblemKeys, omit) + kBenchmark + kPlanner;
}

// A valid job whose [benchmark] (line 9) starts with `lines` (from line 10 on).
inline std::string benchmarkJob(const std::string& lines, const std::set<std::string>& omit = {}) {
    return kProblem + "[benchmark]\n" + completed(lines, kBenchmarkKeys, omit) + kPlanner;
}

// A valid job whose [planner] section (line 13) holds `lines` (from line 14 on).
inline std::string plannerJob(const std::string& lines) {
    return kProblem + kBenchmark + "[planner]\n" + lines;
}

inline Job parse(const std::string& text) { return parseJob(text, kJobFile); }

// What the JobError thrown by parsing `text` says; a test failure when it parses.
inline std::string parseError(const std::string& text) {
    try {
        parseJob(text, kJobFile);
    } catch (const JobError& e) {
        return e.what();
    }
    ADD_FAILURE() << "parsed without error:\n" << text;
    return "";
}

inline ProblemSpec parseProblem(const std::string& lines) {
    return parse(problemJob(lines)).experiments.at(0).problem;
}
inline BenchmarkSpec parseBenchmark(const std::string& lines) {
    return parse(benchmarkJob(lines)).experiments.at(0).benchmark;
}
inline std::vector<PlannerSpec> parsePlanners(const std::string& lines) {
    return parse(plannerJob(lines)).experiments.at(0).planners;
}

}  // namespace bench_mpi::test
