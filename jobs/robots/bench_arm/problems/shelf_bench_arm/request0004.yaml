allowed_planning_time: 10
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 1
goal_constraints:
  - joint_constraints:
      - tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
        position: 0.3
        joint_name: lift_joint
      - position: 0.251849
        tolerance_above: 0.001
        tolerance_below: 0.001
        joint_name: shoulder_pan_joint
        weight: 1
      - weight: 1
        tolerance_above: 0.001
        position: 0.632791
        tolerance_below: 0.001
        joint_name: shoulder_lift_joint
      - tolerance_below: 0.001
        position: 1.357491
        joint_name: elbow_joint
        tolerance_above: 0.001
        weight: 1
      - tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
        position: -0.419486
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        tolerance_below: 0.001
        tolerance_above: 0.001
        position: -1.679612
        weight: 1
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0.008389, 0.061425, 0.652803, 1.530223, -0.61223, 3.071959, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
group_name: arm
workspace_parameters:
  min_corner: [-1.5, -1.5, -0.5]
  header:
    frame_id: ""
  max_corner: [1.5, 1.5, 2]
planner_id: RRTConnectkConfigDefault
