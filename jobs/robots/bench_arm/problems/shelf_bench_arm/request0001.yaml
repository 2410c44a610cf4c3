group_name: arm
max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1.5, 1.5, 2]
  min_corner: [-1.5, -1.5, -0.5]
goal_constraints:
  - joint_constraints:
      - tolerance_below: 0.001
        joint_name: lift_joint
        weight: 1
        tolerance_above: 0.001
        position: 0.036127
      - weight: 1
        joint_name: shoulder_pan_joint
        position: 0.218252
        tolerance_below: 0.001
        tolerance_above: 0.001
      - joint_name: shoulder_lift_joint
        weight: 1
        tolerance_above: 0.001
        tolerance_below: 0.001
        position: 0.782359
      - tolerance_above: 0.001
        position: 1.378788
        weight: 1
        joint_name: elbow_joint
        tolerance_below: 0.001
      - joint_name: wrist_flex_joint
        weight: 1
        tolerance_below: 0.001
        tolerance_above: 0.001
        position: -0.59035
      - joint_name: wrist_roll_joint
        tolerance_above: 0.001
        position: 2.07237
        weight: 1
        tolerance_below: 0.001
allowed_planning_time: 10
num_planning_attempts: 1
start_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0.1, 0, -0.2, 2.3, -0.53, 0, 0.035, -0.033]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
