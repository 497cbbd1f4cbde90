"""Hardware drivers as Drake LeafSystems: the Franka arm and hand (franky) and RealSense
cameras (pyrealsense2), and the hardware station that exports the simulated station's port
names. Needs the `[hardware]` extra: `pip install -e .[hardware]`.
"""
