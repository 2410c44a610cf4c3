name: ''
robot_model_name: probe
robot_state:
  joint_state:
    name: [slider_joint, turn_joint, left_pad_joint, right_pad_joint]
    position: [0.1, 0, 0.02, -0.03]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms:
    - translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    twist: []
    wrench: []
allowed_collision_matrix:
  entry_names: [base, left_pad, right_pad, slider, turner, probe_box]
  entry_values:
  - [false, true, true, true, true, false]
  - [true, false, true, true, false, false]
  - [true, true, false, true, false, false]
  - [true, true, true, false, true, false]
  - [true, false, false, true, false, true]
  - [false, false, false, false, true, false]
fixed_frame_transforms:
- child_frame_id: world
  transform:
    translation: [0, 0, 0]
    rotation: [0, 0, 0, 1]
world:
  collision_objects:
  - id: probe_box
    primitives:
    - type: box
      dimensions: [0.1, 0.1, 0.1]
    primitive_poses:
    - position: [0.3, 0, 0.289]
      orientation: [0, 0, 0, 1]
