#pragma once
// Experiment parameters (docs/jobs.md, "Sweeps and experiment parameters"): `parameter.NAME`
// and `parameter.NAME.type` in [problem], and the one a swept [problem] key adds. They become
// OMPL's experiment properties and the experiments table's columns after the twelfth.

#include <string>
#include <string_view>
#include <vector>

#include "bench_mpi/config.hpp"
#include "sweep.hpp"

namespace bench_mpi::config {

inline constexpr std::string_view kParameterPrefix = "parameter.";

bool isParameterKey(std::string_view key);

// The parameters of one experiment as declared: each one's name, type and the [problem] key
// that gives its value. Types come from every value a sweep gives, so that all experiments
// of one sweep share their columns' types.
class ParameterColumns {
  public:
    // From the experiment's [problem] settings as written and the sweeps among them. A bad
    // name, type or value, or two parameters of one name, is a JobError at its line.
    ParameterColumns(const std::vector<Setting>& problem, const std::vector<Sweep>& sweeps);

    // The parameters of one expanded experiment, whose [problem] settings hold one value per
    // key, sorted by name.
    std::vector<ExperimentParameter> valuesIn(const std::vector<Setting>& problem) const;

  private:
    struct Column {
        std::string name, type;
        std::string key;  // the [problem] key whose value it takes
        SourceLocation where;
    };
    std::vector<Column> columns_;  // sorted by name
};

}  // namespace bench_mpi::config
