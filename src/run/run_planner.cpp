#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <locale>
#include <mutex>
#include <set>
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

namespace bench_mpi::run {
namespace {

using Clock = std::chrono::steady_clock;

// records.hpp's names for OMPL's status codes, which the sandbox and the farm store without
// OMPL.
using OmplStatus = ompl::base::PlannerStatus;
static_assert(static_cast<int>(PlannerStatusCode::Unknown) == OmplStatus::UNKNOWN);
static_assert(static_cast<int>(PlannerStatusCode::InvalidStart) == OmplStatus::INVALID_START);
static_assert(static_cast<int>(PlannerStatusCode::InvalidGoal) == OmplStatus::INVALID_GOAL);
static_assert(static_cast<int>(PlannerStatusCode::UnrecognizedGoalType) ==
              OmplStatus::UNRECOGNIZED_GOAL_TYPE);
static_assert(static_cast<int>(PlannerStatusCode::Timeout) == OmplStatus::TIMEOUT);
static_assert(static_cast<int>(PlannerStatusCode::ApproximateSolution) ==
              OmplStatus::APPROXIMATE_SOLUTION);
static_assert(static_cast<int>(PlannerStatusCode::ExactSolution) == OmplStatus::EXACT_SOLUTION);
static_assert(static_cast<int>(PlannerStatusCode::Crash) == OmplStatus::CRASH);
static_assert(static_cast<int>(PlannerStatusCode::Abort) == OmplStatus::ABORT);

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

// Stops the planner at the time limit or once the process has grown by the memory limit, from
// the planner's own calls: the clock on every call, the resident set at most every 0.1 s
// (reading /proc on every call would slow planners down). No thread of its own: starting one in
// each run's fresh process costs more than the planner's run, for short runs.
constexpr auto kMemoryLookInterval = std::chrono::milliseconds(100);

ompl::base::PlannerTerminationCondition terminationAt(Clock::time_point end,
                                                      std::uint64_t memoryCap) {
    struct Limits {
        Clock::time_point end;
        std::uint64_t memoryCap;
        std::atomic<Clock::rep> nextMemoryLook;
        std::atomic<bool> memoryExceeded{false};
    };
    auto watched = std::make_shared<Limits>();
    watched->end = end;
    watched->memoryCap = memoryCap;
    watched->nextMemoryLook = (Clock::now() + kMemoryLookInterval).time_since_epoch().count();
    return ompl::base::PlannerTerminationCondition([watched] {
        const auto now = Clock::now();
        if (now >= watched->end || watched->memoryExceeded.load(std::memory_order_relaxed))
            return true;
        Clock::rep next = watched->nextMemoryLook.load(std::memory_order_relaxed);
        const Clock::rep time = now.time_since_epoch().count();
        // One of the planner's threads looks, the others go on.
        if (time < next || !watched->nextMemoryLook.compare_exchange_strong(
                               next, (now + kMemoryLookInterval).time_since_epoch().count()))
            return false;
        if (residentBytes(getpid()) < watched->memoryCap) return false;
        watched->memoryExceeded = true;
        return true;
    });
}

// How solve() ended, and how long it took (OMPL times solve() only, not setup()).
struct SolveOutcome {
    ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
    Termination termination = Termination::Completed;
    double seconds = 0;
};

// The start states' validity, checked before the clock starts, as every planner checks it first:
// in a run's fresh process the first checks also pay for touching the collision code and models
// for the first time, which would otherwise count in the planner's `time`.
void checkStartsUntimed(const ompl::base::Planner& planner) {
    const auto& problem = planner.getProblemDefinition();
    for (unsigned i = 0; i < problem->getStartStateCount(); ++i)
        planner.getSpaceInformation()->isValid(problem->getStartState(i));
}

// Sets the planner up and solves under the request's limits, sampling progress meanwhile. A
// planner that throws ends as a crash: "memory limit" for std::bad_alloc, else "exception".
SolveOutcome solve(ompl::base::Planner& planner, const RunRequest& request, RunRecord& record) {
    SolveOutcome outcome;
    auto start = Clock::now();
    bool timed = false;
    try {
        planner.setup();
        ProgressCollector progress(planner.getPlannerProgressProperties(), request, record);
        const std::uint64_t memoryCap = residentBytes(getpid()) + request.limits.memoryBytes;
        checkStartsUntimed(planner);
        // Timed: solve() alone, from the instant its time limit counts from.
        start = Clock::now();
        const auto end = start + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(request.limits.timeSeconds));
        outcome.status = planner.solve(terminationAt(end, memoryCap));
        outcome.seconds = secondsSince(start);
        timed = true;
        progress.stop();
    } catch (const std::bad_alloc&) {
        outcome.status = ompl::base::PlannerStatus::CRASH;
        outcome.termination = Termination::MemoryLimit;
        OMPL_ERROR("planner %s ran out of memory", planner.getName().c_str());
    } catch (const std::exception& e) {
        outcome.status = ompl::base::PlannerStatus::CRASH;
        outcome.termination = Termination::Exception;
        OMPL_ERROR("planner %s threw: %s", planner.getName().c_str(), e.what());
    } catch (...) {  // `throw 42;`: the planner's act all the same
        outcome.status = ompl::base::PlannerStatus::CRASH;
        outcome.termination = Termination::Exception;
        OMPL_ERROR("planner %s threw something that is not a std::exception",
                   planner.getName().c_str());
    }
    if (!timed) outcome.seconds = secondsSince(start);  // a planner that threw
    return outcome;
}

// Whether OMPL may measure a path of these states: two or more, each of finite coordinates
// within the space's bounds. Interpolation, clearance, the collision checks of check() and
// simplification assume it (a NaN or 1e308 state makes them allocate without end or abort),
// and a planner may return any state at all. A path that is not is recorded as found, with
// `correct solution` 0 and nothing that would need those measures (docs/output.md).
bool isMeasurable(const ompl::base::SpaceInformationPtr& si,
                  const std::vector<ompl::base::State*>& states) {
    if (states.size() < 2) return false;
    std::vector<double> coordinates;
    for (const ompl::base::State* state : states) {
        si->getStateSpace()->copyToReals(coordinates, state);
        for (const double value : coordinates)
            if (!std::isfinite(value)) return false;
        if (!si->satisfiesBounds(state)) return false;
    }
    return true;
}

// The properties of a path OMPL may not measure (isMeasurable): its segments, and none of its
// checks passed. Not even its length: SO2's distance asserts its states are within bounds.
void recordUnmeasurable(std::size_t states, PropertyMap& properties) {
    properties["solution segments INTEGER"] = std::to_string(states > 0 ? states - 1 : 0);
    properties["correct solution BOOLEAN"] = "0";
}

// The solution properties OMPL records for a control path (docs/output.md): no smoothness, no
// strict check and no simplification, whatever `simplify` says; the length is a duration.
void recordControlSolution(const ompl::base::SpaceInformationPtr& si,
                           const ompl::base::ProblemDefinitionPtr& pdef, PropertyMap& properties) {
    auto& path = static_cast<ompl::control::PathControl&>(*pdef->getSolutionPath());
    properties["approximate solution BOOLEAN"] = toText(pdef->hasApproximateSolution());
    properties["solution difference REAL"] = formatReal(pdef->getSolutionDifference());
    if (!isMeasurable(si, path.getStates())) {
        recordUnmeasurable(path.getStateCount(), properties);
        return;
    }
    properties["solution length REAL"] = formatReal(path.length());
    properties["solution clearance REAL"] = formatReal(path.asGeometric().clearance());
    properties["solution segments INTEGER"] = std::to_string(path.getControlCount());
    properties["correct solution BOOLEAN"] = toText(path.check());
}

// The solution properties OMPL records for a geometric path (docs/output.md), simplifying the
// path in place as OMPL does.
// `measured` is called once the found path is measured, before simplification.
void recordSolution(const ompl::base::SpaceInformationPtr& si,
                    const ompl::base::ProblemDefinitionPtr& pdef, bool simplify,
                    PropertyMap& properties, const std::function<void()>& measured) {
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
    if (!isMeasurable(si, path.getStates())) {
        recordUnmeasurable(path.getStateCount(), properties);
        properties["correct solution strict BOOLEAN"] = "0";
        return;
    }
    recordPath("");
    properties["correct solution BOOLEAN"] = toText(path.check());
    properties["correct solution strict BOOLEAN"] = toText(strictCheck());
    if (!simplify) return;
    measured();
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
        if (!isMeasurable(si, controlPath->getStates())) return;
        // OMPL 1.5.2's PathControl::cost is not implemented (it returns the identity cost), so
        // the best control path is the shortest in time: its length, the sum of its durations.
        record.pathCost = controlPath->length();
        controlPath->interpolate();
        controlPath->printAsMatrix(text);
        record.pathText = text.str();
        return;
    }
    auto& path = static_cast<ompl::geometric::PathGeometric&>(*pdef->getSolutionPath());
    if (!isMeasurable(si, path.getStates())) return;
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

// The column a run property becomes (the words but the type, joined by '_'; docs/output.md),
// in lower case: SQLite's column names ignore ASCII case.
std::string columnKey(const std::string& name) {
    std::istringstream words(name);
    std::vector<std::string> parts;
    for (std::string word; words >> word;) parts.push_back(word);
    if (!parts.empty()) parts.pop_back();
    std::string key;
    for (const auto& part : parts) key += (key.empty() ? "" : "_") + part;
    for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return key;
}

std::string typeWord(const std::string& name) {
    const auto last = name.find_last_of(' ');
    return last == std::string::npos ? std::string() : name.substr(last + 1);
}

bool readsAsInteger(const std::string& text) {
    std::size_t digits = text.size() > 0 && (text[0] == '-' || text[0] == '+') ? 1 : 0;
    return digits < text.size() &&
           text.find_first_not_of("0123456789", digits) == std::string::npos;
}

bool readsAsReal(const std::string& text) {
    if (text.empty()) return false;
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double value;
    if (in >> value && in.peek() == std::char_traits<char>::eof()) return true;
    // OMPL formats non-finite values as inf, -inf, nan and -nan.
    return text == "inf" || text == "-inf" || text == "nan" || text == "-nan";
}

// Whether a value reads as what its type word says; types bench_mpi does not know pass.
bool readsAsItsType(const std::string& type, const std::string& value) {
    if (type == "REAL" || type == "DOUBLE") return readsAsReal(value);
    if (type == "INTEGER" || type == "BOOLEAN" || type == "ENUM") return readsAsInteger(value);
    return true;
}

// The names of the run properties bench_mpi itself records, from solve() to the database.
const std::vector<std::string>& measuredPropertyNames() {
    // Everything runPlanner, the sandbox and the recorder write, whatever the run did.
    static const std::vector<std::string> names = [] {
        std::vector<std::string> all = {"task id INTEGER",
                                        "run seed INTEGER",
                                        "termination ENUM",
                                        "termination signal INTEGER",
                                        "time REAL",
                                        "memory REAL",
                                        "cpu time REAL",
                                        "status ENUM",
                                        "solved BOOLEAN",
                                        "valid segment fraction REAL",
                                        "approximate solution BOOLEAN",
                                        "solution difference REAL",
                                        "correct solution BOOLEAN",
                                        "correct solution strict BOOLEAN",
                                        "simplification time REAL",
                                        "simplified correct solution BOOLEAN",
                                        "simplified correct solution strict BOOLEAN",
                                        "graph states INTEGER",
                                        "graph motions INTEGER",
                                        "worker rank INTEGER",
                                        "node id INTEGER"};
        for (const char* prefix : {"", "simplified "})
            for (const char* path : {"solution length REAL", "solution smoothness REAL",
                                     "solution clearance REAL", "solution segments INTEGER"})
                all.push_back(std::string(prefix) + path);
        return all;
    }();
    return names;
}

}  // namespace
}  // namespace bench_mpi::run

namespace bench_mpi {

void addPlannerProperties(const PropertyMap& plannerProperties, PropertyMap& properties,
                          std::string& notes) {
    std::set<std::string> taken;
    for (const auto& name : run::measuredPropertyNames()) taken.insert(run::columnKey(name));
    for (const auto& [name, value] : properties) taken.insert(run::columnKey(name));
    for (const auto& [name, value] : plannerProperties) {
        std::string stored = name;
        while (taken.count(run::columnKey(stored))) stored = "planner " + stored;
        if (stored != name)
            notes += "bench_mpi: the planner's property '" + name + "' is stored as '" + stored +
                     "': bench_mpi measures '" + name.substr(0, name.find_last_of(' ')) + "'\n";
        taken.insert(run::columnKey(stored));
        if (run::readsAsItsType(run::typeWord(name), value)) {
            properties[stored] = value;
            continue;
        }
        properties[stored] = "";  // stored as NULL
        notes += "bench_mpi: the planner's property '" + name + "' = '" + value +
                 "' is not of type " + run::typeWord(name) + "; stored as NULL\n";
    }
}

std::string procFileText(const std::string& path) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return {};
    std::string text;
    char buffer[4096];
    ssize_t got;
    while ((got = read(fd, buffer, sizeof buffer)) > 0)
        text.append(buffer, static_cast<std::size_t>(got));
    close(fd);
    return text;
}

std::uint64_t residentBytes(pid_t pid) {
    const std::string statm = procFileText("/proc/" + std::to_string(pid) + "/statm");
    unsigned long long pages = 0, resident = 0;
    if (std::sscanf(statm.c_str(), "%llu %llu", &pages, &resident) != 2) return 0;
    return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

namespace run {
namespace {

// The size of the planner's graph, and its own run properties (addPlannerProperties).
void recordPlannerData(const ompl::base::Planner& planner,
                       const ompl::base::SpaceInformationPtr& si, RunRecord& record) {
    ompl::base::PlannerData data(si);
    planner.getPlannerData(data);
    record.properties["graph states INTEGER"] = std::to_string(data.numVertices());
    record.properties["graph motions INTEGER"] = std::to_string(data.numEdges());
    std::string notes;
    addPlannerProperties(data.properties, record.properties, notes);
    if (!notes.empty()) record.consoleTail = notes;
}

}  // namespace
}  // namespace run

RunRecord runPlanner(Problem& problem, const PlannerRegistry& registry, const PlannerSpec& spec,
                     const RunRequest& request) {
    run::seedOmplRandomness(request.seed);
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

    const run::SolveOutcome solved = run::solve(*planner, request, record);
    problem.checkPathsWithMeshes();
    properties["termination ENUM"] = enumText(solved.termination);
    properties["time REAL"] = formatReal(solved.seconds);
    properties["memory REAL"] = formatReal(residentBytes(getpid()) / (1024.0 * 1024.0));
    properties["status ENUM"] = std::to_string(solved.status);
    properties["solved BOOLEAN"] = run::toText(pdef->hasExactSolution());
    properties["valid segment fraction REAL"] =
        formatReal(si->getMotionValidator()->getValidMotionFraction());
    const auto measured = [&] {
        if (request.onMeasured) request.onMeasured(properties);
    };
    measured();

    if (pdef->hasSolution()) {
        if (problem.isControl())
            run::recordControlSolution(si, pdef, properties);
        else
            run::recordSolution(si, pdef, request.simplify, properties, measured);
        measured();
    }

    run::recordPlannerData(*planner, si, record);
    measured();

    run::recordPath(si, pdef, request.savePaths, record);
    return record;
}

ExperimentSetupRecord describeExperiment(Problem& problem, const PlannerRegistry& registry,
                                         std::uint32_t experimentIndex) {
    ExperimentSetupRecord setup;
    setup.experiment = experimentIndex;
    const auto& si = problem.spaceInformation();
    std::ostringstream plannerProperties;
    for (const PlannerSpec& spec : problem.spec().planners) {
        if (problem.isRobot() && !registry.find(spec.shortName, PlannerKind::Geometric) &&
            registry.find(spec.shortName, PlannerKind::Control))
            throw JobError(spec.where,
                           "planner '" + spec.shortName +
                               "' is a control planner: it plans the controls of a kinodynamic "
                               "system (control =), and a robot problem is planned in its "
                               "group's joint space, by geometric planners (" +
                               std::to_string(registry.names(PlannerKind::Geometric).size()) +
                               " of them, bench_mpi --list-planners)");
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
