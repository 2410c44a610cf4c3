// RobotCollisionChecker: the world's shapes in an FCL dynamic AABB tree, queried with each link
// shape placed by forward kinematics; the checked pairs of link shapes tested after an AABB test.
// What MoveIt checks and allows is in docs/robots.md.

#include <algorithm>
#include <limits>
#include <mutex>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "model_data.hpp"
#include "scene_data.hpp"

namespace bench_mpi {
namespace robot {
namespace {

// What one query needs for itself: the links' poses and the link shapes placed there.
struct Workspace {
    std::vector<Eigen::Isometry3d> linkPoses;
    std::vector<fcl::CollisionObjectd> shapes;
};

// A world shape's candidate against one link shape, from the broad phase.
struct WorldQuery {
    const std::vector<bool>* allowedObjects;  // of this link shape, by world object
    const std::vector<std::size_t>* objectOfShape;
    std::optional<std::size_t> object;  // the object in contact
};

bool onWorldCandidate(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto& query = *static_cast<WorldQuery*>(data);
    const fcl::CollisionObjectd* world = a->getUserData() ? a : b;
    const auto shape = *static_cast<const std::size_t*>(world->getUserData());
    const std::size_t object = (*query.objectOfShape)[shape];
    if ((*query.allowedObjects)[object]) return false;
    const fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, request, result) == 0) return false;
    query.object = object;
    return true;
}

}  // namespace
}  // namespace robot

struct RobotCollisionChecker::Checks {
    std::shared_ptr<const RobotModel> robot;
    std::vector<std::string> objectNames;
    std::vector<std::size_t> objectOfShape;    // by world shape
    std::vector<std::size_t> worldShapeIndex;  // by world shape: its own index (user data)
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> worldObjects;
    fcl::DynamicAABBTreeCollisionManagerd world;
    // By link shape: which world objects it may touch; and whether it may touch them all.
    std::vector<std::vector<bool>> allowedObjects;
    std::vector<bool> touchesNoWorld;
    std::vector<std::pair<std::size_t, std::size_t>> linkShapePairs;  // checked
    PairCounts linkPairs, objectPairs;

    std::mutex mutex;
    std::vector<std::unique_ptr<robot::Workspace>> idle;

    const RobotModel::Data& model() const { return robot->data(); }

    std::unique_ptr<robot::Workspace> acquire() {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            if (!idle.empty()) {
                std::unique_ptr<robot::Workspace> workspace = std::move(idle.back());
                idle.pop_back();
                return workspace;
            }
        }
        auto workspace = std::make_unique<robot::Workspace>();
        for (const robot::LinkShape& shape : model().shapes)
            workspace->shapes.emplace_back(shape.geometry);
        return workspace;
    }

    void release(std::unique_ptr<robot::Workspace> workspace) {
        const std::lock_guard<std::mutex> lock(mutex);
        idle.push_back(std::move(workspace));
    }

    void place(const RobotConfiguration& configuration, robot::Workspace& workspace) const {
        robot->linkPoses(configuration, workspace.linkPoses);
        for (std::size_t s = 0; s < model().shapes.size(); ++s) {
            const robot::LinkShape& shape = model().shapes[s];
            workspace.shapes[s].setTransform(workspace.linkPoses[shape.link] * shape.origin);
            workspace.shapes[s].computeAABB();
        }
    }

    // The first pair in contact: "link × object" or "link × link".
    std::optional<std::string> firstContact(robot::Workspace& workspace) const {
        const std::vector<robot::LinkShape>& shapes = model().shapes;
        for (std::size_t s = 0; s < shapes.size(); ++s) {
            if (touchesNoWorld[s]) continue;
            robot::WorldQuery query{&allowedObjects[s], &objectOfShape, std::nullopt};
            world.collide(&workspace.shapes[s], &query, robot::onWorldCandidate);
            if (query.object)
                return model().links[shapes[s].link].name + " × " + objectNames[*query.object];
        }
        for (const auto& [a, b] : linkShapePairs) {
            if (!workspace.shapes[a].getAABB().overlap(workspace.shapes[b].getAABB())) continue;
            const fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&workspace.shapes[a], &workspace.shapes[b], request, result) > 0)
                return model().links[shapes[a].link].name + " × " +
                       model().links[shapes[b].link].name;
        }
        return std::nullopt;
    }
};

RobotCollisionChecker::RobotCollisionChecker(std::shared_ptr<const RobotModel> robot,
                                             const RobotScene& scene)
    : checks_(std::make_unique<Checks>()) {
    Checks& checks = *checks_;
    checks.robot = std::move(robot);
    const RobotModel::Data& model = checks.robot->data();
    const RobotScene::Data& world = scene.data();
    for (const SceneObject& object : world.objects) checks.objectNames.push_back(object.id);
    checks.worldShapeIndex.resize(world.shapes.size());
    for (std::size_t s = 0; s < world.shapes.size(); ++s) {
        checks.worldShapeIndex[s] = s;
        checks.objectOfShape.push_back(world.shapes[s].object);
        auto object =
            std::make_unique<fcl::CollisionObjectd>(world.shapes[s].geometry, world.shapes[s].pose);
        object->computeAABB();
        object->setUserData(&checks.worldShapeIndex[s]);
        checks.worldObjects.push_back(std::move(object));
    }
    std::vector<fcl::CollisionObjectd*> objects;
    for (const auto& object : checks.worldObjects) objects.push_back(object.get());
    checks.world.registerObjects(objects);
    checks.world.setup();

    // Which link pairs and link-object pairs are checked (docs/robots.md).
    const std::size_t links = model.links.size();
    std::vector<std::vector<bool>> linkAllowsObject(links, std::vector<bool>(world.objects.size()));
    for (std::size_t l = 0; l < links; ++l) {
        if (model.links[l].collisionShapes == 0) continue;
        for (std::size_t o = 0; o < world.objects.size(); ++o) {
            const bool allowed =
                scene.matrixAllows(model.links[l].name, world.objects[o].id).value_or(false);
            linkAllowsObject[l][o] = allowed;
            ++(allowed ? checks.objectPairs.allowed : checks.objectPairs.checked);
        }
    }
    std::vector<std::vector<bool>> linksChecked(links, std::vector<bool>(links));
    for (std::size_t a = 0; a < links; ++a) {
        if (model.links[a].collisionShapes == 0) continue;
        for (std::size_t b = a + 1; b < links; ++b) {
            if (model.links[b].collisionShapes == 0) continue;
            const std::optional<bool> matrix =
                scene.matrixAllows(model.links[a].name, model.links[b].name);
            const bool allowed = matrix.value_or(false) || checks.robot->srdfDisables(a, b) ||
                                 (!matrix && checks.robot->rigidlyJoined(a, b));
            linksChecked[a][b] = !allowed;
            ++(allowed ? checks.linkPairs.allowed : checks.linkPairs.checked);
        }
    }
    for (const robot::LinkShape& shape : model.shapes) {
        checks.allowedObjects.push_back(linkAllowsObject[shape.link]);
        checks.touchesNoWorld.push_back(std::all_of(linkAllowsObject[shape.link].begin(),
                                                    linkAllowsObject[shape.link].end(),
                                                    [](bool allowed) { return allowed; }));
    }
    for (std::size_t a = 0; a < model.shapes.size(); ++a)
        for (std::size_t b = a + 1; b < model.shapes.size(); ++b) {
            const std::size_t la = std::min(model.shapes[a].link, model.shapes[b].link);
            const std::size_t lb = std::max(model.shapes[a].link, model.shapes[b].link);
            if (la != lb && linksChecked[la][lb]) checks.linkShapePairs.emplace_back(a, b);
        }
}

RobotCollisionChecker::~RobotCollisionChecker() = default;

bool RobotCollisionChecker::inCollision(const RobotConfiguration& configuration) const {
    return contact(configuration).has_value();
}

std::optional<std::string> RobotCollisionChecker::contact(
    const RobotConfiguration& configuration) const {
    std::unique_ptr<robot::Workspace> workspace = checks_->acquire();
    checks_->place(configuration, *workspace);
    std::optional<std::string> found = checks_->firstContact(*workspace);
    checks_->release(std::move(workspace));
    return found;
}

double RobotCollisionChecker::clearance(const RobotConfiguration& configuration) const {
    std::unique_ptr<robot::Workspace> workspace = checks_->acquire();
    checks_->place(configuration, *workspace);
    // Exact distances (a mesh's cost a millisecond) in the order of their bounding boxes'
    // distance, a lower bound: once that bound reaches the nearest found, none is nearer.
    struct Candidate {
        double bound;
        const fcl::CollisionObjectd* a;
        const fcl::CollisionObjectd* b;
    };
    std::vector<Candidate> candidates;
    const auto add = [&](const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
        candidates.push_back({a.getAABB().distance(b.getAABB()), &a, &b});
    };
    const auto& shapes = checks_->model().shapes;
    for (std::size_t s = 0; s < shapes.size(); ++s)
        for (std::size_t w = 0; w < checks_->worldObjects.size(); ++w)
            if (!checks_->allowedObjects[s][checks_->objectOfShape[w]])
                add(workspace->shapes[s], *checks_->worldObjects[w]);
    for (const auto& [a, b] : checks_->linkShapePairs)
        add(workspace->shapes[a], workspace->shapes[b]);
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.bound < y.bound; });
    double nearest = std::numeric_limits<double>::infinity();
    for (const Candidate& candidate : candidates) {
        if (candidate.bound >= nearest) break;
        const fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        nearest = std::min(nearest,
                           std::max(0.0, fcl::distance(candidate.a, candidate.b, request, result)));
    }
    checks_->release(std::move(workspace));
    return nearest;
}

PairCounts RobotCollisionChecker::linkPairs() const { return checks_->linkPairs; }
PairCounts RobotCollisionChecker::objectPairs() const { return checks_->objectPairs; }

}  // namespace bench_mpi
