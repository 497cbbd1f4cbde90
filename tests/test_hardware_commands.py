"""The commands on a hardware scenario: `hardware check`, `simulate`, `diagram` (offline), and
the hardware station's ports against the simulated station's: same names, sizes and types."""

import dataclasses
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from ttp_drake.resources import HARDWARE_SCENARIO
from ttp_drake.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
HARDWARE_YAML = HARDWARE_SCENARIO
ARM_ONLY_YAML = """
default:
  hardware: true
  cameras: []
  driver: {franka_hostname: 127.0.0.1, realtime: false, relative_dynamics_factor: 0.3,
           realsense_serials: [], safety: {fault_timeout_s: 0.3}}
"""


def _cli(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "ttp_drake.cli", *args], cwd=ROOT, text=True,
                          capture_output=True, timeout=timeout,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def _ports(system, kind):
    n = system.num_output_ports() if kind == "out" else system.num_input_ports()
    get = system.get_output_port if kind == "out" else system.get_input_port
    out = {}
    for i in range(n):
        p = get(i)
        abstract = p.get_data_type().name == "kAbstractValued"
        vtype = type(p.Allocate().get_value()) if abstract and kind == "out" else None
        out[p.get_name()] = (p.get_data_type().name, p.size(), vtype)
    return out


def test_the_hardware_station_has_the_sim_stations_ports_by_name_size_and_type():
    from pydrake.math import RigidTransform
    from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

    from ttp_drake.hardware.station import MakeHardwareStation
    from ttp_drake.station import MakeStation

    hw = MakeHardwareStation(load_scenario(HARDWARE_YAML), offline=True)
    sim = MakeStation(load_scenario())
    assert _ports(hw, "in") == _ports(sim, "in") == {
        "panda.position": ("kVectorValued", 7, None), "hand.position": ("kVectorValued", 1, None)}
    hw_out, sim_out = _ports(hw, "out"), _ports(sim, "out")
    assert set(hw_out) <= set(sim_out)  # the sim station adds its ground truth
    assert {k: sim_out[k] for k in hw_out} == hw_out
    assert hw_out["panda.state_estimated"] == ("kVectorValued", 14, None)
    assert hw_out["camera0.depth_image"] == ("kAbstractValued", 0, ImageDepth32F)
    assert hw_out["camera1.rgb_image"] == ("kAbstractValued", 0, ImageRgba8U)
    assert hw_out["camera2.X_WB"] == ("kAbstractValued", 0, RigidTransform)
    assert len(hw_out) == 5 + 3 * 3
    # the LCM station (drake-franka-driver) too
    s = load_scenario(HARDWARE_YAML)
    s.driver.interface, s.driver.lcm_url = "lcm", "memq://"
    lcm_station = MakeHardwareStation(s, offline=True)
    assert _ports(lcm_station, "in") == _ports(hw, "in") and _ports(lcm_station, "out") == hw_out


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_diagram_draws_a_hardware_scenario_offline(tmp_path):
    """diagrams/hardware.yaml names 172.16.0.2 and serials no machine here has: drawn without
    connecting to either."""
    out = tmp_path / "hardware.svg"
    done = _cli("diagram", "--scenario", str(HARDWARE_YAML), "--out", str(out))
    assert done.returncode == 0, done.stderr
    svg = out.read_text()
    for name in ("franka_arm_driver", "franka_hand_driver", "realsense_camera0", "dishwasher_bookkeeping"):
        assert name in svg


def _robot_q():
    from ttp_drake.hardware.franka import connect

    robot, _ = connect("127.0.0.1", realtime=False, with_gripper=False)
    return np.array(robot.current_joint_state.position)


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_hardware_check_reports_the_robot_and_moves_nothing_unless_asked(franky_server, tmp_path):
    scenario = tmp_path / "hw.yaml"
    text = HARDWARE_YAML.read_text().replace("172.16.0.2", "127.0.0.1").replace("realtime: true",
                                                                               "realtime: false")
    scenario.write_text(text)
    q_before = _robot_q()
    done = _cli("hardware", "check", "--scenario", str(scenario), "--json", str(tmp_path / "r.json"))
    assert done.returncode == 1, done.stderr  # the scenario's cameras are not connected
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["versions"]["robot_model"] == "panda" and report["versions"]["libfranka"]
    assert np.allclose(report["arm"]["q"], q_before, atol=1e-3)
    assert report["arm"]["has_errors"] is False and report["arm"]["in_envelope"] is True
    assert 0.0 <= report["hand"]["width_m"] <= 0.08
    assert report["problems"] == [f"camera camera{i}: RealSense REPLACE-camera{i}-serial is not connected"
                                  for i in range(3)]
    assert np.allclose(_robot_q(), q_before, atol=1e-3)  # nothing moved
    done = _cli("hardware", "check", "--scenario", str(scenario), "--move-home",
                "--json", str(tmp_path / "r2.json"))
    q0 = load_scenario(scenario).panda.q0
    report = json.loads((tmp_path / "r2.json").read_text())
    assert np.allclose(report["arm"]["q_after_move_home"], q0, atol=0.01)
    assert np.allclose(_robot_q(), q0, atol=0.01)


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_hardware_check_reads_one_depth_frame_per_camera(franky_server):
    from test_hardware import _hardware_scenario, _software_cameras, sim_station_at_rest

    from ttp_drake.hardware.check import run_check
    from ttp_drake.hardware.franka import connect

    sim_scenario, sim_station, ctx = sim_station_at_rest()
    scenario = _hardware_scenario()
    cams = _software_cameras(scenario)
    expected = []
    for cam, cfg in zip(cams, sim_scenario.cameras):
        depth = sim_station.GetOutputPort(f"{cfg.name}.depth_image").Eval(ctx).data[:, :, 0]
        cam.push(sim_station.GetOutputPort(f"{cfg.name}.rgb_image").Eval(ctx).data, depth)
        z16 = np.rint(np.where(np.isfinite(depth), depth, 0.0) / 0.001)
        expected.append(float(np.mean((z16 > 0) & (z16 <= 65535))))
    time.sleep(0.1)
    robot, gripper = connect("127.0.0.1", realtime=False)
    report = run_check(scenario, robot, gripper, camera_sources=cams)
    assert report["ok"], report["problems"]
    got = [c["depth_valid_fraction"] for c in report["cameras"]]
    assert got == pytest.approx(expected, abs=1e-6) and min(got) > 0.5


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_simulate_runs_a_hardware_scenario_in_real_time_from_what_is_measured(franky_server, tmp_path):
    scenario = tmp_path / "arm.yaml"
    scenario.write_text(ARM_ONLY_YAML)
    q_before = _robot_q()
    done = _cli("simulate", "--scenario", str(scenario), "--duration", "1.0",
                "--json", str(tmp_path / "s.json"))
    assert done.returncode == 0, done.stderr
    report = json.loads((tmp_path / "s.json").read_text())
    assert report["dishes"] == [] and np.allclose(report["panda_q"], q_before, atol=2e-3)
    assert report["wall_s"] >= 0.95  # never faster than real time
    assert np.allclose(_robot_q(), q_before, atol=2e-3)  # held where it was


def test_the_scenarios_calibrated_maps_reach_the_tokenizer(tmp_path):
    """`perception.maps` (what `ttp-drake calibrate` wrote) is what the closed loop's and the
    planning diagram's perception apply; a missing file is one line naming the field."""
    from ttp_drake.errors import UserError
    from ttp_drake.perception.real2sim import calibrate, load_points
    from ttp_drake.planning import add_planner
    from ttp_drake.scenario import load_scenario_string
    from ttp_drake.task.policy import ExpertPolicy

    hw = np.array([[0.1, 0.2], [0.6, 0.2], [0.1, 0.9], [0.6, 0.9]])
    pts = tmp_path / "points.yaml"
    pts.write_text(f"areas:\n  counter:\n    hw: {hw.tolist()}\n    sim: {(hw + [0.02, 0.0]).tolist()}\n")
    maps_file = tmp_path / "maps.yaml"
    calibrate(load_points(pts))[0].save(maps_file)
    with pytest.raises(UserError, match=r"perception\.maps: '/no/such\.yaml': no such file"):
        load_scenario_string("default:\n  perception: {maps: /no/such.yaml}\n")
    scenario = load_scenario_string(f"default:\n  perception: {{maps: {maps_file}}}\n")
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.station import MakeStation

    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(dataclasses.replace(scenario, cameras=[])))
    perception, _ = add_planner(builder, station, scenario, ExpertPolicy(), None)
    assert perception.tokenizer._maps.to_sim([0.3, 0.5, 0.5], "counter") == pytest.approx([0.32, 0.5, 0.5],
                                                                                           abs=1e-6)


def test_hardware_check_over_lcm_leaves_moving_to_drake_franka_driver(tmp_path):
    scenario = tmp_path / "lcm.yaml"
    scenario.write_text(ARM_ONLY_YAML.replace("realsense_serials: [],",
                                              "realsense_serials: [], interface: lcm,"))
    for flag in ("--move-home", "--recover"):
        done = _cli("hardware", "check", "--scenario", str(scenario), flag)
        assert done.returncode == 2 and done.stderr.strip().count("\n") == 0, done.stderr
        assert f"driver.interface: lcm: {flag} is drake-franka-driver's to do there" in done.stderr
