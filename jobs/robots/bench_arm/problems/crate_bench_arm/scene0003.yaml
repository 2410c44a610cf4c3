robot_model_name: bench_arm
robot_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
allowed_collision_matrix:
  entry_names: [base_link, forearm_link, hand, left_finger, lift_link, pedestal, pedestal_2, right_finger, shoulder_link, upper_arm_link, wrist_link]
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
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.42, 0.42, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.035447628584, 0.99937153533]
          position: [0.524957, 0.022702, 0.2]
      id: stand
    - primitives:
        - type: box
          dimensions: [0.42, 0.42, 0.02]
      primitive_poses:
        - orientation: [0, 0, -0.035447628584, 0.99937153533]
          position: [0.524957, 0.022702, 0.41]
      id: crate_floor
    - primitives:
        - type: box
          dimensions: [0.02, 0.42, 0.22]
      primitive_poses:
        - position: [0.32546, 0.036872, 0.53]
          orientation: [0, 0, -0.035447628584, 0.99937153533]
      id: side_front
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.02, 0.42, 0.22]
      primitive_poses:
        - orientation: [0, 0, -0.035447628584, 0.99937153533]
          position: [0.724454, 0.008532, 0.53]
    - primitive_poses:
        - orientation: [0, 0, -0.035447628584, 0.99937153533]
          position: [0.539127, 0.222199, 0.53]
      id: side_left
      primitives:
        - dimensions: [0.38, 0.02, 0.22]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.035447628584, 0.99937153533]
          position: [0.510787, -0.176795, 0.53]
      id: side_right
      primitives:
        - dimensions: [0.38, 0.02, 0.22]
          type: box
    - id: lid
      primitives:
        - type: box
          dimensions: [0.42, 0.42, 0.02]
      primitive_poses:
        - position: [0.666557, 0.012644, 0.838922]
          orientation: [0.019921926476, 0.561656930095, -0.029319809305, 0.82661052407]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
