#include "joint_space.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/RandomNumbers.h>

namespace bench_mpi::problem {

namespace ob = ompl::base;

namespace {

const RobotJoint& variableJoint(const RobotProblem& robot, std::size_t variable) {
    return robot.robot().joints()[robot.group().variables[variable]];
}

// The default projection of projection planners (KPIECE, BKPIECE, SBL, ...): the group's first
// two variables, as MoveIt configures its arms (`joints(panda_joint1,panda_joint2)`), each range
// in OMPL's 20 cells (a continuous joint's full turn).
class JointProjection : public ob::ProjectionEvaluator {
  public:
    JointProjection(const ob::StateSpace* space, const RobotProblem& robot)
        : ob::ProjectionEvaluator(space) {
        const auto& locations = space->getValueLocations();
        for (std::size_t v = 0; v < std::min<std::size_t>(2, locations.size()); ++v) {
            locations_.push_back(locations[v]);
            const RobotJoint& joint = variableJoint(robot, v);
            const bool turns = joint.type == JointType::Continuous;
            ranges_.emplace_back(turns ? -M_PI : joint.lower, turns ? M_PI : joint.upper);
        }
    }

    unsigned int getDimension() const override {
        return static_cast<unsigned int>(locations_.size());
    }

    void defaultCellSizes() override {
        bounds_ = ob::RealVectorBounds(getDimension());
        cellSizes_.resize(getDimension());
        for (std::size_t i = 0; i < ranges_.size(); ++i) {
            bounds_.low[i] = ranges_[i].first;
            bounds_.high[i] = ranges_[i].second;
            cellSizes_[i] =
                (ranges_[i].second - ranges_[i].first) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
        }
    }

    void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
        for (std::size_t i = 0; i < locations_.size(); ++i)
            projection[static_cast<Eigen::Index>(i)] =
                *space_->getValueAddressAtLocation(state, locations_[i]);
    }

  private:
    std::vector<ob::StateSpace::ValueLocation> locations_;
    std::vector<std::pair<double, double>> ranges_;
};

// A state space whose default projection is the JointProjection, also when prepare() registers
// the projections again.
template <class Space>
class WithJointProjection : public Space {
  public:
    explicit WithJointProjection(const RobotProblem& robot) : robot_(robot) {}
    void registerProjections() override {
        this->registerDefaultProjection(std::make_shared<JointProjection>(this, robot_));
    }

  private:
    const RobotProblem& robot_;
};

// One real dimension per bounded joint; consecutive ones share a RealVectorStateSpace, and each
// continuous joint is an SO(2). A group of bounded joints only is one RealVectorStateSpace, whose
// distance is OMPL's L2.
ob::StateSpacePtr makeSpace(const RobotProblem& robot) {
    const std::size_t variables = robot.group().variables.size();
    std::vector<std::pair<std::size_t, std::size_t>> runs;  // [first, end) of bounded joints
    bool anyContinuous = false;
    for (std::size_t v = 0; v < variables; ++v) {
        if (variableJoint(robot, v).type == JointType::Continuous) {
            anyContinuous = true;
            continue;
        }
        if (runs.empty() || runs.back().second != v) runs.emplace_back(v, v);
        runs.back().second = v + 1;
    }
    const auto reals = [&](ob::RealVectorStateSpace& space, std::size_t first, std::size_t end) {
        for (std::size_t v = first; v < end; ++v) {
            const RobotJoint& joint = variableJoint(robot, v);
            space.addDimension(joint.name, joint.lower, joint.upper);
        }
    };
    if (!anyContinuous) {
        auto space = std::make_shared<WithJointProjection<ob::RealVectorStateSpace>>(robot);
        reals(*space, 0, variables);
        return space;
    }
    auto compound = std::make_shared<WithJointProjection<ob::CompoundStateSpace>>(robot);
    for (std::size_t v = 0; v < variables;) {
        const RobotJoint& joint = variableJoint(robot, v);
        if (joint.type == JointType::Continuous) {
            auto turn = std::make_shared<ob::SO2StateSpace>();
            turn->setName(joint.name);
            compound->addSubspace(turn, 1.0);
            ++v;
            continue;
        }
        const auto run =
            std::find_if(runs.begin(), runs.end(), [&](const auto& r) { return r.first == v; });
        auto part = std::make_shared<ob::RealVectorStateSpace>();
        reals(*part, run->first, run->second);
        compound->addSubspace(part, 1.0);
        v = run->second;
    }
    compound->lock();
    return compound;
}

std::string valueText(double value) {
    std::ostringstream text;
    text.precision(6);
    text << value;
    return text.str();
}

double angleBetween(double a, double b) {
    const double d = std::fabs(std::remainder(a - b, 2 * M_PI));
    return d;
}

// How far a value lies outside [low, high] (a continuous joint's along the circle).
double outside(const RobotJoint& joint, double value, double low, double high) {
    if (joint.type == JointType::Continuous) {
        if (high - low >= 2 * M_PI) return 0;
        const double centre = (low + high) / 2, half = (high - low) / 2;
        return std::max(0.0, angleBetween(value, centre) - half);
    }
    return std::max({0.0, low - value, value - high});
}

// A state's group values in the calling thread's own buffer, reused by its next call.
const double* groupValues(const JointSpace& space, const ob::State* state) {
    thread_local std::vector<double> values;
    values.resize(space.robot().group().variables.size());
    space.valuesOf(state, values.data());
    return values.data();
}

class JointSpaceChecker : public ob::StateValidityChecker {
  public:
    JointSpaceChecker(const ob::SpaceInformationPtr& si, const JointSpace& space)
        : ob::StateValidityChecker(si), space_(space) {
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
    }

    bool isValid(const ob::State* state) const override {
        if (!si_->satisfiesBounds(state)) return false;
        if (const VampCollisionChecker* vamp = space_.planningVamp())
            return vamp->isValid(groupValues(space_, state));
        return !space_.robot().checker().inCollision(space_.configurationAt(state));
    }

    double clearance(const ob::State* state) const override {
        return space_.robot().checker().clearance(space_.configurationAt(state));
    }

  private:
    const JointSpace& space_;
};

class VampMotionValidator : public ob::MotionValidator {
  public:
    VampMotionValidator(const ob::SpaceInformationPtr& si, const JointSpace& space)
        : ob::MotionValidator(si), space_(space), discrete_(si) {}

    bool checkMotion(const ob::State* from, const ob::State* to) const override {
        const VampCollisionChecker* vamp = space_.planningVamp();
        bool valid = false;
        if (!vamp) {
            valid = discrete_.checkMotion(from, to);
        } else if (si_->satisfiesBounds(to)) {
            const std::size_t n = space_.robot().group().variables.size();
            thread_local std::vector<double> a, b;
            a.resize(n);
            b.resize(n);
            space_.valuesOf(from, a.data());
            space_.valuesOf(to, b.data());
            valid = vamp->motionValid(a.data(), b.data());
        }
        ++(valid ? valid_ : invalid_);
        return valid;
    }

    bool checkMotion(const ob::State* from, const ob::State* to,
                     std::pair<ob::State*, double>& lastValid) const override {
        const bool valid = discrete_.checkMotion(from, to, lastValid);
        ++(valid ? valid_ : invalid_);
        return valid;
    }

  private:
    const JointSpace& space_;
    ob::DiscreteMotionValidator discrete_;  // its states checked by the space's own checker
};

// The goal constraints' tolerance boxes (docs/robots.md): satisfied within `threshold` of a box,
// sampled uniformly in one box chosen at random.
class JointBoxGoal : public ob::GoalSampleableRegion {
  public:
    JointBoxGoal(const ob::SpaceInformationPtr& si, const JointSpace& space, double threshold)
        : ob::GoalSampleableRegion(si), space_(space) {
        setThreshold(threshold);
    }

    double distanceGoal(const ob::State* state) const override {
        const std::size_t n = space_.robot().group().variables.size();
        std::vector<double> values(n);
        space_.valuesOf(state, values.data());
        double nearest = std::numeric_limits<double>::infinity();
        for (const RobotProblem::GoalBox& box : space_.robot().goals()) {
            double squared = 0;
            for (std::size_t v = 0; v < n; ++v) {
                const double d =
                    outside(variableJoint(space_.robot(), v), values[v], box.low[v], box.high[v]);
                squared += d * d;
            }
            nearest = std::min(nearest, std::sqrt(squared));
        }
        return nearest;
    }

    void sampleGoal(ob::State* state) const override {
        const auto& boxes = space_.robot().goals();
        const RobotProblem::GoalBox& box =
            boxes[rng_.uniformInt(0, static_cast<int>(boxes.size()) - 1)];
        std::vector<double> values(box.low.size());
        for (std::size_t v = 0; v < values.size(); ++v) {
            values[v] =
                box.low[v] == box.high[v] ? box.low[v] : rng_.uniformReal(box.low[v], box.high[v]);
            if (variableJoint(space_.robot(), v).type == JointType::Continuous)
                values[v] = std::remainder(values[v], 2 * M_PI);
        }
        space_.setValues(values.data(), state);
        si_->enforceBounds(state);
    }

    unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

  private:
    const JointSpace& space_;
    mutable ompl::RNG rng_;
};

std::atomic<std::uint64_t> nextIdentity{1};

}  // namespace

JointSpace::JointSpace(const RobotProblem& robot)
    : robot_(robot), space_(makeSpace(robot)), identity_(nextIdentity++) {
    space_->setup();
    const auto& locations = space_->getValueLocations();
    locations_.assign(locations.begin(), locations.end());
}

void JointSpace::valuesOf(const ob::State* state, double* values) const {
    for (std::size_t v = 0; v < locations_.size(); ++v)
        values[v] = *space_->getValueAddressAtLocation(state, locations_[v]);
}

void JointSpace::setValues(const double* values, ob::State* state) const {
    for (std::size_t v = 0; v < locations_.size(); ++v)
        *space_->getValueAddressAtLocation(state, locations_[v]) = values[v];
}

const RobotConfiguration& JointSpace::configurationAt(const ob::State* state) const {
    // The rest of the robot stays at the start, so a thread's configuration is copied from the
    // start once and only the group's values change.
    thread_local std::uint64_t owner = 0;
    thread_local RobotConfiguration configuration;
    thread_local std::vector<double> values;
    if (owner != identity_) {
        owner = identity_;
        configuration = robot_.start();
        values.resize(locations_.size());
    }
    valuesOf(state, values.data());
    robot_.setGroupValues(values.data(), configuration);
    return configuration;
}

ob::StateValidityCheckerPtr makeJointSpaceChecker(const ob::SpaceInformationPtr& si,
                                                  const JointSpace& space) {
    return std::make_shared<JointSpaceChecker>(si, space);
}

const VampCollisionChecker* JointSpace::planningVamp() const {
    return pathsWithFcl_ ? nullptr : robot_.vampChecker();
}

ob::MotionValidatorPtr makeJointSpaceMotionValidator(const ob::SpaceInformationPtr& si,
                                                     const JointSpace& space) {
    return std::make_shared<VampMotionValidator>(si, space);
}

ob::GoalPtr makeJointSpaceGoal(const ob::SpaceInformationPtr& si, const JointSpace& space,
                               double threshold) {
    const auto& boxes = space.robot().goals();
    if (!std::all_of(boxes.begin(), boxes.end(),
                     [](const RobotProblem::GoalBox& box) { return box.isPoint(); }))
        return std::make_shared<JointBoxGoal>(si, space, threshold);
    auto goal = std::make_shared<ob::GoalStates>(si);
    for (const RobotProblem::GoalBox& box : boxes) {
        ob::ScopedState<> state(si);
        space.setValues(box.low.data(), state.get());
        goal->addState(state);
    }
    goal->setThreshold(threshold);
    return goal;
}

std::vector<std::string> robotFacts(const JointSpace& space) {
    const RobotProblem& robot = space.robot();
    const RobotModel& model = robot.robot();
    std::vector<std::string> facts;
    std::size_t shapes = 0, withShapes = 0;
    for (const RobotLink& link : model.links()) {
        shapes += link.collisionShapes;
        withShapes += link.collisionShapes > 0;
    }
    std::string links;
    for (const RobotLink& link : model.links()) links += (links.empty() ? "" : ", ") + link.name;
    facts.push_back("robot " + model.name() + " (" + model.urdf().asWritten + ", " +
                    model.srdf().asWritten + "): " + std::to_string(model.links().size()) +
                    " links, " + std::to_string(withShapes) + " with " + std::to_string(shapes) +
                    " collision shapes: " + links);
    facts.push_back("group " + robot.group().name + ": " +
                    std::to_string(robot.group().variables.size()) + " variables");
    const std::vector<double> start = robot.startValues();
    for (std::size_t v = 0; v < robot.group().variables.size(); ++v) {
        const RobotJoint& joint = variableJoint(robot, v);
        facts.push_back("  " + joint.name + " (" + jointTypeName(joint.type) + ") " +
                        joint.limitsText() + ", start " + valueText(start[v]));
    }
    for (const RobotJoint& joint : model.joints())
        if (joint.mimic)
            facts.push_back(
                "  " + joint.name + " mimics " + model.joints()[joint.mimic->leader].name + " (x " +
                valueText(joint.mimic->multiplier) + " + " + valueText(joint.mimic->offset) + ")");
    const VampCollisionChecker* vamp = robot.vampChecker();
    facts.push_back(vamp ? "collision checker: vamp (" + vamp->description() +
                               "; motions at VAMP's resolution); paths checked with fcl"
                         : std::string("collision checker: fcl"));
    const PairCounts links_ = robot.checker().linkPairs();
    const PairCounts objects = robot.checker().objectPairs();
    facts.push_back("link pairs: " + std::to_string(links_.checked) + " checked, " +
                    std::to_string(links_.allowed) +
                    " allowed (by the scene's matrix, the SRDF, or one rigid body)");
    facts.push_back("link-object pairs: " + std::to_string(objects.checked) + " checked, " +
                    std::to_string(objects.allowed) + " allowed by the scene's matrix");
    facts.push_back("scene " + robot.scene().file().asWritten + ": " +
                    std::to_string(robot.scene().objects().size()) + " objects");
    for (const SceneObject& object : robot.scene().objects()) {
        std::string shapesText;
        for (const std::string& shape : object.shapes)
            shapesText += (shapesText.empty() ? "" : "; ") + shape;
        facts.push_back("  " + object.id + ": " + shapesText);
    }
    std::vector<std::string> ignored = robot.scene().robotState().ignoredJoints;
    ignored.insert(ignored.end(), robot.request().start.ignoredJoints.begin(),
                   robot.request().start.ignoredJoints.end());
    std::sort(ignored.begin(), ignored.end());
    ignored.erase(std::unique(ignored.begin(), ignored.end()), ignored.end());
    if (!ignored.empty()) {
        std::string names;
        for (const std::string& name : ignored) names += (names.empty() ? "" : ", ") + name;
        facts.push_back("the states name joints the robot lacks, left out (ignored_joints): " +
                        names);
    }
    const MotionRequest& request = robot.request();
    std::string recorded = "request " + request.file.asWritten + ": ";
    recorded += request.plannerId.empty() ? "no planner_id" : "planner_id " + request.plannerId;
    recorded += request.allowedPlanningTime
                    ? ", allowed_planning_time " + valueText(*request.allowedPlanningTime) + " s"
                    : ", no allowed_planning_time";
    facts.push_back(recorded + " (recorded, not obeyed: the job's planners and time_limit are)");
    std::string goal = "goal: " + robot.goalSource() + ", ";
    const auto& boxes = robot.goals();
    const bool points = std::all_of(boxes.begin(), boxes.end(),
                                    [](const RobotProblem::GoalBox& box) { return box.isPoint(); });
    goal += std::to_string(boxes.size()) + (points ? " goal state" : " tolerance box");
    goal += boxes.size() == 1 ? "" : "s";
    facts.push_back(goal);
    return facts;
}

}  // namespace bench_mpi::problem
