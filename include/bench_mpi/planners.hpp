#pragma once
// The planners a job can name: OMPL.app's short names for every planner OMPL 1.5.2 ships,
// plus names for those OMPL.app cannot reach, plus those of later OMPL releases that the OMPL
// in use has (docs/planners.md). Geometric planners plan geometric problems and
// control planners kinodynamic (`control =`) ones; rrt, est, kpiece, pdst and sst name one of
// each, so a name is looked up with the problem's kind. Parameters go through OMPL's own
// ParamSet, so every parameter a planner declares is settable and nothing else is. Plugins
// (shared libraries written against bench_mpi/plugin.hpp) add geometric planners of their own.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "bench_mpi/config.hpp"

namespace bench_mpi {

enum class PlannerKind { Geometric, Control };

// "geometric" or "control".
const char* kindName(PlannerKind kind);

struct PlannerEntry {
    std::string shortName;  // as written in [planner], lower case
    std::string className;  // "ompl::geometric::RRTConnect", for listings
    // Called with a control::SpaceInformation for a control planner.
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)> allocate;
    PlannerKind kind = PlannerKind::Geometric;
    // What brought it, for --list-planners: "OMPL 1.7.0", the release that added it ("OMPL
    // 1.5.2" for those every OMPL bench_mpi builds against has), or "plugin libmine.so".
    std::string origin{};
};

class PlannerRegistry {
  public:
    // Every planner of the OMPL in use that can be built from a SpaceInformation alone: of
    // OMPL 1.5.2, all the geometric ones and every control planner but LTLPlanner (which needs
    // an LTL specification and a product graph); of later releases, those docs/planners.md
    // lists.
    static PlannerRegistry builtin();

    // Throws std::invalid_argument if the name is taken for the entry's kind.
    void add(PlannerEntry entry);
    // nullptr if unknown.
    const PlannerEntry* find(std::string_view shortName, PlannerKind kind) const;
    // The names of one kind, sorted.
    std::vector<std::string> names(PlannerKind kind) const;
    // Every entry, sorted by name, then geometric before control: what --list-planners shows.
    std::vector<const PlannerEntry*> entries() const;

  private:
    std::vector<PlannerEntry> entries_;
};

// Adds the planners of a plugin library (see bench_mpi/plugin.hpp) to `registry`: all of them,
// or none when one is bad. The library stays loaded for the life of the process. Throws
// std::runtime_error, "cannot load plugin <library>: <why>", when the library cannot be opened,
// has no entry point, was built for another plugin API version, or names a planner with an
// empty name, a '.', upper-case letters, or a name that is already registered.
void loadPlugin(PlannerRegistry& registry, const std::filesystem::path& library);

// The registry a job's runs use: the built-in planners, then those of the job's `plugin` lines in
// file order, then those of `extraPlugins` (--plugin). Throws JobError for a plugin that cannot
// be loaded: at its line, or at "--plugin" for an extra one.
PlannerRegistry plannerRegistryFor(const Job& job,
                                   const std::vector<std::filesystem::path>& extraPlugins);

// Allocates the planner instance `spec` describes on `si`, with its name and parameters set:
// a control planner when `si` is a control::SpaceInformation, else a geometric one. Throws
// JobError at the spec's line for an unknown planner, one of the other kind, or one that the
// OMPL in use lacks (the message names the release that has it), and at the
// parameter's line for a parameter the planner does not declare (the message lists those it
// does) or a value it rejects.
ompl::base::PlannerPtr makePlanner(const PlannerRegistry& registry, const PlannerSpec& spec,
                                   const ompl::base::SpaceInformationPtr& si);

}  // namespace bench_mpi
