#include "versioned_planners.hpp"

#include <algorithm>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <vector>

#include <ompl/config.h>
#include <ompl/control/SpaceInformation.h>

// Each header as the release that brought it ships it (docs/planners.md).
#if OMPL_VERSION_VALUE >= 1006000
#include <ompl/multilevel/planners/qmp/QMP.h>
#include <ompl/multilevel/planners/qmp/QMPStar.h>
#include <ompl/multilevel/planners/qrrt/QRRT.h>
#include <ompl/multilevel/planners/qrrt/QRRTStar.h>
#else
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#endif
#if OMPL_VERSION_VALUE >= 1007000
#include <ompl/geometric/planners/informedtrees/EIRMstar.h>
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#endif
#if OMPL_VERSION_VALUE >= 2000000
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>
#include <ompl/geometric/planners/rrt/ATRRT.h>
#include <ompl/geometric/planners/rrt/TRRTstar.h>
#endif

#include "bench_mpi/version.hpp"

namespace bench_mpi::planners {
namespace {

// Debian's ompl/config.h leaves OMPL_VERSION empty, so the version CMake found is what a run
// records; these must be one OMPL.
static_assert(OMPL_VERSION_VALUE == BENCH_MPI_OMPL_VERSION_VALUE,
              "ompl/config.h is of another OMPL than the one CMake found (OMPL_VERSION)");

constexpr int kOmpl160 = 1006000;
constexpr int kOmpl170 = 1007000;
constexpr int kOmpl200 = 2000000;

constexpr const char* kHybrid =
    "plans hybrid systems: it needs jump and flow sets and maps, which no kinodynamic "
    "(control =) problem of bench_mpi defines";

// Sorted by release, then name.
constexpr LaterPlanner kLaterPlanners[] = {
    {"qmp", "ompl::multilevel::QMP", PlannerKind::Geometric, kOmpl160, nullptr},
    {"qmpstar", "ompl::multilevel::QMPStar", PlannerKind::Geometric, kOmpl160, nullptr},
    {"qrrtstar", "ompl::multilevel::QRRTStar", PlannerKind::Geometric, kOmpl160, nullptr},
    {"strrtstar", "ompl::geometric::STRRTstar", PlannerKind::Geometric, kOmpl160,
     "plans in space and time: it needs a SpaceTimeStateSpace, which no problem of bench_mpi "
     "has"},
    {"eirmstar", "ompl::geometric::EIRMstar", PlannerKind::Geometric, kOmpl170, nullptr},
    {"eitstar", "ompl::geometric::EITstar", PlannerKind::Geometric, kOmpl170, nullptr},
    {"aorrtc", "ompl::geometric::AORRTC", PlannerKind::Geometric, kOmpl200, nullptr},
    {"atrrt", "ompl::geometric::ATRRT", PlannerKind::Geometric, kOmpl200, nullptr},
    {"blitstar", "ompl::geometric::BLITstar", PlannerKind::Geometric, kOmpl200, nullptr},
    {"trrtstar", "ompl::geometric::TRRTstar", PlannerKind::Geometric, kOmpl200, nullptr},
    {"hyrrt", "ompl::control::HyRRT", PlannerKind::Control, kOmpl200, kHybrid},
    {"hysst", "ompl::control::HySST", PlannerKind::Control, kOmpl200, kHybrid},
};

using Allocate = decltype(PlannerEntry::allocate);

// The entry of kLaterPlanners named `shortName`, which this OMPL has, built by `allocate`.
// Unused where the OMPL in use has none.
[[maybe_unused]] void addLater(PlannerRegistry& registry, std::string_view shortName,
                               Allocate allocate) {
    const LaterPlanner* later = findLaterPlanner(shortName, PlannerKind::Geometric);
    if (!later || later->unusable || later->since > OMPL_VERSION_VALUE)
        throw std::logic_error("no usable later planner '" + std::string(shortName) + "'");
    registry.add({later->shortName, later->className, std::move(allocate), later->kind,
                  omplRelease(later->since)});
}

template <class P>
void addLater(PlannerRegistry& registry, std::string_view shortName) {
    addLater(registry, shortName,
             [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
                 return std::make_shared<P>(si);
             });
}

#if OMPL_VERSION_VALUE >= 2000000
// OMPL 2.0's AORRTC frees its inner planner, which only setup() makes, when it is destroyed: one
// destroyed before setup (a job's parameter value it rejects) would crash bench_mpi.
class AORRTCSafeBeforeSetup : public ompl::geometric::AORRTC {
  public:
    using AORRTC::AORRTC;
    ~AORRTCSafeBeforeSetup() override {
        if (!aox_planner) aox_planner = std::make_shared<ompl::geometric::AOXRRTConnect>(si_);
    }
};
#endif

// Multi-level planners plan over a hierarchy of spaces; with the problem's space alone, over
// one level.
template <class P>
Allocate oneLevel(const char* name) {
    return [name](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
        std::vector<ompl::base::SpaceInformationPtr> levels{si};
        return std::make_shared<P>(levels, name);
    };
}

}  // namespace

const LaterPlanner* findLaterPlanner(std::string_view shortName, PlannerKind kind) {
    const auto it = std::find_if(std::begin(kLaterPlanners), std::end(kLaterPlanners),
                                 [&](const LaterPlanner& later) {
                                     return later.shortName == shortName && later.kind == kind;
                                 });
    return it == std::end(kLaterPlanners) ? nullptr : it;
}

std::string omplRelease(int versionValue) {
    return "OMPL " + std::to_string(versionValue / 1000000) + "." +
           std::to_string(versionValue / 1000 % 1000) + "." + std::to_string(versionValue % 1000);
}

void addVersionedPlanners(PlannerRegistry& registry) {
    const std::string baseline = omplRelease(kOmplBaseline);
#if OMPL_VERSION_VALUE >= 1006000
    namespace ml = ompl::multilevel;
    registry.add({"qrrt", "ompl::multilevel::QRRT", oneLevel<ml::QRRT>("QRRT"),
                  PlannerKind::Geometric, baseline});
    addLater(registry, "qrrtstar", oneLevel<ml::QRRTStar>("QRRTStar"));
    addLater(registry, "qmp", oneLevel<ml::QMP>("QMP"));
    addLater(registry, "qmpstar", oneLevel<ml::QMPStar>("QMPStar"));
#else
    registry.add({"qrrt", "ompl::geometric::QRRT", oneLevel<ompl::geometric::QRRT>("QRRT"),
                  PlannerKind::Geometric, baseline});
#endif
#if OMPL_VERSION_VALUE >= 1007000
    addLater<ompl::geometric::EITstar>(registry, "eitstar");
    addLater<ompl::geometric::EIRMstar>(registry, "eirmstar");
#endif
#if OMPL_VERSION_VALUE >= 2000000
    addLater<AORRTCSafeBeforeSetup>(registry, "aorrtc");
    addLater<ompl::geometric::ATRRT>(registry, "atrrt");
    addLater<ompl::geometric::BLITstar>(registry, "blitstar");
    addLater<ompl::geometric::TRRTstar>(registry, "trrtstar");
#endif
}

}  // namespace bench_mpi::planners
