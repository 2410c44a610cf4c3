name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: bench_arm
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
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
    - primitive_poses:
        - position: [0.916118, 0.295859, 0.7]
          orientation: [0, 0, 0.133924947456, 0.990991477486]
        - orientation: [0, 0, 0.133924947456, 0.990991477486]
          position: [0.875019, -0.119967, 0.7]
        - position: [0.667978, 0.632053, 0.7]
          orientation: [0, 0, 0.133924947456, 0.990991477486]
        - orientation: [0, 0, 0.133924947456, 0.990991477486]
          position: [0.771499, 0.256043, 0.35]
        - orientation: [0, 0, 0.133924947456, 0.990991477486]
          position: [0.771499, 0.256043, 0.7]
        - position: [0.771499, 0.256043, 1.05]
          orientation: [0, 0, 0.133924947456, 0.990991477486]
      primitives:
        - dimensions: [0.02, 0.8, 1.4]
          type: box
        - dimensions: [0.32, 0.02, 1.4]
          type: box
        - dimensions: [0.32, 0.02, 1.4]
          type: box
        - dimensions: [0.32, 0.76, 0.02]
          type: box
        - dimensions: [0.32, 0.76, 0.02]
          type: box
        - dimensions: [0.32, 0.76, 0.02]
          type: box
      id: shelf
    - primitive_poses:
        - orientation: [0, 0, 0.133924947456, 0.990991477486]
          position: [0.771499, 0.256043, 1.415]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.36, 0.84, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.044534023064, 0.999007868232]
          position: [0.717747, 0.526628, 1.2]
      primitives:
        - dimensions: [0.22, 0.05, 0.28]
          type: box
      id: book
    - primitives:
        - dimensions: [0.12, 0.033]
          type: cylinder
      id: can
      primitive_poses:
        - position: [0.870969, 0.045438, 0.42]
          orientation: [0, 0, 0.133924947456, 0.990991477486]
