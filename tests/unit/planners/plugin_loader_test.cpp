// Plugins: the worked example of jobs/plugin, the fault-injection planners (loaded, never run
// here), and the libraries the loader must refuse.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <ompl/config.h>

#include "bench_mpi/planners.hpp"
#include "bench_mpi/problem.hpp"
#include "bench_mpi/run.hpp"
#include "easy_problems.hpp"

namespace bench_mpi {
namespace {

// What loadPlugin throws; a test failure when it does not.
std::string loadError(PlannerRegistry& registry, const std::filesystem::path& library) {
    try {
        loadPlugin(registry, library);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    ADD_FAILURE() << library << " loaded without error";
    return "";
}

// The names `registry` holds beyond the built-in ones.
std::set<std::string> addedNames(const PlannerRegistry& registry) {
    const std::vector<std::string> builtin =
        PlannerRegistry::builtin().names(PlannerKind::Geometric);
    std::set<std::string> added;
    for (const std::string& name : registry.names(PlannerKind::Geometric)) {
        if (std::find(builtin.begin(), builtin.end(), name) == builtin.end()) added.insert(name);
    }
    return added;
}

RunRecord runOnce(const ExperimentSpec& experiment, const PlannerRegistry& registry,
                  const PlannerSpec& planner) {
    Problem problem(experiment);
    RunRequest request;
    request.limits = test::easyRunLimits(5);
    request.seed = 3;
    return runPlanner(problem, registry, planner, request);
}

TEST(ExamplePlugin, RegistersStraightLine) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    EXPECT_EQ(addedNames(registry), (std::set<std::string>{"straightline"}));
    EXPECT_EQ(registry.find("straightline", PlannerKind::Geometric)->className,
              "straight_line::StraightLinePlanner");
}

TEST(ExamplePlugin, TakesTheStraightMotionWhenItIsFree) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easySE2Experiment(dir, "straightline");
    const RunRecord run = runOnce(experiment, registry, experiment.planners[0]);
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
    EXPECT_EQ(run.properties.at("graph states INTEGER"), "2");
    EXPECT_NEAR(std::stod(run.properties.at("solution length REAL")), 10.0, 1e-9);
}

// jobs/plugin_example.cfg's maze2d: a baffle blocks the straight motion.
TEST(ExamplePlugin, FallsBackToRrtConnectWhenTheStraightMotionIsBlocked) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    const Job job = parseJobFile(test::sourceDir() / "jobs" / "plugin_example.cfg");
    const ExperimentSpec& maze = job.experiments.at(0);
    ASSERT_EQ(maze.problem.name, "maze2d");
    const auto straightLine =
        std::find_if(maze.planners.begin(), maze.planners.end(),
                     [](const PlannerSpec& p) { return p.shortName == "straightline" && !p.name; });
    ASSERT_NE(straightLine, maze.planners.end());
    const RunRecord run = runOnce(maze, registry, *straightLine);
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.properties.at("correct solution BOOLEAN"), "1");
    EXPECT_GT(std::stoi(run.properties.at("graph states INTEGER")), 2);
}

TEST(ExamplePlugin, DeclaresItsParameters) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    const test::ScratchDir dir;
    ExperimentSpec experiment = test::easySE2Experiment(dir, "straightline");
    PlannerSpec& spec = experiment.planners[0];
    spec.params.push_back({"try_direct", "0", {"job.cfg", 3}});
    spec.params.push_back({"range", "2.5", {"job.cfg", 4}});
    Problem problem(experiment);
    const auto planner = makePlanner(registry, spec, problem.spaceInformation());
    EXPECT_EQ(planner->params()["try_direct"].getValue(), "0");
    EXPECT_EQ(planner->params()["range"].getValue(), "2.5");
    // Without the straight attempt it is RRTConnect, which builds more than the two ends.
    const RunRecord run = runOnce(experiment, registry, spec);
    EXPECT_EQ(run.properties.at("solved BOOLEAN"), "1");
    EXPECT_GT(std::stoi(run.properties.at("graph states INTEGER")), 2);
}

TEST(MakePlanner, UnknownPlannerSaysHowToLoadAPlugin) {
    const test::ScratchDir dir;
    const ExperimentSpec experiment = test::easySE2Experiment(dir, "straightline");
    Problem problem(experiment);
    try {
        makePlanner(PlannerRegistry::builtin(), experiment.planners[0], problem.spaceInformation());
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("easy.cfg:1: unknown planner 'straightline' (a "
                                              "plugin's planners need `plugin = LIB.so` in "
                                              "[benchmark] or --plugin LIB.so); known geometric "
                                              "planners: ",
                                              0),
                  0u)
            << e.what();
    }
}

TEST(FaultPlugin, RegistersOnePlannerPerMisbehaviour) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_FAULT_PLUGIN);
    EXPECT_EQ(addedNames(registry), (std::set<std::string>{"segfault",
                                                           "abort",
                                                           "throws",
                                                           "terminate",
                                                           "exit0",
                                                           "exit3",
                                                           "spin",
                                                           "spinblocksigterm",
                                                           "membomb",
                                                           "threads",
                                                           "children",
                                                           "flood",
                                                           "sleepy",
                                                           "stopshelper",
                                                           "stopshelperonce",
                                                           "forgeframes",
                                                           "closefds",
                                                           "killshelper",
                                                           "escapingbomb",
                                                           "daemons",
                                                           "leavesgroup",
                                                           "untouched",
                                                           "holdspipes",
                                                           "forgeshelperanswer",
                                                           "slowdata",
                                                           "hangdata",
                                                           "crashdata",
                                                           "clashingdata",
                                                           "delayed",
                                                           "throwsint",
                                                           "reportspid",
                                                           "crashessecond",
                                                           "touchesonce",
                                                           "nanpath",
                                                           "infpath",
                                                           "minusinfpath",
                                                           "hugepath",
                                                           "emptypath",
                                                           "onestatepath"}));
    EXPECT_EQ(registry.find("membomb", PlannerKind::Geometric)->className,
              "fault_injection::MemBombPlanner");
}

TEST(PluginLoader, RefusesANameThatIsTakenNamingIt) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    EXPECT_EQ(loadError(registry, BENCH_MPI_EXAMPLE_PLUGIN),
              std::string("cannot load plugin ") + BENCH_MPI_EXAMPLE_PLUGIN +
                  ": planner name 'straightline' is already registered");
}

TEST(PluginLoader, AddsNothingFromALibraryWithOneBadName) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_EQ(loadError(registry, BENCH_MPI_MISNAMED_PLUGIN),
              std::string("cannot load plugin ") + BENCH_MPI_MISNAMED_PLUGIN +
                  ": planner name 'CamelCase' has upper-case letters, which [planner] "
                  "lower-cases; register it in lower case");
    EXPECT_EQ(registry.find("validname", PlannerKind::Geometric), nullptr);
    EXPECT_TRUE(addedNames(registry).empty());
}

TEST(PluginLoader, NamesAMissingLibrary) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_EQ(loadError(registry, "/nonexistent/libmine.so"),
              "cannot load plugin /nonexistent/libmine.so: cannot open shared object file: No "
              "such file or directory");
}

TEST(PluginLoader, RefusesALibraryWithoutTheEntryPoint) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_EQ(loadError(registry, BENCH_MPI_NOT_A_PLUGIN),
              std::string("cannot load plugin ") + BENCH_MPI_NOT_A_PLUGIN +
                  ": it has no entry point bench_mpi_plugin_planners; define it with "
                  "BENCH_MPI_PLUGIN_PLANNERS from bench_mpi/plugin.hpp");
}

TEST(PluginLoader, RefusesAnotherPluginApiVersion) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    EXPECT_EQ(loadError(registry, BENCH_MPI_FUTURE_PLUGIN),
              std::string("cannot load plugin ") + BENCH_MPI_FUTURE_PLUGIN +
                  ": it was built for plugin API version 3, this bench_mpi reads version 2; "
                  "rebuild it against this bench_mpi's bench_mpi/plugin.hpp");
}

TEST(PluginLoader, RefusesAPluginOfAnotherOmplNamingBoth) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    const int major = OMPL_MAJOR_VERSION, minor = OMPL_MINOR_VERSION, patch = OMPL_PATCH_VERSION;
    const std::string release = std::to_string(minor) + "." + std::to_string(patch);
    EXPECT_EQ(loadError(registry, BENCH_MPI_OTHER_OMPL_PLUGIN),
              std::string("cannot load plugin ") + BENCH_MPI_OTHER_OMPL_PLUGIN +
                  ": it was built against OMPL " + std::to_string(major + 1) + "." + release +
                  ", this bench_mpi against OMPL " + std::to_string(major) + "." + release +
                  "; rebuild it against the same OMPL (its CMake package and bench_mpi.pc name "
                  "it)");
    EXPECT_TRUE(addedNames(registry).empty());
}

TEST(PluginLoader, ListsAPluginsPlannersAsItsOwn) {
    PlannerRegistry registry = PlannerRegistry::builtin();
    loadPlugin(registry, BENCH_MPI_EXAMPLE_PLUGIN);
    EXPECT_EQ(registry.find("straightline", PlannerKind::Geometric)->origin,
              "plugin " + std::filesystem::path(BENCH_MPI_EXAMPLE_PLUGIN).filename().string());
}

TEST(PlannerRegistryFor, AddsTheJobsPluginsThenTheExtraOnes) {
    Job job;
    job.plugins.push_back({BENCH_MPI_EXAMPLE_PLUGIN, "libexample.so", {"job.cfg", 4}});
    const PlannerRegistry registry = plannerRegistryFor(job, {BENCH_MPI_FAULT_PLUGIN});
    PlannerRegistry faultPlannersOnly = PlannerRegistry::builtin();
    loadPlugin(faultPlannersOnly, BENCH_MPI_FAULT_PLUGIN);
    // The example plugin's one planner and every fault planner.
    EXPECT_EQ(addedNames(registry).size(), 1 + addedNames(faultPlannersOnly).size());
    EXPECT_NE(registry.find("straightline", PlannerKind::Geometric), nullptr);
    EXPECT_NE(registry.find("sleepy", PlannerKind::Geometric), nullptr);
}

TEST(PlannerRegistryFor, ReportsAJobsPluginAtItsLine) {
    Job job;
    job.plugins.push_back({"/nonexistent/libmine.so", "libmine.so", {"job.cfg", 4}});
    try {
        plannerRegistryFor(job, {});
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "job.cfg:4: cannot load plugin /nonexistent/libmine.so: cannot open shared "
                  "object file: No such file or directory");
    }
}

TEST(PlannerRegistryFor, ReportsAnExtraPluginAsGivenWithPlugin) {
    Job job;
    job.plugins.push_back({BENCH_MPI_EXAMPLE_PLUGIN, "libexample.so", {"job.cfg", 4}});
    try {
        plannerRegistryFor(job, {BENCH_MPI_EXAMPLE_PLUGIN});
        FAIL() << "no error";
    } catch (const JobError& e) {
        EXPECT_EQ(std::string(e.what()), std::string("--plugin: cannot load plugin ") +
                                             BENCH_MPI_EXAMPLE_PLUGIN +
                                             ": planner name 'straightline' is already registered");
    }
}

}  // namespace
}  // namespace bench_mpi
