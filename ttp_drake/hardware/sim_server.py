"""franky-sim (libfranka's protocol, a MuJoCo Panda) on 127.0.0.1, to try the hardware
station without a robot: `python -m ttp_drake.hardware.sim_server` serves until Ctrl-C.

The simulated Panda stands on a pedestal of the layout's base height (its floor is the
kitchen's floor, not the base's plane), in a process of its own: its 1 kHz loop stays off
the diagram's interpreter lock, and a test can freeze or kill it.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from contextlib import contextmanager

READY = "franky-sim serving on 127.0.0.1"


def serve(hostname: str = "127.0.0.1") -> None:
    import franky_sim
    from franky_sim.mujoco_simulator import MujocoSimulator

    from ttp_drake.task import layout

    with MujocoSimulator(enable_visualization=False) as sim:
        sim.add_robot(position=(0.0, 0.0, layout.ROBOT_BASE_XYZ_M[2]))
        with franky_sim.SimulationServer(sim, hostname_candidates=[hostname]) as server:
            print(READY, flush=True)
            try:
                server.run_forever()
            except KeyboardInterrupt:
                pass


def _start() -> tuple[subprocess.Popen | None, str]:
    proc = subprocess.Popen([sys.executable, "-m", "ttp_drake.hardware.sim_server"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    last = ""
    for line in proc.stdout:
        if READY in line:
            return proc, ""
        last = line.strip() or last
    proc.wait(10)
    return None, last


@contextmanager
def franky_sim_process(wait_busy_s: float = 60.0):
    """A franky-sim server process on 127.0.0.1 for the duration of the block. While another
    one serves there (another test run on a shared machine), it tries again for `wait_busy_s`."""
    t_end = time.monotonic() + wait_busy_s
    while True:
        proc, why = _start()
        if proc is not None or "available hostname" not in why or time.monotonic() > t_end:
            break
        time.sleep(1.0)
    if proc is None:
        raise RuntimeError(f"franky-sim did not start: {why}")
    try:
        yield proc
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGCONT)
            proc.kill()
        proc.wait(10)


if __name__ == "__main__":
    serve()
