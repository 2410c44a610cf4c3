// Problem::prepare: a planner instance's context applied as OMPL.app's planner-switch event
// applies it (docs/cfg-format.md#context-keys), on top of restored defaults, and strictly: a key or
// value OMPL.app would ignore with a warning is an error here.

#include <charconv>
#include <cmath>
#include <map>

#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/control/SpaceInformation.h>

#include "joint_space.hpp"
#include "space_defaults.hpp"

namespace bench_mpi {

using namespace problem;  // the module's internals

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

using SamplerFactory = ob::ValidStateSamplerPtr (*)(const ob::SpaceInformation*);

template <class Sampler>
ob::ValidStateSamplerPtr makeSampler(const ob::SpaceInformation* si) {
    return std::make_shared<Sampler>(si);
}

struct SamplerKind {
    const char* name;  // the value of `sampler`
    SamplerFactory make;
};

// CFGBenchmark::allocValidStateSampler's choices.
constexpr SamplerKind kSamplers[] = {
    {"uniform", makeSampler<ob::UniformValidStateSampler>},
    {"gaussian", makeSampler<ob::GaussianValidStateSampler>},
    {"obstacle_based", makeSampler<ob::ObstacleBasedValidStateSampler>},
    {"max_clearance", makeSampler<ob::MaximizeClearanceValidStateSampler>},
    {"bridge_test", makeSampler<ob::BridgeTestValidStateSampler>},
};

std::string commaSeparated(const std::vector<std::string>& words) {
    std::string text;
    for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
    return text;
}

const SamplerKind& samplerNamed(const Setting& setting) {
    std::vector<std::string> names;
    for (const SamplerKind& kind : kSamplers) {
        if (setting.value == kind.name) return kind;
        names.emplace_back(kind.name);
    }
    throw JobError(setting.where,
                   "unknown sampler '" + setting.value + "'; valid: " + commaSeparated(names));
}

double numberIn(const Setting& setting) {
    const std::string& text = setting.value;
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
        throw JobError(setting.where, setting.key + " must be a number, not '" + text + "'");
    return value;
}

// OMPL's ParamSet answers a bad value with false, or by letting the setter's exception out.
void setParam(ob::ParamSet& params, const Setting& setting) {
    std::string why;
    try {
        if (params.setParam(setting.key, setting.value)) return;
    } catch (const std::exception& error) {
        why = std::string(": ") + error.what();
    }
    throw JobError(setting.where, "invalid value '" + setting.value + "' for " + setting.key + why);
}

ob::OptimizationObjectivePtr makeObjective(ObjectiveKind kind, const ob::SpaceInformationPtr& si) {
    switch (kind) {
        case ObjectiveKind::PathLength:
            return std::make_shared<ob::PathLengthOptimizationObjective>(si);
        case ObjectiveKind::MaxMinClearance:
            return std::make_shared<ob::MaximizeMinClearanceObjective>(si);
        case ObjectiveKind::MechanicalWork:
            return std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
        case ObjectiveKind::None:
            break;
    }
    return nullptr;
}

void restoreDefaults(ob::SpaceInformation& si, const double longestValidSegmentFraction,
                     const unsigned validSegmentCountFactor,
                     const std::optional<ControlDefaults>& control) {
    const ob::StateSpacePtr& space = si.getStateSpace();
    space->setLongestValidSegmentFraction(longestValidSegmentFraction);
    space->setValidSegmentCountFactor(validSegmentCountFactor);
    space->registerProjections();  // a fresh default projection, with computed cell sizes
    si.clearValidStateSamplerAllocator();
    if (control) {
        auto& controlSi = static_cast<oc::SpaceInformation&>(si);
        controlSi.setPropagationStepSize(control->propagationStepSize);
        controlSi.setMinMaxControlDuration(control->minControlDuration,
                                           control->maxControlDuration);
    }
    si.setup();  // recomputes segment lengths and binds params() to the fresh projection
}

// OMPL reads control durations with lexical_cast<unsigned>, which takes "-1" for 4294967295,
// and control::SpaceInformation::setup throws (or silently picks a step size) for values it
// cannot use. So the three control settings are checked here, where their lines are known.
void checkControlSetting(const Setting& setting) {
    if (setting.key == "propagation_step_size") {
        const double step = numberIn(setting);
        if (!(step > 0) || !std::isfinite(step))
            throw JobError(setting.where, "propagation_step_size must be greater than 0, not '" +
                                              setting.value + "'");
        return;
    }
    if (setting.key != "min_control_duration" && setting.key != "max_control_duration") return;
    unsigned steps = 0;
    const std::string& text = setting.value;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), steps);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || steps == 0)
        throw JobError(setting.where, setting.key +
                                          " must be a whole number of propagation "
                                          "steps, 1 or more, not '" +
                                          text + "'");
}

void checkControlDurations(const oc::SpaceInformation& si, const std::vector<Setting>& context) {
    if (si.getMinControlDuration() <= si.getMaxControlDuration()) return;
    const Setting* last = nullptr;  // the later of the two lines made them cross
    for (const Setting& setting : context)
        if (setting.key == "min_control_duration" || setting.key == "max_control_duration")
            last = &setting;
    throw JobError(last->where, "min_control_duration (" +
                                    std::to_string(si.getMinControlDuration()) +
                                    ") exceeds max_control_duration (" +
                                    std::to_string(si.getMaxControlDuration()) + ")");
}

[[noreturn]] void throwUnknownKey(const Setting& setting, const ob::SpaceInformation& si,
                                  const ob::ValidStateSamplerPtr& sampler) {
    std::vector<std::string> known;
    si.params().getParamNames(known);
    known.emplace_back("sampler");
    known.emplace_back("objective.threshold");
    if (sampler) {
        std::vector<std::string> samplerKeys;
        sampler->params().getParamNames(samplerKeys);
        known.insert(known.end(), samplerKeys.begin(), samplerKeys.end());
    }
    throw JobError(setting.where, "unknown problem setting '" + setting.key +
                                      "'; valid: " + commaSeparated(known));
}

// Applies `context` to `si` and returns the objective threshold it asks for, if any.
std::optional<double> applyContext(ob::SpaceInformation& si, const ProblemSpec& problem,
                                   const std::vector<Setting>& context) {
    const Setting* samplerSetting = nullptr;
    for (const Setting& setting : context)
        if (setting.key == "sampler") samplerSetting = &setting;
    const SamplerKind* sampler = samplerSetting ? &samplerNamed(*samplerSetting) : nullptr;
    // The sampler's parameters are checked on an instance now, not when a planner allocates one.
    const ob::ValidStateSamplerPtr samplerProbe = sampler ? sampler->make(&si) : nullptr;
    std::map<std::string, std::string> samplerParams;

    std::optional<double> objectiveThreshold;
    for (const Setting& setting : context) {
        if (setting.key == "sampler") continue;
        if (setting.key == "objective.threshold") {
            if (problem.objective == ObjectiveKind::None)
                throw JobError(setting.where,
                               "objective.threshold needs an objective ([problem] objective)");
            objectiveThreshold = numberIn(setting);
        } else if (si.params().hasParam(setting.key)) {
            checkControlSetting(setting);
            setParam(si.params(), setting);
        } else if (samplerProbe && samplerProbe->params().hasParam(setting.key)) {
            setParam(samplerProbe->params(), setting);
            samplerParams[setting.key] = setting.value;
        } else {
            throwUnknownKey(setting, si, samplerProbe);
        }
    }
    if (sampler)
        si.setValidStateSamplerAllocator(
            [make = sampler->make, samplerParams](const ob::SpaceInformation* forSi) {
                ob::ValidStateSamplerPtr instance = make(forSi);
                instance->params().setParams(samplerParams);
                return instance;
            });
    if (const auto* controlSi = dynamic_cast<const oc::SpaceInformation*>(&si))
        checkControlDurations(*controlSi, context);
    si.setup();  // a new segment fraction takes effect only here
    return objectiveThreshold;
}

}  // namespace

ob::ProblemDefinitionPtr Problem::prepare(const std::vector<Setting>& context) {
    // Defaults first: OMPL.app lets settings persist into later instances, and
    // projection.cellsize_factor multiplies the current cell sizes, so it would compound.
    const auto restore = [this] {
        restoreDefaults(*si_, defaults_->longestValidSegmentFraction,
                        defaults_->validSegmentCountFactor, defaults_->control);
        defaults_->changed = false;
    };
    if (defaults_->changed) restore();
    std::optional<double> objectiveThreshold;
    if (!context.empty()) {
        defaults_->changed = true;
        try {
            objectiveThreshold = applyContext(*si_, spec_.problem, context);
        } catch (const JobError&) {
            restore();  // leave no half-applied context behind
            throw;
        }
    }
    if (!objectiveThreshold) objectiveThreshold = spec_.problem.objectiveThreshold;

    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    if (isRobot()) {
        jointSpace_->checkPathsWithFcl(false);  // the job's checker plans
        pdef->addStartState(startState());
        pdef->setGoal(problem::makeJointSpaceGoal(si_, *jointSpace_, spec_.problem.threshold));
    } else {
        pdef->setStartAndGoalStates(startState(), goalState(), spec_.problem.threshold);
    }
    // A fresh objective per call, so that one instance's threshold never reaches another.
    if (ob::OptimizationObjectivePtr objective = makeObjective(spec_.problem.objective, si_)) {
        if (objectiveThreshold) objective->setCostThreshold(ob::Cost(*objectiveThreshold));
        pdef->setOptimizationObjective(objective);
    }
    return pdef;
}

}  // namespace bench_mpi
