#include "planner_section.hpp"

#include <algorithm>
#include <map>

#include "problem_section.hpp"
#include "setting_list.hpp"
#include "setting_values.hpp"

namespace bench_mpi {
namespace {

constexpr std::string_view kContextPrefix = "problem.";

struct Instance {
    PlannerSpec spec;
    std::vector<Setting> ownContext;  // its `problem.K` settings
};

// Applies [planner] lines in file order, as OMPL.app does.
class PlannerSection {
  public:
    explicit PlannerSection(ProblemSpec& problem) : problem_(problem) {}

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
        setParam(instances_[last_].spec, Setting{param, setting.value, setting.where});
    }

    std::vector<PlannerSpec> finish(const SourceLocation& noPlannersAt) {
        if (instances_.empty()) {
            throw JobError(noPlannersAt,
                           "no planners: add at least one planner instance under [planner], "
                           "e.g. 'rrtconnect ='");
        }
        std::vector<PlannerSpec> planners;
        for (Instance& instance : instances_) {
            instance.spec.context = overlay(problem_.context, instance.ownContext);
            planners.push_back(std::move(instance.spec));
        }
        // OMPL.app keeps instances in a std::map<short name, vector>.
        std::stable_sort(
            planners.begin(), planners.end(),
            [](const PlannerSpec& a, const PlannerSpec& b) { return a.shortName < b.shortName; });
        return planners;
    }

  private:
    std::size_t createInstance(const std::string& shortName, const SourceLocation& where) {
        Instance instance;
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
        // It is part of the path files' names (<experiment>_geometric_<name>_<run>.path) and of a
        // log line; spaces and '*' are fine there (OMPL.app allows them), these are not.
        const auto bad = std::find_if(param.value.begin(), param.value.end(), [](char c) {
            return c == '/' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
        });
        if (bad != param.value.end()) {
            throw JobError(param.where, spec.shortName + "." + quotedSetting(param) +
                                            " contains a '/' or a control character; the name "
                                            "becomes part of path file names");
        }
        spec.name = std::move(param);
    }

    void applyContext(const Setting& setting, const std::string& key) {
        if (key.empty()) throw JobError(setting.where, "'" + setting.key + "' names no key");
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
            Instance& instance = instances_[last_];
            addOnce(instance.ownContext, std::move(context), instanceScope(instance.spec));
        }
    }

    // `problem.objective` in [planner] defines the experiment's objective (OMPL.app has no
    // per-instance objective).
    void setObjective(const Setting& setting) {
        if (problem_.objective != ObjectiveKind::None) {
            throw JobError(setting.where,
                           setting.key + ": the objective is already set at line " +
                               std::to_string(problem_.objectiveAt.line) +
                               "; there is one objective per experiment, not one per planner");
        }
        problem_.objective = objectiveKind(setting);
        problem_.objectiveAt = setting.where;
    }

    ProblemSpec& problem_;
    std::vector<Instance> instances_;              // in file order
    std::map<std::string, std::size_t> newestOf_;  // short name -> its newest instance
    std::size_t last_ = 0;                         // the last planner's newest instance
    std::vector<Setting> pending_;                 // `problem.K` before the first planner
};

}  // namespace

std::vector<PlannerSpec> readPlanners(const std::vector<Setting>& settings, ProblemSpec& problem,
                                      const SourceLocation& noPlannersAt) {
    PlannerSection section(problem);
    for (const Setting& setting : settings) section.apply(setting);
    return section.finish(noPlannersAt);
}

}  // namespace bench_mpi
