#pragma once
// The [problem] keys of a robot problem (docs/robots.md): urdf, srdf, scene and request, or a
// whole set of MotionBenchMaker problems (`problems =`), the planning group, start and goal.
// Only names and files are read here; the robot module reads what the files hold.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

// Whether a declared [problem] key belongs to robot problems only.
bool isRobotProblemKey(std::string_view key);
// The robot problems' keys, for the list of declared [problem] keys.
const std::vector<std::string_view>& robotProblemKeys();

// A robot problem from its [problem] settings (`urdf` among them). Rigid-body keys (robot,
// world, start.x, volume.*, control, ...) are errors at their line. For a set, scene and request
// stay empty: problemSet lists them.
RobotSceneSpec readRobotScene(const std::vector<Setting>& settings, const SourceLocation& missingAt,
                              const std::filesystem::path& jobFolder);

// One problem of a set: the pair sceneNNNN.yaml + requestNNNN.yaml of one number.
struct SetProblem {
    std::string number;  // as the file names write it: "0001"
    JobFile scene, request;
};

// The problems a `problems =` folder holds, by number, narrowed to `problems.numbers` and
// `problems.count`; nothing when the settings have no `problems`. An unreadable or empty folder,
// a scene without its request (or the other way round), or a chosen number the folder lacks is a
// JobError at its line.
std::vector<SetProblem> problemSet(const std::vector<Setting>& settings,
                                   const std::filesystem::path& jobFolder);

// The set's name when the job gives none: the folder's name, with each character a name may not
// hold as '_'.
std::string setNameOf(const Setting& problems);

// The experiment parameter that numbers a set's problems, and the key in their names
// ("box_panda_problem=0001"), so that summary and the report group them under the set's name as
// they group a sweep's experiments.
inline constexpr std::string_view kSetNumberParameter = "problem";

}  // namespace bench_mpi::config
