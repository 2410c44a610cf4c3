planner_id: RRTConnectkConfigDefault
allowed_planning_time: 10
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.013102
        weight: 1
        tolerance_above: 0.001
        joint_name: lift_joint
        tolerance_below: 0.001
      - position: -0.38729
        tolerance_above: 0.001
        joint_name: shoulder_pan_joint
        tolerance_below: 0.001
        weight: 1
      - joint_name: shoulder_lift_joint
        tolerance_above: 0.001
        tolerance_below: 0.001
        position: 0.699253
        weight: 1
      - weight: 1
        tolerance_below: 0.001
        joint_name: elbow_joint
        tolerance_above: 0.001
        position: 1.459841
      - position: -0.588298
        tolerance_above: 0.001
        weight: 1
        tolerance_below: 0.001
        joint_name: wrist_flex_joint
      - weight: 1
        tolerance_above: 0.001
        joint_name: wrist_roll_joint
        position: 2.172687
        tolerance_below: 0.001
group_name: arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1.5, 1.5, 2]
  min_corner: [-1.5, -1.5, -0.5]
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0.1, 0, -0.2, 2.3, -0.53, 0, 0.035, -0.033]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
num_planning_attempts: 1
