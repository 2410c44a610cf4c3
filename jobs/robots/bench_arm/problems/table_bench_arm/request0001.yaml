workspace_parameters:
  min_corner: [-1.5, -1.5, -0.5]
  header:
    frame_id: ""
  max_corner: [1.5, 1.5, 2]
group_name: arm
goal_constraints:
  - joint_constraints:
      - position: 0
        joint_name: lift_joint
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - position: -0.399844
        tolerance_above: 0.001
        weight: 1
        tolerance_below: 0.001
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.739691
        weight: 1
        tolerance_above: 0.001
        tolerance_below: 0.001
      - joint_name: elbow_joint
        position: 1.649306
        weight: 1
        tolerance_below: 0.001
        tolerance_above: 0.001
      - tolerance_below: 0.001
        joint_name: wrist_flex_joint
        weight: 1
        tolerance_above: 0.001
        position: -0.8182
      - weight: 1
        tolerance_above: 0.001
        tolerance_below: 0.001
        joint_name: wrist_roll_joint
        position: 0.620414
planner_id: RRTConnectkConfigDefault
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0.3, 0.120389, 0.833003, 1.414069, 0.89452, -0.24698, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
allowed_planning_time: 10
num_planning_attempts: 1
