name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
robot_model_name: bench_arm
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.18760726005, 0.982244122393]
          position: [0.890709, -0.422961, 0.7]
        - position: [0.607532, -0.730224, 0.7]
          orientation: [0, 0, -0.18760726005, 0.982244122393]
        - orientation: [0, 0, -0.18760726005, 0.982244122393]
          position: [0.895003, -0.005131, 0.7]
        - orientation: [0, 0, -0.18760726005, 0.982244122393]
          position: [0.751268, -0.367678, 0.35]
        - orientation: [0, 0, -0.18760726005, 0.982244122393]
          position: [0.751268, -0.367678, 0.7]
        - orientation: [0, 0, -0.18760726005, 0.982244122393]
          position: [0.751268, -0.367678, 1.05]
      id: shelf
      primitives:
        - dimensions: [0.02, 0.8, 1.4]
          type: box
        - type: box
          dimensions: [0.32, 0.02, 1.4]
        - dimensions: [0.32, 0.02, 1.4]
          type: box
        - type: box
          dimensions: [0.32, 0.76, 0.02]
        - dimensions: [0.32, 0.76, 0.02]
          type: box
        - dimensions: [0.32, 0.76, 0.02]
          type: box
    - primitive_poses:
        - position: [0.751268, -0.367678, 1.415]
          orientation: [0, 0, -0.18760726005, 0.982244122393]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.36, 0.84, 0.03]
    - primitives:
        - type: box
          dimensions: [0.22, 0.05, 0.28]
      id: book
      primitive_poses:
        - orientation: [0, 0, -0.249932519876, 0.968263257337]
          position: [0.835417, -0.209693, 1.2]
    - primitive_poses:
        - position: [0.772611, -0.422376, 0.42]
          orientation: [0, 0, -0.18760726005, 0.982244122393]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.033]
      id: can
