// A planning scene file (moveit_msgs/PlanningScene, docs/robots.md): world.collision_objects with
// their primitives, meshes and planes, allowed_collision_matrix, robot_state.

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/plane.h>
#include <fcl/geometry/shape/sphere.h>

#include <sstream>

#include "fcl_shapes.hpp"
#include "scene_data.hpp"
#include "yaml_file.hpp"

namespace bench_mpi {
namespace robot {
namespace {

// shape_msgs/SolidPrimitive: its type by name or by its constant, and its dimensions' count.
struct PrimitiveType {
    const char* name;
    int constant;
    std::size_t dimensions;
    const char* dimensionNames;
};

constexpr PrimitiveType kPrimitives[] = {
    {"box", 1, 3, "[x, y, z], the full side lengths"},
    {"sphere", 2, 1, "[radius]"},
    {"cylinder", 3, 2, "[height, radius]"},
    {"cone", 4, 2, "[height, radius]"},
};

const PrimitiveType& primitiveType(const YamlFile& file, const YAML::Node& node) {
    const std::string type = file.text(node, "a primitive's type");
    for (const PrimitiveType& known : kPrimitives)
        if (type == known.name || type == std::to_string(known.constant)) return known;
    file.fail(node, "unknown primitive type '" + type +
                        "'; shape_msgs/SolidPrimitive has box (1), sphere (2), cylinder (3) and "
                        "cone (4)");
}

std::string dimensionsText(const std::vector<double>& dimensions) {
    std::ostringstream text;
    text.precision(4);
    for (std::size_t i = 0; i < dimensions.size(); ++i) text << (i ? " x " : "") << dimensions[i];
    return text.str();
}

// A primitive's FCL shape. Cylinders and cones are [height, radius] in the message and
// (radius, length) in FCL.
std::shared_ptr<fcl::CollisionGeometryd> primitiveShape(const PrimitiveType& type,
                                                        const std::vector<double>& d) {
    switch (type.constant) {
        case 1:
            return std::make_shared<fcl::Boxd>(d[0], d[1], d[2]);
        case 2:
            return std::make_shared<fcl::Sphered>(d[0]);
        case 3:
            return std::make_shared<fcl::Cylinderd>(d[1], d[0]);
        default:
            return std::make_shared<fcl::Coned>(d[1], d[0]);
    }
}

class SceneReader {
  public:
    SceneReader(const YamlFile& file, RobotScene::Data& data) : file_(file), data_(data) {}

    void readObject(const YAML::Node& object) {
        const std::size_t index = data_.objects.size();
        SceneObject described{file_.text(file_.required(object, "id"), "a collision object's id"),
                              {},
                              file_.at(object).line};
        if (const YAML::Node operation = file_.field(object, "operation"); operation.IsDefined()) {
            const std::string text = file_.text(operation, "operation");
            if (text != "0" && text != "ADD" && text != "add")
                file_.fail(operation, "object " + described.id + ": operation " + text +
                                          " (only ADD, 0, makes a world from nothing)");
        }
        Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
        if (const YAML::Node pose = file_.field(object, "pose"); pose.IsDefined())
            objectPose = file_.pose(pose);
        const auto posesOf = [&](const char* shapes, const char* poses) {
            const std::vector<YAML::Node> shapeItems =
                file_.items(file_.field(object, shapes), shapes);
            const std::vector<YAML::Node> poseItems =
                file_.items(file_.field(object, poses), poses);
            if (shapeItems.size() != poseItems.size())
                file_.fail(object, "object " + described.id + " has " +
                                       std::to_string(shapeItems.size()) + " " + shapes + " and " +
                                       std::to_string(poseItems.size()) + " " + poses);
            std::vector<std::pair<YAML::Node, Eigen::Isometry3d>> placed;
            for (std::size_t i = 0; i < shapeItems.size(); ++i)
                placed.emplace_back(shapeItems[i], objectPose * file_.pose(poseItems[i]));
            return placed;
        };
        for (const auto& [primitive, pose] : posesOf("primitives", "primitive_poses")) {
            const PrimitiveType& type = primitiveType(file_, file_.required(primitive, "type"));
            const YAML::Node dimensionsNode = file_.required(primitive, "dimensions");
            const std::vector<YAML::Node> items = file_.items(dimensionsNode, "dimensions");
            if (items.size() != type.dimensions)
                file_.fail(dimensionsNode, std::string("a ") + type.name + " has " +
                                               std::to_string(type.dimensions) + " dimensions " +
                                               type.dimensionNames + ", not " +
                                               std::to_string(items.size()));
            std::vector<double> dimensions;
            for (const YAML::Node& item : items) {
                dimensions.push_back(file_.number(item, "a dimension"));
                if (!(dimensions.back() > 0))
                    file_.fail(item, std::string("a ") + type.name + "'s dimensions " +
                                         type.dimensionNames + " must be greater than 0");
            }
            add(index, primitiveShape(type, dimensions), pose,
                std::string(type.name) + " " + dimensionsText(dimensions), described);
        }
        for (const auto& [mesh, pose] : posesOf("meshes", "mesh_poses"))
            addMesh(index, mesh, pose, described);
        for (const auto& [plane, pose] : posesOf("planes", "plane_poses")) {
            const std::vector<double> c = file_.numbers(file_.required(plane, "coef"), 4, "coef");
            const Eigen::Vector3d normal(c[0], c[1], c[2]);
            if (!(normal.norm() > 0)) file_.fail(plane, "a plane's normal (a, b, c) is zero");
            // ax + by + cz + d = 0 is FCL's n . x = -d, both scaled to a unit normal.
            add(index, std::make_shared<fcl::Planed>(normal / normal.norm(), -c[3] / normal.norm()),
                pose, "plane", described);
        }
        if (described.shapes.empty())
            file_.fail(object, "object " + described.id + " has no primitives, meshes or planes");
        data_.objects.push_back(std::move(described));
    }

    void readMatrix(const YAML::Node& matrix) {
        const std::vector<std::string> names =
            file_.texts(file_.field(matrix, "entry_names"), "entry_names");
        const YAML::Node valuesNode = file_.field(matrix, "entry_values");
        const std::vector<YAML::Node> rows = file_.items(valuesNode, "entry_values");
        if (rows.size() != names.size())
            file_.fail(valuesNode.IsDefined() ? valuesNode : matrix,
                       "the allowed collision matrix has " + std::to_string(names.size()) +
                           " entry names and " + std::to_string(rows.size()) + " rows");
        for (std::size_t i = 0; i < names.size(); ++i) data_.entries.emplace(names[i], i);
        data_.allowed.assign(names.size(), std::vector<bool>(names.size(), false));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            // A list of booleans, or moveit_msgs/AllowedCollisionEntry {enabled: [...]}.
            const YAML::Node row = rows[i].IsMap() ? file_.required(rows[i], "enabled") : rows[i];
            const std::vector<YAML::Node> values = file_.items(row, "a matrix row");
            if (values.size() != names.size())
                file_.fail(rows[i], "row " + std::to_string(i + 1) + " (" + names[i] +
                                        ") of the allowed collision matrix has " +
                                        std::to_string(values.size()) + " values, not " +
                                        std::to_string(names.size()));
            for (std::size_t j = 0; j < values.size(); ++j)
                data_.allowed[i][j] = file_.boolean(values[j], "a matrix value");
        }
        for (std::size_t i = 0; i < names.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (data_.allowed[i][j] != data_.allowed[j][i])
                    file_.fail(rows[i], "the allowed collision matrix is not symmetric: " +
                                            names[i] + " x " + names[j] + " is " +
                                            (data_.allowed[i][j] ? "true" : "false") + ", " +
                                            names[j] + " x " + names[i] + " is not");
        const std::vector<std::string> defaultNames =
            file_.texts(file_.field(matrix, "default_entry_names"), "default_entry_names");
        const YAML::Node defaultsNode = file_.field(matrix, "default_entry_values");
        const std::vector<YAML::Node> defaults = file_.items(defaultsNode, "default_entry_values");
        if (defaults.size() != defaultNames.size())
            file_.fail(defaultsNode.IsDefined() ? defaultsNode : matrix,
                       "the allowed collision matrix has " + std::to_string(defaultNames.size()) +
                           " default entry names and " + std::to_string(defaults.size()) +
                           " default values");
        for (std::size_t i = 0; i < defaults.size(); ++i)
            data_.defaults[defaultNames[i]] = file_.boolean(defaults[i], "a default value");
    }

  private:
    void add(std::size_t object, std::shared_ptr<fcl::CollisionGeometryd> geometry,
             const Eigen::Isometry3d& pose, const std::string& what, SceneObject& described) {
        data_.shapes.push_back(SceneShape{object, std::move(geometry), pose});
        described.shapes.push_back(what + " at " + pointText(pose.translation()));
    }

    // shape_msgs/Mesh: vertices [{x, y, z}] and triangles [{vertex_indices: [a, b, c]}].
    void addMesh(std::size_t object, const YAML::Node& mesh, const Eigen::Isometry3d& pose,
                 SceneObject& described) {
        std::vector<Eigen::Vector3d> points;
        for (const YAML::Node& vertex : file_.items(file_.required(mesh, "vertices"), "vertices"))
            points.push_back(file_.point(vertex, "a vertex"));
        std::vector<std::array<int, 3>> triangles;
        for (const YAML::Node& triangle :
             file_.items(file_.required(mesh, "triangles"), "triangles")) {
            const YAML::Node indices = file_.required(triangle, "vertex_indices");
            const std::vector<double> corners = file_.numbers(indices, 3, "vertex_indices");
            std::array<int, 3> face{};
            for (int c = 0; c < 3; ++c) {
                if (corners[c] < 0 || corners[c] >= static_cast<double>(points.size()) ||
                    corners[c] != static_cast<int>(corners[c]))
                    file_.fail(indices, "a triangle's vertex index is not one of the mesh's " +
                                            std::to_string(points.size()) + " vertices");
                face[c] = static_cast<int>(corners[c]);
            }
            triangles.push_back(face);
        }
        if (triangles.empty()) file_.fail(mesh, "a mesh without triangles");
        add(object, triangleModel(points, triangles), pose,
            "mesh of " + std::to_string(triangles.size()) + " triangles", described);
    }

    const YamlFile& file_;
    RobotScene::Data& data_;
};

}  // namespace
}  // namespace robot

RobotScene RobotScene::load(const JobFile& file, const RobotModel& robot,
                            const std::vector<std::string>& ignoredJoints) {
    const robot::YamlFile yaml(file, "planning scene");
    auto data = std::make_unique<Data>();
    data->file = file;
    robot::SceneReader reader(yaml, *data);
    const YAML::Node world = yaml.field(yaml.root(), "world");
    for (const YAML::Node& object :
         yaml.items(yaml.field(world, "collision_objects"), "collision_objects"))
        reader.readObject(object);
    reader.readMatrix(yaml.field(yaml.root(), "allowed_collision_matrix"));
    data->robotState =
        yaml.robotState(yaml.field(yaml.root(), "robot_state"), robot, ignoredJoints);
    return RobotScene(std::move(data));
}

RobotScene::RobotScene(std::unique_ptr<Data> data) : data_(std::move(data)) {}
RobotScene::RobotScene(RobotScene&&) noexcept = default;
RobotScene::~RobotScene() = default;

const JobFile& RobotScene::file() const { return data_->file; }
const std::vector<SceneObject>& RobotScene::objects() const { return data_->objects; }
const RobotStateMessage& RobotScene::robotState() const { return data_->robotState; }

std::optional<bool> RobotScene::matrixAllows(std::string_view a, std::string_view b) const {
    const auto first = data_->entries.find(std::string(a));
    const auto second = data_->entries.find(std::string(b));
    if (first != data_->entries.end() && second != data_->entries.end())
        return data_->allowed[first->second][second->second];
    for (const std::string_view name : {a, b}) {
        const auto found = data_->defaults.find(std::string(name));
        if (found != data_->defaults.end()) return found->second;
    }
    return std::nullopt;
}

}  // namespace bench_mpi
