world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.722647, 0.029613, 0.705]
      primitives:
        - dimensions: [0.6, 1, 0.03]
          type: box
      id: table_top
    - primitives:
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
        - type: cylinder
          dimensions: [0.69, 0.025]
        - dimensions: [0.69, 0.025]
          type: cylinder
      id: table_legs
      primitive_poses:
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.479146, -0.43933, 0.345]
        - position: [0.446476, 0.48009, 0.345]
          orientation: [0, 0, 0.017758067449, 0.999842313088]
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.998818, -0.420865, 0.345]
        - position: [0.966148, 0.498555, 0.345]
          orientation: [0, 0, 0.017758067449, 0.999842313088]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: can_1
      primitive_poses:
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.726637, -0.307084, 0.79]
    - primitive_poses:
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.792649, 0.377623, 0.79]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: can_2
    - id: cube
      primitive_poses:
        - orientation: [0, 0, 0.120091904054, 0.992762778604]
          position: [0.564832, 0.06833, 0.77]
      primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.1]
    - primitives:
        - type: box
          dimensions: [0.3, 0.02, 0.25]
      id: divider
      primitive_poses:
        - orientation: [0, 0, 0.017758067449, 0.999842313088]
          position: [0.845512, -0.048877, 0.845]
    - id: ball
      primitives:
        - type: sphere
          dimensions: [0.04]
      primitive_poses:
        - position: [0.908394, -0.277514, 0.76]
          orientation: [0, 0, 0.017758067449, 0.999842313088]
robot_model_name: bench_arm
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0.002]
    name: [lift_joint, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_flex_joint, wrist_roll_joint, left_finger_joint, right_finger_joint]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
name: ""
