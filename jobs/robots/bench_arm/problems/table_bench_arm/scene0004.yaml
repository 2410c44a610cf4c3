world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.6, 1, 0.03]
      primitive_poses:
        - position: [0.693615, 0.246069, 0.705]
          orientation: [0, 0, 0.207236714958, 0.97829082791]
      id: table_top
    - id: table_legs
      primitive_poses:
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [0.642466, -0.279844, 0.345]
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [0.269428, 0.561134, 0.345]
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [1.117801, -0.068996, 0.345]
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [0.744763, 0.771981, 0.345]
      primitives:
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
    - primitive_poses:
        - position: [0.793155, -0.084957, 0.79]
          orientation: [0, 0, 0.207236714958, 0.97829082791]
      id: can_1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [0.630744, 0.47954, 0.79]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: can_2
    - primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.1]
      id: cube
      primitive_poses:
        - orientation: [0, 0, 0.179805590303, 0.983702165137]
          position: [0.544784, 0.217884, 0.77]
    - primitive_poses:
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [0.84763, 0.194804, 0.845]
      primitives:
        - dimensions: [0.3, 0.02, 0.25]
          type: box
      id: divider
    - id: ball
      primitives:
        - type: sphere
          dimensions: [0.04]
      primitive_poses:
        - orientation: [0, 0, 0.207236714958, 0.97829082791]
          position: [1.006017, 0.013809, 0.76]
robot_state:
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
