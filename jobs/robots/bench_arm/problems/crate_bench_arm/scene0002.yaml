world:
  collision_objects:
    - primitives:
        - dimensions: [0.42, 0.42, 0.4]
          type: box
      primitive_poses:
        - position: [0.549215, 0.13076, 0.2]
          orientation: [0, 0, 0.156184672708, 0.987727871436]
      id: stand
    - id: crate_floor
      primitive_poses:
        - position: [0.549215, 0.13076, 0.41]
          orientation: [0, 0, 0.156184672708, 0.987727871436]
      primitives:
        - dimensions: [0.42, 0.42, 0.02]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.42, 0.22]
      primitive_poses:
        - orientation: [0, 0, 0.156184672708, 0.987727871436]
          position: [0.358973, 0.069053, 0.53]
      id: side_front
    - primitives:
        - dimensions: [0.02, 0.42, 0.22]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.156184672708, 0.987727871436]
          position: [0.739458, 0.192468, 0.53]
      id: side_back
    - id: side_left
      primitive_poses:
        - position: [0.487508, 0.321003, 0.53]
          orientation: [0, 0, 0.156184672708, 0.987727871436]
      primitives:
        - dimensions: [0.38, 0.02, 0.22]
          type: box
    - primitive_poses:
        - position: [0.610922, -0.059482, 0.53]
          orientation: [0, 0, 0.156184672708, 0.987727871436]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.38, 0.02, 0.22]
    - id: lid
      primitive_poses:
        - orientation: [-0.082335772341, 0.52069985964, 0.132719526001, 0.839331879641]
          position: [0.668764, 0.169537, 0.832588]
      primitives:
        - dimensions: [0.42, 0.42, 0.02]
          type: box
allowed_collision_matrix:
  entry_values:
    - [false, true, true, true, true, true, true, true, true, true, true]
    - [true, false, false, false, false, false, false, false, true, true, true]
    - [true, false, false, true, false, false, false, true, false, true, true]
    - [true, false, true, false, false, false, false, false, false, false, true]
    - [true, false, false, false, false, true, true, false, true, true, false]
    - [true, false, false, false, true, false, true, false, true, true, false]
    - [true, false, false, false, true, true, false, false, true, true, false]
    - [true, false, true, false, false, false, false, false, false, false, true]
    - [true, true, false, false, true, true, true, false, false, true, true]
    - [true, true, true, false, true, true, true, false, true, false, true]
    - [true, true, true, true, false, false, false, true, true, true, false]
  entry_names: [base_link, forearm_link, hand, left_finger, lift_link, pedestal, pedestal_2, right_finger, shoulder_link, upper_arm_link, wrist_link]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: bench_arm
robot_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
