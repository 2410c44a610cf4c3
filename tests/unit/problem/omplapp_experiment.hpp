#pragma once
// Test-only: an ExperimentSpec from the [problem] section of an OMPL.app .cfg, so that the
// problem tests need no config parser. Only the keys the shipped cfgs use are read; any other
// key becomes a context Setting, as the real parser makes it.

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "bench_mpi/config.hpp"

namespace bench_mpi::test {

inline std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

inline ExperimentSpec omplappExperiment(const std::filesystem::path& cfg) {
    std::map<std::string, std::pair<std::string, int>> keys;  // key -> (value, line)
    std::ifstream in(cfg);
    std::string text, section;
    for (int line = 1; std::getline(in, text); ++line) {
        text = trimmed(text.substr(0, text.find('#')));
        if (text.empty()) continue;
        if (text.front() == '[') {
            section = text.substr(1, text.size() - 2);
        } else if (section == "problem") {
            const auto equals = text.find('=');
            keys[trimmed(text.substr(0, equals))] = {trimmed(text.substr(equals + 1)), line};
        }
    }
    const auto where = [&](const std::string& key) {
        return SourceLocation{cfg.string(), keys.count(key) ? keys[key].second : 0};
    };
    const auto take = [&](const std::string& key) {
        const std::string value = keys.count(key) ? keys[key].first : "";
        keys.erase(key);
        return value;
    };
    const auto number = [&](const std::string& key, double fallback = 0) {
        const std::string value = take(key);
        return value.empty() ? fallback : std::stod(value);
    };
    const auto mesh = [&](const std::string& key) {
        MeshFile file;
        file.where = where(key);
        file.asWritten = take(key);
        file.path = cfg.parent_path() / file.asWritten;
        return file;
    };
    ExperimentSpec experiment;
    ProblemSpec& problem = experiment.problem;
    problem.name = take("name");
    problem.kind = keys.count("start.z") ? ProblemKind::SE3 : ProblemKind::SE2;
    problem.robot = mesh("robot");
    if (keys.count("world")) problem.world = mesh("world");
    for (auto [pose, prefix] : {std::pair{&problem.start, "start."}, {&problem.goal, "goal."}}) {
        const std::string p = prefix;
        pose->where = where(p + "x");
        pose->x = number(p + "x");
        pose->y = number(p + "y");
        pose->z = number(p + "z");
        pose->theta = number(p + "theta");
        pose->axisX = number(p + "axis.x");
        pose->axisY = number(p + "axis.y");
        pose->axisZ = number(p + "axis.z");
    }
    problem.threshold = number("threshold", 1e-6);
    if (keys.count("volume.min.x")) {
        Box box;
        box.where = where("volume.min.x");
        for (const char* axis : {"x", "y", "z"}) {
            if (problem.kind == ProblemKind::SE2 && std::string(axis) == "z") break;
            box.low.push_back(number(std::string("volume.min.") + axis));
            box.high.push_back(number(std::string("volume.max.") + axis));
        }
        problem.volume = box;
    }
    if (keys.count("objective")) {
        problem.objectiveAt = where("objective");
        if (take("objective").rfind("length", 0) == 0)
            problem.objective = ObjectiveKind::PathLength;
    }
    const std::string control = take("control");
    if (control == "kinematic_car") problem.control = ControlSystem::KinematicCar;
    if (control == "dynamic_car") problem.control = ControlSystem::DynamicCar;
    if (control == "blimp") problem.control = ControlSystem::Blimp;
    if (control == "quadrotor") problem.control = ControlSystem::Quadrotor;
    if (keys.count("objective.threshold"))
        problem.objectiveThreshold = number("objective.threshold");
    for (const auto& [key, value] : keys)
        problem.context.push_back({key, value.first, {cfg.string(), value.second}});
    experiment.where = {cfg.string(), 0};
    return experiment;
}

}  // namespace bench_mpi::test
