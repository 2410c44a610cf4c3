#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench_mpi/run.hpp"

namespace bench_mpi {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// OMPL logs an error when the seed changes after the first RNG exists; in a process that
// runs several tasks that is expected, and every RNG created afterwards follows the new seed.
void seedOmplRandomness(std::uint32_t seed) {
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(level);
}

// Resident set size of this process, the measure OMPL's Benchmark uses.
std::size_t residentMemoryBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

std::string toText(bool value) { return std::to_string(static_cast<int>(value)); }

// Samples a planner's progress properties every `interval` while it solves, as OMPL's
// Benchmark does: the first sample after one interval, none after solve returns.
class ProgressCollector {
  public:
    ProgressCollector(const ompl::base::Planner::PlannerProgressProperties& properties,
                      const RunRequest& request, RunRecord& record)
        : properties_(properties),
          interval_(request.progressInterval),
          onSample_(request.onProgressSample),
          record_(record) {
        if (properties_.empty()) return;
        record_.progressNames.push_back("time REAL");
        for (const auto& [name, value] : properties_) record_.progressNames.push_back(name);
        std::sort(record_.progressNames.begin(), record_.progressNames.end());
        thread_ = std::thread([this] { collect(); });
    }

    ~ProgressCollector() { stop(); }

    void stop() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            solved_ = true;
        }
        wake_.notify_all();
        if (thread_.joinable()) thread_.join();
    }

  private:
    void collect() {
        const auto start = Clock::now();
        const auto period = std::chrono::duration<double>(interval_);
        std::unique_lock<std::mutex> lock(mutex_);
        while (!wake_.wait_for(lock, period, [this] { return solved_; })) {
            PropertyMap sample{{"time REAL", formatReal(secondsSince(start))}};
            for (const auto& [name, value] : properties_) sample[name] = value();
            std::vector<std::string> row;
            for (const auto& name : record_.progressNames) row.push_back(sample[name]);
            if (onSample_) onSample_(record_.progressNames, row);
            record_.progress.push_back(std::move(row));
        }
    }

    const ompl::base::Planner::PlannerProgressProperties& properties_;
    const double interval_;
    const std::function<void(const std::vector<std::string>&, const std::vector<std::string>&)>&
        onSample_;
    RunRecord& record_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool solved_ = false;
    std::thread thread_;
};

// Stops the planner at the time limit (checked on every call, so a planner that polls stops
// within one iteration of it) or when the process has grown by the memory limit (checked
// every 0.1 s from a thread, as reading /proc on every call would slow planners down).
ompl::base::PlannerTerminationCondition limits(double timeLimit, double memoryLimitMb) {
    const std::size_t memoryCap =
        residentMemoryBytes() + static_cast<std::size_t>(memoryLimitMb * 1024 * 1024);
    return ompl::base::plannerOrTerminationCondition(
        ompl::base::timedPlannerTerminationCondition(timeLimit),
        ompl::base::PlannerTerminationCondition(
            [memoryCap] { return residentMemoryBytes() >= memoryCap; }, 0.1));
}

// The solution properties of spec section 3.4: no smoothness, no strict check and no
// simplification for control paths, whatever `simplify` says; the length is a duration.
void recordControlSolution(const ompl::base::ProblemDefinitionPtr& pdef, PropertyMap& properties) {
    const auto& path = static_cast<const ompl::control::PathControl&>(*pdef->getSolutionPath());
    properties["approximate solution BOOLEAN"] = toText(pdef->hasApproximateSolution());
    properties["solution difference REAL"] = formatReal(pdef->getSolutionDifference());
    properties["solution length REAL"] = formatReal(path.length());
    properties["solution clearance REAL"] = formatReal(path.asGeometric().clearance());
    properties["solution segments INTEGER"] = std::to_string(path.getControlCount());
    properties["correct solution BOOLEAN"] = toText(path.check());
}

// The solution properties of spec section 3.3, simplifying the path in place as OMPL does.
void recordSolution(const ompl::base::SpaceInformationPtr& si,
                    const ompl::base::ProblemDefinitionPtr& pdef, bool simplify,
                    PropertyMap& properties) {
    auto& path = static_cast<ompl::geometric::PathGeometric&>(*pdef->getSolutionPath());
    const auto& space = si->getStateSpace();
    const unsigned factor = space->getValidSegmentCountFactor();
    auto strictCheck = [&] {
        space->setValidSegmentCountFactor(factor * 4);
        const bool correct = path.check();
        space->setValidSegmentCountFactor(factor);
        return correct;
    };
    auto recordPath = [&](const std::string& prefix) {
        properties[prefix + "solution length REAL"] = formatReal(path.length());
        properties[prefix + "solution smoothness REAL"] = formatReal(path.smoothness());
        properties[prefix + "solution clearance REAL"] = formatReal(path.clearance());
        properties[prefix + "solution segments INTEGER"] = std::to_string(path.getStateCount() - 1);
    };
    properties["approximate solution BOOLEAN"] = toText(pdef->hasApproximateSolution());
    properties["solution difference REAL"] = formatReal(pdef->getSolutionDifference());
    recordPath("");
    properties["correct solution BOOLEAN"] = toText(path.check());
    properties["correct solution strict BOOLEAN"] = toText(strictCheck());
    if (!simplify) return;
    // A fresh simplifier, created after the run's seed, so simplification is reproducible.
    ompl::geometric::PathSimplifier simplifier(si, pdef->getGoal());
    const auto start = Clock::now();
    simplifier.simplifyMax(path);
    properties["simplification time REAL"] = formatReal(secondsSince(start));
    recordPath("simplified ");
    properties["simplified correct solution BOOLEAN"] = toText(path.check());
    properties["simplified correct solution strict BOOLEAN"] = toText(strictCheck());
}

// The solution as OMPL.app's save_paths writes it: interpolated, printAsMatrix.
void recordPath(const ompl::base::SpaceInformationPtr& si,
                const ompl::base::ProblemDefinitionPtr& pdef, SavePaths savePaths,
                RunRecord& record) {
    if (savePaths == SavePaths::None || !pdef->hasSolution()) return;
    if (savePaths == SavePaths::Best && !pdef->hasExactSolution()) return;
    std::ostringstream text;
    if (auto* controlPath =
            dynamic_cast<ompl::control::PathControl*>(pdef->getSolutionPath().get())) {
        // OMPL 1.5.2's PathControl::cost is not implemented (it returns the identity cost), so
        // the best control path is the shortest in time: its length, the sum of its durations.
        record.pathCost = controlPath->length();
        controlPath->interpolate();
        controlPath->printAsMatrix(text);
        record.pathText = text.str();
        return;
    }
    auto& path = static_cast<ompl::geometric::PathGeometric&>(*pdef->getSolutionPath());
    // OMPL.app dereferences a missing objective here; path length is what users mean.
    auto objective = pdef->getOptimizationObjective();
    if (!objective) objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
    const double cost = path.cost(objective).value();
    const bool higherIsBetter =
        objective->isCostBetterThan(ompl::base::Cost(1.0), ompl::base::Cost(0.0));
    record.pathCost = higherIsBetter ? -cost : cost;
    path.interpolate();
    path.printAsMatrix(text);
    record.pathText = text.str();
}

}  // namespace

RunRecord runPlanner(Problem& problem, const PlannerRegistry& registry, const PlannerSpec& spec,
                     const RunRequest& request) {
    seedOmplRandomness(request.seed);
    RunRecord record;
    record.taskId = request.taskId;
    PropertyMap& properties = record.properties;
    properties["task id INTEGER"] = std::to_string(request.taskId);
    properties["run seed INTEGER"] = std::to_string(request.seed);

    const auto& si = problem.spaceInformation();
    const auto pdef = problem.prepare(spec.context);
    const auto planner = makePlanner(registry, spec, si);
    planner->setProblemDefinition(pdef);
    si->getMotionValidator()->resetMotionCounter();

    auto status = ompl::base::PlannerStatus::UNKNOWN;
    auto termination = Termination::Completed;
    auto start = Clock::now();
    try {
        planner->setup();
        start = Clock::now();  // OMPL times solve() only
        ProgressCollector progress(planner->getPlannerProgressProperties(), request, record);
        status = planner->solve(limits(request.timeLimit, request.memoryLimit));
        progress.stop();
    } catch (const std::bad_alloc&) {
        status = ompl::base::PlannerStatus::CRASH;
        termination = Termination::MemoryLimit;
        OMPL_ERROR("planner %s ran out of memory", planner->getName().c_str());
    } catch (const std::exception& e) {
        status = ompl::base::PlannerStatus::CRASH;
        termination = Termination::Exception;
        OMPL_ERROR("planner %s threw: %s", planner->getName().c_str(), e.what());
    }
    properties["termination ENUM"] = std::to_string(static_cast<int>(termination));
    properties["time REAL"] = formatReal(secondsSince(start));
    properties["memory REAL"] = formatReal(residentMemoryBytes() / (1024.0 * 1024.0));
    properties["status ENUM"] =
        std::to_string(static_cast<ompl::base::PlannerStatus::StatusType>(status));
    properties["solved BOOLEAN"] = toText(pdef->hasExactSolution());
    properties["valid segment fraction REAL"] =
        formatReal(si->getMotionValidator()->getValidMotionFraction());
    if (request.onSolved) request.onSolved(properties);

    if (pdef->hasSolution()) {
        if (problem.isControl())
            recordControlSolution(pdef, properties);
        else
            recordSolution(si, pdef, request.simplify, properties);
    }

    ompl::base::PlannerData data(si);
    planner->getPlannerData(data);
    properties["graph states INTEGER"] = std::to_string(data.numVertices());
    properties["graph motions INTEGER"] = std::to_string(data.numEdges());
    for (const auto& [name, value] : data.properties) properties[name] = value;

    recordPath(si, pdef, request.savePaths, record);
    return record;
}

ExperimentSetupRecord describeExperiment(Problem& problem, const PlannerRegistry& registry,
                                         std::uint32_t experimentIndex) {
    ExperimentSetupRecord setup;
    setup.experiment = experimentIndex;
    const auto& si = problem.spaceInformation();
    std::ostringstream plannerProperties;
    for (const PlannerSpec& spec : problem.spec().planners) {
        const auto pdef = problem.prepare(spec.context);
        const auto planner = makePlanner(registry, spec, si);
        planner->setProblemDefinition(pdef);
        try {
            planner->setup();
        } catch (const std::exception& e) {
            throw JobError(spec.where, "planner '" + spec.shortName +
                                           "' cannot be set up for this problem: " + e.what());
        }
        PlannerRecord record;
        // After setup: BIT* renames itself kBITstar there, and OMPL logs that name.
        record.name = (problem.isControl() ? "control_" : "geometric_") + planner->getName();
        std::map<std::string, std::string> common;
        planner->params().getParams(common);
        si->params().getParams(common);
        record.commonProperties.insert(common.begin(), common.end());
        setup.planners.push_back(std::move(record));
        planner->printProperties(plannerProperties);
    }
    setup.setupText = problem.describe(problem.prepare(problem.spec().problem.context)) +
                      "\nProperties of benchmarked planners:\n" + plannerProperties.str();
    return setup;
}

}  // namespace bench_mpi
