// RobotModel: the URDF read by urdfdom (tinyxml2 beside it for the lines of errors), each joint of
// urdfdom's tree a KDL segment (as kdl_parser builds them, without its ROS dependencies), the
// links' collision shapes as FCL geometry, and the SRDF (srdf_file.cpp). Forward kinematics walks
// the joints in tree order, each segment's pose from KDL.

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <regex>
#include <sstream>

#include <console_bridge/console.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <urdf_parser/urdf_parser.h>

#include "bench_mpi/geometry.hpp"
#include "fcl_shapes.hpp"
#include "model_data.hpp"
#include "robot_files.hpp"
#include "srdf_file.hpp"

namespace bench_mpi {

const char* jointTypeName(JointType type) {
    switch (type) {
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
        case JointType::Fixed:
            return "fixed";
        case JointType::Floating:
            return "floating";
        case JointType::Planar:
            return "planar";
    }
    return "unknown";
}

bool RobotJoint::hasValue() const {
    return type == JointType::Revolute || type == JointType::Continuous ||
           type == JointType::Prismatic;
}

std::string RobotJoint::limitsText() const {
    if (type == JointType::Continuous) return "continuous";
    std::ostringstream text;
    text.precision(10);
    text << '[' << lower << ", " << upper << ']';
    return text.str();
}

namespace robot {
namespace {

// urdfdom reports through console_bridge; its errors are kept for the message, the rest dropped.
class UrdfdomMessages : public console_bridge::OutputHandler {
  public:
    UrdfdomMessages() : previous_(console_bridge::getOutputHandler()) {
        console_bridge::useOutputHandler(this);
    }
    ~UrdfdomMessages() override { console_bridge::useOutputHandler(previous_); }
    UrdfdomMessages(const UrdfdomMessages&) = delete;
    UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;

    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
            errors += (errors.empty() ? "" : "; ") + text;
    }
    std::string errors;

  private:
    console_bridge::OutputHandler* previous_;
};

// The elements of the URDF by name, for the lines of errors.
struct UrdfLines {
    std::map<std::string, const tinyxml2::XMLElement*> links, joints;

    explicit UrdfLines(const tinyxml2::XMLDocument& document) {
        const tinyxml2::XMLElement* robot = document.FirstChildElement("robot");
        for (auto* e = robot ? robot->FirstChildElement() : nullptr; e;
             e = e->NextSiblingElement()) {
            const char* name = e->Attribute("name");
            if (!name) continue;
            if (std::string_view(e->Name()) == "link") links.emplace(name, e);
            if (std::string_view(e->Name()) == "joint") joints.emplace(name, e);
        }
    }

    int link(const std::string& name) const {
        const auto found = links.find(name);
        return found == links.end() ? 0 : found->second->GetLineNum();
    }
    int joint(const std::string& name) const {
        const auto found = joints.find(name);
        return found == joints.end() ? 0 : found->second->GetLineNum();
    }
    // The line of a link's index-th <collision>'s geometry.
    int collisionGeometry(const std::string& linkName, std::size_t index) const {
        const auto found = links.find(linkName);
        if (found == links.end()) return 0;
        std::size_t at = 0;
        for (auto* c = found->second->FirstChildElement("collision"); c;
             c = c->NextSiblingElement("collision"), ++at) {
            if (at != index) continue;
            const auto* geometry = c->FirstChildElement("geometry");
            const auto* shape = geometry ? geometry->FirstChildElement() : nullptr;
            return shape ? shape->GetLineNum() : c->GetLineNum();
        }
        return found->second->GetLineNum();
    }
    // urdfdom names what it refuses in brackets ("Joint [j2] is missing a parent"): its line.
    int ofMessage(const std::string& message) const {
        static const std::regex kBracketed("\\[([^\\]]+)\\]");
        for (auto m = std::sregex_iterator(message.begin(), message.end(), kBracketed);
             m != std::sregex_iterator(); ++m) {
            if (const int line = joint((*m)[1]); line) return line;
            if (const int line = link((*m)[1]); line) return line;
        }
        return 0;
    }
};

// package://PKG/REST: PKG is a folder beside the URDF (MotionBenchMaker's layout) or a folder
// holding it (a ROS package's); file://PATH is PATH; a relative path is the URDF's folder's.
std::filesystem::path meshPath(const JobFile& urdf, const std::string& filename,
                               const SourceLocation& where) {
    const std::filesystem::path folder = urdf.path.parent_path();
    constexpr std::string_view kPackage = "package://", kFile = "file://";
    if (filename.rfind(kFile, 0) == 0) return filename.substr(kFile.size());
    if (filename.rfind(kPackage, 0) != 0) {
        const std::filesystem::path path(filename);
        return path.is_absolute() ? path : folder / path;
    }
    const std::string rest = filename.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
        throw JobError(where, "'" + filename + "' names no file inside its package");
    const std::string package = rest.substr(0, slash);
    const std::filesystem::path inside = rest.substr(slash + 1);
    std::error_code error;
    if (std::filesystem::exists(folder / package / inside, error)) return folder / package / inside;
    for (std::filesystem::path up = std::filesystem::absolute(folder, error);;
         up = up.parent_path()) {
        if (up.filename() == package && std::filesystem::exists(up / inside, error))
            return up / inside;
        if (up == up.parent_path()) break;
    }
    throw JobError(where, "'" + filename + "' does not resolve: there is no " +
                              (folder / package / inside).string() + " (package " + package +
                              " as a folder beside the URDF), and no folder named " + package +
                              " above the URDF holds " + inside.string());
}

KDL::Vector kdlVector(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame kdlFrame(const urdf::Pose& pose) {
    const urdf::Rotation& q = pose.rotation;
    return KDL::Frame(KDL::Rotation::Quaternion(q.x, q.y, q.z, q.w), kdlVector(pose.position));
}

Eigen::Isometry3d eigenPose(const urdf::Pose& pose) {
    const urdf::Rotation& q = pose.rotation;
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return transform;
}

JointType jointType(const urdf::Joint& joint, const JobFile& urdf, int line) {
    switch (joint.type) {
        case urdf::Joint::REVOLUTE:
            return JointType::Revolute;
        case urdf::Joint::CONTINUOUS:
            return JointType::Continuous;
        case urdf::Joint::PRISMATIC:
            return JointType::Prismatic;
        case urdf::Joint::FIXED:
            return JointType::Fixed;
        case urdf::Joint::FLOATING:
            return JointType::Floating;
        case urdf::Joint::PLANAR:
            return JointType::Planar;
        case urdf::Joint::UNKNOWN:
            break;
    }
    throw JobError(lineOf(urdf, line), "joint " + joint.name + " has an unknown type");
}

// kdl_parser's construction: the joint's origin and axis in the parent link's frame, the segment
// ending at the child link's frame (the joint's origin). Floating and planar joints are fixed
// segments here: their motion is the state's transform, applied after.
KDL::Segment kdlSegment(const urdf::Joint& joint, JointType type) {
    const KDL::Frame origin = kdlFrame(joint.parent_to_joint_origin_transform);
    KDL::Vector axis = kdlVector(joint.axis);
    if (axis.Norm() > 0) axis = axis / axis.Norm();
    KDL::Joint kdlJoint(joint.name, KDL::Joint::None);
    if (type == JointType::Revolute || type == JointType::Continuous)
        kdlJoint = KDL::Joint(joint.name, origin.p, origin.M * axis, KDL::Joint::RotAxis);
    else if (type == JointType::Prismatic)
        kdlJoint = KDL::Joint(joint.name, origin.p, origin.M * axis, KDL::Joint::TransAxis);
    return KDL::Segment(joint.child_link_name, kdlJoint, origin);
}

std::shared_ptr<fcl::CollisionGeometryd> shapeGeometry(const urdf::Geometry& geometry,
                                                       const JobFile& urdf,
                                                       const SourceLocation& where) {
    switch (geometry.type) {
        case urdf::Geometry::BOX: {
            const auto& box = static_cast<const urdf::Box&>(geometry);
            return std::make_shared<fcl::Boxd>(box.dim.x, box.dim.y, box.dim.z);
        }
        case urdf::Geometry::CYLINDER: {
            const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
            return std::make_shared<fcl::Cylinderd>(cylinder.radius, cylinder.length);
        }
        case urdf::Geometry::SPHERE:
            return std::make_shared<fcl::Sphered>(
                static_cast<const urdf::Sphere&>(geometry).radius);
        case urdf::Geometry::MESH: {
            const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
            const std::filesystem::path path = meshPath(urdf, mesh.filename, where);
            Mesh loaded = [&] {
                try {
                    return Mesh::load(path);
                } catch (const MeshError& error) {
                    throw JobError(where, "cannot load mesh '" + mesh.filename + "' (resolved to " +
                                              path.string() + "): " + error.problem());
                }
            }();
            const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
            std::vector<Eigen::Vector3d> points;
            std::vector<std::array<int, 3>> triangles;
            for (const Eigen::Vector3f& corner : loaded.triangleCorners())
                points.push_back(corner.cast<double>().cwiseProduct(scale));
            for (int t = 0; t < static_cast<int>(loaded.triangleCount()); ++t)
                triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
            return triangleModel(points, triangles);
        }
    }
    throw JobError(where, "a collision geometry of unknown type");
}

// Union-find over fixed joints: each link's rigid body, named by its smallest link index.
std::vector<std::size_t> rigidBodies(const std::vector<RobotLink>& links,
                                     const std::vector<RobotJoint>& joints) {
    std::vector<std::size_t> body(links.size());
    std::iota(body.begin(), body.end(), 0);
    const std::function<std::size_t(std::size_t)> find = [&](std::size_t link) {
        return body[link] == link ? link : body[link] = find(body[link]);
    };
    for (const RobotJoint& joint : joints) {
        if (joint.type != JointType::Fixed) continue;
        const std::size_t a = find(joint.parentLink), b = find(joint.childLink);
        body[std::max(a, b)] = std::min(a, b);
    }
    for (std::size_t link = 0; link < links.size(); ++link) body[link] = find(link);
    return body;
}

class ModelBuilder {
  public:
    ModelBuilder(const JobFile& urdf, const urdf::ModelInterface& model, const UrdfLines& lines,
                 RobotModel::Data& data)
        : urdf_(urdf), model_(model), lines_(lines), data_(data) {}

    void build() {
        const urdf::LinkConstSharedPtr root = model_.getRoot();
        addLink(*root, std::nullopt);
        resolveMimics();
        data_.rigidBody = rigidBodies(data_.links, data_.joints);
    }

  private:
    void addLink(const urdf::Link& link, std::optional<std::size_t> parentJoint) {
        const std::size_t index = data_.links.size();
        data_.links.push_back(RobotLink{link.name, parentJoint, link.collision_array.size()});
        linkIndex_[link.name] = index;
        for (std::size_t c = 0; c < link.collision_array.size(); ++c) {
            const urdf::Collision& collision = *link.collision_array[c];
            const SourceLocation where = lineOf(urdf_, lines_.collisionGeometry(link.name, c));
            if (!collision.geometry)
                throw JobError(where, "a <collision> of link " + link.name + " has no geometry");
            data_.shapes.push_back(LinkShape{index,
                                             shapeGeometry(*collision.geometry, urdf_, where),
                                             eigenPose(collision.origin)});
        }
        for (const urdf::JointSharedPtr& joint : link.child_joints) addJoint(*joint, index);
    }

    void addJoint(const urdf::Joint& joint, std::size_t parentLink) {
        const int line = lines_.joint(joint.name);
        RobotJoint added;
        added.name = joint.name;
        added.type = jointType(joint, urdf_, line);
        added.parentLink = parentLink;
        added.line = line;
        if (added.isBounded()) {
            if (!joint.limits)
                throw JobError(lineOf(urdf_, line), "joint " + joint.name + " is " +
                                                        jointTypeName(added.type) +
                                                        " but has no <limit lower upper>");
            added.lower = joint.limits->lower;
            added.upper = joint.limits->upper;
            if (!(added.lower <= added.upper))
                throw JobError(lineOf(urdf_, line), "joint " + joint.name + "'s limits " +
                                                        added.limitsText() + " are empty");
        }
        // A fixed joint has no value to follow with (Panda's fingers are fixed and mimic).
        if (joint.mimic && added.hasValue())
            mimicLeaders_.emplace(data_.joints.size(), joint.mimic);
        data_.segments.push_back(kdlSegment(joint, added.type));
        const std::size_t index = data_.joints.size();
        data_.joints.push_back(std::move(added));
        jointIndex_[joint.name] = index;
        const urdf::LinkConstSharedPtr child = model_.getLink(joint.child_link_name);
        data_.joints[index].childLink = data_.links.size();
        addLink(*child, index);
    }

    // A mimic joint follows a leader that is not itself mimic: chains are composed.
    void resolveMimics() {
        for (const auto& [follower, mimic] : mimicLeaders_) {
            const RobotJoint& joint = data_.joints[follower];
            const auto leader = jointIndex_.find(mimic->joint_name);
            if (leader == jointIndex_.end() || !data_.joints[leader->second].hasValue())
                throw JobError(lineOf(urdf_, joint.line),
                               "joint " + joint.name + " mimics '" + mimic->joint_name +
                                   "', which is not a revolute, continuous or prismatic joint of "
                                   "this robot");
            data_.joints[follower].mimic =
                JointMimic{leader->second, mimic->multiplier, mimic->offset};
        }
        for (std::size_t j = 0; j < data_.joints.size(); ++j) {
            std::size_t steps = 0;
            while (data_.joints[j].mimic && data_.joints[data_.joints[j].mimic->leader].mimic) {
                if (++steps > data_.joints.size())
                    throw JobError(lineOf(urdf_, data_.joints[j].line),
                                   "joint " + data_.joints[j].name + " mimics itself in a cycle");
                JointMimic& mimic = *data_.joints[j].mimic;
                const JointMimic& next = *data_.joints[mimic.leader].mimic;
                mimic = JointMimic{next.leader, mimic.multiplier * next.multiplier,
                                   mimic.multiplier * next.offset + mimic.offset};
            }
        }
    }

    const JobFile& urdf_;
    const urdf::ModelInterface& model_;
    const UrdfLines& lines_;
    RobotModel::Data& data_;
    std::map<std::string, std::size_t> linkIndex_, jointIndex_;
    std::map<std::size_t, urdf::JointMimicSharedPtr> mimicLeaders_;
};

Eigen::Isometry3d eigenFrame(const KDL::Frame& frame) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) transform.linear()(r, c) = frame.M(r, c);
        transform.translation()[r] = frame.p[r];
    }
    return transform;
}

}  // namespace
}  // namespace robot

std::shared_ptr<const RobotModel> RobotModel::load(const JobFile& urdf, const JobFile& srdf) {
    auto data = std::make_unique<Data>();
    data->urdf = urdf;
    data->srdf = srdf;
    const std::string text = robot::readFileText(urdf, "URDF");
    tinyxml2::XMLDocument document;
    robot::parseXml(urdf, text, document);
    const robot::UrdfLines lines(document);
    urdf::ModelInterfaceSharedPtr model;
    {
        robot::UrdfdomMessages messages;
        model = urdf::parseURDF(text);
        if (!model)
            throw JobError(
                robot::lineOf(urdf, lines.ofMessage(messages.errors)),
                "urdfdom cannot read the URDF: " +
                    (messages.errors.empty() ? std::string("no reason given") : messages.errors));
    }
    data->name = model->getName();
    robot::ModelBuilder(urdf, *model, lines, *data).build();
    data->semantics = robot::readSemantics(srdf, *data);
    return std::make_shared<const RobotModel>(std::move(data));
}

RobotModel::RobotModel(std::unique_ptr<Data> data) : data_(std::move(data)) {}
RobotModel::~RobotModel() = default;

const std::string& RobotModel::name() const { return data_->name; }
const JobFile& RobotModel::urdf() const { return data_->urdf; }
const JobFile& RobotModel::srdf() const { return data_->srdf; }
const std::vector<RobotLink>& RobotModel::links() const { return data_->links; }
const std::vector<RobotJoint>& RobotModel::joints() const { return data_->joints; }

std::optional<std::size_t> RobotModel::jointNamed(std::string_view name) const {
    for (std::size_t j = 0; j < data_->joints.size(); ++j)
        if (data_->joints[j].name == name) return j;
    return std::nullopt;
}

std::optional<std::size_t> RobotModel::linkNamed(std::string_view name) const {
    for (std::size_t l = 0; l < data_->links.size(); ++l)
        if (data_->links[l].name == name) return l;
    return std::nullopt;
}

const PlanningGroup* RobotModel::group(std::string_view name) const {
    for (const PlanningGroup& group : data_->semantics.groups)
        if (group.name == name) return &group;
    return nullptr;
}

std::vector<std::string> RobotModel::groupNames() const {
    std::vector<std::string> names;
    for (const PlanningGroup& group : data_->semantics.groups) names.push_back(group.name);
    return names;
}

const std::vector<std::pair<std::size_t, double>>* RobotModel::groupState(
    std::string_view group, std::string_view name) const {
    const auto states = data_->semantics.groupStates.find(std::string(group));
    if (states == data_->semantics.groupStates.end()) return nullptr;
    const auto state = states->second.find(std::string(name));
    return state == states->second.end() ? nullptr : &state->second;
}

std::vector<std::string> RobotModel::groupStateNames(std::string_view group) const {
    std::vector<std::string> names;
    const auto states = data_->semantics.groupStates.find(std::string(group));
    if (states != data_->semantics.groupStates.end())
        for (const auto& [name, values] : states->second) names.push_back(name);
    return names;
}

const std::string& RobotModel::virtualJointName() const { return data_->semantics.virtualJoint; }

bool RobotModel::srdfDisables(std::size_t linkA, std::size_t linkB) const {
    return data_->semantics.disabledPairs.count({std::min(linkA, linkB), std::max(linkA, linkB)}) >
           0;
}

std::size_t RobotModel::srdfDisabledPairs() const { return data_->semantics.disabledPairs.size(); }

bool RobotModel::rigidlyJoined(std::size_t linkA, std::size_t linkB) const {
    return data_->rigidBody[linkA] == data_->rigidBody[linkB];
}

RobotConfiguration RobotModel::zeroConfiguration() const {
    RobotConfiguration configuration;
    configuration.values.assign(data_->joints.size(), 0.0);
    configuration.jointTransforms.assign(data_->joints.size(), Eigen::Isometry3d::Identity());
    // MoveIt's default values: 0 when the limits hold it, else the middle of the limits.
    for (std::size_t j = 0; j < data_->joints.size(); ++j) {
        const RobotJoint& joint = data_->joints[j];
        if (joint.isBounded() && (joint.lower > 0 || joint.upper < 0))
            configuration.values[j] = (joint.lower + joint.upper) / 2;
    }
    return configuration;
}

void RobotModel::linkPoses(const RobotConfiguration& configuration,
                           std::vector<Eigen::Isometry3d>& poses) const {
    poses.resize(data_->links.size());
    poses[0] = configuration.root;  // the root link comes first
    for (std::size_t j = 0; j < data_->joints.size(); ++j) {
        const RobotJoint& joint = data_->joints[j];
        const double value =
            joint.mimic ? joint.mimic->multiplier * configuration.values[joint.mimic->leader] +
                              joint.mimic->offset
                        : configuration.values[j];
        Eigen::Isometry3d& pose = poses[joint.childLink];
        pose = poses[joint.parentLink] * robot::eigenFrame(data_->segments[j].pose(value));
        if (joint.type == JointType::Floating || joint.type == JointType::Planar)
            pose = pose * configuration.jointTransforms[j];
    }
}

std::shared_ptr<const RobotModel> RobotModels::load(const JobFile& urdf, const JobFile& srdf) {
    auto& model = models_[{std::filesystem::absolute(urdf.path).lexically_normal().string(),
                           std::filesystem::absolute(srdf.path).lexically_normal().string()}];
    if (!model) model = RobotModel::load(urdf, srdf);
    return model;
}

}  // namespace bench_mpi
