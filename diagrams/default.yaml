# The default simulated station (used by `ttp-drake demo`, `simulate` and the tests).
# Poses are of each dish's bounding-box centre in the world (z up, metres; the counter top is
# at z = 0.45, see ttp_drake/task/layout.py). All six dishes are within the Panda's reach.
default:
  dishes:
  - category: glass
    X_WO: {translation: [0.00, 0.42, 0.519]}
  - category: cup
    X_WO: {translation: [0.17, 0.40, 0.505]}
  - category: small_bowl
    X_WO: {translation: [0.37, 0.42, 0.484]}
  - category: small_plate
    X_WO: {translation: [0.55, 0.40, 0.46]}
  - category: big_bowl
    X_WO: {translation: [0.05, 0.64, 0.50]}
  - category: big_plate
    X_WO: {translation: [0.32, 0.66, 0.463]}
  random_dishes: {count: 0, seed: 0}
  dishwasher: {door_rad: 0.0, top_rack_m: 0.0, bottom_rack_m: 0.0}
  panda:
    q0: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
    hand_width0_m: 0.08
    hand_force_N: 40.0
  plant:
    time_step: 0.004
    contact_model: point
    discrete_contact_approximation: lagged
  cameras:
  # camera0: above the counter, looking down at the dishes.
  - name: camera0
    width: 640
    height: 480
    focal: !FovDegrees {y: 55}
    clipping_near: 0.05
    clipping_far: 5.0
    z_near: 0.1
    z_far: 3.0
    X_PB:
      translation: [0.05, 0.55, 1.40]
      rotation: !Rpy {deg: [-165.26, 0.0, -90.0]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  # camera1: above the sink, looking at the dishwasher's front and its pulled-out racks.
  - name: camera1
    width: 640
    height: 480
    focal: !FovDegrees {y: 55}
    clipping_near: 0.05
    clipping_far: 5.0
    z_near: 0.1
    z_far: 3.0
    X_PB:
      translation: [0.30, -0.80, 1.20]
      rotation: !Rpy {deg: [-138.03, 0.0, -20.56]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  # camera2: behind-left of the robot, an overview of counter, robot and dishwasher.
  - name: camera2
    width: 640
    height: 480
    focal: !FovDegrees {y: 55}
    clipping_near: 0.05
    clipping_far: 5.0
    z_near: 0.1
    z_far: 3.0
    X_PB:
      translation: [-0.50, 0.90, 1.30]
      rotation: !Rpy {deg: [-127.33, 0.0, -126.38]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  hardware: false
