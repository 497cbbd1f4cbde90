# The hardware station: the real Franka (franky, libfranka's protocol) and three RealSense
# cameras, with the same exported ports as the simulated station. Before use: set the robot's
# address, your cameras' serials (in the order of `cameras`) and their calibrated poses
# (X_PB) and intrinsics. No test connects to the address below; tests override it with
# 127.0.0.1 (a franky-sim server) and feed software cameras.
default:
  dishwasher: {door_rad: 0.0, top_rack_m: 0.0, bottom_rack_m: 0.0}
  panda:
    q0: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]
    hand_width0_m: 0.08
    hand_force_N: 70.0
  cameras:
  # camera0: above the counter, looking down at the dishes.
  - name: camera0
    fps: 30.0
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
  # camera1: right of the robot, looking at the dishwasher and its racks.
  - name: camera1
    fps: 30.0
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
  # camera2: behind-left of the robot, an overview of counter, robot and dishwasher.
  - name: camera2
    fps: 30.0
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
  hardware: true
  driver:
    franka_hostname: 172.16.0.2   # Franka's usual FCI address
    realtime: true
    relative_dynamics_factor: 0.1
    arm_period_s: 0.01
    hand_period_s: 0.05
    hand_speed_m_s: 0.05
    realsense_serials: ["REPLACE-camera0-serial", "REPLACE-camera1-serial", "REPLACE-camera2-serial"]
    robot: panda          # panda or fr3: the joint limits the envelope and franky use
    interface: franky     # franky (libfranka's protocol), or lcm (a drake-franka-driver bus)
    lcm_url: ""           # for interface: lcm (empty: LCM's default udpm:// bus)
    # Per-motion dynamics factors, multiplied by relative_dynamics_factor above.
    motion_factors: {stream: 1.0, stop: 1.0, home: 0.5}
    # Every target is checked against this before it is sent (ttp_drake/hardware/envelope.py).
    safety:
      # position_margin_rad, off each end of every joint's range, defaults to the margin the
      # planner keeps (scene/panda.py JOINT_MARGIN_RAD, 0.05): more refuses the plans' postures
      dynamics_margin: 0.1         # of each velocity/acceleration/jerk limit, never used
      tracking_error_rad: 0.15     # measured vs target: the arm is stopped
      fault_timeout_s: 0.05        # no new robot state this long: connection lost
      watchdog_s: 0.5              # the diagram not ticking the driver this long: stop motion
      collision_torque_Nm: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0]
      collision_force_N: [30.0, 30.0, 30.0, 30.0, 30.0, 30.0]
      # The workspace box and the keep-out boxes (world frame, m) default to the layout's:
      # around the robot's base as far as it reaches, above the bottom rack's floor; the
      # counter below its top and the dishwasher below its bottom rack. Measure your kitchen
      # and set them, e.g.
      #   workspace: {name: workspace, min_m: [x, y, z], max_m: [x, y, z]}
      #   keep_out:
      #   - {name: counter, min_m: [x, y, z], max_m: [x, y, z]}
