# The default simulated station (used by `ttp-drake demo`, `simulate` and the tests).
# Poses are of each dish's bounding-box centre in the world (z up, metres; the counter top is
# at z = 0.45, see ttp_drake/task/layout.py). All six dishes are within the Panda's reach.
default:
  dishes:
  - category: glass
    X_WO: {translation: [0.20, -0.80, 0.519]}
  - category: cup
    X_WO: {translation: [0.40, -0.82, 0.505]}
  - category: small_bowl
    X_WO: {translation: [0.62, -0.82, 0.484]}
  - category: small_plate
    X_WO: {translation: [0.82, -0.80, 0.46]}
  - category: big_bowl
    X_WO: {translation: [0.28, -1.05, 0.50]}
  - category: big_plate
    X_WO: {translation: [0.58, -1.06, 0.463]}
  random_dishes: {count: 0, seed: 0}
  dishwasher: {door_rad: 0.0, top_rack_m: 0.0, bottom_rack_m: 0.0}
  panda:
    q0: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
    hand_width0_m: 0.08
    hand_force_N: 70.0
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
      translation: [0.45, -0.62, 1.45]
      rotation: !Rpy {deg: [-161.74, 0.0, -180.0]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  # camera1: front-left of the dishwasher (the side away from the robot), looking at its open door and pulled-out racks.
  - name: camera1
    width: 640
    height: 480
    focal: !FovDegrees {y: 55}
    clipping_near: 0.05
    clipping_far: 5.0
    z_near: 0.1
    z_far: 3.0
    X_PB:
      translation: [-0.35, 0.55, 1.30]
      rotation: !Rpy {deg: [-136.76, 0.0, -123.85]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  # camera2: behind the counter's far end: an overview of counter, robot and dishwasher.
  - name: camera2
    width: 640
    height: 480
    focal: !FovDegrees {y: 55}
    clipping_near: 0.05
    clipping_far: 5.0
    z_near: 0.1
    z_far: 3.0
    X_PB:
      translation: [1.10, -1.75, 1.45]
      rotation: !Rpy {deg: [-127.08, 0.0, 30.26]}
    background: {rgba: [0.9, 0.9, 0.95, 1.0]}
  hardware: false
