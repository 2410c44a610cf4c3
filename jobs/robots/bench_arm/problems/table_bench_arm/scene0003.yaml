name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.6, 1, 0.03]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.097445218398, 0.995240890142]
          position: [0.740738, -0.149016, 0.705]
    - primitive_poses:
        - position: [0.396452, -0.549849, 0.345]
          orientation: [0, 0, -0.097445218398, 0.995240890142]
        - orientation: [0, 0, -0.097445218398, 0.995240890142]
          position: [0.574898, 0.352679, 0.345]
        - orientation: [0, 0, -0.097445218398, 0.995240890142]
          position: [0.906577, -0.65071, 0.345]
        - position: [1.085023, 0.251818, 0.345]
          orientation: [0, 0, -0.097445218398, 0.995240890142]
      primitives:
        - dimensions: [0.69, 0.025]
          type: cylinder
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
        - dimensions: [0.69, 0.025]
          type: cylinder
      id: table_legs
    - id: can_1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.654856, -0.483821, 0.79]
          orientation: [0, 0, -0.097445218398, 0.995240890142]
    - id: can_2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.869959, 0.087186, 0.79]
          orientation: [0, 0, -0.097445218398, 0.995240890142]
    - id: cube
      primitive_poses:
        - position: [0.587568, -0.145855, 0.77]
          orientation: [0, 0, -0.335474724535, 0.942049207419]
      primitives:
        - dimensions: [0.1, 0.1, 0.1]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.097445218398, 0.995240890142]
          position: [0.837497, -0.278311, 0.845]
      id: divider
      primitives:
        - type: box
          dimensions: [0.3, 0.02, 0.25]
    - id: ball
      primitive_poses:
        - orientation: [0, 0, -0.097445218398, 0.995240890142]
          position: [0.841844, -0.512011, 0.76]
      primitives:
        - type: sphere
          dimensions: [0.04]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
