name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.42, 0.42, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.047637586277, 0.998864685718]
          position: [0.539994, 0.12342, 0.2]
      id: stand
    - id: crate_floor
      primitives:
        - dimensions: [0.42, 0.42, 0.02]
          type: box
      primitive_poses:
        - position: [0.539994, 0.12342, 0.41]
          orientation: [0, 0, 0.047637586277, 0.998864685718]
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.02, 0.42, 0.22]
      primitive_poses:
        - position: [0.340902, 0.104386, 0.53]
          orientation: [0, 0, 0.047637586277, 0.998864685718]
    - id: side_back
      primitives:
        - dimensions: [0.02, 0.42, 0.22]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.047637586277, 0.998864685718]
          position: [0.739086, 0.142453, 0.53]
    - primitive_poses:
        - position: [0.520961, 0.322512, 0.53]
          orientation: [0, 0, 0.047637586277, 0.998864685718]
      primitives:
        - dimensions: [0.38, 0.02, 0.22]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.38, 0.02, 0.22]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.047637586277, 0.998864685718]
          position: [0.559027, -0.075673, 0.53]
    - primitive_poses:
        - position: [0.662897, 0.135169, 0.831602]
          orientation: [-0.024879108541, 0.521665031245, 0.040624741039, 0.851819379652]
      id: lid
      primitives:
        - dimensions: [0.42, 0.42, 0.02]
          type: box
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
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: bench_arm
