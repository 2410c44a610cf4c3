#include <algorithm>
#include <map>
#include <set>

#include "bench_mpi/suite.hpp"

namespace bench_mpi {

std::vector<SuiteMembers> suitesOf(const Study& study) {
    const std::vector<Experiment>& experiments = study.experiments();
    std::vector<SuiteMembers> suites;
    std::map<std::string, std::set<std::string>> namesOfBase;
    for (const Experiment& experiment : experiments)
        if (experiment.baseName != experiment.name)
            namesOfBase[experiment.baseName].insert(experiment.name);
    std::map<std::string, std::size_t> suiteOfBase;
    for (std::size_t row = 0; row < experiments.size(); ++row) {
        const Experiment& experiment = experiments[row];
        if (experiment.baseName == experiment.name || namesOfBase[experiment.baseName].size() < 2)
            continue;
        const auto [where, added] = suiteOfBase.try_emplace(experiment.baseName, suites.size());
        if (added) suites.push_back({experiment.baseName, {}});
        suites[where->second].experiments.push_back(row);
    }
    std::set<std::string> names;
    for (const Experiment& experiment : experiments) names.insert(experiment.name);
    const bool oneSuiteHoldsAll =
        suites.size() == 1 && suites.front().experiments.size() == experiments.size();
    if (names.size() >= 2 && !oneSuiteHoldsAll) {
        SuiteMembers all{kAllExperiments, std::vector<std::size_t>(experiments.size())};
        for (std::size_t row = 0; row < experiments.size(); ++row) all.experiments[row] = row;
        suites.push_back(std::move(all));
    }
    return suites;
}

}  // namespace bench_mpi
