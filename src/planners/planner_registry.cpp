#include "bench_mpi/planners.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include <ompl/control/SpaceInformation.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "bench_mpi/version.hpp"
#include "control_planners.hpp"
#include "versioned_planners.hpp"

namespace bench_mpi {
namespace {

namespace og = ompl::geometric;

template <class P>
PlannerEntry geometric(std::string shortName, std::string className) {
    return {std::move(shortName), "ompl::geometric::" + className,
            [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
                return std::make_shared<P>(si);
            },
            PlannerKind::Geometric};
}

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
    return text;
}

}  // namespace

PlannerRegistry PlannerRegistry::builtin() {
    PlannerRegistry registry;
    // OMPL.app 1.5.2's short names (its KNOWN_PLANNERS list), same classes.
    registry.add(geometric<og::RRTConnect>("rrtconnect", "RRTConnect"));
    registry.add(geometric<og::LazyRRT>("lazyrrt", "LazyRRT"));
    registry.add(geometric<og::LazyPRM>("lazyprm", "LazyPRM"));
    registry.add(geometric<og::KPIECE1>("kpiece", "KPIECE1"));
    registry.add(geometric<og::BKPIECE1>("bkpiece", "BKPIECE1"));
    registry.add(geometric<og::LBKPIECE1>("lbkpiece", "LBKPIECE1"));
    registry.add(geometric<og::EST>("est", "EST"));
    registry.add(geometric<og::BiEST>("biest", "BiEST"));
    registry.add(geometric<og::ProjEST>("projest", "ProjEST"));
    registry.add(geometric<og::SBL>("sbl", "SBL"));
    registry.add(geometric<og::PRM>("prm", "PRM"));
    registry.add(geometric<og::RRT>("rrt", "RRT"));
    registry.add(geometric<og::BITstar>("bitstar", "BITstar"));
    registry.add(geometric<og::RRTXstatic>("rrtxstatic", "RRTXstatic"));
    registry.add(geometric<og::STRIDE>("stride", "STRIDE"));
    registry.add(geometric<og::PDST>("pdst", "PDST"));
    registry.add(geometric<og::RRTstar>("rrtstar", "RRTstar"));
    registry.add(geometric<og::PRMstar>("prmstar", "PRMstar"));
    registry.add(geometric<og::LazyPRMstar>("lazyprmstar", "LazyPRMstar"));
    registry.add(geometric<og::SPARS>("spars", "SPARS"));
    registry.add(geometric<og::SPARStwo>("spars2", "SPARStwo"));
    registry.add(geometric<og::SST>("sst", "SST"));
    registry.add(geometric<og::LBTRRT>("lbtrrt", "LBTRRT"));
    registry.add(geometric<og::LazyLBTRRT>("lazylbtrrt", "LazyLBTRRT"));
    registry.add(geometric<og::TRRT>("trrt", "TRRT"));
    registry.add(geometric<og::FMT>("fmt", "FMT"));
    registry.add(geometric<og::BFMT>("bfmt", "BFMT"));
    registry.add(
        geometric<og::AnytimePathShortening>("anytimepathshortening", "AnytimePathShortening"));
    registry.add(geometric<og::CForest>("cforest", "CForest"));

    // Planners OMPL.app cannot reach: in its allocator but not in KNOWN_PLANNERS (abitstar,
    // aitstar), or not in its allocator at all.
    registry.add(geometric<og::ABITstar>("abitstar", "ABITstar"));
    registry.add(geometric<og::AITstar>("aitstar", "AITstar"));
    registry.add(geometric<og::InformedRRTstar>("informedrrtstar", "InformedRRTstar"));
    registry.add(geometric<og::SORRTstar>("sorrtstar", "SORRTstar"));
    registry.add(geometric<og::RRTsharp>("rrtsharp", "RRTsharp"));
    registry.add(geometric<og::BiTRRT>("bitrrt", "BiTRRT"));
    registry.add(geometric<og::pRRT>("prrt", "pRRT"));
    registry.add(geometric<og::pSBL>("psbl", "pSBL"));
    registry.add(geometric<og::RLRT>("rlrt", "RLRT"));
    registry.add(geometric<og::BiRLRT>("birlrt", "BiRLRT"));
    // OMPL's docs and OMPL.app's cubicles_opt.cfg say `aps`, which OMPL.app silently ignores.
    registry.add(geometric<og::AnytimePathShortening>("aps", "AnytimePathShortening"));

    planners::addControlPlanners(registry);
    for (PlannerEntry& entry : registry.entries_)
        entry.origin = planners::omplRelease(planners::kOmplBaseline);
    // QRRT, which moved in OMPL 1.6.0, and the planners of later releases.
    planners::addVersionedPlanners(registry);
    return registry;
}

const char* kindName(PlannerKind kind) {
    return kind == PlannerKind::Control ? "control" : "geometric";
}

void PlannerRegistry::add(PlannerEntry entry) {
    if (find(entry.shortName, entry.kind))
        throw std::invalid_argument(std::string(kindName(entry.kind)) + " planner name '" +
                                    entry.shortName + "' is already registered");
    entries_.push_back(std::move(entry));
}

const PlannerEntry* PlannerRegistry::find(std::string_view shortName, PlannerKind kind) const {
    const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const PlannerEntry& e) {
        return e.shortName == shortName && e.kind == kind;
    });
    return it == entries_.end() ? nullptr : &*it;
}

std::vector<std::string> PlannerRegistry::names(PlannerKind kind) const {
    std::vector<std::string> names;
    for (const auto& entry : entries_)
        if (entry.kind == kind) names.push_back(entry.shortName);
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<const PlannerEntry*> PlannerRegistry::entries() const {
    std::vector<const PlannerEntry*> sorted;
    for (const auto& entry : entries_) sorted.push_back(&entry);
    std::sort(sorted.begin(), sorted.end(), [](const PlannerEntry* a, const PlannerEntry* b) {
        return std::tie(a->shortName, a->kind) < std::tie(b->shortName, b->kind);
    });
    return sorted;
}

namespace {

// An unknown name, or one of the other kind: OMPL.app prints "Unknown planner" and crashes.
[[noreturn]] void throwNoSuchPlanner(const PlannerRegistry& registry, const PlannerSpec& spec,
                                     PlannerKind kind) {
    const PlannerKind other =
        kind == PlannerKind::Control ? PlannerKind::Geometric : PlannerKind::Control;
    const std::string known =
        std::string("known ") + kindName(kind) + " planners: " + joined(registry.names(kind));
    if (const planners::LaterPlanner* later = planners::findLaterPlanner(spec.shortName, kind)) {
        const std::string what = "planner '" + spec.shortName + "' (" + later->className + ", " +
                                 planners::omplRelease(later->since) + ")";
        if (later->unusable) throw JobError(spec.where, what + " " + later->unusable);
        throw JobError(spec.where, what +
                                       " is not in OMPL " BENCH_MPI_OMPL_VERSION
                                       ", which this bench_mpi is built against; build it "
                                       "against " +
                                       planners::omplRelease(later->since) +
                                       " or later (docs/install.md)");
    }
    if (registry.find(spec.shortName, other)) {
        throw JobError(spec.where, "planner '" + spec.shortName + "' is a " + kindName(other) +
                                       " planner, but this is a " +
                                       (kind == PlannerKind::Control ? "kinodynamic (control =)"
                                                                     : "geometric (no control =)") +
                                       " problem; " + known);
    }
    throw JobError(spec.where, "unknown planner '" + spec.shortName +
                                   "' (a plugin's planners need `plugin = LIB.so` in "
                                   "[benchmark] or --plugin LIB.so); " +
                                   known);
}

}  // namespace

ompl::base::PlannerPtr makePlanner(const PlannerRegistry& registry, const PlannerSpec& spec,
                                   const ompl::base::SpaceInformationPtr& si) {
    const PlannerKind kind = std::dynamic_pointer_cast<ompl::control::SpaceInformation>(si)
                                 ? PlannerKind::Control
                                 : PlannerKind::Geometric;
    const PlannerEntry* entry = registry.find(spec.shortName, kind);
    if (!entry) throwNoSuchPlanner(registry, spec, kind);
    ompl::base::PlannerPtr planner = entry->allocate(si);
    // A swept instance is named by its values, so that logs and databases tell its copies apart.
    std::string name = spec.name ? spec.name->value : planner->getName();
    for (const SweptValue& value : spec.swept) name += " " + value.key + "=" + value.value;
    if (spec.name || !spec.swept.empty()) planner->setName(name);
    for (const Setting& param : spec.params) {
        if (!planner->params().hasParam(param.key)) {
            std::vector<std::string> declared;
            planner->params().getParamNames(declared);
            throw JobError(param.where, "planner '" + spec.shortName + "' has no parameter '" +
                                            param.key + "'; it declares: " + joined(declared));
        }
        bool accepted = false;
        std::string reason;
        try {
            accepted = planner->params().setParam(param.key, param.value);
        } catch (const std::exception& e) {  // OMPL's number parser throws
            reason = std::string(": ") + e.what();
        }
        if (!accepted) {
            throw JobError(param.where, "planner '" + spec.shortName + "' rejects " + param.key +
                                            " = '" + param.value + "'" + reason);
        }
    }
    return planner;
}

}  // namespace bench_mpi
