world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.6, 1, 0.03]
      primitive_poses:
        - position: [0.727746, -0.084254, 0.705]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
      id: table_top
    - primitives:
        - type: cylinder
          dimensions: [0.69, 0.025]
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
        - dimensions: [0.69, 0.025]
          type: cylinder
      primitive_poses:
        - position: [0.466775, -0.543704, 0.345]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
        - position: [0.468717, 0.376294, 0.345]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
        - position: [0.986774, -0.544802, 0.345]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
        - position: [0.988716, 0.375196, 0.345]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
      id: table_legs
    - id: can_1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.726721, -0.235253, 0.79]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
    - id: can_2
      primitive_poses:
        - orientation: [0, 0, -0.001055606245, 0.999999442848]
          position: [0.796893, 0.185522, 0.79]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.1]
      primitive_poses:
        - position: [0.554671, -0.052886, 0.77]
          orientation: [0, 0, -0.161230307282, 0.986916809064]
      id: cube
    - primitive_poses:
        - position: [0.847576, -0.164865, 0.845]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
      id: divider
      primitives:
        - dimensions: [0.3, 0.02, 0.25]
          type: box
    - primitives:
        - dimensions: [0.04]
          type: sphere
      id: ball
      primitive_poses:
        - position: [0.915678, -0.440774, 0.76]
          orientation: [0, 0, -0.001055606245, 0.999999442848]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_model_name: bench_arm
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
