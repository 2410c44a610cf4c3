#include "planner_section.hpp"

#include <algorithm>
#include <map>

#include "experiment_parameters.hpp"
#include "problem_section.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi::config {
namespace {

constexpr std::string_view kContextPrefix = "problem.";

// Whether a planner's name (or a swept value, which becomes part of it) holds a '/' or a
// control character: it is part of the path files' names
// (<experiment>_geometric_<name>_<run>.path) and of a log line; spaces and '*' are fine there
// (OMPL.app allows them).
bool breaksFileNames(std::string_view name) {
    return std::any_of(name.begin(), name.end(), [](char c) {
        return c == '/' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
}

[[noreturn]] void throwObjectiveSet(const Setting& setting, const SourceLocation& setAt) {
    throw JobError(setting.where, setting.key + ": the objective is already set at line " +
                                      std::to_string(setAt.line) +
                                      "; there is one objective per experiment, not one per "
                                      "planner");
}

// Applies [planner] lines in file order, as OMPL.app does.
class PlannerSection {
  public:
    void apply(const Setting& setting) {
        if (setting.key.substr(0, kContextPrefix.size()) == kContextPrefix) {
            applyContext(setting, setting.key.substr(kContextPrefix.size()));
            return;
        }
        const auto dot = setting.key.find('.');
        if (dot == std::string::npos) {
            if (!setting.value.empty()) {
                throw JobError(setting.where, quotedSetting(setting) +
                                                  ": an instance line takes no value; write '" +
                                                  setting.key + " =' and set parameters as '" +
                                                  setting.key + ".param = value'");
            }
            createInstance(setting.key, setting.where);
            return;
        }
        const std::string shortName = setting.key.substr(0, dot);
        const std::string param = setting.key.substr(dot + 1);
        if (shortName.empty() || param.empty()) {
            throw JobError(setting.where, "'" + setting.key +
                                              "' is neither 'planner =' nor 'planner.param = "
                                              "value'");
        }
        const auto newest = newestOf_.find(shortName);
        last_ =
            newest == newestOf_.end() ? createInstance(shortName, setting.where) : newest->second;
        DeclaredInstance& instance = instances_[last_];
        if (param == "name" && isSweep(setting)) {
            throw JobError(setting.where, quotedSetting(setting) +
                                              ": a planner's name cannot sweep (a swept "
                                              "instance's name gets its values appended); " +
                                              std::string(kSweepsAllowed));
        }
        if (std::optional<Sweep> sweep = Sweep::of(setting, param))
            instance.sweeps.push_back(std::move(*sweep));
        setParam(instance.spec, Setting{param, setting.value, setting.where});
    }

    // The instances in OMPL.app's order, each with its index in it.
    std::vector<DeclaredInstance> finish(const SourceLocation& noPlannersAt) {
        if (instances_.empty()) {
            throw JobError(noPlannersAt,
                           "no planners: add at least one planner instance under [planner], "
                           "e.g. 'rrtconnect ='");
        }
        // OMPL.app keeps instances in a std::map<short name, vector>.
        std::stable_sort(instances_.begin(), instances_.end(),
                         [](const DeclaredInstance& a, const DeclaredInstance& b) {
                             return a.spec.shortName < b.spec.shortName;
                         });
        for (std::size_t i = 0; i < instances_.size(); ++i)
            instances_[i].spec.declared = static_cast<std::uint32_t>(i);
        return std::move(instances_);
    }

    const std::optional<Setting>& objective() const { return objective_; }

  private:
    std::size_t createInstance(const std::string& shortName, const SourceLocation& where) {
        DeclaredInstance instance;
        instance.spec.shortName = shortName;
        instance.spec.where = where;
        instance.ownContext = std::move(pending_);
        pending_.clear();
        instances_.push_back(std::move(instance));
        last_ = instances_.size() - 1;
        newestOf_[shortName] = last_;
        return last_;
    }

    std::string instanceScope(const PlannerSpec& spec) const {
        return "for this " + spec.shortName + " instance (line " + std::to_string(spec.where.line) +
               ")";
    }

    void setParam(PlannerSpec& spec, Setting param) {
        if (param.key != "name") {
            addOnce(spec.params, std::move(param), instanceScope(spec));
            return;
        }
        if (spec.name) throwRepeated(*spec.name, param, instanceScope(spec));
        if (param.value.empty()) {
            throw JobError(param.where,
                           spec.shortName + ".name is empty; give the name the log should show");
        }
        if (breaksFileNames(param.value)) {
            throw JobError(param.where, spec.shortName + "." + quotedSetting(param) +
                                            " contains a '/' or a control character; the name "
                                            "becomes part of path file names");
        }
        spec.name = std::move(param);
    }

    void applyContext(const Setting& setting, const std::string& key) {
        if (key.empty()) throw JobError(setting.where, "'" + setting.key + "' names no key");
        if (isSweep(setting)) {
            throw JobError(setting.where, quotedSetting(setting) +
                                              ": a planner's problem keys cannot sweep; sweep " +
                                              key + " in [problem] instead (" +
                                              std::string(kSweepsAllowed) + ")");
        }
        if (isParameterKey(key)) {
            throw JobError(setting.where, setting.key +
                                              ": experiment parameters belong to the experiment; "
                                              "give " +
                                              key + " in [problem]");
        }
        if (key == "objective") {
            setObjective(setting);
            return;
        }
        if (key == "objective.threshold") {
            numberValue(setting);  // only checked: it stays a context key, applied per instance
        } else if (isDeclaredProblemKey(key)) {
            throw JobError(setting.where, setting.key + ": " + key +
                                              " cannot be set per planner; give it in [problem]");
        }
        Setting context{key, setting.value, setting.where};
        if (instances_.empty()) {
            addOnce(pending_, std::move(context), "before the first planner");
        } else {
            DeclaredInstance& instance = instances_[last_];
            addOnce(instance.ownContext, std::move(context), instanceScope(instance.spec));
        }
    }

    // `problem.objective` in [planner] defines the experiment's objective (OMPL.app has no
    // per-instance objective).
    void setObjective(const Setting& setting) {
        if (objective_) throwObjectiveSet(setting, objective_->where);
        objectiveKind(setting);  // checked here, applied to each problem it plans
        objective_ = setting;
    }

    std::optional<Setting> objective_;
    std::vector<DeclaredInstance> instances_;      // in file order
    std::map<std::string, std::size_t> newestOf_;  // short name -> its newest instance
    std::size_t last_ = 0;                         // the last planner's newest instance
    std::vector<Setting> pending_;                 // `problem.K` before the first planner
};

}  // namespace

DeclaredPlanners::DeclaredPlanners(const std::vector<Setting>& settings,
                                   const SourceLocation& noPlannersAt) {
    PlannerSection section;
    for (const Setting& setting : settings) section.apply(setting);
    instances_ = section.finish(noPlannersAt);
    objective_ = section.objective();
}

std::uint64_t DeclaredPlanners::instanceCount() const {
    std::uint64_t count = 0;
    for (const DeclaredInstance& instance : instances_)
        count = saturatingSum(count, combinationCount(instance.sweeps));
    return count;
}

const Sweep* DeclaredPlanners::largestSweep() const {
    const Sweep* largest = nullptr;
    for (const DeclaredInstance& instance : instances_) {
        for (const Sweep& sweep : instance.sweeps)
            if (!largest || sweep.size() > largest->size()) largest = &sweep;
    }
    return largest;
}

std::vector<PlannerSpec> DeclaredPlanners::expanded(ProblemSpec& problem) const {
    if (objective_) {
        if (problem.objective != ObjectiveKind::None)
            throwObjectiveSet(*objective_, problem.objectiveAt);
        problem.objective = objectiveKind(*objective_);
        problem.objectiveAt = objective_->where;
    }
    std::vector<PlannerSpec> planners;
    for (const DeclaredInstance& instance : instances_) {
        PlannerSpec spec = instance.spec;
        spec.context = overlay(problem.context, instance.ownContext);
        for (const Sweep& sweep : instance.sweeps) {
            for (const std::string& value : sweep.values()) {
                if (breaksFileNames(value)) {
                    throw JobError(sweep.setting().where,
                                   quotedSetting(sweep.setting()) + ": '" + value +
                                       "' contains a '/' or a control character; a swept value "
                                       "becomes part of the planner's name and of path file "
                                       "names");
                }
            }
        }
        for (std::vector<SweptValue>& values : sweepCombinations(instance.sweeps)) {
            PlannerSpec copy = spec;
            for (const SweptValue& value : values) {
                for (Setting& param : copy.params)
                    if (param.key == value.key) param.value = value.value;
            }
            copy.swept = std::move(values);
            planners.push_back(std::move(copy));
        }
    }
    return planners;
}

}  // namespace bench_mpi::config
