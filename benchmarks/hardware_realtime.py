"""Does the hardware station hold real time with three cameras? franky-sim on 127.0.0.1 and
three librealsense software devices fed the simulated cameras' images at 30 fps; prints how
long 3 s of the station took on the robot's clock (the arm driver keeps the diagram at it: a
real robot's is real time; franky-sim's runs slower than the wall clock on a loaded machine)
and on the wall clock. Usage, from the repository root:

    python benchmarks/hardware_realtime.py
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np


def main() -> None:
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.franka import connect
    from ttp_drake.hardware.realsense import software_cameras
    from ttp_drake.hardware.sim_server import franky_sim_process
    from ttp_drake.hardware.station import MakeHardwareStation
    from ttp_drake.resources import HARDWARE_SCENARIO
    from ttp_drake.scenario import load_scenario
    from ttp_drake.station import MakeStation, fix_commands

    sim_scenario = load_scenario()
    sim_station = MakeStation(sim_scenario)
    sctx = sim_station.CreateDefaultContext()
    fix_commands(sim_station, sctx, sim_scenario)
    images = [(sim_station.GetOutputPort(f"{c.name}.rgb_image").Eval(sctx).data,
               sim_station.GetOutputPort(f"{c.name}.depth_image").Eval(sctx).data[:, :, 0])
              for c in sim_scenario.cameras]
    s = load_scenario(HARDWARE_SCENARIO)
    s = dataclasses.replace(s, driver=dataclasses.replace(
        s.driver, franka_hostname="127.0.0.1", realtime=False, realsense_serials=["software"] * 3))
    with franky_sim_process():
        robot, gripper = connect("127.0.0.1", realtime=False)
        cams = software_cameras(s.cameras)
        station = MakeHardwareStation(s, robot, gripper, cams)
        sim = Simulator(station)
        sim.set_target_realtime_rate(1.0)
        ctx = sim.get_mutable_context()
        station.GetInputPort("panda.position").FixValue(ctx, np.array(robot.current_joint_state.position))
        station.GetInputPort("hand.position").FixValue(ctx, [float(gripper.width)])
        t0, r0 = time.monotonic(), robot.state.time.to_sec()
        while ctx.get_time() < 3.0:
            for cam, (rgb, depth) in zip(cams, images):  # what three cameras deliver at 30 fps
                cam.push(rgb, depth)
            sim.AdvanceTo(ctx.get_time() + 1 / 30)
        wall, clock = time.monotonic() - t0, robot.state.time.to_sec() - r0
    print(f"three cameras at 30 fps: 3.0 s of the hardware station in {clock:.2f} s of the robot's clock "
          f"(real-time factor {3.0 / clock:.2f}), {wall:.2f} s of the wall clock (franky-sim's clock at "
          f"{clock / wall:.2f}x)")


if __name__ == "__main__":
    main()
