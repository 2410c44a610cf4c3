#pragma once
// StraightLine: try the straight motion from start to goal first, and plan with RRTConnect only
// when it is blocked. On open problems it answers at the cost of one motion check; on cluttered
// ones it costs that check more than RRTConnect. A plain OMPL planner: nothing in it knows of
// bench_mpi (straight_line_plugin.cpp makes it a plugin).

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace straight_line {

class StraightLinePlanner : public ompl::base::Planner {
  public:
    explicit StraightLinePlanner(const ompl::base::SpaceInformationPtr& si);

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
    void setup() override;
    void clear() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    // Parameter `try_direct`: 0 skips the straight motion, leaving plain RRTConnect (a control).
    void setTryDirect(bool tryDirect) { tryDirect_ = tryDirect; }
    bool getTryDirect() const { return tryDirect_; }
    // Parameter `range`: the fallback RRTConnect's range (0: chosen from the space's extent).
    void setRange(double range) { fallback_->setRange(range); }
    double getRange() const { return fallback_->getRange(); }

  private:
    // The straight path from a start to the goal, or nullptr if every such motion is blocked.
    std::shared_ptr<ompl::geometric::PathGeometric> straightPath(
        const ompl::base::PlannerTerminationCondition& ptc);

    std::shared_ptr<ompl::geometric::RRTConnect> fallback_;
    bool tryDirect_ = true;
    std::shared_ptr<ompl::geometric::PathGeometric> directPath_;  // the last solve's, if straight
};

}  // namespace straight_line
