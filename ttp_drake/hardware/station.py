"""MakeHardwareStation: the station's diagram with the real robot and cameras in it.

The same exported port names as the simulated station (`ttp_drake.station`), so everything
downstream (perception, planner, controllers) is the same object in both:

.. pydrake_system::

    name: station (hardware)
    input_ports:
    - panda.position
    - hand.position
    output_ports:
    - panda.position_measured
    - panda.velocity_estimated
    - panda.state_estimated
    - hand.state
    - dishwasher.state
    - camera0.rgb_image
    - camera0.depth_image
    - camera0.X_WB
    - (camera1, camera2 likewise)

The simulator-only ground truth (body poses, contact results, label images) has no
hardware counterpart and is not exported. Run it with `Simulator.set_target_realtime_rate(1)`.
"""

from __future__ import annotations

from pydrake.systems.framework import Diagram, DiagramBuilder

from ttp_drake.hardware import stopping
from ttp_drake.hardware.dishwasher import DishwasherBookkeeping, joint_positions
from ttp_drake.hardware.envelope import SafetyEnvelope
from ttp_drake.hardware.franka import FrankaArmDriver, FrankaHandDriver, configure, connect
from ttp_drake.hardware.limits import robot_limits
from ttp_drake.hardware.realsense import RealSenseCamera, open_camera
from ttp_drake.scenario import Scenario
from ttp_drake.task import layout


def make_envelope(scenario: Scenario) -> SafetyEnvelope:
    d = scenario.driver
    return SafetyEnvelope(robot_limits(d.robot), d.safety, d.arm_period_s,
                          d.relative_dynamics_factor * d.motion_factors.stream)


def MakeHardwareStation(scenario: Scenario, robot=None, gripper=None, cameras=None,
                        offline: bool = False, lcm=None, lcm_pump=None) -> Diagram:
    """The hardware station. `robot`/`gripper` (franky objects) and `cameras` (frame sources,
    one per scenario camera) are connected here from the scenario's driver settings unless
    given (tests pass ones served on loopback). The robot is configured from the scenario
    (the model's limits less the margin, dynamics factor, collision thresholds).
    `offline=True` connects to nothing: the diagram is only for drawing or inspecting, and
    its first update raises. `driver.interface: lcm` builds the LCM station instead
    (`ttp_drake.hardware.lcm`; `lcm`: a DrakeLcm to use instead of `driver.lcm_url`'s,
    `lcm_pump`: runs an in-process other end while the first status is awaited)."""
    d = scenario.driver
    if d.interface == "lcm":
        from ttp_drake.hardware.lcm import MakeLcmHardwareStation

        return MakeLcmHardwareStation(scenario, lcm, gripper, cameras, offline, lcm_pump)
    if not offline:
        if robot is None or gripper is None:
            robot, gripper = connect(d.franka_hostname, d.realtime)
        stopping.release(robot)
        configure(robot, robot_limits(d.robot), d.safety, d.relative_dynamics_factor)
    if cameras is None:
        cameras = [None] * len(scenario.cameras) if offline else open_cameras(scenario)
    if len(cameras) != len(scenario.cameras):
        raise ValueError(f"{len(cameras)} camera sources for {len(scenario.cameras)} cameras")

    builder = DiagramBuilder()
    arm = builder.AddSystem(FrankaArmDriver(robot, make_envelope(scenario), d.arm_period_s,
                                            d.motion_factors, q0=scenario.panda.q0))
    hand = builder.AddSystem(FrankaHandDriver(gripper, d.hand_period_s, d.hand_speed_m_s,
                                              scenario.panda.hand_force_N, scenario.panda.hand_width0_m))
    builder.ExportInput(arm.GetInputPort("panda.position"), "panda.position")
    builder.ExportInput(hand.GetInputPort("hand.position"), "hand.position")
    for name in ("panda.position_measured", "panda.velocity_estimated", "panda.state_estimated"):
        builder.ExportOutput(arm.GetOutputPort(name), name)
    builder.ExportOutput(hand.GetOutputPort("hand.state"), "hand.state")
    add_dishwasher_and_cameras(builder, scenario, cameras)
    diagram = builder.Build()
    diagram.set_name("station")
    return diagram


def open_cameras(scenario: Scenario) -> list:
    return [open_camera(serial, c.width, c.height, int(round(c.fps)))
            for serial, c in zip(scenario.driver.realsense_serials, scenario.cameras)]


def add_dishwasher_and_cameras(builder: DiagramBuilder, scenario: Scenario, cameras: list) -> None:
    """The dishwasher's book-keeping and one RealSense driver per camera, exported under the
    simulated station's names (every kind of hardware station has them)."""
    dw = scenario.dishwasher
    q0 = joint_positions(dw.door_rad > 0.5 * layout.DISHWASHER.door_open_rad,
                         dw.top_rack_m > 0.5 * layout.rack("top").travel_m,
                         dw.bottom_rack_m > 0.5 * layout.rack("bottom").travel_m)
    book = builder.AddSystem(DishwasherBookkeeping(q0))
    builder.ExportOutput(book.GetOutputPort("dishwasher.state"), "dishwasher.state")
    for config, source in zip(scenario.cameras, cameras):
        cam = builder.AddNamedSystem(
            f"realsense_{config.name}",
            RealSenseCamera(source, config.X_PB.GetDeterministicValue(), config.width, config.height,
                            1.0 / config.fps))
        for port in ("rgb_image", "depth_image", "X_WB"):
            builder.ExportOutput(cam.GetOutputPort(port), f"{config.name}.{port}")


def measured_start(station: Diagram, context) -> tuple:
    """(q, hand width) the hardware station measured at its start: what a run holds first."""
    return (station.GetOutputPort("panda.position_measured").Eval(context),
            float(station.GetOutputPort("hand.state").Eval(context)[0]))


def arm_driver(station: Diagram) -> FrankaArmDriver | None:
    """The station's franky arm driver (None for other kinds of station)."""
    if station.HasSubsystemNamed("franka_arm_driver"):
        return station.GetSubsystemByName("franka_arm_driver")
    return None
