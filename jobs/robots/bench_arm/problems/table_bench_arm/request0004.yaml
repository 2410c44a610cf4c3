allowed_planning_time: 10
goal_constraints:
  - joint_constraints:
      - weight: 1
        joint_name: lift_joint
        tolerance_below: 0.001
        tolerance_above: 0.001
        position: 0.3
      - position: 0.832024
        weight: 1
        tolerance_below: 0.001
        joint_name: shoulder_pan_joint
        tolerance_above: 0.001
      - weight: 1
        tolerance_above: 0.001
        joint_name: shoulder_lift_joint
        tolerance_below: 0.001
        position: 0.83907
      - position: 1.229979
        tolerance_below: 0.001
        joint_name: elbow_joint
        tolerance_above: 0.001
        weight: 1
      - weight: 1
        position: 1.072543
        tolerance_below: 0.001
        tolerance_above: 0.001
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 1.265614
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
start_state:
  joint_state:
    position: [0.093656, -0.106705, 0.937306, 1.612294, -0.978804, 0.596015, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
group_name: arm
workspace_parameters:
  min_corner: [-1.5, -1.5, -0.5]
  max_corner: [1.5, 1.5, 2]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
num_planning_attempts: 1
