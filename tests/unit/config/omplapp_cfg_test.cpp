// OMPL.app's own benchmark configs, and the annotated example of docs/cfg-format.md.

#include <gtest/gtest.h>

#include <algorithm>

#include "job_text.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {
namespace {

std::vector<std::string> described(const std::vector<Setting>& settings) {
    std::vector<std::string> text;
    for (const Setting& s : settings)
        text.push_back(s.key + "=" + s.value + "@" + std::to_string(s.where.line));
    return text;
}

using Lines = std::vector<std::string>;

const std::string kAnnotatedExample = R"([problem]
name=cubicles_se3              # experiment name (no spaces!)
robot=3D/cubicles_robot.dae    # resolved against cfg dir, then resources dir
world=3D/cubicles_env.dae
start.x=-4.96
start.y=-40.62
start.z=70.57
start.axis.x=0
start.axis.y=0
start.axis.z=1
start.theta=0                  # axis-angle angle
goal.x=200.49
goal.y=-40.62
goal.z=70.57
goal.axis.x=0
goal.axis.y=0
goal.axis.z=1
goal.theta=0
threshold=1e-15
longest_valid_segment_fraction = 0.01   # global context option
[benchmark]
time_limit=8.0
mem_limit=4096.0
run_count=50
output=../results/             # relative to cfg dir; must exist
[planner]
rrtconnect.range=50            # creates rrtconnect #0, range=50
rrtconnect=                    # creates rrtconnect #1
rrtconnect.range=100           #   sets #1
kpiece=                        # kpiece #0
problem.longest_valid_segment_fraction = 0.2   # context for kpiece #0 only
kpiece=                        # kpiece #1 (gets global 0.01)
problem.projection.cellsize_factor = 4.0
)";

TEST(AnnotatedExample, ParsesAsOmplAppReadsIt) {
    const Job job = parse(kAnnotatedExample);
    ASSERT_EQ(job.experiments.size(), 1u);
    const ExperimentSpec& experiment = job.experiments[0];
    const ProblemSpec& problem = experiment.problem;
    EXPECT_EQ(problem.name, "cubicles_se3");
    EXPECT_EQ(problem.kind, ProblemKind::SE3);
    EXPECT_EQ(problem.robot.path, std::filesystem::path("/jobs/study/3D/cubicles_robot.dae"));
    EXPECT_EQ(problem.world->path, std::filesystem::path("/jobs/study/3D/cubicles_env.dae"));
    EXPECT_EQ(problem.start.x, -4.96);
    EXPECT_EQ(problem.start.z, 70.57);
    EXPECT_EQ(problem.start.axisZ, 1);
    EXPECT_EQ(problem.goal.x, 200.49);
    EXPECT_EQ(problem.threshold, 1e-15);
    EXPECT_FALSE(problem.volume);
    EXPECT_EQ(described(problem.context), (Lines{"longest_valid_segment_fraction=0.01@20"}));
    EXPECT_EQ(experiment.benchmark.timeLimit, 8);
    EXPECT_EQ(experiment.benchmark.memLimit, 4096);
    EXPECT_EQ(experiment.benchmark.runCount, 50u);
    EXPECT_EQ(job.outputDir, std::filesystem::path("/jobs/results/"));
}

TEST(AnnotatedExample, RunsKpieceInstancesBeforeRrtconnectOnes) {
    const auto planners = parse(kAnnotatedExample).experiments.at(0).planners;
    ASSERT_EQ(planners.size(), 4u);

    EXPECT_EQ(planners[0].shortName, "kpiece");  // kpiece #0
    EXPECT_EQ(planners[0].where.line, 30);
    EXPECT_TRUE(planners[0].params.empty());
    EXPECT_EQ(described(planners[0].context), (Lines{"longest_valid_segment_fraction=0.2@31"}));

    EXPECT_EQ(planners[1].shortName, "kpiece");  // kpiece #1
    EXPECT_EQ(planners[1].where.line, 32);
    EXPECT_EQ(described(planners[1].context), (Lines{"longest_valid_segment_fraction=0.01@20",
                                                     "projection.cellsize_factor=4.0@33"}));

    EXPECT_EQ(planners[2].shortName, "rrtconnect");  // rrtconnect #0
    EXPECT_EQ(planners[2].where.line, 27);
    EXPECT_EQ(described(planners[2].params), (Lines{"range=50@27"}));
    EXPECT_EQ(described(planners[2].context), (Lines{"longest_valid_segment_fraction=0.01@20"}));

    EXPECT_EQ(planners[3].shortName, "rrtconnect");  // rrtconnect #1
    EXPECT_EQ(planners[3].where.line, 28);
    EXPECT_EQ(described(planners[3].params), (Lines{"range=100@29"}));
    EXPECT_EQ(described(planners[3].context), (Lines{"longest_valid_segment_fraction=0.01@20"}));
}

std::vector<std::filesystem::path> cfgFilesUnder(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
        if (entry.path().extension() == ".cfg") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(OmplAppCfgs, AllParse) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const auto files = cfgFilesUnder(problems);
    ASSERT_GE(files.size(), 13u);
    for (const auto& file : files) {
        const std::string name = file.filename().string();
        try {
            const Job job = parseJobFile(file);
            ASSERT_EQ(job.experiments.size(), 1u) << name;
            const ProblemSpec& problem = job.experiments[0].problem;
            EXPECT_TRUE(std::filesystem::is_regular_file(problem.robot.path)) << name;
            ASSERT_TRUE(problem.world) << name;
            EXPECT_TRUE(std::filesystem::is_regular_file(problem.world->path)) << name;
            EXPECT_TRUE(problem.volume) << name;
            EXPECT_FALSE(job.experiments[0].planners.empty()) << name;
            EXPECT_TRUE(job.warnings.empty()) << name;
            // Nothing sweeps: the instances are as declared, and there are no parameters.
            EXPECT_EQ(job.experiments[0].declared, 0u) << name;
            EXPECT_TRUE(job.experiments[0].swept.empty()) << name;
            EXPECT_TRUE(job.experiments[0].parameters.empty()) << name;
            for (std::size_t p = 0; p < job.experiments[0].planners.size(); ++p) {
                EXPECT_EQ(job.experiments[0].planners[p].declared, p) << name;
                EXPECT_TRUE(job.experiments[0].planners[p].swept.empty()) << name;
            }
        } catch (const JobError& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

TEST(OmplAppCfgs, DetectEachProblemsKind) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    EXPECT_EQ(parseJobFile(problems / "2D/Maze_planar.cfg").experiments.at(0).problem.kind,
              ProblemKind::SE2);
    EXPECT_EQ(parseJobFile(problems / "3D/Twistycool.cfg").experiments.at(0).problem.kind,
              ProblemKind::SE3);
    EXPECT_EQ(parseJobFile(problems / "3D/Twistycooler.cfg").experiments.at(0).benchmark.savePaths,
              SavePaths::Best);
}

TEST(OmplAppCfgs, ReadTheKinodynamicCfgsWithTheirSystems) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const ExperimentSpec car = parseJobFile(problems / "2D/Maze_kcar.cfg").experiments.at(0);
    EXPECT_EQ(car.problem.control, ControlSystem::KinematicCar);
    EXPECT_EQ(car.problem.kind, ProblemKind::SE2);
    const ExperimentSpec dcar = parseJobFile(problems / "2D/BugTrap_dcar.cfg").experiments.at(0);
    EXPECT_EQ(dcar.problem.control, ControlSystem::DynamicCar);
    // Both list the same six control planners, run in OMPL.app's order.
    std::vector<std::string> names;
    for (const PlannerSpec& planner : dcar.planners) names.push_back(planner.shortName);
    EXPECT_EQ(names,
              (std::vector<std::string>{"est", "kpiece", "pdst", "rrt", "syclopest", "sycloprrt"}));
}

TEST(OmplAppCfgs, ReadCubiclesOptWithItsNamedInstances) {
    BENCH_MPI_REQUIRE_OMPLAPP(problems);
    const Job job = parseJobFile(problems / "3D/cubicles_opt.cfg");
    const ExperimentSpec& experiment = job.experiments.at(0);
    EXPECT_EQ(experiment.problem.objective, ObjectiveKind::PathLength);
    EXPECT_EQ(experiment.problem.objectiveThreshold, 0.0);
    std::vector<std::string> instances;
    for (const PlannerSpec& p : experiment.planners)
        instances.push_back(p.shortName + (p.name ? "/" + p.name->value : ""));
    EXPECT_EQ(instances, (Lines{"aps/APS1", "aps/APS4", "cforest/CForest4", "cforest/CForest8",
                                "lbtrrt", "prm", "prmstar/PRM*", "rrtstar/RRT*",
                                "rrtstar/RRT*prune", "spars", "spars2/SPARS2"}));
    EXPECT_EQ(described(experiment.planners[1].params), (Lines{"num_planners=4@55"}));
}

}  // namespace
}  // namespace bench_mpi::test
