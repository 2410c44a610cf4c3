#include "srdf_file.hpp"

#include <algorithm>
#include <functional>

#include "robot_files.hpp"

namespace bench_mpi::robot {
namespace {

class SemanticsReader {
  public:
    SemanticsReader(const JobFile& srdf, const RobotModel::Data& robot)
        : srdf_(srdf), robot_(robot) {}

    Semantics read(const tinyxml2::XMLElement& root) {
        for (auto* e = root.FirstChildElement("group"); e; e = e->NextSiblingElement("group")) {
            const std::string name = requiredAttribute(srdf_, *e, "name");
            if (!groupElements_.emplace(name, e).second)
                throw JobError(at(*e), "a second group named " + name);
            groupOrder_.push_back(name);
        }
        for (const std::string& name : groupOrder_) {
            PlanningGroup group{name, {}};
            std::vector<std::size_t> joints = groupJoints(name);
            std::sort(joints.begin(), joints.end());
            joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
            for (const std::size_t joint : joints)
                if (robot_.joints[joint].hasValue() && !robot_.joints[joint].mimic)
                    group.variables.push_back(joint);
            semantics_.groups.push_back(std::move(group));
        }
        for (auto* e = root.FirstChildElement("group_state"); e;
             e = e->NextSiblingElement("group_state"))
            readGroupState(*e);
        if (const auto* e = root.FirstChildElement("virtual_joint"))
            semantics_.virtualJoint = requiredAttribute(srdf_, *e, "name");
        for (auto* e = root.FirstChildElement("disable_collisions"); e;
             e = e->NextSiblingElement("disable_collisions")) {
            const std::optional<std::size_t> a = link(requiredAttribute(srdf_, *e, "link1"));
            const std::optional<std::size_t> b = link(requiredAttribute(srdf_, *e, "link2"));
            if (a && b && *a != *b)
                semantics_.disabledPairs.insert({std::min(*a, *b), std::max(*a, *b)});
        }
        return std::move(semantics_);
    }

  private:
    SourceLocation at(const tinyxml2::XMLElement& e) const { return lineOf(srdf_, e.GetLineNum()); }

    std::optional<std::size_t> link(const std::string& name) const {
        for (std::size_t l = 0; l < robot_.links.size(); ++l)
            if (robot_.links[l].name == name) return l;
        return std::nullopt;
    }

    std::optional<std::size_t> joint(const std::string& name) const {
        for (std::size_t j = 0; j < robot_.joints.size(); ++j)
            if (robot_.joints[j].name == name) return j;
        return std::nullopt;
    }

    std::size_t requiredLink(const tinyxml2::XMLElement& e, const char* attribute) const {
        const std::string name = requiredAttribute(srdf_, e, attribute);
        if (const auto found = link(name)) return *found;
        throw JobError(at(e), "the robot " + robot_.name + " has no link " + name);
    }

    // The joints of a group and of its subgroups.
    std::vector<std::size_t> groupJoints(const std::string& name) {
        const tinyxml2::XMLElement& group = *groupElements_.at(name);
        if (std::find(resolving_.begin(), resolving_.end(), name) != resolving_.end())
            throw JobError(at(group), "group " + name + " contains itself");
        resolving_.push_back(name);
        std::vector<std::size_t> joints;
        for (auto* e = group.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string_view kind = e->Name();
            if (kind == "joint") {
                const std::string jointName = requiredAttribute(srdf_, *e, "name");
                const auto found = joint(jointName);
                if (!found)
                    throw JobError(at(*e),
                                   "the robot " + robot_.name + " has no joint " + jointName);
                joints.push_back(*found);
            } else if (kind == "link") {
                if (const auto parent = robot_.links[requiredLink(*e, "name")].parentJoint)
                    joints.push_back(*parent);
            } else if (kind == "chain") {
                const std::size_t base = requiredLink(*e, "base_link");
                std::size_t tip = requiredLink(*e, "tip_link");
                while (tip != base) {
                    const auto parent = robot_.links[tip].parentJoint;
                    if (!parent)
                        throw JobError(at(*e), "the chain's tip_link " +
                                                   requiredAttribute(srdf_, *e, "tip_link") +
                                                   " is not below its base_link " +
                                                   robot_.links[base].name);
                    joints.push_back(*parent);
                    tip = robot_.joints[*parent].parentLink;
                }
            } else if (kind == "group") {
                const std::string subgroup = requiredAttribute(srdf_, *e, "name");
                if (groupElements_.count(subgroup) == 0)
                    throw JobError(at(*e), "the SRDF defines no group " + subgroup);
                const std::vector<std::size_t> more = groupJoints(subgroup);
                joints.insert(joints.end(), more.begin(), more.end());
            }
        }
        resolving_.pop_back();
        return joints;
    }

    void readGroupState(const tinyxml2::XMLElement& e) {
        const std::string group = requiredAttribute(srdf_, e, "group");
        const std::string name = requiredAttribute(srdf_, e, "name");
        if (groupElements_.count(group) == 0)
            throw JobError(at(e), "group state " + name + " is of group " + group +
                                      ", which the SRDF does not define");
        auto& values = semantics_.groupStates[group][name];
        for (auto* j = e.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
            const std::string jointName = requiredAttribute(srdf_, *j, "name");
            const auto found = joint(jointName);
            if (!found)
                throw JobError(at(*j), "the robot " + robot_.name + " has no joint " + jointName);
            if (!robot_.joints[*found].hasValue()) continue;  // a fixed joint keeps its place
            double value = 0;
            if (j->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS)
                throw JobError(at(*j), "joint " + jointName + " of group state " + name +
                                           " has no numeric value");
            values.emplace_back(*found, value);
        }
    }

    const JobFile& srdf_;
    const RobotModel::Data& robot_;
    std::map<std::string, const tinyxml2::XMLElement*> groupElements_;
    std::vector<std::string> groupOrder_;
    std::vector<std::string> resolving_;
    Semantics semantics_;
};

}  // namespace

Semantics readSemantics(const JobFile& srdf, const RobotModel::Data& robot) {
    const std::string text = readFileText(srdf, "SRDF");
    tinyxml2::XMLDocument document;
    parseXml(srdf, text, document);
    const tinyxml2::XMLElement* root = document.FirstChildElement("robot");
    if (!root) throw JobError(lineOf(srdf, 1), "an SRDF's root element is <robot>");
    return SemanticsReader(srdf, robot).read(*root);
}

}  // namespace bench_mpi::robot
