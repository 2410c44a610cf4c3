allowed_planning_time: 10
group_name: arm
start_state:
  joint_state:
    position: [0.3, -0.73021, 0.863105, 0.938396, -0.230705, 2.9, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
workspace_parameters:
  max_corner: [1.5, 1.5, 2]
  header:
    frame_id: ""
  min_corner: [-1.5, -1.5, -0.5]
max_acceleration_scaling_factor: 0
num_planning_attempts: 1
goal_constraints:
  - joint_constraints:
      - tolerance_above: 0.001
        weight: 1
        tolerance_below: 0.001
        joint_name: lift_joint
        position: 0
      - tolerance_above: 0.001
        joint_name: shoulder_pan_joint
        tolerance_below: 0.001
        position: -0.562561
        weight: 1
      - weight: 1
        tolerance_below: 0.001
        tolerance_above: 0.001
        position: 1.434826
        joint_name: shoulder_lift_joint
      - tolerance_above: 0.001
        tolerance_below: 0.001
        position: 1.059564
        weight: 1
        joint_name: elbow_joint
      - weight: 1
        tolerance_below: 0.001
        joint_name: wrist_flex_joint
        tolerance_above: 0.001
        position: -0.923593
      - joint_name: wrist_roll_joint
        weight: 1
        tolerance_above: 0.001
        tolerance_below: 0.001
        position: -2.9
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
