#include "memory_cgroup.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/random.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "bench_mpi/sandbox.hpp"
#include "bench_mpi/wire.hpp"  // systemError

namespace bench_mpi::sandbox {
namespace {

namespace fs = std::filesystem;

constexpr double kEmptySeconds = 10;

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Writes `text` to a cgroup file in one write(), as the kernel wants it; errno on failure.
int writeText(const fs::path& file, const std::string& text) {
    const int fd = open(file.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return errno;
    const ssize_t written = write(fd, text.data(), text.size());
    const int error = written == static_cast<ssize_t>(text.size()) ? 0 : errno;
    close(fd);
    return error;
}

void writeOrThrow(const fs::path& file, const std::string& text) {
    if (const int error = writeText(file, text)) {
        errno = error;
        throw systemError("cannot write " + text + " to " + file.string());
    }
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    return {std::istream_iterator<std::string>(in), {}};
}

bool hasWord(const std::string& text, const std::string& word) {
    for (const std::string& each : words(text))
        if (each == word) return true;
    return false;
}

std::uint64_t numberIn(const fs::path& file) {
    std::uint64_t value = 0;
    std::ifstream(file) >> value;
    return value;
}

// A random name part, to tell the cgroups one process makes from those of others.
std::string newCgroupTag() {
    std::uint64_t bits = 0;
    if (getrandom(&bits, sizeof bits, 0) != sizeof bits)
        bits =
            static_cast<std::uint64_t>(getpid()) ^
            static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(bits));
    return text;
}

// Whether `directory`'s children get the memory controller, enabling it if need be (which the
// kernel refuses while the cgroup has processes, unless it is the root).
bool givesChildrenMemory(const fs::path& directory) {
    const fs::path control = directory / "cgroup.subtree_control";
    return hasWord(readText(control), "memory") || writeText(control, "+memory") == 0;
}

// Where a process makes its runs' cgroups, and the cgroup it is in itself.
struct Placement {
    fs::path parent, home;
};

// On cgroup v2, the cgroup whose children the runs' cgroups are: this process's own, if it
// can give them the memory controller; else its parent, if this process is in a leaf that
// it (or the worker that started it) moved into; else its own after moving itself into a
// leaf, if it is alone in it. nullopt if none.
std::optional<Placement> v2Placement(const fs::path& own, const fs::path& mount) {
    if (givesChildrenMemory(own)) return Placement{own, own};
    if (own != mount && givesChildrenMemory(own.parent_path()))
        return Placement{own.parent_path(), own};
    const std::vector<pid_t> members = pidsIn(readText(own / "cgroup.procs"));
    if (members != std::vector<pid_t>{getpid()}) return std::nullopt;
    const fs::path leaf = own / ("bench_mpi-" + newCgroupTag());
    std::error_code error;
    if (!fs::create_directory(leaf, error)) return std::nullopt;
    if (writeText(leaf / "cgroup.procs", "0") == 0) {
        if (givesChildrenMemory(own)) return Placement{own, leaf};
        writeText(own / "cgroup.procs", "0");  // back where it was
    }
    fs::remove(leaf, error);
    return std::nullopt;
}

const std::string kRunCgroupPrefix = "bench_mpi-run-";

// Kills every process in the cgroup until none is left: cgroup.kill where the kernel has it
// (Linux 5.14), else by pid from cgroup.procs, pass after pass (a process forked meanwhile is
// met by the next). A killed process leaves cgroup.procs when it dies, reaped or not. Gives
// up after kEmptySeconds: processes stuck in the kernel end later, the cgroup stays.
void emptyCgroup(const fs::path& directory) {
    const bool killAtOnce = writeText(directory / "cgroup.kill", "1") == 0;
    const auto start = std::chrono::steady_clock::now();
    while (true) {
        const std::vector<pid_t> alive = pidsIn(readText(directory / "cgroup.procs"));
        if (alive.empty()) return;
        if (!killAtOnce)
            for (const pid_t pid : alive) ::kill(pid, SIGKILL);
        if (std::chrono::steady_clock::now() - start > std::chrono::duration<double>(kEmptySeconds))
            return;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

// Held while a run's cgroup is made or abandoned ones are removed: no cgroup is taken for
// abandoned between its making and its owner's lock on it.
class ParentLock {
  public:
    explicit ParentLock(const fs::path& parent)
        : fd_(open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
        if (fd_ >= 0) flock(fd_, LOCK_EX);
    }
    ~ParentLock() {
        if (fd_ >= 0) close(fd_);
    }
    ParentLock(const ParentLock&) = delete;
    ParentLock& operator=(const ParentLock&) = delete;

  private:
    int fd_;
};

// Empties and removes the runs' cgroups under `parent` that no RunCgroup holds locked: those
// of helpers that died (a lock ends with its process).
void removeUnlocked(const fs::path& parent) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(parent, error)) {
        if (entry.path().filename().string().rfind(kRunCgroupPrefix, 0) != 0) continue;
        const int fd = open(entry.path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0) continue;
        if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
            emptyCgroup(entry.path());
            fs::remove(entry.path(), error);
        }
        close(fd);
    }
}

// The mount point of a mountinfo line ("id parent dev root mountpoint options ... - type
// source superoptions") whose type is `type`, with its root, and its superoptions.
struct Mount {
    fs::path root, point;
    std::string superOptions;
};

std::vector<Mount> mountsOfType(const std::string& mountinfo, const std::string& type) {
    std::vector<Mount> found;
    std::istringstream lines(mountinfo);
    std::string line;
    while (std::getline(lines, line)) {
        const std::vector<std::string> fields = words(line);
        std::size_t dash = 6;
        while (dash < fields.size() && fields[dash] != "-") ++dash;
        if (dash + 3 >= fields.size() || fields[dash + 1] != type) continue;
        found.push_back({fields[3], fields[4], fields[dash + 3]});
    }
    return found;
}

// The directory of cgroup `path` (as /proc/self/cgroup names it) on `mount`, if it is
// inside the mount's root.
std::optional<fs::path> directoryOn(const Mount& mount, const std::string& path) {
    const std::string root = mount.root.string();
    if (root != "/" && path != root && path.rfind(root + "/", 0) != 0) return std::nullopt;
    const std::string inside = root == "/" ? path : path.substr(root.size());
    return mount.point / fs::path(inside).relative_path();
}

}  // namespace

bool cgroupsDisabled() {
    const char* off = std::getenv(kNoCgroupVariable);
    return off && *off;
}

std::vector<pid_t> pidsIn(const std::string& procsText) {
    std::vector<pid_t> pids;
    std::istringstream in(procsText);
    pid_t pid = 0;
    while (in >> pid) pids.push_back(pid);
    return pids;
}

std::optional<std::uint64_t> keyedValue(const std::string& text, const std::string& key) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        const std::vector<std::string> fields = words(line);
        if (fields.size() == 2 && fields[0] == key) return std::stoull(fields[1]);
    }
    return std::nullopt;
}

std::vector<CgroupPlace> memoryCgroupsOf(const std::string& procSelfCgroup,
                                         const std::string& mountinfo) {
    std::vector<CgroupPlace> places;
    // Lines "hierarchy-id:controllers:path"; cgroup v2's is "0::path".
    std::istringstream lines(procSelfCgroup);
    std::string line, unified, v1Memory;
    while (std::getline(lines, line)) {
        const auto first = line.find(':'), second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos) continue;
        std::string controllers = line.substr(first + 1, second - first - 1);
        const std::string path = line.substr(second + 1);
        if (line.substr(0, first) == "0" && controllers.empty()) unified = path;
        std::replace(controllers.begin(), controllers.end(), ',', ' ');
        if (hasWord(controllers, "memory")) v1Memory = path;
    }
    if (!unified.empty())
        for (const Mount& mount : mountsOfType(mountinfo, "cgroup2"))
            if (const auto directory = directoryOn(mount, unified);
                directory && hasWord(readText(*directory / "cgroup.controllers"), "memory")) {
                places.push_back({CgroupVersion::V2, *directory});
                break;
            }
    if (!v1Memory.empty())
        for (const Mount& mount : mountsOfType(mountinfo, "cgroup")) {
            std::string options = mount.superOptions;
            std::replace(options.begin(), options.end(), ',', ' ');
            if (!hasWord(options, "memory")) continue;
            if (const auto directory = directoryOn(mount, v1Memory)) {
                places.push_back({CgroupVersion::V1, *directory});
                break;
            }
        }
    return places;
}

std::optional<RunCgroups> RunCgroups::find() {
    return findIn(memoryCgroupsOf(readText("/proc/self/cgroup"), readText("/proc/self/mountinfo")));
}

std::optional<RunCgroups> RunCgroups::findIn(const std::vector<CgroupPlace>& places) {
    for (const CgroupPlace& place : places) {
        std::optional<Placement> placement = Placement{place.directory, place.directory};
        if (place.version == CgroupVersion::V2) {
            // The mount point: the top of the directories above.
            fs::path mount = place.directory;
            while (mount.has_relative_path() &&
                   fs::exists(mount.parent_path() / "cgroup.controllers"))
                mount = mount.parent_path();
            placement = v2Placement(place.directory, mount);
        }
        if (!placement) continue;
        RunCgroups cgroups(place.version, placement->parent, placement->home);
        try {
            RunCgroup probe = cgroups.create(64u << 20);
            probe.oomKilled();  // throws where the kernel does not count OOM kills (< 4.13)
            return cgroups;
        } catch (const std::exception&) {
        }
    }
    return std::nullopt;
}

RunCgroups::RunCgroups(CgroupVersion version, std::filesystem::path parent,
                       std::filesystem::path home)
    : version_(version), parent_(std::move(parent)), home_(std::move(home)), tag_(newCgroupTag()) {}

RunCgroup RunCgroups::create(std::uint64_t limitBytes) {
    const fs::path directory = parent_ / (kRunCgroupPrefix + tag_ + "-" + std::to_string(made_++));
    const ParentLock parent(parent_);
    removeUnlocked(parent_);
    std::error_code error;
    if (!fs::create_directory(directory, error))
        throw std::runtime_error("cannot make the run's memory cgroup " + directory.string() +
                                 ": " + (error ? error.message() : "it exists"));
    RunCgroup cgroup(version_, directory, home_);  // removed again should a write fail
    const std::string limit = std::to_string(limitBytes);
    if (version_ == CgroupVersion::V2) {
        writeOrThrow(directory / "memory.max", limit);
        if (fs::exists(directory / "memory.swap.max"))
            writeOrThrow(directory / "memory.swap.max", "0");
    } else {
        writeOrThrow(directory / "memory.limit_in_bytes", limit);
        // Memory and swap together, where the kernel accounts swap: no swap.
        if (fs::exists(directory / "memory.memsw.limit_in_bytes"))
            writeOrThrow(directory / "memory.memsw.limit_in_bytes", limit);
    }
    return cgroup;
}

RunCgroup::RunCgroup(CgroupVersion version, std::filesystem::path directory,
                     std::filesystem::path home)
    : version_(version), directory_(std::move(directory)), home_(std::move(home)) {
    lockFd_ = open(directory_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (lockFd_ >= 0) flock(lockFd_, LOCK_EX | LOCK_NB);
    procsFd_ = open((directory_ / "cgroup.procs").c_str(), O_WRONLY | O_CLOEXEC);
    keptPeak_ = fs::exists(
        directory_ / (version_ == CgroupVersion::V2 ? "memory.peak" : "memory.max_usage_in_bytes"));
}

RunCgroup::RunCgroup(RunCgroup&& other) noexcept
    : version_(other.version_),
      directory_(std::move(other.directory_)),
      home_(std::move(other.home_)),
      lockFd_(other.lockFd_),
      procsFd_(other.procsFd_),
      sampledPeak_(other.sampledPeak_),
      keptPeak_(other.keptPeak_) {
    other.directory_.clear();
    other.procsFd_ = -1;
    other.lockFd_ = -1;
}

RunCgroup::~RunCgroup() {
    if (procsFd_ >= 0) close(procsFd_);
    if (!directory_.empty()) {
        empty();
        std::error_code error;
        fs::remove(directory_, error);  // what cannot be removed yet is swept later
    }
    if (lockFd_ >= 0) close(lockFd_);
}

int RunCgroup::join() const {
    if (procsFd_ < 0) return EBADF;
    return write(procsFd_, "0", 1) == 1 ? 0 : errno;
}

void RunCgroup::sample() {
    if (keptPeak_) return;
    const char* current =
        version_ == CgroupVersion::V2 ? "memory.current" : "memory.usage_in_bytes";
    sampledPeak_ = std::max(sampledPeak_, numberIn(directory_ / current));
}

std::uint64_t RunCgroup::peakBytes() const {
    if (!keptPeak_) return sampledPeak_;
    return numberIn(directory_ /
                    (version_ == CgroupVersion::V2 ? "memory.peak" : "memory.max_usage_in_bytes"));
}

void RunCgroup::resetPeak() {
    if (version_ == CgroupVersion::V1 &&
        writeText(directory_ / "memory.max_usage_in_bytes", "0") == 0)
        return;
    keptPeak_ = false;
    sampledPeak_ = 0;
    sample();
}

bool RunCgroup::oomKilled() const {
    const fs::path file =
        directory_ / (version_ == CgroupVersion::V2 ? "memory.events" : "memory.oom_control");
    const auto kills = keyedValue(readText(file), "oom_kill");
    if (!kills) throw std::runtime_error(file.string() + " does not count OOM kills");
    return *kills > 0;
}

void RunCgroup::empty() {
    // A run as root may have moved this process in: it goes back first, not to be killed.
    const std::vector<pid_t> members = pidsIn(readText(directory_ / "cgroup.procs"));
    if (std::find(members.begin(), members.end(), getpid()) != members.end())
        writeText(home_ / "cgroup.procs", "0");
    emptyCgroup(directory_);
}

void removeAbandonedRunCgroups(const std::filesystem::path& parent) {
    const ParentLock locked(parent);
    removeUnlocked(parent);
}

}  // namespace bench_mpi::sandbox
