// The file syntax (docs/cfg-format.md#syntax), errors' form, and reading job files.

#include <gtest/gtest.h>

#include "job_text.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {
namespace {

TEST(JobError, SaysFileLineAndMessage) {
    const JobError error(SourceLocation{"a/job.cfg", 12}, "bad thing");
    EXPECT_STREQ(error.what(), "a/job.cfg:12: bad thing");
    EXPECT_EQ(error.where().file, "a/job.cfg");
    EXPECT_EQ(error.where().line, 12);
    EXPECT_EQ(error.message(), "bad thing");
}

TEST(JobError, LeavesOutLineZero) {
    EXPECT_STREQ(JobError(SourceLocation{"job.cfg", 0}, "unreadable").what(),
                 "job.cfg: unreadable");
    EXPECT_EQ((SourceLocation{"job.cfg", 0}).str(), "job.cfg");
    EXPECT_EQ((SourceLocation{"job.cfg", 3}).str(), "job.cfg:3");
}

TEST(CfgSyntax, KeepsTextAndFile) {
    const Job job = parse(kValidJob);
    EXPECT_EQ(job.text, kValidJob);
    EXPECT_EQ(job.file, kJobFile);
    EXPECT_TRUE(job.warnings.empty());
}

TEST(CfgSyntax, TrimsKeysAndValues) {
    const ProblemSpec problem =
        parse(problemJob("  \t start.x \t=\t  7.5  \nname=  cubicles\t\n", {"start.x"}))
            .experiments.at(0)
            .problem;
    EXPECT_EQ(problem.start.x, 7.5);
    EXPECT_EQ(problem.name, "cubicles");
}

TEST(CfgSyntax, HashStartsACommentAnywhere) {
    const Job job = parse("# a job\n" + problemJob("robot = r.dae # the robot\nstart.x = 1#5\n"));
    const ProblemSpec& problem = job.experiments.at(0).problem;
    EXPECT_EQ(problem.robot.asWritten, "r.dae");
    EXPECT_EQ(problem.start.x, 1);
    EXPECT_EQ(job.experiments.at(0).where.line, 2);  // the [problem] line, after the comment
}

TEST(CfgSyntax, CountsBlankAndCommentLines) {
    EXPECT_EQ(parseError(problemJob("\n   \n# comment\nstart.x = abc\n")),
              "/jobs/study/job.cfg:5: start.x = 'abc' is not a number");
}

TEST(CfgSyntax, AcceptsCrLfLineEnds) {
    std::string crlf;
    for (const char c : kValidJob + "[problem]\nsampler = gaussian\n") {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    const Job job = parse(crlf);
    EXPECT_EQ(job.experiments.at(0).problem.robot.asWritten, "robot.dae");
    EXPECT_EQ(job.experiments.at(0).problem.context.at(0).value, "gaussian");
    EXPECT_EQ(job.experiments.at(0).planners.at(0).shortName, "rrt");

    EXPECT_EQ(parseError(problemJob("robot = r.dae\r\nstart.x = abc\r\n")),
              "/jobs/study/job.cfg:3: start.x = 'abc' is not a number");
}

TEST(CfgSyntax, AcceptsALastLineWithoutNewline) {
    EXPECT_EQ(parse(kProblem + kBenchmark + "[planner]\nprm =")
                  .experiments.at(0)
                  .planners.at(0)
                  .shortName,
              "prm");
}

TEST(CfgSyntax, RejectsALineThatIsNeitherSectionNorKey) {
    EXPECT_EQ(parseError("[problem]\nrobot = r.dae\nstart.x 5\n"),
              "/jobs/study/job.cfg:3: 'start.x 5' is neither a [section] line nor a 'key = value' "
              "line");
    EXPECT_EQ(parseError("[problem\nrobot = r.dae\n"),
              "/jobs/study/job.cfg:1: '[problem' is neither a [section] line nor a 'key = value' "
              "line");
}

TEST(CfgSyntax, RejectsAKeylessLine) {
    EXPECT_EQ(parseError("[problem]\n = 5\n"),
              "/jobs/study/job.cfg:2: '= 5' has no key before '='");
}

TEST(CfgSyntax, RejectsUnknownSections) {
    const std::string known = "known sections: [problem], [benchmark], [planner], [experiment]";
    EXPECT_EQ(parseError(kValidJob + "[plannner]\nrrt =\n"),
              "/jobs/study/job.cfg:15: unknown section [plannner]; " + known);
    // OMPL.app would not recognise a padded name either.
    EXPECT_EQ(parseError("[ problem ]\n"),
              "/jobs/study/job.cfg:1: unknown section [ problem ]; " + known);
}

TEST(CfgSyntax, MatchesSectionNamesIgnoringCase) {
    const Job job = parse("[PROBLEM]\n" + kProblemKeys + "[Benchmark]\n" + kBenchmarkKeys +
                          "[Planner]\nest =\n");
    EXPECT_EQ(job.experiments.at(0).benchmark.runCount, 3u);
    EXPECT_EQ(job.experiments.at(0).planners.at(0).shortName, "est");
}

TEST(CfgSyntax, RejectsKeysBeforeAnySection) {
    EXPECT_EQ(parseError("# header\nname = x\n" + kValidJob),
              "/jobs/study/job.cfg:2: 'name' comes before any section; put it under [problem], "
              "[benchmark] or [planner]");
}

TEST(CfgSyntax, AllowsEmptyValuesSyntactically) {
    // `rrt =` is an empty value; for a number an empty value is just not a number.
    EXPECT_EQ(parseError(problemJob("start.x =\n")),
              "/jobs/study/job.cfg:2: start.x = '' is not a number");
}

TEST(CfgSyntax, CombinesRepeatedSectionsOfOneKind) {
    const Job job = parse(kValidJob + "[problem]\nthreshold = 0.25\n");
    EXPECT_EQ(job.experiments.at(0).problem.threshold, 0.25);
    EXPECT_EQ(parseError(kValidJob + "[problem]\nrobot = other.dae\n"),
              "/jobs/study/job.cfg:16: robot is already set at line 2 in [problem]; each key may "
              "be given only once");
}

TEST(ParseJobFile, ReadsTheFileAndResolvesAgainstItsFolder) {
    ScratchDir dir;
    const auto file = dir.write("jobs/j.cfg", problemJob("world = ../meshes/env.dae\n"));
    const Job job = parseJobFile(file);
    EXPECT_EQ(job.file, file);
    EXPECT_EQ(job.text, problemJob("world = ../meshes/env.dae\n"));
    const ProblemSpec& problem = job.experiments.at(0).problem;
    EXPECT_EQ(problem.robot.path, dir.path() / "jobs/robot.dae");
    EXPECT_EQ(problem.world->path, dir.path() / "meshes/env.dae");
    EXPECT_EQ(job.outputDir, dir.path() / "jobs");
}

TEST(ParseJobFile, ReportsErrorsWithThePathAsGiven) {
    ScratchDir dir;
    const auto file = dir.write("bad.cfg", problemJob("start.x = abc\n"));
    try {
        parseJobFile(file);
        FAIL() << "parsed";
    } catch (const JobError& e) {
        EXPECT_EQ(e.where().file, file.string());
        EXPECT_EQ(e.what(), file.string() + ":2: start.x = 'abc' is not a number");
    }
}

TEST(ParseJobFile, ReportsAFileThatCannotBeRead) {
    ScratchDir dir;
    const auto missing = dir.path() / "none.cfg";
    try {
        parseJobFile(missing);
        FAIL() << "parsed";
    } catch (const JobError& e) {
        EXPECT_EQ(e.what(), missing.string() + ": cannot read job file: No such file or directory");
        EXPECT_EQ(e.where().line, 0);
    }
    try {
        parseJobFile(dir.path());
        FAIL() << "parsed";
    } catch (const JobError& e) {
        EXPECT_EQ(e.what(), dir.path().string() + ": cannot read job file: it is a folder");
    }
}

}  // namespace
}  // namespace bench_mpi::test
