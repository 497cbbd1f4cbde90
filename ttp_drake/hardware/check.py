"""`ttp-drake hardware check`: what is connected, before anything moves.

Connects to the robot and the hand, reports the robot model the scenario names, the franky
and libfranka versions (and whether that libfranka is the one the model needs), the joint
state (inside the safety envelope or not), the hand's width and the robot's errors; lists
the RealSense serials on this machine's USB, checks the scenario's against them and grabs
one depth frame per camera (its valid-pixel fraction). Nothing moves unless asked
(`move_home`), and `recover_from_errors` is only called when asked (`recover`).
"""

from __future__ import annotations

import glob
import importlib.metadata
import os
import re
import time

import numpy as np

from ttp_drake.hardware.stopping import FrankaError, one_line

FRAME_WAIT_S = 2.0
# libfranka >= 0.10 speaks the FR3's protocol only; a Panda (FCI of system 4.x) needs < 0.10.
FR3_LIBFRANKA = (0, 10)


def libfranka_version() -> str | None:
    """The libfranka bundled with franky-control (its shared library's name says which)."""
    try:
        import franky
    except ImportError:
        return None
    libs = os.path.join(os.path.dirname(os.path.dirname(franky.__file__)), "franky_control.libs")
    for path in glob.glob(os.path.join(libs, "libfranka*.so.*")):
        m = re.search(r"\.so\.(\d+\.\d+\.\d+)$", path)
        if m:
            return m.group(1)
    return None


def versions(robot_model: str) -> dict:
    out = {"robot_model": robot_model}
    for dist in ("franky-control", "pyrealsense2"):
        try:
            out[dist] = importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            out[dist] = None
    lf = libfranka_version()
    out["libfranka"] = lf
    if lf is not None:
        fr3 = tuple(int(x) for x in lf.split(".")[:2]) >= FR3_LIBFRANKA
        out["libfranka_matches_model"] = fr3 == (robot_model == "fr3")
    return out


def check_arm(robot, envelope) -> dict:
    js = robot.current_joint_state
    q, v = np.asarray(js.position, float), np.asarray(js.velocity, float)
    out = {"q": q.round(4).tolist(), "dq": v.round(4).tolist(), "has_errors": bool(robot.has_errors)}
    state = robot.state
    out["errors"] = str(state.current_errors) if robot.has_errors else ""
    out["robot_mode"] = str(state.robot_mode)
    return out | _in_envelope(envelope, q)


def _in_envelope(envelope, q: np.ndarray) -> dict:
    try:
        envelope.check_position(q)
        return {"in_envelope": True, "envelope": ""}
    except FrankaError as e:
        return {"in_envelope": False, "envelope": str(e)}


# lcmt_panda_status.robot_mode, by name; the last three are errors the robot must recover from
LCM_MODES = {"kOther": "other", "kIdle": "idle", "kMove": "move", "kGuiding": "guiding",
             "kReflex": "reflex", "kUserStopped": "user stopped",
             "kAutomaticErrorRecovery": "automatic error recovery"}
LCM_ERROR_MODES = ("reflex", "user stopped", "automatic error recovery")


def check_lcm_arm(lcm, envelope, pump=None) -> dict:
    """`check_arm` from drake-franka-driver's first lcmt_panda_status on the bus (`pump()`
    runs an in-process other end meanwhile)."""
    from ttp_drake.hardware.lcm import wait_for_status

    msg = wait_for_status(lcm, pump=pump)
    q, v = np.asarray(msg.joint_position, float), np.asarray(msg.joint_velocity, float)
    mode = next((name for k, name in LCM_MODES.items() if getattr(msg, k) == msg.robot_mode),
                str(msg.robot_mode))
    out = {"q": q.round(4).tolist(), "dq": v.round(4).tolist(), "robot_mode": mode,
           "has_errors": mode in LCM_ERROR_MODES}
    out["errors"] = f"the robot is in {mode} mode" if out["has_errors"] else ""
    return out | _in_envelope(envelope, q)


def check_hand(gripper) -> dict:
    return {"width_m": round(float(gripper.width), 4), "max_width_m": round(float(gripper.max_width), 4),
            "is_grasped": bool(gripper.is_grasped), "server_version": int(gripper.server_version)}


def depth_fraction(source, wait_s: float = FRAME_WAIT_S) -> float | None:
    """The fraction of pixels with a depth in one frame set from `source` (None: no frame)."""
    from ttp_drake.hardware.realsense import frames_to_images

    t_end = time.monotonic() + wait_s
    while time.monotonic() < t_end:
        frames = source.poll()
        if frames is not None:
            _, depth = frames_to_images(frames, source.depth_scale_m)
            d = depth.data[:, :, 0]
            return float(np.mean(np.isfinite(d) & (d > 0)))
        time.sleep(0.01)
    return None


def check_cameras(scenario, sources=None, connected: list[str] | None = None) -> list[dict]:
    """One entry per scenario camera: serial, connected, depth valid-pixel fraction. With
    `sources` (frame sources, e.g. software devices) those are read instead of opening the
    serials."""
    from ttp_drake.hardware.realsense import connected_serials, open_camera

    if connected is None:
        connected = connected_serials() if sources is None else []
    out = []
    for i, (serial, cam) in enumerate(zip(scenario.driver.realsense_serials, scenario.cameras)):
        row = {"name": cam.name, "serial": serial, "connected": sources is not None or serial in connected,
               "depth_valid_fraction": None, "error": ""}
        try:
            if sources is not None:
                row["depth_valid_fraction"] = depth_fraction(sources[i])
            elif row["connected"]:
                row["depth_valid_fraction"] = depth_fraction(
                    open_camera(serial, cam.width, cam.height, int(round(cam.fps))))
        except Exception as e:  # a camera that opens but streams nothing: reported, not raised
            row["error"] = one_line(e)
        if row["connected"] and row["depth_valid_fraction"] is None and not row["error"]:
            row["error"] = f"no frame in {FRAME_WAIT_S:g} s"
        out.append(row)
    return out


def run_check(scenario, robot=None, gripper=None, camera_sources=None, move_home: bool = False,
              recover: bool = False, lcm=None, lcm_pump=None) -> dict:
    """The report of `ttp-drake hardware check` (a dict), with `ok` false where anything
    failed: not connected, robot errors, joints outside the envelope, a missing camera.
    With `driver.interface: lcm` the arm is read from drake-franka-driver's status on
    `driver.lcm_url` (or `lcm`, with `lcm_pump` running its other end) and the hand from
    franky on `franka_hostname`; moving and recovering are drake-franka-driver's there."""
    from ttp_drake.hardware.franka import configure, connect, connect_gripper, move_to
    from ttp_drake.hardware.limits import robot_limits
    from ttp_drake.hardware.station import make_envelope

    d = scenario.driver
    over_lcm = d.interface == "lcm"
    if over_lcm and (move_home or recover):
        raise ValueError("over LCM, moving home and recovering from errors are drake-franka-driver's")
    report = {"versions": versions(d.robot), "hostname": d.lcm_url if over_lcm else d.franka_hostname,
              "interface": d.interface, "problems": []}
    envelope = make_envelope(scenario)
    try:
        if over_lcm:
            from pydrake.lcm import DrakeLcm

            report["arm"] = check_lcm_arm(lcm or DrakeLcm(d.lcm_url), envelope, lcm_pump)
            report["hand"] = check_hand(gripper or connect_gripper(d.franka_hostname))
        else:
            if robot is None or gripper is None:
                robot, gripper = connect(d.franka_hostname, d.realtime)
            report["arm"] = check_arm(robot, envelope)
            report["hand"] = check_hand(gripper)
    except FrankaError as e:
        report["problems"].append(str(e))
        robot = None
    except Exception as e:  # franky's network and command exceptions
        report["problems"].append(f"the Franka failed: {one_line(e)}")
        robot = None
    if "arm" in report:
        arm = report["arm"]
        if arm["has_errors"] and recover and robot is not None:
            arm["recovered"] = bool(robot.recover_from_errors())
            arm["has_errors"] = bool(robot.has_errors)
        if arm["has_errors"]:
            report["problems"].append(f"the robot reports errors: {arm['errors']}"
                                      + ("" if recover else " (--recover calls recover_from_errors)"))
        if not arm["in_envelope"]:
            report["problems"].append(f"the arm is outside the envelope: {arm['envelope']}")
        if move_home and not arm["has_errors"] and robot is not None:
            configure(robot, robot_limits(d.robot), d.safety, d.relative_dynamics_factor)
            move_to(robot, envelope, scenario.panda.q0, d.motion_factors.home)
            report["arm"]["q_after_move_home"] = np.round(robot.current_joint_state.position, 4).tolist()
    from ttp_drake.hardware.realsense import connected_serials

    report["connected_serials"] = connected_serials() if camera_sources is None else []
    report["cameras"] = check_cameras(scenario, camera_sources, report["connected_serials"])
    for c in report["cameras"]:
        if not c["connected"]:
            report["problems"].append(f"camera {c['name']}: RealSense {c['serial']} is not connected")
        elif c["error"]:
            report["problems"].append(f"camera {c['name']}: {c['error']}")
    if report["versions"].get("libfranka_matches_model") is False:
        report["warnings"] = [f"libfranka {report['versions']['libfranka']} is for the "
                              f"{'FR3' if d.robot == 'panda' else 'Panda'}; a {d.robot} needs "
                              f"libfranka {'< 0.10' if d.robot == 'panda' else '>= 0.10'} (README)"]
    report["ok"] = not report["problems"]
    return report


def print_report(report: dict) -> None:
    v = report["versions"]
    print(f"robot model (scenario): {v['robot_model']}; franky-control {v['franky-control']}, "
          f"libfranka {v['libfranka']}, pyrealsense2 {v['pyrealsense2']}")
    for w in report.get("warnings", []):
        print(f"  warning: {w}")
    arm = report.get("arm")
    if arm:
        print(f"arm at {report['hostname']}: q {arm['q']} rad, mode {arm['robot_mode']}, "
              f"errors: {arm['errors'] or 'none'}, "
              f"{'inside the envelope' if arm['in_envelope'] else 'OUTSIDE: ' + arm['envelope']}")
        if "q_after_move_home" in arm:
            print(f"  moved home: q {arm['q_after_move_home']}")
    hand = report.get("hand")
    if hand:
        print(f"hand: width {hand['width_m']} m of {hand['max_width_m']} m, grasped {hand['is_grasped']}")
    print(f"RealSense on this machine: {', '.join(report['connected_serials']) or 'none'}")
    for c in report["cameras"]:
        frac = c["depth_valid_fraction"]
        state = ("not connected" if not c["connected"] else c["error"] if c["error"]
                 else f"depth valid on {100 * frac:.1f} % of the pixels")
        print(f"camera {c['name']} (RealSense {c['serial']}): {state}")
    print("all checks passed" if report["ok"] else "problems:\n  " + "\n  ".join(report["problems"]))
