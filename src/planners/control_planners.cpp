#include "control_planners.hpp"

#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>

namespace bench_mpi::planners {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

oc::SpaceInformationPtr controlSpaceInformation(const ob::SpaceInformationPtr& si) {
    auto control = std::dynamic_pointer_cast<oc::SpaceInformation>(si);
    if (!control) throw std::invalid_argument("a control planner needs a control problem");
    return control;
}

// CFGBenchmark::allocDecomposition's grid over the robot's position, the state's first two or
// three reals: 32 x 32 cells in 2D, 16 x 16 x 16 in 3D, spanning the position bounds.
class PositionGrid : public oc::GridDecomposition {
  public:
    PositionGrid(const ob::StateSpacePtr& space, const ob::RealVectorBounds& bounds)
        : oc::GridDecomposition(bounds.low.size() == 2 ? 32 : 16,
                                static_cast<int>(bounds.low.size()), bounds),
          space_(space),
          position_(space->getValueLocations()[0]) {}

    void project(const ob::State* state, std::vector<double>& coord) const override {
        const double* position = space_->getValueAddressAtLocation(state, position_);
        coord.assign(position, position + getDimension());
    }

    // A uniform state with its position moved to `coord`, as OMPL.app samples.
    void sampleFullState(const ob::StateSamplerPtr& sampler, const std::vector<double>& coord,
                         ob::State* state) const override {
        sampler->sampleUniform(state);
        double* position = space_->getValueAddressAtLocation(state, position_);
        std::copy(coord.begin(), coord.begin() + getDimension(), position);
    }

  private:
    ob::StateSpacePtr space_;
    ob::StateSpace::ValueLocation position_;
};

oc::DecompositionPtr positionGrid(const oc::SpaceInformationPtr& si) {
    const ob::StateSpacePtr& space = si->getStateSpace();
    // The position is the real-vector space holding the first real (in SE2 and SE3 alike).
    const ob::StateSpace* position = space->getValueLocations().at(0).stateLocation.space;
    return std::make_shared<PositionGrid>(space,
                                          position->as<ob::RealVectorStateSpace>()->getBounds());
}

template <class P>
PlannerEntry control(std::string shortName, std::string className) {
    return {std::move(shortName), "ompl::control::" + className,
            [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                return std::make_shared<P>(controlSpaceInformation(si));
            },
            PlannerKind::Control};
}

template <class P>
PlannerEntry syclop(std::string shortName, std::string className) {
    return {std::move(shortName), "ompl::control::" + className,
            [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                const oc::SpaceInformationPtr controlSi = controlSpaceInformation(si);
                return std::make_shared<P>(controlSi, positionGrid(controlSi));
            },
            PlannerKind::Control};
}

}  // namespace

void addControlPlanners(PlannerRegistry& registry) {
    // CFGBenchmark::allocPlanner's control planners, which are all of OMPL 1.5.2's but
    // LTLPlanner.
    registry.add(control<oc::RRT>("rrt", "RRT"));
    registry.add(control<oc::EST>("est", "EST"));
    registry.add(control<oc::KPIECE1>("kpiece", "KPIECE1"));
    registry.add(control<oc::PDST>("pdst", "PDST"));
    registry.add(control<oc::SST>("sst", "SST"));
    registry.add(syclop<oc::SyclopRRT>("sycloprrt", "SyclopRRT"));
    registry.add(syclop<oc::SyclopEST>("syclopest", "SyclopEST"));
}

}  // namespace bench_mpi::planners
