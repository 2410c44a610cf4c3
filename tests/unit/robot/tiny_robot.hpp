#pragma once
// A hand-made robot whose poses are worked out by hand, with one joint of each kind, and planning
// scenes around it, written into a scratch folder.
//
//   base (box 0.2) --shoulder: revolute about z at (0, 0, 0.5), [-3, 3]--> arm
//   arm: a box 1 x 0.1 x 0.1 from x = 0 to x = 1 (its centre at x = 0.5)
//   arm --slide: prismatic along x at (1, 0, 0), [0, 0.5]--> slider (sphere 0.05)
//   slider --spin: continuous about y at (0.1, 0, 0)--> wheel (cylinder radius 0.05, length
//     0.02, axis z: lying flat at spin = 0)
//   wheel --fix: fixed, turned by yaw pi/2--> cap (box 0.03; one rigid body with the wheel)
//   arm --follow: revolute at (0.2, 0, 0.1), mimics shoulder x -1 + 0.1--> finger (box 0.04,
//     above the arm)
// At shoulder = 0 the arm's top face is at z = 0.55 and its side at y = 0.05.

#include <string>

#include "bench_mpi/robot.hpp"
#include "test_support.hpp"

namespace bench_mpi::test {

inline const char* kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="slider">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="arm"/><child link="slider"/>
    <origin xyz="1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <link name="wheel">
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision>
  </link>
  <joint name="spin" type="continuous">
    <parent link="slider"/><child link="wheel"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="cap">
    <collision><geometry><box size="0.03 0.03 0.03"/></geometry></collision>
  </link>
  <joint name="fix" type="fixed">
    <parent link="wheel"/><child link="cap"/><origin rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="finger">
    <collision><geometry><box size="0.04 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="follow" type="revolute">
    <parent link="arm"/><child link="finger"/>
    <origin xyz="0.2 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="shoulder" multiplier="-1" offset="0.1"/>
  </joint>
</robot>
)";

inline const char* kTinySrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <group name="whole"><joint name="shoulder"/><joint name="slide"/><joint name="spin"/></group>
  <group name="turn"><chain base_link="base" tip_link="arm"/></group>
  <group_state name="home" group="whole">
    <joint name="shoulder" value="0.5"/><joint name="slide" value="0.1"/><joint name="spin" value="0"/>
  </group_state>
  <disable_collisions link1="base" link2="arm" reason="Adjacent"/>
  <disable_collisions link1="arm" link2="slider" reason="Adjacent"/>
  <disable_collisions link1="arm" link2="wheel" reason="Never"/>
  <disable_collisions link1="arm" link2="cap" reason="Never"/>
  <disable_collisions link1="arm" link2="finger" reason="Adjacent"/>
  <disable_collisions link1="slider" link2="wheel" reason="Adjacent"/>
  <disable_collisions link1="slider" link2="cap" reason="Never"/>
  <disable_collisions link1="no_such_sensor" link2="arm" reason="Never"/>
</robot>
)";

// A planning scene with `objects` (the YAML of world.collision_objects' items, each starting
// "- id: ...") and a matrix (the YAML of allowed_collision_matrix's fields, or nothing).
inline std::string tinyScene(const std::string& objects, const std::string& matrix = "") {
    return "robot_state:\n  joint_state:\n    name: [shoulder, slide, spin]\n"
           "    position: [0, 0, 0]\n" +
           (matrix.empty() ? std::string() : "allowed_collision_matrix:\n" + matrix) +
           "world:\n  collision_objects:\n" + objects;
}

// One box (or other primitive) as a world object.
inline std::string tinyObject(const std::string& id, const std::string& type,
                              const std::string& dimensions, const std::string& position) {
    return "    - id: " + id + "\n      primitives:\n        - type: " + type +
           "\n          dimensions: [" + dimensions + "]\n      primitive_poses:\n" +
           "        - position: [" + position + "]\n          orientation: [0, 0, 0, 1]\n";
}

inline const char* kTinyRequest = R"(group_name: whole
start_state:
  joint_state:
    name: [shoulder, slide, spin]
    position: [0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder
        position: 1.5
      - joint_name: slide
        position: 0.2
      - joint_name: spin
        position: 3
allowed_planning_time: 5
planner_id: RRTConnectkConfigDefault
)";

// The tiny robot's files in a scratch folder, and a spec naming them.
struct TinyRobot {
    ScratchDir dir;
    RobotSceneSpec spec;

    explicit TinyRobot(const std::string& scene = tinyScene(tinyObject("far", "box",
                                                                       "0.1, 0.1, 0.1", "3, 3, 3")),
                       const std::string& request = kTinyRequest) {
        spec.urdf = file("tiny.urdf", kTinyUrdf, 2);
        spec.srdf = file("tiny.srdf", kTinySrdf, 3);
        spec.scene = file("scene0001.yaml", scene, 4);
        spec.request = file("request0001.yaml", request, 5);
    }

    JobFile file(const std::string& name, const std::string& text, int cfgLine) const {
        return JobFile{dir.write(name, text), name, {"tiny.cfg", cfgLine}};
    }
};

}  // namespace bench_mpi::test
