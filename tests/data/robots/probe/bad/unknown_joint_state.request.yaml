group_name: probe
start_state:
  joint_state:
    name: [slider_joint, turn_joint, left_pad_joint, right_pad_joint, elbow_joint]
    position: [0.1, 0, 0.02, -0.03, 0.5]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms:
    - translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    twist: []
    wrench: []
goal_constraints:
- joint_constraints:
  - joint_name: slider_joint
    position: 0
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1
  - joint_name: turn_joint
    position: 3.141592653589793
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1
allowed_planning_time: 5
num_planning_attempts: 1
planner_id: RRTConnectkConfigDefault
workspace_parameters:
  header:
    frame_id: ''
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
