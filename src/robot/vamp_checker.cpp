// VampCollisionChecker with VAMP (BENCH_MPI_VAMP): the group's variables in the joint order of
// the VAMP robot that has exactly these joints, the scene's primitives as VAMP's shapes, and
// VAMP's validate_motion (a state is a motion to itself, as OMPL's VAMP checker does it).
// What VAMP checks and what it ignores: docs/robots.md#vamp.

#include <algorithm>
#include <array>
#include <string_view>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <vamp/collision/environment.hh>
#include <vamp/collision/factory.hh>
#include <vamp/planning/validate.hh>
#include <vamp/robots/baxter.hh>
#include <vamp/robots/fetch.hh>
#include <vamp/robots/panda.hh>
#include <vamp/robots/ur5.hh>
#include <vamp/vector.hh>

#include "fcl_shapes.hpp"
#include "scene_data.hpp"

namespace bench_mpi {

struct VampCollisionChecker::Checks {
    virtual ~Checks() = default;
    virtual bool isValid(const double* values) const = 0;
    virtual bool motionValid(const double* from, const double* to) const = 0;
    std::string description;
};

namespace robot {
namespace {

constexpr std::size_t kRake = vamp::FloatVectorWidth;
using Environment = vamp::collision::Environment<vamp::FloatVector<kRake>>;

// How VAMP, which checks no cylinders, covers one: by the capsule around it (exact on its side,
// one radius beyond each end), or by the cuboid around it (exact at its ends, beyond the side).
enum class CylinderCover { Capsule, Cuboid };

// The scene's world shapes as VAMP's: boxes as cuboids, spheres, and cylinders covered as
// `cover` says. Anything else is an error at its object's line.
vamp::collision::Environment<float> vampScene(const RobotScene& scene, CylinderCover cover) {
    vamp::collision::Environment<float> environment;
    const RobotScene::Data& data = scene.data();
    for (const SceneShape& shape : data.shapes) {
        const Eigen::Vector3f centre = shape.pose.translation().cast<float>();
        const Eigen::Matrix3f rotation = shape.pose.linear().cast<float>();  // rigid poses
        if (const auto* box = dynamic_cast<const fcl::Boxd*>(shape.geometry.get())) {
            const Eigen::Vector3f half = (box->side / 2).cast<float>();
            environment.cuboids.emplace_back(
                centre.x(), centre.y(), centre.z(), rotation(0, 0), rotation(1, 0), rotation(2, 0),
                rotation(0, 1), rotation(1, 1), rotation(2, 1), rotation(0, 2), rotation(1, 2),
                rotation(2, 2), half.x(), half.y(), half.z());
        } else if (const auto* ball = dynamic_cast<const fcl::Sphered*>(shape.geometry.get())) {
            environment.spheres.push_back(vamp::collision::factory::sphere::flat(
                centre.x(), centre.y(), centre.z(), static_cast<float>(ball->radius)));
        } else if (const auto* cylinder =
                       dynamic_cast<const fcl::Cylinderd*>(shape.geometry.get())) {
            const auto radius = static_cast<float>(cylinder->radius);
            const auto half = static_cast<float>(cylinder->lz / 2);
            if (cover == CylinderCover::Cuboid) {
                environment.cuboids.emplace_back(
                    centre.x(), centre.y(), centre.z(), rotation(0, 0), rotation(1, 0),
                    rotation(2, 0), rotation(0, 1), rotation(1, 1), rotation(2, 1), rotation(0, 2),
                    rotation(1, 2), rotation(2, 2), radius, radius, half);
                continue;
            }
            const Eigen::Vector3f axis = rotation.col(2) * half;
            const Eigen::Vector3f a = centre + axis, b = centre - axis;
            environment.capsules.push_back(vamp::collision::factory::capsule::endpoints::flat(
                a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), radius));
        } else {
            const SceneObject& object = data.objects[shape.object];
            throw JobError(SourceLocation{data.file.asWritten, object.line},
                           "object " + object.id +
                               " has a shape VAMP's checker cannot take (a mesh, a cone or a "
                               "plane; it takes boxes, spheres and cylinders): plan this scene "
                               "with collision_checker = fcl");
        }
    }
    // VAMP's checks stop at the first shape beyond a sphere's reach: they need the shapes nearest
    // the origin first.
    environment.sort();
    return environment;
}

template <class Robot>
class RobotChecks : public VampCollisionChecker::Checks {
  public:
    RobotChecks(std::array<std::size_t, Robot::dimension> order, const RobotScene& scene,
                CylinderCover cover)
        : order_(order), environment_(vampScene(scene, cover)) {
        description = std::string("VAMP's ") + Robot::name + ", " +
                      std::to_string(Robot::n_spheres) + " spheres; the scene as " +
                      std::to_string(environment_.cuboids.size()) + " cuboids, " +
                      std::to_string(environment_.capsules.size()) + " capsules, " +
                      std::to_string(environment_.spheres.size()) + " spheres (cylinders as " +
                      (cover == CylinderCover::Capsule ? "capsules" : "cuboids") + ")";
    }

    bool isValid(const double* values) const override {
        const typename Robot::Configuration q = configuration(values);
        return vamp::planning::validate_motion<Robot, kRake, 1>(q, q, environment_);
    }

    bool motionValid(const double* from, const double* to) const override {
        return vamp::planning::validate_motion<Robot, kRake, Robot::resolution>(
            configuration(from), configuration(to), environment_);
    }

  private:
    typename Robot::Configuration configuration(const double* values) const {
        typename Robot::ConfigurationBuffer buffer{};
        for (std::size_t i = 0; i < Robot::dimension; ++i)
            buffer[i] = static_cast<float>(values[order_[i]]);
        return typename Robot::Configuration(buffer.data());
    }

    std::array<std::size_t, Robot::dimension> order_;  // VAMP's joint i: the group's variable
    Environment environment_;
};

// "panda (panda_joint1, ..., panda_joint7)"
template <class Robot>
std::string robotText() {
    std::string joints;
    for (const std::string_view joint : Robot::joint_names)
        joints += (joints.empty() ? "" : ", ") + std::string(joint);
    return std::string(Robot::name) + " (" + joints + ")";
}

// How many of the start and goals FCL finds valid and these checks do not.
std::size_t refusedValid(const VampCollisionChecker::Checks& checks, const RobotProblem& problem) {
    std::vector<const std::vector<double>*> states;
    const std::vector<double> start = problem.startValues();
    states.push_back(&start);
    for (const RobotProblem::GoalBox& goal : problem.goals()) states.push_back(&goal.target);
    std::size_t refused = 0;
    RobotConfiguration configuration = problem.start();
    for (const std::vector<double>* values : states) {
        problem.setGroupValues(values->data(), configuration);
        refused += !checks.isValid(values->data()) && !problem.whyInvalid(configuration);
    }
    return refused;
}

// The checks for the VAMP robot whose joints are the group's variables; null for none. Its
// cylinders are capsules, unless that refuses more of the start and goals than cuboids do
// (MotionBenchMaker's box scenes, whose goals reach for a can from above).
template <class Robot>
std::unique_ptr<VampCollisionChecker::Checks> checksFor(const RobotProblem& problem) {
    const std::vector<std::size_t>& variables = problem.group().variables;
    if (variables.size() != Robot::dimension) return nullptr;
    std::array<std::size_t, Robot::dimension> order{};
    for (std::size_t i = 0; i < Robot::dimension; ++i) {
        const auto found = std::find_if(variables.begin(), variables.end(), [&](std::size_t j) {
            return problem.robot().joints()[j].name == Robot::joint_names[i];
        });
        if (found == variables.end()) return nullptr;
        order[i] = static_cast<std::size_t>(found - variables.begin());
    }
    auto capsules =
        std::make_unique<RobotChecks<Robot>>(order, problem.scene(), CylinderCover::Capsule);
    const std::size_t refused = refusedValid(*capsules, problem);
    if (refused == 0) return capsules;
    auto cuboids =
        std::make_unique<RobotChecks<Robot>>(order, problem.scene(), CylinderCover::Cuboid);
    if (refusedValid(*cuboids, problem) < refused) return cuboids;
    return capsules;
}

}  // namespace
}  // namespace robot

bool VampCollisionChecker::available() { return true; }

VampCollisionChecker::VampCollisionChecker(const RobotProblem& problem,
                                           const SourceLocation& where) {
    using namespace vamp::robots;
    checks_ = robot::checksFor<Panda>(problem);
    if (!checks_) checks_ = robot::checksFor<UR5>(problem);
    if (!checks_) checks_ = robot::checksFor<Fetch>(problem);
    if (!checks_) checks_ = robot::checksFor<Baxter>(problem);
    if (!checks_) {
        std::string variables;
        for (const std::size_t j : problem.group().variables)
            variables += (variables.empty() ? "" : ", ") + problem.robot().joints()[j].name;
        throw JobError(where, "collision_checker = vamp: group " + problem.group().name + " (" +
                                  variables + ") is none of VAMP's robots, whose groups are " +
                                  robot::robotText<Panda>() + "; " + robot::robotText<UR5>() +
                                  "; " + robot::robotText<Fetch>() + "; " +
                                  robot::robotText<Baxter>());
    }
    // VAMP's sphere models stand at the world's origin.
    const Eigen::Isometry3d& root = problem.start().root;
    if (!root.isApprox(Eigen::Isometry3d::Identity(), 1e-9))
        throw JobError(where, "collision_checker = vamp: the scene places the robot's root at " +
                                  robot::pointText(root.translation()) +
                                  " (or turned), where VAMP's robots stand at the world's origin");
}

VampCollisionChecker::~VampCollisionChecker() = default;

bool VampCollisionChecker::isValid(const double* values) const { return checks_->isValid(values); }

bool VampCollisionChecker::motionValid(const double* from, const double* to) const {
    return checks_->motionValid(from, to);
}

std::string VampCollisionChecker::description() const { return checks_->description; }

}  // namespace bench_mpi
