#include <unistd.h>

#include <iostream>
#include <random>

#include <ompl/util/Console.h>

#include "bench_mpi/recorder.hpp"
#include "commands.hpp"
#include "prepared_job.hpp"
#include "progress_line.hpp"

namespace bench_mpi {
namespace {

std::uint64_t chooseSeed() {
    std::random_device device;
    const std::uint64_t seed = (static_cast<std::uint64_t>(device()) << 31) ^ device();
    return seed == 0 ? 1 : seed;
}

// Output folders are created; a database that exists is refused before any run.
ResultStore createStore(const OutputFiles& files) {
    std::error_code error;
    for (const auto& folder : {files.database.parent_path(), files.pathsDir}) {
        if (!folder.empty()) std::filesystem::create_directories(folder, error);
        if (error)
            throw JobError(
                {}, "cannot create output folder " + folder.string() + ": " + error.message());
    }
    try {
        return ResultStore::create(files.database);
    } catch (const StoreError& e) {
        throw JobError({}, e.what());
    }
}

bool exactlySolved(const RunRecord& run) {
    const auto solved = run.properties.find("solved BOOLEAN");
    return solved != run.properties.end() && solved->second == "1";
}

}  // namespace

int runJob(const CommandLine& commandLine) {
    const auto prepared = prepareJob(commandLine.jobFile);
    const Job& job = prepared->job;
    const std::uint64_t seed = job.seed ? *job.seed : chooseSeed();
    if (!job.seed)
        std::cerr << "seed " << seed << " (add `seed = " << seed
                  << "` to [benchmark] to repeat these runs)\n";

    const OutputFiles files = outputFilesFor(job, commandLine.outPrefix);
    JobRecorder recorder(job, seed, files, createStore(files));
    recorder.recordNode(describeLocalNode());
    for (const ExperimentSetupRecord& setup : prepared->setups) recorder.recordSetup(setup);

    const TaskMatrix matrix(job, seed, commandLine.order);
    ProgressLine progress(std::cerr, isatty(STDERR_FILENO), matrix.size());
    // Planners' own messages would drown the progress line.
    if (!commandLine.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const Task& task : matrix.tasks()) {
        recorder.taskStarted(task);
        const RunRecord run = prepared->runner->run(task);
        recorder.recordRun(task, run);
        progress.runFinished(!exactlySolved(run));
    }
    progress.finish();
    recorder.finish();
    std::cerr << "database: " << files.database.string() << "\n";
    for (const auto& log : files.logs) std::cerr << "log: " << log.string() << "\n";
    return 0;
}

}  // namespace bench_mpi
