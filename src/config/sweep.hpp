#pragma once
// `sweep(...)` values (docs/jobs.md, "Sweeps and experiment parameters"): a setting that takes
// each value of a list or a range in turn, expanding its planner instance or experiment.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench_mpi/config.hpp"

namespace bench_mpi::config {

// A setting whose whole value is `sweep(a, b, c)` or `sweep(start .. end [step s])`.
class Sweep {
  public:
    // The sweep a setting's value states; nothing when the value is not `sweep(...)`. A
    // malformed sweep is a JobError quoting the setting. Its values are for `key` (a planner
    // parameter's name; by default the setting's key).
    static std::optional<Sweep> of(const Setting& setting, std::optional<std::string> key = {});

    const Setting& setting() const { return setting_; }
    const std::string& key() const { return key_; }
    // How many values it has, known before any is made (at most UINT64_MAX).
    std::uint64_t size() const { return size_; }
    // Its values as text, in order: a list's items as written, a range's numbers rounded to as
    // many decimals as the most precise of its ends and step as written, without trailing
    // zeros ("0.15", "0.2"; not 0.15000000000000002).
    std::vector<std::string> values() const;

  private:
    Sweep(Setting setting, std::string key) : setting_(std::move(setting)), key_(std::move(key)) {}
    void readList(const std::vector<std::string>& items);
    void readRange(const std::string& range);

    Setting setting_;
    std::string key_;
    std::uint64_t size_ = 0;
    std::vector<std::string> items_;  // a list
    double start_ = 0, step_ = 0;     // a range
    int decimals_ = 0;
};

// Whether a setting's value is meant as a sweep (it starts with "sweep(").
bool isSweep(const Setting& setting);

// Each combination of one value per sweep (the cross product), the first sweep outermost and
// each sweep's values in order; one empty combination when there are no sweeps.
std::vector<std::vector<SweptValue>> sweepCombinations(const std::vector<Sweep>& sweeps);

// Products and sums of counts that stop at UINT64_MAX instead of wrapping.
std::uint64_t saturatingProduct(std::uint64_t a, std::uint64_t b);
std::uint64_t saturatingSum(std::uint64_t a, std::uint64_t b);

// How many combinations the sweeps make (saturating).
std::uint64_t combinationCount(const std::vector<Sweep>& sweeps);

// Where sweeps may be written, for messages refusing one elsewhere.
inline constexpr std::string_view kSweepsAllowed =
    "sweep() is allowed in [problem] keys, parameter.NAME and planner parameters";

}  // namespace bench_mpi::config
