start_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0.1, 0, -0.2, 2.3, -0.53, 0, 0.035, -0.033]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
num_planning_attempts: 1
planner_id: RRTConnectkConfigDefault
goal_constraints:
  - joint_constraints:
      - joint_name: lift_joint
        position: 0.098594
      - position: 0.097685
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.249364
      - position: 1.13752
        joint_name: elbow_joint
      - position: 0.754709
        joint_name: wrist_flex_joint
      - position: -1.177601
        joint_name: wrist_roll_joint
workspace_parameters:
  min_corner: [-1.5, -1.5, -0.5]
  header:
    frame_id: ""
  max_corner: [1.5, 1.5, 2]
group_name: arm
allowed_planning_time: 10
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
