#include "straight_line_planner.hpp"

#include <vector>

#include <ompl/base/PlannerData.h>

namespace straight_line {

namespace ob = ompl::base;
namespace og = ompl::geometric;

StraightLinePlanner::StraightLinePlanner(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "StraightLine"), fallback_(std::make_shared<og::RRTConnect>(si)) {
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    specs_.directed = true;
    declareParam<bool>("try_direct", this, &StraightLinePlanner::setTryDirect,
                       &StraightLinePlanner::getTryDirect, "0,1");
    declareParam<double>("range", this, &StraightLinePlanner::setRange,
                         &StraightLinePlanner::getRange, "0.:1.:10000.");
}

void StraightLinePlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
    ob::Planner::setProblemDefinition(pdef);
    fallback_->setProblemDefinition(pdef);
}

void StraightLinePlanner::setup() {
    ob::Planner::setup();
    fallback_->setup();
}

void StraightLinePlanner::clear() {
    ob::Planner::clear();
    fallback_->clear();
    directPath_.reset();
}

std::shared_ptr<og::PathGeometric> StraightLinePlanner::straightPath(
    const ob::PlannerTerminationCondition& ptc) {
    std::vector<const ob::State*> starts;
    while (const ob::State* start = pis_.nextStart()) starts.push_back(start);
    // One goal sample: for a goal state (what OMPL.app problems have) it is the goal itself.
    const ob::State* goal = pis_.nextGoal(ptc);
    if (!goal) return nullptr;
    for (const ob::State* start : starts) {
        if (ptc) break;
        if (si_->checkMotion(start, goal))
            return std::make_shared<og::PathGeometric>(si_, start, goal);
    }
    return nullptr;
}

ob::PlannerStatus StraightLinePlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    directPath_ = tryDirect_ ? straightPath(ptc) : nullptr;
    if (!directPath_) return fallback_->solve(ptc);
    pdef_->addSolutionPath(directPath_, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void StraightLinePlanner::getPlannerData(ob::PlannerData& data) const {
    ob::Planner::getPlannerData(data);
    if (!directPath_) {
        fallback_->getPlannerData(data);
        return;
    }
    const ob::PlannerDataVertex start(directPath_->getState(0));
    const ob::PlannerDataVertex goal(directPath_->getState(1));
    data.addStartVertex(start);
    data.addGoalVertex(goal);
    data.addEdge(start, goal);
}

}  // namespace straight_line
