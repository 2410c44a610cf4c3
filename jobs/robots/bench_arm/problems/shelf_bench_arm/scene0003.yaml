robot_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.02, 0.8, 1.4]
        - dimensions: [0.32, 0.02, 1.4]
          type: box
        - type: box
          dimensions: [0.32, 0.02, 1.4]
        - dimensions: [0.32, 0.76, 0.02]
          type: box
        - type: box
          dimensions: [0.32, 0.76, 0.02]
        - type: box
          dimensions: [0.32, 0.76, 0.02]
      primitive_poses:
        - orientation: [0, 0, -0.083206533039, 0.996532324042]
          position: [0.918231, -0.093057, 0.7]
        - position: [0.705631, -0.452781, 0.7]
          orientation: [0, 0, -0.083206533039, 0.996532324042]
        - orientation: [0, 0, -0.083206533039, 0.996532324042]
          position: [0.834984, 0.316419, 0.7]
        - orientation: [0, 0, -0.083206533039, 0.996532324042]
          position: [0.770308, -0.068181, 0.35]
        - position: [0.770308, -0.068181, 0.7]
          orientation: [0, 0, -0.083206533039, 0.996532324042]
        - orientation: [0, 0, -0.083206533039, 0.996532324042]
          position: [0.770308, -0.068181, 1.05]
      id: shelf
    - primitive_poses:
        - position: [0.770308, -0.068181, 1.415]
          orientation: [0, 0, -0.083206533039, 0.996532324042]
      id: shelf_top
      primitives:
        - dimensions: [0.36, 0.84, 0.03]
          type: box
    - primitive_poses:
        - position: [0.830197, 0.167352, 1.2]
          orientation: [0, 0, -0.166249934726, 0.986083647164]
      id: book
      primitives:
        - dimensions: [0.22, 0.05, 0.28]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.033]
      id: can
      primitive_poses:
        - position: [0.768831, -0.318164, 0.42]
          orientation: [0, 0, -0.083206533039, 0.996532324042]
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
robot_model_name: bench_arm
