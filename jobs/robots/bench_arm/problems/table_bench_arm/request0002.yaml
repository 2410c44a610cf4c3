num_planning_attempts: 1
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0.3, -0.611822, 1.004761, 0.899361, 1.23747, 0.266992, 0.035, -0.033]
goal_constraints:
  - joint_constraints:
      - tolerance_above: 0.001
        tolerance_below: 0.001
        joint_name: lift_joint
        position: 0
        weight: 1
      - tolerance_above: 0.001
        tolerance_below: 0.001
        position: 0.228733
        joint_name: shoulder_pan_joint
        weight: 1
      - tolerance_above: 0.001
        position: 0.791385
        weight: 1
        joint_name: shoulder_lift_joint
        tolerance_below: 0.001
      - tolerance_above: 0.001
        joint_name: elbow_joint
        tolerance_below: 0.001
        weight: 1
        position: 1.539497
      - position: -0.760086
        weight: 1
        tolerance_above: 0.001
        tolerance_below: 0.001
        joint_name: wrist_flex_joint
      - position: 2.839436
        weight: 1
        joint_name: wrist_roll_joint
        tolerance_below: 0.001
        tolerance_above: 0.001
group_name: arm
workspace_parameters:
  min_corner: [-1.5, -1.5, -0.5]
  max_corner: [1.5, 1.5, 2]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
planner_id: RRTConnectkConfigDefault
allowed_planning_time: 10
