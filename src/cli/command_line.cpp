#include <CLI/CLI.hpp>
#include <array>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "bench_mpi/cli.hpp"
#include "bench_mpi/config.hpp"
#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/version.hpp"

namespace bench_mpi {
namespace {

constexpr const char* kProgram = "bench_mpi";

// CLI11's help, with each command's usage written out: CLI11 2.1 would show every positional
// that it does not require itself as optional, and the run's other forms not at all.
class HelpFormatter : public CLI::Formatter {
  public:
    HelpFormatter() { column_width(27); }
    void setUsage(const CLI::App* command, std::string usage) { usages_[command] = usage; }
    std::string make_usage(const CLI::App* command, std::string) const override {
        return usages_.at(command);
    }

  private:
    std::map<const CLI::App*, std::string> usages_;
};

// bench_mpi's command tree, each option bound to its field of one CommandLine. The top-level
// command is the run (with --dry-run, --list-planners and --version as its other modes);
// check, import, merge, summary, compare and report are subcommands.
class CommandParser {
  public:
    explicit CommandParser(CommandLine& commandLine);

    // Parses the arguments into the CommandLine; throws UsageError.
    void parse(const std::vector<std::string>& arguments);

    // bench_mpi --help: the top-level command, its options and the subcommands.
    std::string topLevelHelp() const { return app_.help(); }

  private:
    // The top-level command: the run's job and options, then its flags and other modes.
    void addRunOptions();
    // The top-level usage, listing every subcommand: called once they are all added.
    void setRunUsage();
    void addRunFlags();
    void addCheck();
    // The run, --dry-run and check parse the job; the others take no job.
    void addAllowLargeSweep(CLI::App& command);
    // import and merge: DB, then the files that go into it.
    CLI::App* addDatabaseCommand(const std::string& name, const std::string& description,
                                 const std::string& inputs, const std::string& inputsHelp,
                                 const std::string& footer);
    void addSummary();
    void addCostOption(CLI::App& command);
    void addCompare();
    void addReport();
    void setJob(const std::string& job) { commandLine_.jobFile = job; }
    void setVerbose() { commandLine_.verbose = true; }
    void setDatabase(const std::string& database) { commandLine_.database = database; }
    void setInputs(const std::vector<std::string>& files) {
        commandLine_.inputs.assign(files.begin(), files.end());
    }

    std::array<const CLI::App*, 7> allCommands() const {
        return {&app_, check_, import_, merge_, summary_, compare_, report_};
    }
    // The subcommand given, else the top-level command.
    const CLI::App& commandGiven() const;
    std::string commandName(const CLI::App& command) const;
    UsageError usageError(const CLI::App& command, const std::string& message) const;
    void rejectLeftovers(const CLI::App& command) const;
    void rejectTopLevelArguments(const CLI::App& subcommand) const;
    void chooseCommand();

    CommandLine& commandLine_;
    std::shared_ptr<HelpFormatter> formatter_ = std::make_shared<HelpFormatter>();
    CLI::App app_{"Benchmarks OMPL planners, alone or over MPI (mpirun -n N bench_mpi ...).",
                  kProgram};
    CLI::App* check_ = nullptr;
    CLI::App* import_ = nullptr;
    CLI::App* merge_ = nullptr;
    CLI::App* summary_ = nullptr;
    CLI::App* compare_ = nullptr;
    CLI::App* report_ = nullptr;
    CLI::Option* jobOfRun_ = nullptr;
    CLI::Option* dryRun_ = nullptr;
    CLI::Option* listPlanners_ = nullptr;
    CLI::Option* version_ = nullptr;
};

// --order's values; the message names the value given.
const CLI::Validator kTaskOrderName(
    [](std::string& order) -> std::string {
        if (order == "roundrobin" || order == "ompl") return "";
        return "must be 'roundrobin' or 'ompl', not '" + order + "'";
    },
    "");

CommandParser::CommandParser(CommandLine& commandLine) : commandLine_(commandLine) {
    // The subcommands take the formatter (and allow_extras) from app_ when they are added.
    app_.formatter(formatter_);
    // Unknown arguments are reported by rejectLeftovers, which names the command they miss.
    app_.allow_extras();
    // --verbose=false would otherwise be taken as --verbose.
    app_.option_defaults()->disable_flag_override();
    addRunOptions();
    addRunFlags();
    addCheck();
    import_ = addDatabaseCommand(
        "import", "add OMPL benchmark logs to a database", "LOG", "the logs to add",
        "Exit status: 0 done; 1 the database could not be written; 2 a usage error or a\n"
        "malformed log (the logs before it are kept).");
    merge_ = addDatabaseCommand(
        "merge", "add bench_mpi databases to a database", "OTHER.db", "the databases to add",
        "Exit status: 0 done; 1 a database could not be read or written; 2 a usage error.");
    addSummary();
    addCompare();
    addReport();
    app_.require_subcommand(0, 1);
    setRunUsage();
}

void CommandParser::setRunUsage() {
    // The subcommands' names from the tree, so that a new one is listed without an edit here.
    std::string names;
    for (const CLI::App* command : app_.get_subcommands({}))
        names += (names.empty() ? "" : "|") + command->get_name();
    formatter_->setUsage(&app_,
                         "Usage: bench_mpi [OPTIONS] JOB.cfg\n"
                         "       bench_mpi --dry-run [--plugin LIB.so]... [--allow-large-sweep] "
                         "JOB.cfg\n"
                         "       bench_mpi --list-planners [--plugin LIB.so]...\n"
                         "       bench_mpi " +
                             names + " ...  (bench_mpi SUBCOMMAND --help)\n");
}

void CommandParser::addRunOptions() {
    app_.footer(
        "Exit status: 0 done; 1 the run failed at run time (the message says why; the\n"
        "database keeps every run stored before); 2 a usage or job error (nothing written);\n"
        "3 stopped by a signal before the job was done (go on with --resume).");
    jobOfRun_ =
        app_.add_option_function<std::string>(
                "JOB.cfg", [this](const std::string& job) { setJob(job); }, "the job to run")
            ->type_name("");
    app_.add_option_function<std::string>(
            "--out", [this](const std::string& prefix) { commandLine_.outPrefix = prefix; },
            "write PREFIX.db and PREFIX.log instead of next to the job")
        ->type_name("PREFIX")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app_.add_option_function<std::string>(
            "--order",
            [this](const std::string& order) {
                commandLine_.order = order == "ompl" ? TaskOrder::Ompl : TaskOrder::RoundRobin;
            },
            "roundrobin: run 0 of every planner, then run 1, ... (the default)\n"
            "ompl: OMPL's order, planner by planner")
        ->type_name("roundrobin|ompl")
        ->check(kTaskOrderName)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app_.add_option_function<std::vector<std::string>>(
            "--plugin",
            [this](const std::vector<std::string>& libraries) {
                for (const std::string& library : libraries) {
                    if (library.empty())
                        throw CLI::ValidationError("--plugin", "needs the path of a library");
                    // Absolute, so that it means the same on every rank.
                    commandLine_.plugins.push_back(std::filesystem::absolute(library));
                }
            },
            "load the planners of a plugin library (repeatable)")
        ->type_name("LIB.so")
        // One library per --plugin: the word after it is the job, not another library.
        ->allow_extra_args(false);
}

void CommandParser::addRunFlags() {
    app_.add_flag_function(
        "--verbose", [this](std::int64_t) { setVerbose(); }, "show OMPL's own messages");
    app_.add_flag_function(
        "--resume", [this](std::int64_t) { commandLine_.resume = true; },
        "go on with a stopped job: run the tasks its database lacks");
    app_.add_flag_function(
        "--in-process", [this](std::int64_t) { commandLine_.inProcess = true; },
        "run planners in the worker process, without the per-run sandbox\n"
        "and its hard limits (for debugging a planner)");
    addAllowLargeSweep(app_);
    dryRun_ =
        app_.add_flag("--dry-run", "print the experiment x planner x run matrix, run nothing");
    listPlanners_ = app_.add_flag("--list-planners", "print the planner names a job can use");
    version_ = app_.add_flag("--version", "print the versions of bench_mpi and OMPL");
}

void CommandParser::addCheck() {
    check_ = app_.add_subcommand("check", "check the problem of a job (and a .path file)");
    formatter_->setUsage(
        check_, "Usage: bench_mpi check JOB.cfg [--path FILE] [--verbose] [--allow-large-sweep]\n");
    check_->footer("Exit status: 0 valid; 1 invalid states or motions; 2 a usage or job error.");
    check_
        ->add_option_function<std::string>(
            "JOB.cfg", [this](const std::string& job) { setJob(job); }, "the job to check")
        ->type_name("");
    check_
        ->add_option_function<std::string>(
            "--path", [this](const std::string& path) { commandLine_.pathFile = path; },
            "also check every state and motion of a .path file (OMPL.app's, or a robot's "
            "joint-space path)")
        ->type_name("FILE")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    check_->add_flag_function(
        "--verbose", [this](std::int64_t) { setVerbose(); }, "show OMPL's own messages");
    addAllowLargeSweep(*check_);
}

void CommandParser::addAllowLargeSweep(CLI::App& command) {
    command.add_flag_function(
        "--allow-large-sweep", [this](std::int64_t) { commandLine_.allowLargeSweep = true; },
        "let the job's sweeps expand past " + std::to_string(kDefaultMaxPlannerInstances) +
            " planner instances");
}

CLI::App* CommandParser::addDatabaseCommand(const std::string& name, const std::string& description,
                                            const std::string& inputs,
                                            const std::string& inputsHelp,
                                            const std::string& footer) {
    CLI::App* command = app_.add_subcommand(name, description);
    formatter_->setUsage(command, "Usage: bench_mpi " + name + " DB " + inputs + "...\n");
    command->footer(footer);
    command
        ->add_option_function<std::string>(
            "DB", [this](const std::string& database) { commandLine_.database = database; },
            "the database, created if missing")
        ->type_name("");
    command
        ->add_option_function<std::vector<std::string>>(
            inputs, [this](const std::vector<std::string>& files) { setInputs(files); }, inputsHelp)
        ->type_name("");
    return command;
}

void CommandParser::addSummary() {
    summary_ = app_.add_subcommand("summary",
                                   "print per planner: runs, solved, median time, how runs ended");
    formatter_->setUsage(summary_,
                         "Usage: bench_mpi summary DB [--experiment NAME]\n"
                         "       bench_mpi summary DB --suite [--cost COLUMN]\n");
    summary_->footer(
        "Reads any database of OMPL's schema (a running job's too), read-only.\n"
        "A suite: two or more experiments, a problem sweep's or a problem set's (one base\n"
        "name), or all of the database's (docs/statistics.md).\n"
        "Exit status: 0 done; 1 the database could not be read; 2 a usage error, no\n"
        "experiment of that name, no suite, or a cost column the runs lack.");
    summary_
        ->add_option_function<std::string>(
            "DB", [this](const std::string& database) { setDatabase(database); }, "the database")
        ->type_name("");
    summary_
        ->add_option_function<std::string>(
            "--experiment", [this](const std::string& name) { commandLine_.experiment = name; },
            "only the experiments of this name")
        ->type_name("NAME")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    summary_->add_flag_function(
        "--suite", [this](std::int64_t) { commandLine_.suite = true; },
        "the views over each problem set instead (docs/statistics.md)");
    addCostOption(*summary_);
}

void CommandParser::addCostOption(CLI::App& command) {
    command
        .add_option_function<std::string>(
            "--cost", [this](const std::string& column) { commandLine_.costColumn = column; },
            "a problem's cost: this run attribute's median (default: the time)")
        ->type_name("COLUMN")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void CommandParser::addCompare() {
    compare_ = app_.add_subcommand("compare", "what changed significantly between two studies");
    formatter_->setUsage(compare_, "Usage: bench_mpi compare BASE.db NEW.db [--cost COLUMN]\n");
    compare_->footer(
        "Matches experiments and planners by name; per pair: success (Fisher's exact test),\n"
        "median time and final cost (Mann-Whitney U, Vargha-Delaney A12), Holm-corrected per\n"
        "experiment and measure. Over 6 or more experiments in common, the verdict is the\n"
        "suite's: per planner, Wilcoxon's signed-rank test on the per-problem median costs,\n"
        "Holm-corrected over the planners (docs/statistics.md).\n"
        "Exit status: 0 no significant regression; 1 something got significantly worse;\n"
        "2 a usage error, a database that cannot be read, or nothing in common.");
    compare_
        ->add_option_function<std::string>(
            "BASE.db", [this](const std::string& database) { setDatabase(database); },
            "the study before")
        ->type_name("");
    compare_
        ->add_option_function<std::string>(
            "NEW.db", [this](const std::string& next) { commandLine_.inputs = {next}; },
            "the study after")
        ->type_name("");
    addCostOption(*compare_);
}

void CommandParser::addReport() {
    report_ = app_.add_subcommand("report", "write one HTML page of databases' results");
    formatter_->setUsage(report_, "Usage: bench_mpi report DB... [-o FILE.html]\n");
    report_->footer(
        "The page opens from file:// in a browser, with no server and no network.\n"
        "Exit status: 0 done; 1 a database could not be read or the page not written;\n"
        "2 a usage error.");
    report_
        ->add_option_function<std::vector<std::string>>(
            "DB", [this](const std::vector<std::string>& files) { setInputs(files); },
            "the databases")
        ->type_name("");
    report_
        ->add_option_function<std::string>(
            "-o,--output", [this](const std::string& page) { commandLine_.reportFile = page; },
            "the page to write (default: next to the first database, .html)")
        ->type_name("FILE.html")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void CommandParser::parse(const std::vector<std::string>& arguments) {
    try {
        // CLI11 takes the arguments in reverse order.
        std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
        app_.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        commandLine_.command = Command::Help;
        commandLine_.helpText = app_.help();  // that of the subcommand given, if any
        return;
    } catch (const CLI::ParseError& e) {
        throw usageError(commandGiven(), e.what());
    }
    const CLI::App& command = commandGiven();
    rejectLeftovers(command);
    if (&command != &app_) rejectTopLevelArguments(command);
    chooseCommand();
}

const CLI::App& CommandParser::commandGiven() const {
    for (const CLI::App* subcommand : {check_, import_, merge_, summary_, compare_, report_})
        if (subcommand->parsed()) return *subcommand;
    return app_;
}

std::string CommandParser::commandName(const CLI::App& command) const {
    return &command == &app_ ? kProgram : std::string(kProgram) + " " + command.get_name();
}

UsageError CommandParser::usageError(const CLI::App& command, const std::string& message) const {
    const std::string name = commandName(command);
    return UsageError(
        message, formatter_->make_usage(&command, name) + "Run '" + name + " --help' for more.\n");
}

// What CLI11 left over: an option of another command, an unknown option, or one argument more.
void CommandParser::rejectLeftovers(const CLI::App& command) const {
    for (const std::string& leftover : command.remaining()) {
        if (leftover.size() < 2 || leftover[0] != '-') continue;
        const std::string option = leftover.substr(0, leftover.find('='));
        for (const CLI::App* other : allCommands())
            if (other != &command && other->get_option_no_throw(option) != nullptr)
                throw usageError(command, option + " is an option of '" + commandName(*other) +
                                              "', not of '" + commandName(command) + "'");
        throw usageError(command, "unknown option '" + option + "'");
    }
    if (!command.remaining().empty())
        throw usageError(command, "unexpected argument '" + command.remaining().front() + "'");
}

// The arguments before a subcommand are the top-level command's; the subcommand takes only the
// options it has too (bench_mpi --verbose check JOB.cfg).
void CommandParser::rejectTopLevelArguments(const CLI::App& subcommand) const {
    for (const CLI::Option* option : app_.get_options()) {
        if (option->count() == 0) continue;
        if (option->get_positional())
            throw usageError(subcommand, "unexpected argument '" + option->results().front() + "'");
        if (subcommand.get_option_no_throw(option->get_name()) == nullptr)
            throw usageError(subcommand, option->get_name() + " is an option of '" +
                                             commandName(app_) + "', not of '" +
                                             commandName(subcommand) + "'");
    }
}

void CommandParser::chooseCommand() {
    const CLI::App& command = commandGiven();
    if (&command == summary_) {
        commandLine_.command = Command::Summary;
        if (commandLine_.database.empty()) throw usageError(command, "'summary' needs a database");
        if (commandLine_.suite && commandLine_.experiment)
            throw usageError(command, "--suite and --experiment exclude each other");
        if (commandLine_.costColumn && !commandLine_.suite)
            throw usageError(command, "--cost is an option of 'summary --suite'");
        return;
    }
    if (&command == compare_) {
        commandLine_.command = Command::Compare;
        if (commandLine_.database.empty() || commandLine_.inputs.empty())
            throw usageError(command, "'compare' needs two databases, BASE.db and NEW.db");
        return;
    }
    if (&command == report_) {
        commandLine_.command = Command::Report;
        if (commandLine_.inputs.empty()) throw usageError(command, "'report' needs a database");
        return;
    }
    if (&command == import_ || &command == merge_) {
        commandLine_.command = &command == import_ ? Command::Import : Command::Merge;
        if (commandLine_.database.empty() || commandLine_.inputs.empty())
            throw usageError(
                command, "'" + command.get_name() + "' needs a database and " +
                             (&command == import_ ? "the logs to add" : "the databases to add"));
        return;
    }
    // Each mode counts once, however often it was given.
    const int modesGiven =
        int{dryRun_->count() > 0} + int{listPlanners_->count() > 0} + int{version_->count() > 0};
    if (modesGiven > 1)
        throw usageError(command, "--dry-run, --list-planners and --version exclude each other");
    if (&command == check_)
        commandLine_.command = Command::Check;
    else if (*dryRun_)
        commandLine_.command = Command::DryRun;
    else if (*listPlanners_)
        commandLine_.command = Command::ListPlanners;
    else if (*version_)
        commandLine_.command = Command::Version;
    const bool needsJob = commandLine_.command == Command::Run ||
                          commandLine_.command == Command::DryRun ||
                          commandLine_.command == Command::Check;
    if (needsJob && commandLine_.jobFile.empty()) throw usageError(command, "no job file given");
    if (!needsJob && *jobOfRun_)
        throw usageError(command, "unexpected argument '" + jobOfRun_->results().front() + "'");
}

}  // namespace

UsageError::UsageError(const std::string& message, std::string usage)
    : std::runtime_error(message), usage_(std::move(usage)) {}

std::string usageText() {
    CommandLine unused;
    return CommandParser(unused).topLevelHelp();
}

CommandLine parseCommandLine(const std::vector<std::string>& arguments) {
    CommandLine commandLine;
    CommandParser(commandLine).parse(arguments);
    return commandLine;
}

int benchMpiMain(int argc, char** argv) {
    // A broken pipe (a run or helper that died) is an error to handle, not a reason to die.
    std::signal(SIGPIPE, SIG_IGN);
    if (argc == 2 && std::string(argv[1]) == kSandboxHelperArgument) return runSandboxHelper();
    try {
        return runCommand(parseCommandLine(std::vector<std::string>(argv + 1, argv + argc)));
    } catch (const UsageError& e) {
        std::cerr << "bench_mpi: " << e.what() << "\n" << e.usage();
        return 2;
    }
}

}  // namespace bench_mpi
