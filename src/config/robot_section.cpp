#include "robot_section.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>
#include <tuple>
#include <utility>

#include "cfg_text.hpp"
#include "problem_section.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi::config {
namespace {

const std::vector<std::string_view> kRobotKeys = {"urdf",           "srdf",
                                                  "scene",          "request",
                                                  "problems",       "problems.numbers",
                                                  "problems.count", "problems.invalid",
                                                  "group",          "start",
                                                  "goal",           "collision_checker",
                                                  "ignored_joints"};

// The [problem] keys that describe a rigid body, which a robot problem has no use for.
bool isRigidBodyKey(std::string_view key) {
    const KeyList exact = {"robot", "world", "control", "statespace", "turningradius"};
    for (const std::string_view prefix : {"start.", "goal.", "volume."})
        if (key.substr(0, prefix.size()) == prefix) return true;
    return contains(exact, key);
}

JobFile fileOf(const Setting& setting, const std::filesystem::path& jobFolder) {
    return JobFile{pathValue(setting, jobFolder), setting.value, setting.where};
}

// "a, b c" -> {"a", "b", "c"}: values separated by commas and blanks.
std::vector<std::string> words(std::string_view text) {
    std::vector<std::string> result;
    std::string word;
    for (const char c : text) {
        if (c == ',' || c == ' ' || c == '\t') {
            if (!word.empty()) result.push_back(std::exchange(word, {}));
            continue;
        }
        word += c;
    }
    if (!word.empty()) result.push_back(word);
    return result;
}

bool isJointName(std::string_view word) {
    return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
               c == '/';
    });
}

JointTarget readTarget(const Setting& setting) {
    JointTarget target;
    target.where = setting.where;
    const std::vector<std::string> items = words(setting.value);
    const std::string usage =
        ": give an SRDF group state of the planning group (`" + setting.key +
        " = ready`), joint values (`" + setting.key +
        " = joint1=0.3, joint4=-2`) or a value for each of the group's variables in its order";
    if (items.empty()) throw JobError(setting.where, setting.key + " is empty" + usage);
    if (setting.value.find('=') != std::string::npos) {
        for (const std::string& item : items) {
            const std::size_t equals = item.find('=');
            const std::optional<double> value =
                equals == std::string::npos ? std::nullopt : numberText(item.substr(equals + 1));
            if (!value || !isJointName(item.substr(0, equals)))
                throw JobError(setting.where, quotedSetting(setting) + ": '" + item +
                                                  "' is not JOINT=VALUE" + usage);
            const std::string joint = item.substr(0, equals);
            for (const auto& [earlier, unused] : target.jointValues)
                if (earlier == joint)
                    throw JobError(setting.where,
                                   quotedSetting(setting) + " names " + joint + " twice");
            target.jointValues.emplace_back(joint, *value);
        }
        return target;
    }
    if (numberText(items.front())) {
        for (const std::string& item : items) {
            const std::optional<double> value = numberText(item);
            if (!value)
                throw JobError(setting.where,
                               quotedSetting(setting) + ": '" + item + "' is not a number" + usage);
            target.groupValues.push_back(*value);
        }
        return target;
    }
    if (items.size() != 1 || !isJointName(items.front()))
        throw JobError(setting.where,
                       quotedSetting(setting) + " is not a group state's name" + usage);
    target.groupState = items.front();
    return target;
}

// `problems.numbers`: "5", "1..20", "3, 7, 12" or a mix; each a whole number from 0.
std::vector<std::uint64_t> chosenNumbers(const Setting& setting) {
    std::vector<std::uint64_t> numbers;
    const auto bad = [&](const std::string& why) {
        return JobError(setting.where, quotedSetting(setting) + ": " + why +
                                           "; give numbers and ranges of the set's problems, "
                                           "as in `problems.numbers = 1..20, 25`");
    };
    const auto whole = [&](std::string_view text) {
        const std::optional<std::int64_t> value = integerText(text);
        if (!value || *value < 0) throw bad("'" + std::string(text) + "' is not a whole number");
        return static_cast<std::uint64_t>(*value);
    };
    for (const std::string& item : words(setting.value)) {
        const std::size_t dots = item.find("..");
        if (dots == std::string::npos) {
            numbers.push_back(whole(item));
            continue;
        }
        const std::uint64_t first = whole(item.substr(0, dots));
        const std::uint64_t last = whole(item.substr(dots + 2));
        if (last < first) throw bad("the range " + item + " runs backwards");
        if (last - first > 1000000) throw bad("the range " + item + " is longer than any set");
        for (std::uint64_t n = first; n <= last; ++n) numbers.push_back(n);
    }
    if (numbers.empty()) throw bad("no number given");
    std::sort(numbers.begin(), numbers.end());
    numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
    return numbers;
}

// The scene and request files of a folder, by number (as a number) and as written.
struct SetFiles {
    std::map<std::uint64_t, std::string> scenes, requests;  // number -> its digits as written
};

SetFiles setFiles(const Setting& setting, const std::filesystem::path& folder) {
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error))
        throw JobError(
            setting.where,
            quotedSetting(setting) + ": " + folder.string() +
                (std::filesystem::exists(folder, error) ? " is not a folder" : " does not exist") +
                " (a set is a folder of sceneNNNN.yaml and "
                "requestNNNN.yaml, as MotionBenchMaker writes them)");
    static const std::regex kProblemFile("(scene|request)([0-9]{1,9})\\.yaml");
    SetFiles files;
    std::filesystem::directory_iterator entries(folder, error);
    if (error)
        throw JobError(setting.where, quotedSetting(setting) + ": cannot list " + folder.string() +
                                          ": " + error.message());
    for (const auto& entry : entries) {
        const std::string name = entry.path().filename().string();
        std::smatch match;
        if (!std::regex_match(name, match, kProblemFile)) continue;
        auto& byNumber = match[1] == "scene" ? files.scenes : files.requests;
        const std::uint64_t number = std::stoull(match[2]);
        const auto [earlier, added] = byNumber.emplace(number, match[2]);
        if (!added)
            throw JobError(setting.where, quotedSetting(setting) + ": " + folder.string() +
                                              " holds both " + std::string(match[1]) +
                                              earlier->second + ".yaml and " + name);
    }
    return files;
}

}  // namespace

bool isRobotProblemKey(std::string_view key) { return contains(kRobotKeys, key); }

const std::vector<std::string_view>& robotProblemKeys() { return kRobotKeys; }

RobotSceneSpec readRobotScene(const std::vector<Setting>& settings, const SourceLocation& missingAt,
                              const std::filesystem::path& jobFolder) {
    const Setting& urdf = *findSetting(settings, "urdf");
    for (const Setting& setting : settings)
        if (isRigidBodyKey(setting.key))
            throw JobError(setting.where, setting.key + " does not apply to a robot problem (" +
                                              quotedSetting(urdf) + ", line " +
                                              std::to_string(urdf.where.line) +
                                              "): the robot moves in its joint space");
    RobotSceneSpec robot;
    robot.urdf = fileOf(urdf, jobFolder);
    const Setting* srdf = findSetting(settings, "srdf");
    if (!srdf)
        throw JobError(missingAt,
                       "missing srdf: a robot problem needs the robot's SRDF beside its URDF "
                       "(its planning groups and the link pairs that are never checked)");
    robot.srdf = fileOf(*srdf, jobFolder);

    const Setting* scene = findSetting(settings, "scene");
    const Setting* request = findSetting(settings, "request");
    const Setting* problems = findSetting(settings, "problems");
    if (problems && (scene || request)) {
        const Setting& single = scene ? *scene : *request;
        throw JobError(single.where, single.key + " and problems (line " +
                                         std::to_string(problems->where.line) +
                                         ") both name the problem: give scene and request for "
                                         "one problem, or problems for a whole set");
    }
    if (!problems) {
        if (!scene || !request)
            throw JobError(scene || request ? (scene ? scene : request)->where : missingAt,
                           std::string("missing ") + (scene ? "request" : "scene") +
                               ": a robot problem needs scene and request (a planning scene and "
                               "a motion plan request), or problems = a folder of them");
        robot.scene = fileOf(*scene, jobFolder);
        robot.request = fileOf(*request, jobFolder);
        for (const char* key : {"problems.numbers", "problems.count", "problems.invalid"})
            if (const Setting* s = findSetting(settings, key))
                throw JobError(s->where, s->key + " has no effect without problems (a set)");
    }
    if (const Setting* invalid = findSetting(settings, "problems.invalid")) {
        if (invalid->value != "skip" && invalid->value != "error")
            throw JobError(invalid->where,
                           quotedSetting(*invalid) +
                               " is neither skip nor error (what a problem with an invalid start "
                               "or goal does: stop the job, the default, or stay out of it)");
        robot.skipInvalid = invalid->value == "skip";
    }
    if (const Setting* group = findSetting(settings, "group")) {
        if (!isJointName(group->value))
            throw JobError(group->where, quotedSetting(*group) + " is not a group's name");
        robot.group = *group;
    }
    if (const Setting* ignored = findSetting(settings, "ignored_joints")) {
        robot.ignoredJoints = words(ignored->value);
        robot.ignoredJointsAt = ignored->where;
        for (const std::string& joint : robot.ignoredJoints)
            if (!isJointName(joint))
                throw JobError(ignored->where,
                               quotedSetting(*ignored) + ": '" + joint + "' is not a joint's name");
        if (robot.ignoredJoints.empty())
            throw JobError(ignored->where,
                           "ignored_joints is empty; name the joints the "
                           "states name that the robot lacks");
    }
    robot.collisionBackendAt = urdf.where;
    if (const Setting* checker = findSetting(settings, "collision_checker")) {
        if (checker->value != "fcl" && checker->value != "vamp")
            throw JobError(checker->where,
                           quotedSetting(*checker) +
                               " is neither fcl nor vamp (what checks states and motions while "
                               "the robot plans: FCL on the meshes, the default, or VAMP's "
                               "spheres)");
        robot.collisionBackend =
            checker->value == "vamp" ? RobotCollisionBackend::Vamp : RobotCollisionBackend::Fcl;
        robot.collisionBackendAt = checker->where;
    }
    if (const Setting* start = findSetting(settings, "start")) robot.start = readTarget(*start);
    if (const Setting* goal = findSetting(settings, "goal")) robot.goal = readTarget(*goal);
    return robot;
}

std::vector<SetProblem> problemSet(const std::vector<Setting>& settings,
                                   const std::filesystem::path& jobFolder) {
    const Setting* problems = findSetting(settings, "problems");
    if (!problems) return {};
    const std::filesystem::path folder = pathValue(*problems, jobFolder);
    const SetFiles files = setFiles(*problems, folder);
    for (const auto& [mine, other, missing] :
         {std::tuple{&files.scenes, &files.requests, "request"},
          std::tuple{&files.requests, &files.scenes, "scene"}}) {
        for (const auto& [number, digits] : *mine)
            if (other->count(number) == 0)
                throw JobError(problems->where, quotedSetting(*problems) + ": problem " + digits +
                                                    " of " + folder.string() + " has no " +
                                                    missing + digits + ".yaml");
    }
    if (files.scenes.empty())
        throw JobError(problems->where, quotedSetting(*problems) + ": " + folder.string() +
                                            " holds no sceneNNNN.yaml and requestNNNN.yaml");

    std::vector<std::uint64_t> numbers;
    for (const auto& [number, digits] : files.scenes) numbers.push_back(number);
    if (const Setting* chosen = findSetting(settings, "problems.numbers")) {
        numbers = chosenNumbers(*chosen);
        for (const std::uint64_t number : numbers)
            if (files.scenes.count(number) == 0)
                throw JobError(chosen->where, quotedSetting(*chosen) + ": " + folder.string() +
                                                  " has no problem " + std::to_string(number) +
                                                  " (it has " +
                                                  std::to_string(files.scenes.size()) +
                                                  ", numbered " + files.scenes.begin()->second +
                                                  " to " + files.scenes.rbegin()->second + ")");
    }
    if (const Setting* count = findSetting(settings, "problems.count")) {
        const std::optional<std::uint64_t> first = decimalDigits(*count);
        if (!first || *first == 0)
            throw JobError(count->where, quotedSetting(*count) +
                                             " is not a count of problems (a whole number from 1)");
        if (*first < numbers.size()) numbers.resize(*first);
    }

    std::vector<SetProblem> set;
    for (const std::uint64_t number : numbers) {
        SetProblem problem;
        problem.number = files.scenes.at(number);
        const std::string prefix = problems->value + (problems->value.back() == '/' ? "" : "/");
        problem.scene = JobFile{folder / ("scene" + problem.number + ".yaml"),
                                prefix + "scene" + problem.number + ".yaml", problems->where};
        problem.request =
            JobFile{folder / ("request" + files.requests.at(number) + ".yaml"),
                    prefix + "request" + files.requests.at(number) + ".yaml", problems->where};
        set.push_back(std::move(problem));
    }
    return set;
}

std::string setNameOf(const Setting& problems) {
    std::string name = std::filesystem::path(problems.value).lexically_normal().filename().string();
    if (name.empty())
        name = std::filesystem::path(problems.value).lexically_normal().parent_path().filename();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !isExperimentNameCharacter(c); }, '_');
    if (name.empty() || name.front() == '-' || name.front() == '.' || name.front() == '+')
        name = "set" + name;
    return name;
}

}  // namespace bench_mpi::config
