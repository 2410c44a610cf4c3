group_name: arm
workspace_parameters:
  max_corner: [1.5, 1.5, 2]
  header:
    frame_id: ""
  min_corner: [-1.5, -1.5, -0.5]
allowed_planning_time: 10
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.088892
        joint_name: lift_joint
      - position: 0.133764
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.278434
      - position: 1.025333
        joint_name: elbow_joint
      - position: 0.837825
        joint_name: wrist_flex_joint
      - position: 2.8
        joint_name: wrist_roll_joint
planner_id: RRTConnectkConfigDefault
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0.132058, -2.230395, -1.988721, -1.112327, 1.530252, -3, 0.035, -0.033]
num_planning_attempts: 1
