robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
robot_model_name: bench_arm
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.915109, -0.0438, 0.7]
          orientation: [0, 0, -0.017614712265, 0.99984484892]
        - orientation: [0, 0, -0.017614712265, 0.99984484892]
          position: [0.751465, -0.428274, 0.7]
        - position: [0.778939, 0.351242, 0.7]
          orientation: [0, 0, -0.017614712265, 0.99984484892]
        - orientation: [0, 0, -0.017614712265, 0.99984484892]
          position: [0.765202, -0.038516, 0.35]
        - position: [0.765202, -0.038516, 0.7]
          orientation: [0, 0, -0.017614712265, 0.99984484892]
        - position: [0.765202, -0.038516, 1.05]
          orientation: [0, 0, -0.017614712265, 0.99984484892]
      primitives:
        - type: box
          dimensions: [0.02, 0.8, 1.4]
        - type: box
          dimensions: [0.32, 0.02, 1.4]
        - type: box
          dimensions: [0.32, 0.02, 1.4]
        - dimensions: [0.32, 0.76, 0.02]
          type: box
        - type: box
          dimensions: [0.32, 0.76, 0.02]
        - dimensions: [0.32, 0.76, 0.02]
          type: box
      id: shelf
    - primitive_poses:
        - position: [0.765202, -0.038516, 1.415]
          orientation: [0, 0, -0.017614712265, 0.99984484892]
      primitives:
        - type: box
          dimensions: [0.36, 0.84, 0.03]
      id: shelf_top
    - primitive_poses:
        - position: [0.776135, -0.296116, 1.2]
          orientation: [0, 0, -0.026854276137, 0.999639358896]
      id: book
      primitives:
        - dimensions: [0.22, 0.05, 0.28]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.017614712265, 0.99984484892]
          position: [0.801016, -0.157989, 0.77]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.033]
      id: can
name: ""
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
