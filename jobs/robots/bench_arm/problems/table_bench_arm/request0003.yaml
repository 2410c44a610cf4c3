group_name: arm
planner_id: RRTConnectkConfigDefault
num_planning_attempts: 1
allowed_planning_time: 10
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1.5, 1.5, 2]
  min_corner: [-1.5, -1.5, -0.5]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0.007651, -0.636308, 0.797553, 1.556815, -0.783571, 2.957989, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
goal_constraints:
  - joint_constraints:
      - tolerance_above: 0.001
        weight: 1
        joint_name: lift_joint
        position: 0.3
        tolerance_below: 0.001
      - tolerance_above: 0.001
        position: -0.047573
        joint_name: shoulder_pan_joint
        tolerance_below: 0.001
        weight: 1
      - weight: 1
        tolerance_below: 0.001
        position: 0.988231
        tolerance_above: 0.001
        joint_name: shoulder_lift_joint
      - tolerance_above: 0.001
        position: 0.932726
        weight: 1
        joint_name: elbow_joint
        tolerance_below: 0.001
      - tolerance_below: 0.001
        weight: 1
        tolerance_above: 0.001
        position: 1.220636
        joint_name: wrist_flex_joint
      - position: -0.266876
        tolerance_below: 0.001
        joint_name: wrist_roll_joint
        tolerance_above: 0.001
        weight: 1
