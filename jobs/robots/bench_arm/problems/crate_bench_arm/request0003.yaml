max_acceleration_scaling_factor: 0
allowed_planning_time: 10
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.10244
        joint_name: lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.088072
      - joint_name: shoulder_lift_joint
        position: 1.20944
      - joint_name: elbow_joint
        position: 1.259948
      - position: 0.672204
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 2.263006
num_planning_attempts: 1
group_name: arm
workspace_parameters:
  max_corner: [1.5, 1.5, 2]
  min_corner: [-1.5, -1.5, -0.5]
  header:
    frame_id: ""
planner_id: RRTConnectkConfigDefault
start_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0.1, 0, -0.2, 2.3, -0.53, 0, 0.035, -0.033]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
