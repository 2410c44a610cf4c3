#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench_mpi/cli.hpp"

namespace bench_mpi {
namespace {

using Arguments = std::vector<std::string>;

// The UsageError that parsing the arguments throws; fails the test if there is none.
UsageError usageErrorOf(const Arguments& arguments) {
    try {
        parseCommandLine(arguments);
    } catch (const UsageError& e) {
        return e;
    }
    ADD_FAILURE() << "no usage error";
    return UsageError("", "");
}

void expectUsageError(const Arguments& arguments, const std::string& message,
                      const std::string& usage) {
    const UsageError error = usageErrorOf(arguments);
    EXPECT_EQ(error.what(), message);
    EXPECT_NE(error.usage().find(usage), std::string::npos) << error.usage();
}

constexpr const char* kRunUsage = "Usage: bench_mpi [OPTIONS] JOB.cfg";
constexpr const char* kCheckUsage = "Usage: bench_mpi check JOB.cfg [--path FILE]";
constexpr const char* kImportUsage = "Usage: bench_mpi import DB LOG...";
constexpr const char* kMergeUsage = "Usage: bench_mpi merge DB OTHER.db...";
constexpr const char* kSummaryUsage = "Usage: bench_mpi summary DB [--experiment NAME]";
constexpr const char* kCompareUsage = "Usage: bench_mpi compare BASE.db NEW.db";
constexpr const char* kReportUsage = "Usage: bench_mpi report DB... [-o FILE.html]";

TEST(Run, JobAloneRunsItWithTheDefaults) {
    const CommandLine commandLine = parseCommandLine({"job.cfg"});
    EXPECT_EQ(commandLine.command, Command::Run);
    EXPECT_EQ(commandLine.jobFile, "job.cfg");
    EXPECT_FALSE(commandLine.outPrefix);
    EXPECT_FALSE(commandLine.pathFile);
    EXPECT_EQ(commandLine.order, std::nullopt);
    EXPECT_FALSE(commandLine.verbose);
    EXPECT_FALSE(commandLine.resume);
    EXPECT_FALSE(commandLine.inProcess);
    EXPECT_TRUE(commandLine.plugins.empty());
}

TEST(Run, EveryOptionBeforeOrAfterTheJob) {
    const CommandLine commandLine = parseCommandLine(
        {"--out", "results/x", "job.cfg", "--order=ompl", "--verbose", "--resume", "--in-process"});
    EXPECT_EQ(commandLine.command, Command::Run);
    EXPECT_EQ(commandLine.jobFile, "job.cfg");
    EXPECT_EQ(commandLine.outPrefix, std::filesystem::path("results/x"));
    EXPECT_EQ(commandLine.order, TaskOrder::Ompl);
    EXPECT_TRUE(commandLine.verbose);
    EXPECT_TRUE(commandLine.resume);
    EXPECT_TRUE(commandLine.inProcess);
}

TEST(Run, OrderTakesItsValueEitherWayAndTheLastCounts) {
    EXPECT_EQ(parseCommandLine({"--order", "ompl", "job.cfg"}).order, TaskOrder::Ompl);
    EXPECT_EQ(parseCommandLine({"--order=roundrobin", "job.cfg"}).order, TaskOrder::RoundRobin);
    EXPECT_EQ(parseCommandLine({"--order=ompl", "--order", "roundrobin", "job.cfg"}).order,
              TaskOrder::RoundRobin);
    EXPECT_EQ(parseCommandLine({"--out=a", "--out", "b", "job.cfg"}).outPrefix,
              std::filesystem::path("b"));
}

TEST(Run, PluginsAreRepeatableInOrderAndMadeAbsolute) {
    const CommandLine commandLine =
        parseCommandLine({"--plugin", "a.so", "--plugin=/lib/b.so", "job.cfg"});
    EXPECT_EQ(commandLine.jobFile, "job.cfg");
    ASSERT_EQ(commandLine.plugins.size(), 2u);
    EXPECT_EQ(commandLine.plugins[0], std::filesystem::absolute("a.so"));
    EXPECT_EQ(commandLine.plugins[1], std::filesystem::path("/lib/b.so"));
}

TEST(Run, DryRunListPlannersHelpVersion) {
    const CommandLine dryRun = parseCommandLine({"--dry-run", "--plugin", "p.so", "job.cfg"});
    EXPECT_EQ(dryRun.command, Command::DryRun);
    EXPECT_EQ(dryRun.jobFile, "job.cfg");
    EXPECT_EQ(dryRun.plugins.size(), 1u);
    const CommandLine list = parseCommandLine({"--list-planners", "--plugin", "p.so"});
    EXPECT_EQ(list.command, Command::ListPlanners);
    EXPECT_EQ(list.plugins.size(), 1u);
    EXPECT_EQ(parseCommandLine({"--version"}).command, Command::Version);
    EXPECT_EQ(parseCommandLine({"--dry-run", "job.cfg", "--dry-run"}).command, Command::DryRun);
    for (const char* help : {"--help", "-h"}) {
        const CommandLine commandLine = parseCommandLine({help});
        EXPECT_EQ(commandLine.command, Command::Help);
        EXPECT_EQ(commandLine.helpText, usageText());
    }
}

TEST(Run, TopLevelHelpListsTheOptionsAndTheSubcommands) {
    const std::string help = usageText();
    for (const char* item :
         {"--out PREFIX", "--order roundrobin|ompl", "--plugin LIB.so", "--verbose", "--resume",
          "--in-process", "--dry-run", "--list-planners", "--version", "check", "import", "merge",
          "summary", "compare", "report",
          "bench_mpi check|import|merge|summary|compare|report ...  (bench_mpi SUBCOMMAND --help)"})
        EXPECT_NE(help.find(item), std::string::npos) << item;
    EXPECT_EQ(help.find("--path"), std::string::npos);
}

// The run, --dry-run and check parse the job, bounded unless --allow-large-sweep.
TEST(Run, AllowLargeSweepForTheRunTheDryRunAndCheck) {
    EXPECT_FALSE(parseCommandLine({"job.cfg"}).allowLargeSweep);
    EXPECT_FALSE(parseCommandLine({"check", "job.cfg"}).allowLargeSweep);
    EXPECT_TRUE(parseCommandLine({"--allow-large-sweep", "job.cfg"}).allowLargeSweep);
    const CommandLine dryRun = parseCommandLine({"--dry-run", "job.cfg", "--allow-large-sweep"});
    EXPECT_EQ(dryRun.command, Command::DryRun);
    EXPECT_TRUE(dryRun.allowLargeSweep);
    const CommandLine check = parseCommandLine({"check", "job.cfg", "--allow-large-sweep"});
    EXPECT_EQ(check.command, Command::Check);
    EXPECT_TRUE(check.allowLargeSweep);
    EXPECT_TRUE(parseCommandLine({"--allow-large-sweep", "check", "job.cfg"}).allowLargeSweep);
    EXPECT_NE(usageText().find("--allow-large-sweep"), std::string::npos);
    expectUsageError({"summary", "a.db", "--allow-large-sweep"},
                     "--allow-large-sweep is an option of 'bench_mpi', not of 'bench_mpi summary'",
                     "Usage: bench_mpi summary DB");
}

TEST(Check, JobAndPath) {
    const CommandLine commandLine = parseCommandLine({"check", "job.cfg", "--path", "p.path"});
    EXPECT_EQ(commandLine.command, Command::Check);
    EXPECT_EQ(commandLine.jobFile, "job.cfg");
    EXPECT_EQ(commandLine.pathFile, std::filesystem::path("p.path"));
    EXPECT_FALSE(commandLine.verbose);
    const CommandLine withoutPath = parseCommandLine({"check", "job.cfg"});
    EXPECT_EQ(withoutPath.command, Command::Check);
    EXPECT_FALSE(withoutPath.pathFile);
}

TEST(Check, VerboseBeforeOrAfterTheSubcommand) {
    EXPECT_TRUE(parseCommandLine({"--verbose", "check", "job.cfg"}).verbose);
    EXPECT_TRUE(parseCommandLine({"check", "--verbose", "job.cfg"}).verbose);
}

TEST(Check, HelpListsOnlyItsOwnOptions) {
    const CommandLine commandLine = parseCommandLine({"check", "--help"});
    EXPECT_EQ(commandLine.command, Command::Help);
    EXPECT_NE(commandLine.helpText.find(kCheckUsage), std::string::npos);
    EXPECT_NE(commandLine.helpText.find("--path FILE"), std::string::npos);
    EXPECT_EQ(commandLine.helpText.find("--out"), std::string::npos);
    EXPECT_EQ(commandLine.helpText.find("--plugin"), std::string::npos);
}

TEST(ImportMerge, DatabaseAndInputs) {
    const CommandLine import = parseCommandLine({"import", "a.db", "x.log", "y.log"});
    EXPECT_EQ(import.command, Command::Import);
    EXPECT_EQ(import.database, "a.db");
    EXPECT_EQ(import.inputs, (std::vector<std::filesystem::path>{"x.log", "y.log"}));
    const CommandLine merge = parseCommandLine({"merge", "a.db", "b.db"});
    EXPECT_EQ(merge.command, Command::Merge);
    EXPECT_EQ(merge.database, "a.db");
    EXPECT_EQ(merge.inputs, (std::vector<std::filesystem::path>{"b.db"}));
}

TEST(ImportMerge, HelpOfEach) {
    const CommandLine import = parseCommandLine({"import", "--help"});
    EXPECT_EQ(import.command, Command::Help);
    EXPECT_NE(import.helpText.find(kImportUsage), std::string::npos);
    EXPECT_EQ(import.helpText.find("--verbose"), std::string::npos);
    const CommandLine merge = parseCommandLine({"merge", "-h"});
    EXPECT_EQ(merge.command, Command::Help);
    EXPECT_NE(merge.helpText.find(kMergeUsage), std::string::npos);
}

TEST(Summary, DatabaseAndExperiment) {
    const CommandLine all = parseCommandLine({"summary", "a.db"});
    EXPECT_EQ(all.command, Command::Summary);
    EXPECT_EQ(all.database, "a.db");
    EXPECT_FALSE(all.experiment);
    const CommandLine one =
        parseCommandLine({"summary", "--experiment", "maze", "a.db", "--experiment=cubicles"});
    EXPECT_EQ(one.database, "a.db");
    EXPECT_EQ(one.experiment, "cubicles");  // the last one counts
    const CommandLine help = parseCommandLine({"summary", "--help"});
    EXPECT_EQ(help.command, Command::Help);
    EXPECT_NE(help.helpText.find(kSummaryUsage), std::string::npos);
    expectUsageError({"summary"}, "'summary' needs a database", kSummaryUsage);
    expectUsageError({"summary", "a.db", "b.db"}, "unexpected argument 'b.db'", kSummaryUsage);
    expectUsageError({"summary", "a.db", "--resume"},
                     "--resume is an option of 'bench_mpi', not of 'bench_mpi summary'",
                     kSummaryUsage);
}

TEST(Compare, BaseThenNew) {
    const CommandLine compare = parseCommandLine({"compare", "base.db", "new.db"});
    EXPECT_EQ(compare.command, Command::Compare);
    EXPECT_EQ(compare.database, "base.db");
    EXPECT_EQ(compare.inputs, (std::vector<std::filesystem::path>{"new.db"}));
    const CommandLine help = parseCommandLine({"compare", "--help"});
    EXPECT_EQ(help.command, Command::Help);
    EXPECT_NE(help.helpText.find(kCompareUsage), std::string::npos);
}

TEST(Compare, NeedsExactlyTwoDatabases) {
    expectUsageError({"compare"}, "'compare' needs two databases, BASE.db and NEW.db",
                     kCompareUsage);
    expectUsageError({"compare", "base.db"}, "'compare' needs two databases, BASE.db and NEW.db",
                     kCompareUsage);
    expectUsageError({"compare", "a.db", "b.db", "c.db"}, "unexpected argument 'c.db'",
                     kCompareUsage);
    expectUsageError({"compare", "a.db", "b.db", "--out", "x"},
                     "--out is an option of 'bench_mpi', not of 'bench_mpi compare'",
                     kCompareUsage);
}

TEST(Report, DatabasesAndThePage) {
    const CommandLine report = parseCommandLine({"report", "a.db", "b.db", "-o", "x.html"});
    EXPECT_EQ(report.command, Command::Report);
    EXPECT_EQ(report.inputs, (std::vector<std::filesystem::path>{"a.db", "b.db"}));
    EXPECT_EQ(report.reportFile, std::filesystem::path("x.html"));
    EXPECT_FALSE(parseCommandLine({"report", "a.db"}).reportFile);
    const CommandLine help = parseCommandLine({"report", "--help"});
    EXPECT_EQ(help.command, Command::Help);
    EXPECT_NE(help.helpText.find(kReportUsage), std::string::npos);
}

TEST(Report, NeedsADatabase) {
    expectUsageError({"report"}, "'report' needs a database", kReportUsage);
    expectUsageError({"report", "a.db", "--out", "x"},
                     "--out is an option of 'bench_mpi', not of 'bench_mpi report'", kReportUsage);
}

TEST(Errors, UnknownOptionsAndArguments) {
    expectUsageError({"--frobnicate", "job.cfg"}, "unknown option '--frobnicate'", kRunUsage);
    expectUsageError({"check", "job.cfg", "-x"}, "unknown option '-x'", kCheckUsage);
    expectUsageError({"import", "a.db", "--frobnicate=1", "x.log"}, "unknown option '--frobnicate'",
                     kImportUsage);
    expectUsageError({"a.cfg", "b.cfg"}, "unexpected argument 'b.cfg'", kRunUsage);
    expectUsageError({"check", "a.cfg", "b.cfg"}, "unexpected argument 'b.cfg'", kCheckUsage);
    expectUsageError({"a.cfg", "check", "b.cfg"}, "unexpected argument 'a.cfg'", kCheckUsage);
    expectUsageError({"--list-planners", "a.cfg"}, "unexpected argument 'a.cfg'", kRunUsage);
    expectUsageError({"--version", "a.cfg"}, "unexpected argument 'a.cfg'", kRunUsage);
    expectUsageError({"--verbose=false", "a.cfg"}, "verbose was given a disallowed flag override",
                     kRunUsage);
}

TEST(Errors, MissingJobDatabaseOrInputs) {
    expectUsageError({}, "no job file given", kRunUsage);
    expectUsageError({"--dry-run"}, "no job file given", kRunUsage);
    expectUsageError({"check", "--path", "p.path"}, "no job file given", kCheckUsage);
    expectUsageError({"import"}, "'import' needs a database and the logs to add", kImportUsage);
    expectUsageError({"import", "a.db"}, "'import' needs a database and the logs to add",
                     kImportUsage);
    expectUsageError({"merge", "a.db"}, "'merge' needs a database and the databases to add",
                     kMergeUsage);
}

TEST(Errors, BadOrMissingValues) {
    expectUsageError({"--order=random", "job.cfg"},
                     "--order: must be 'roundrobin' or 'ompl', not 'random'", kRunUsage);
    expectUsageError({"job.cfg", "--order"}, "--order: 1 required roundrobin|ompl missing",
                     kRunUsage);
    expectUsageError({"job.cfg", "--out"}, "--out: 1 required PREFIX missing", kRunUsage);
    expectUsageError({"job.cfg", "--plugin"}, "--plugin: 1 required LIB.so missing", kRunUsage);
    expectUsageError({"--plugin", "", "job.cfg"}, "--plugin: needs the path of a library",
                     kRunUsage);
    expectUsageError({"check", "job.cfg", "--path"}, "--path: 1 required FILE missing",
                     kCheckUsage);
}

TEST(Errors, AnOptionOfAnotherCommandIsNamed) {
    expectUsageError({"--path", "p.path", "job.cfg"},
                     "--path is an option of 'bench_mpi check', not of 'bench_mpi'", kRunUsage);
    expectUsageError({"check", "job.cfg", "--out", "x"},
                     "--out is an option of 'bench_mpi', not of 'bench_mpi check'", kCheckUsage);
    expectUsageError({"--out", "x", "check", "job.cfg"},
                     "--out is an option of 'bench_mpi', not of 'bench_mpi check'", kCheckUsage);
    expectUsageError({"--dry-run", "check", "job.cfg"},
                     "--dry-run is an option of 'bench_mpi', not of 'bench_mpi check'",
                     kCheckUsage);
    expectUsageError({"check", "--list-planners", "job.cfg"},
                     "--list-planners is an option of 'bench_mpi', not of 'bench_mpi check'",
                     kCheckUsage);
    expectUsageError({"--verbose", "import", "a.db", "x.log"},
                     "--verbose is an option of 'bench_mpi', not of 'bench_mpi import'",
                     kImportUsage);
    expectUsageError({"merge", "a.db", "b.db", "--path", "p"},
                     "--path is an option of 'bench_mpi check', not of 'bench_mpi merge'",
                     kMergeUsage);
    expectUsageError({"merge", "a.db", "b.db", "--plugin=x.so"},
                     "--plugin is an option of 'bench_mpi', not of 'bench_mpi merge'", kMergeUsage);
}

TEST(Errors, ModesExcludeEachOther) {
    for (const Arguments& arguments :
         {Arguments{"--dry-run", "--list-planners"}, Arguments{"--dry-run", "--version", "j.cfg"},
          Arguments{"--list-planners", "--version"}})
        expectUsageError(arguments, "--dry-run, --list-planners and --version exclude each other",
                         kRunUsage);
}

}  // namespace
}  // namespace bench_mpi
