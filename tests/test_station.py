"""The station in real physics: resting dishes, racks sliding with dishes, grasps, pushes,
cameras that see the dishes where the plant has them, and a Meshcat recording that renders."""

import math
import shutil
import subprocess

import numpy as np
import pytest
from pydrake.common.schema import Transform
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from ttp_drake.scenario import DishSpawn, DishwasherInit, RandomDishes, Scenario, load_scenario
from ttp_drake.scene import motions, panda
from ttp_drake.scene.dishes import WALL_M
from ttp_drake.scene.images import depth_array, depth_to_points_W
from ttp_drake.station import (
    MakeStation,
    dish_poses,
    fix_commands,
    make_meshcat,
    meshcat_visualizer,
    station_dishes,
    station_plant,
)
from ttp_drake.task import layout
from ttp_drake.task.categories import category

W = motions.Waypoint


def _spawn(cat: str, xyz, yaw_deg: float = 0.0, quat=None) -> DishSpawn:
    t = Transform()
    t.translation = list(xyz)
    if quat is not None:  # w, x, y, z
        from pydrake.common.eigen_geometry import Quaternion
        from pydrake.math import RollPitchYaw

        q = np.asarray(quat, float)
        t.set_rotation_rpy_deg(np.degrees(RollPitchYaw(Quaternion(q / np.linalg.norm(q))).vector()))
    else:
        t.set_rotation_rpy_deg([0.0, 0.0, yaw_deg])
    return DishSpawn(cat, t)


def _sim(scenario):
    station = MakeStation(scenario)
    sim = Simulator(station)
    ctx = sim.get_mutable_context()
    fix_commands(station, ctx, scenario)
    return station, sim, ctx


def test_exported_ports():
    station = MakeStation(load_scenario())
    ins = {station.get_input_port(i).get_name(): station.get_input_port(i)
           for i in range(station.num_input_ports())}
    outs = {station.get_output_port(i).get_name(): station.get_output_port(i)
            for i in range(station.num_output_ports())}
    assert set(ins) == {"panda.position", "hand.position"}
    assert ins["panda.position"].size() == 7 and ins["hand.position"].size() == 1
    sizes = {"panda.position_measured": 7, "panda.velocity_estimated": 7,
             "panda.state_estimated": 14, "panda.torque_commanded": 7, "hand.state": 2,
             "hand.force": 1, "dishwasher.state": 6}
    for name, n in sizes.items():
        assert outs[name].size() == n, name
    for i in range(3):
        ctx = station.CreateDefaultContext()
        rgb = outs[f"camera{i}.rgb_image"].Allocate()
        depth = outs[f"camera{i}.depth_image"].Allocate()
        assert isinstance(rgb.get_value(), ImageRgba8U)
        assert isinstance(depth.get_value(), ImageDepth32F)
        del ctx
    for name in ("body_poses", "query_object", "contact_results", "plant.state"):
        assert name in outs
    assert isinstance(outs["query_object"].Allocate(), AbstractValue)


@pytest.mark.slow
def test_dishes_rest_on_the_counter():
    """Every category, resting on the counter, drifts less than 2 mm in 2 s."""
    s = load_scenario()
    hz = category("tray").half_extents_m[2]
    s.dishes.append(_spawn("tray", (0.90, -1.12, layout.COUNTER_TOP_Z_M + hz), 90.0))
    s.cameras = []
    station, sim, ctx = _sim(s)
    assert sorted(d.category for d in station_dishes(station)) == sorted(
        ["glass", "cup", "small_bowl", "small_plate", "big_bowl", "big_plate", "tray"])
    start = dish_poses(station, ctx)
    sim.AdvanceTo(2.0)
    end = dish_poses(station, ctx)
    for name, X in start.items():
        drift = np.linalg.norm(end[name].translation() - X.translation())
        assert drift < 0.002, f"{name} drifted {drift * 1000:.2f} mm"
        tilt = (end[name].rotation().inverse() @ X.rotation()).ToAngleAxis().angle()
        assert tilt < 0.01, f"{name} turned {tilt:.3f} rad"


def _rack_joint_dofs(plant):
    dw = plant.GetModelInstanceByName("dishwasher")
    return {r: plant.GetJointByName(f"{r}_rack_slide", dw).velocity_start() for r in layout.RACKS}


@pytest.mark.slow
def test_dishes_stay_in_the_racks_while_they_slide():
    """A cup and a small plate (on edge, between tines) in the top rack, a bowl and a big plate
    in the bottom rack ride the racks in and out."""
    out = {r: layout.rack(r).travel_m for r in layout.RACKS}
    load = {"top": [("cup", 4), ("small_plate", 2)], "bottom": [("big_bowl", 1), ("big_plate", 3)]}
    spawns = []
    for r, dishes in load.items():
        for cat, i in dishes:
            p = layout.dish_in_rack_pose_W(layout.candidates(r, cat)[i], True)
            spawns.append(_spawn(cat, p[:3], quat=p[3:]))
    s = Scenario(
        dishes=spawns,
        dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad,
                                  top_rack_m=out["top"], bottom_rack_m=out["bottom"]),
    )
    station, sim, ctx = _sim(s)
    plant = station_plant(station)
    pc = plant.GetMyContextFromRoot(ctx)
    dofs = _rack_joint_dofs(plant)
    dw = plant.GetModelInstanceByName("dishwasher")
    racks = {r: plant.GetBodyByName(f"{r}_rack", dw) for r in layout.RACKS}
    names = [d.name for d in station_dishes(station)]
    in_rack = dict(zip(names, [r for r, dishes in load.items() for _ in dishes]))

    def X_RO():
        poses = dish_poses(station, ctx)
        return {n: plant.EvalBodyPoseInWorld(pc, racks[r]).inverse() @ poses[n] for n, r in in_rack.items()}

    sim.AdvanceTo(0.5)  # the plates lean onto their tines
    start = X_RO()
    # Drive both rack joints with a force (a PD on the joint) through out -> in -> out.
    plan = [(0.5, 1.0), (1.7, 0.0), (2.2, 0.0), (3.4, 1.0), (3.8, 1.0)]
    force_port = plant.get_applied_generalized_force_input_port()
    lowest = {r: 1.0 for r in layout.RACKS}
    t = 0.5
    while t < plan[-1][0]:
        t += 0.01
        for (t0, a), (t1, b) in zip(plan, plan[1:]):
            if t0 <= t <= t1:
                u = (t - t0) / (t1 - t0)
                frac = a + (b - a) * (3 * u**2 - 2 * u**3)
        tau = np.zeros(plant.num_velocities())
        v = plant.GetVelocities(pc)
        q = plant.GetPositions(pc)
        for r, i in dofs.items():
            x = q[plant.get_joint(plant.GetJointByName(f"{r}_rack_slide", dw).index()).position_start()]
            tau[i] = 400.0 * (frac * out[r] - x) - 40.0 * v[i]
            lowest[r] = min(lowest[r], x / out[r])
        force_port.FixValue(pc, tau)
        sim.AdvanceTo(t)
    assert all(v < 0.05 for v in lowest.values()), f"racks did not go in: {lowest}"
    end = X_RO()
    for n, r in in_rack.items():
        moved = np.linalg.norm(end[n].translation() - start[n].translation())
        assert moved < 0.01, f"{n} in the {r} rack moved {moved * 1000:.1f} mm in the rack"
        assert end[n].translation()[2] == pytest.approx(start[n].translation()[2], abs=0.003), n
        turned = (end[n].rotation().inverse() @ start[n].rotation()).ToAngleAxis().angle()
        assert turned < np.radians(3), f"{n} in the {r} rack turned {np.degrees(turned):.1f} deg"


def _grasp_points(cat: str, c: np.ndarray):
    """TCP position of a top-down pinch on the dish's wall (or rim) at its -y side."""
    hx, hy, hz = category(cat).half_extents_m
    if cat == "cup":
        axis, r, z = c + [-hx + hy, 0, 0], hy - WALL_M / 2, c[2] + hz - 0.03
    elif cat == "glass":
        axis, r, z = c, min(hx, hy) - WALL_M / 2, c[2] + hz - 0.03
    elif cat in ("small_bowl", "big_bowl"):
        axis, r, z = c, min(hx, hy) - WALL_M / 2, c[2] + hz - 0.02
    elif cat == "tray":
        axis, r, z = c, hy - WALL_M / 2, c[2] + hz - 0.02
    else:  # plates: pinch the rim, fingertips above the plate's base
        axis, r, z = c, min(hx, hy) - WALL_M / 2 - 0.002, c[2] - hz + 0.016
    p = np.array([axis[0], axis[1] - r, z])
    return p


def _pick(cat: str, close: bool):
    """Approach, pinch (or not), lift 10 cm, hold 2 s. Returns (z start, z lifted, z end, width)."""
    hz = category(cat).half_extents_m[2]
    c = np.array([0.45, -0.85, layout.COUNTER_TOP_Z_M + hz])
    s = Scenario(dishes=[_spawn(cat, c)])
    station, sim, ctx = _sim(s)
    name = station_dishes(station)[0].name
    m = motions.arm_model()
    p = _grasp_points(cat, c)
    R = motions.R_WG_DOWN_Y
    q0 = np.array(s.panda.q0)
    q_pre = motions.solve_ik(m, RigidTransform(R, p + [0, 0, 0.12]), q0)
    q_g = motions.solve_ik(m, RigidTransform(R, p), q_pre)
    q_up = motions.solve_ik(m, RigidTransform(R, p + [0, 0, 0.10]), q_g)
    w = 0.0 if close else 0.08  # closing drives the fingers past the wall
    motions.run_waypoints(sim, station, [W(0, q0, 0.08), W(1.5, q_pre, 0.08), W(2.5, q_g, 0.08),
                                         W(3.0, q_g, w), W(3.5, q_g, w)])
    z0 = dish_poses(station, ctx)[name].translation()[2]
    motions.run_waypoints(sim, station, [W(3.5, q_g, w), W(4.5, q_up, w), W(4.7, q_up, w)])
    z1 = dish_poses(station, ctx)[name].translation()[2]
    motions.run_waypoints(sim, station, [W(4.7, q_up, w), W(6.7, q_up, w)])
    z2 = dish_poses(station, ctx)[name].translation()[2]
    width = station.GetOutputPort("hand.state").Eval(ctx)[0]
    force = -station.GetOutputPort("hand.force").Eval(ctx)[0]
    if close:  # squeezing, at most at the limit (a 4 mm wall sinks into the pads)
        assert 5.0 < force <= s.panda.hand_force_N + 1e-6, force
    else:
        assert force == pytest.approx(0.0, abs=1e-6), force
    return c[2], z0, z1, z2, width


@pytest.mark.slow
@pytest.mark.parametrize("cat", ["cup", "small_plate", "glass", "big_plate", "small_bowl",
                                 "big_bowl", "tray"])
def test_hand_lifts_and_holds(cat):
    """A pinch on the wall (rim), a 10 cm lift, 2 s held."""
    z_rest, z0, z1, z2, width = _pick(cat, close=True)
    assert z0 == pytest.approx(z_rest, abs=0.01), "the dish was disturbed before the lift"
    assert 0.0 < width < 0.01, f"the fingers should pinch a 4 mm wall, width {width}"
    # Plates and bowls swing down a little about the pinch (their centre of mass is 5 to 12 cm
    # from it), so their centre rises less than the hand.
    upright = cat in ("cup", "glass", "tray")
    assert z1 - z_rest > (0.09 if upright else 0.05), f"lifted only {z1 - z_rest:.3f} m"
    assert abs(z2 - z1) < 0.005, f"slipped {z1 - z2:.4f} m while held 2 s"


@pytest.mark.slow
def test_open_hand_lifts_nothing():
    z_rest, z0, z1, z2, width = _pick("cup", close=False)
    assert width == pytest.approx(0.08, abs=1e-3)
    assert abs(z2 - z_rest) < 0.002 and abs(z1 - z_rest) < 0.002


# Hand pointing along +x (towards the dishwasher), fingers closing along world y.
R_WG_FORWARD = RotationMatrix(np.array([[0, 0, 1.0], [0, 1.0, 0], [-1.0, 0, 0]]))


@pytest.mark.slow
def test_hand_pushes_a_rack_in_up_to_its_limit():
    s = Scenario(dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad,
                                           top_rack_m=0.25))
    station, sim, ctx = _sim(s)
    m = motions.arm_model()
    q0 = np.array(s.panda.q0)
    z = layout.rack("top").floor_z_m + 0.03  # fingertips on the rack's front wall
    front_in = layout.rack("top").center_in_x_m - layout.rack("top").inner_size_m[0] / 2
    # Start with the fingertips 8 cm short of the front wall (the rack is out 0.25 m).
    X_a = RigidTransform(R_WG_FORWARD, [front_in - 0.25 - 0.09, 0, z])
    qa = motions.solve_ik(m, X_a, q0)
    # A straight push, fingertips ending 2.6 cm past the front wall pushed fully in: the
    # joint limit must stop the rack.
    push = motions.straight_line(m, X_a, RigidTransform(R_WG_FORWARD, [front_in + 0.01, 0, z]),
                                 qa, 2.0, 4.0, 0.0)
    seen = []
    motions.run_waypoints(
        sim, station, [W(0, q0, 0.08), W(0.5, q0, 0.0), W(2.0, qa, 0.0)] + push[1:]
        + [W(4.5, push[-1].q, 0.0)],
        monitor=lambda c: seen.append(station.GetOutputPort("dishwasher.state").Eval(c)[:3]))
    seen = np.array(seen)
    assert seen[0, 1] == pytest.approx(0.25, abs=1e-3)
    assert seen[-1, 1] == pytest.approx(0.0, abs=2e-3), "the rack was pushed fully in"
    assert seen[:, 1].min() > -1e-3 and seen[:, 1].max() < 0.25 + 1e-3, "within its limits"
    assert np.allclose(seen[:, 2], 0.0, atol=1e-6), "the other rack did not move"


@pytest.mark.slow
def test_hand_pushes_the_door_open_up_to_its_limit():
    s = Scenario(dishwasher=DishwasherInit(door_rad=0.8))
    station, sim, ctx = _sim(s)
    m = motions.arm_model()
    q0 = np.array(s.panda.q0)
    R = motions.R_WG_DOWN_X
    # Above the door's face, then straight down to 5 mm below the flat door's inner face: the
    # hinge's limit must stop it.
    X_a = RigidTransform(R, [0.42, 0, 0.55])
    qa = motions.solve_ik(m, X_a, q0)
    down = motions.straight_line(m, X_a, RigidTransform(R, [0.42, 0, layout.DISHWASHER.hinge_z_m]), qa,
                                 2.0, 4.0, 0.0)
    seen = []
    motions.run_waypoints(
        sim, station,
        [W(0, q0, 0.08), W(0.5, q0, 0.0), W(2.0, qa, 0.0)] + down[1:] + [W(4.5, down[-1].q, 0.0)],
        monitor=lambda c: seen.append(station.GetOutputPort("dishwasher.state").Eval(c)[:3]))
    seen = np.array(seen)
    limit = layout.DISHWASHER.door_open_rad
    assert seen[0, 0] == pytest.approx(0.8, abs=1e-3)
    assert seen[-1, 0] == pytest.approx(limit, abs=0.02), "the door was pushed open"
    assert seen[:, 0].max() < limit + 1e-3 and seen[:, 0].min() > 0.8 - 1e-3


@pytest.mark.slow
def test_cameras_see_the_dishes_where_the_plant_has_them():
    """Every depth pixel labelled as a dish back-projects into that dish's box (1 cm)."""
    s = load_scenario()
    station = MakeStation(s)
    ctx = station.CreateDefaultContext()
    fix_commands(station, ctx, s)
    plant = station_plant(station)
    poses = dish_poses(station, ctx)
    seen = {d.name: 0 for d in station_dishes(station)}
    for cam in s.cameras:
        sensor = station.GetSubsystemByName(f"rgbd_sensor_{cam.name}")
        core = sensor.default_depth_render_camera().core()
        K = core.intrinsics().intrinsic_matrix()
        X_WD = station.GetOutputPort(f"{cam.name}.X_WB").Eval(ctx) @ core.sensor_pose_in_camera_body()
        depth = depth_array(station.GetOutputPort(f"{cam.name}.depth_image").Eval(ctx))
        labels = np.array(station.GetOutputPort(f"{cam.name}.label_image").Eval(ctx).data)[:, :, 0]
        assert np.isfinite(depth).mean() > 0.5, f"{cam.name} sees mostly nothing"
        p_W = depth_to_points_W(depth, K, X_WD)
        for d in station_dishes(station):
            body = plant.GetBodyByName("body", plant.GetModelInstanceByName(d.name))
            pts = p_W[labels == int(body.index())]
            pts = pts[np.all(np.isfinite(pts), axis=1)]
            seen[d.name] += len(pts)
            if len(pts) == 0:
                continue
            X_OW = poses[d.name].inverse()
            p_O = (X_OW.rotation().matrix() @ pts.T).T + X_OW.translation()
            excess = (np.abs(p_O) - np.array(category(d.category).half_extents_m)).max()
            assert excess < 0.01, f"{cam.name} sees {d.name} {excess * 100:.1f} cm off"
    for name, n in seen.items():
        assert n > 500, f"{name} seen by too few pixels ({n})"


def _red_pixels(png_path) -> tuple[int, np.ndarray]:
    import matplotlib.image

    img = matplotlib.image.imread(str(png_path))[:, :, :3]
    return int(((img[:, :, 0] > 0.5) & (img[:, :, 1] < 0.25) & (img[:, :, 2] < 0.25)).sum()), img


@pytest.mark.slow
def test_meshcat_recording_renders_in_headless_chromium(tmp_path):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("Debian's chromium is not installed (make setup installs it)")
    s = load_scenario()
    s.cameras = []
    meshcat = make_meshcat()
    assert meshcat.web_url().startswith("http://localhost:")
    station = MakeStation(s, meshcat)
    sim = Simulator(station)
    fix_commands(station, sim.get_mutable_context(), s)
    meshcat.SetCameraPose([1.1, -1.75, 1.45], [0.4, -0.3, 0.4])
    vis = meshcat_visualizer(station)
    vis.StartRecording()
    sim.AdvanceTo(0.2)
    vis.StopRecording()
    vis.PublishRecording()
    page = tmp_path / "station.html"
    page.write_text(meshcat.StaticHtml())
    shot = tmp_path / "station.png"
    subprocess.run(
        [chromium, "--headless=new", "--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--window-size=1024,768", "--virtual-time-budget=8000",
         f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={shot}", page.as_uri()],
        check=True, capture_output=True, timeout=120,
    )
    red, img = _red_pixels(shot)
    assert img.std() > 0.05, "the screenshot is blank"
    assert red > 30, "the red cup is not in the picture"


@pytest.mark.slow
@pytest.mark.parametrize("rack", layout.RACKS)
def test_hand_pulls_a_rack_out_and_pushes_it_in_by_its_handle(rack):
    """The rack primitive in physics, the door open: the fingers close across the handle bar
    and pull the rack out (by friction), let go; then the closed fingertips push it back in
    to its limit. The other rack does not move."""
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.reach import Workcell

    s = Scenario(dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad))
    s.cameras = []
    station, sim, ctx = _sim(s)
    cell = Workcell()
    state = station.GetOutputPort("dishwasher.state")
    i, other = (1, 2) if rack == "top" else (2, 1)
    for goal in (P.RACK_PULL_M, 0.0):
        dw = np.array(state.Eval(ctx)[:3])
        q = station.GetOutputPort("panda.position_measured").Eval(ctx)
        model = cell.bind(dw, hand_may_touch=True, moved=f"{rack}_rack")
        plan = P.move_rack(model, q, ctx.get_time(), rack, float(dw[i]), goal)
        motions.run_waypoints(sim, station, plan)
        out = float(state.Eval(ctx)[i])
        if goal > 0:
            assert out > 0.33, f"the {rack} rack came out only {out:.3f} m"
        else:
            assert out == pytest.approx(0.0, abs=0.02), f"the {rack} rack is still {out:.3f} m out"
        assert float(state.Eval(ctx)[other]) == pytest.approx(0.0, abs=1e-3), "the other rack stayed"


@pytest.mark.slow
def test_hand_opens_and_closes_the_door_by_contact():
    """The door primitives in physics, both racks in: the handle on the door's top edge pinched
    from above and pulled open, the door pushed down flat to the hinge's limit; then the same
    handle (now at the open door's free end) pinched from above and lifted along the arc, and
    the door pushed shut by the front of the hand against the hinge's other limit."""
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.reach import Workcell

    d = layout.DISHWASHER
    s = Scenario()
    s.cameras = []
    station, sim, ctx = _sim(s)
    cell = Workcell()
    state = station.GetOutputPort("dishwasher.state")
    seen = []
    plan = P.open_door(cell.bind((0.0, 0.0, 0.0), hand_may_touch=True, moved="door"), s.panda.q0, 0.0)
    motions.run_waypoints(sim, station, plan, monitor=lambda c: seen.append(state.Eval(c)[:3]))
    opened = np.array(state.Eval(ctx)[:3])
    assert max(v[0] for v in seen[:50]) < 0.01, "shut until the handle is pulled"
    assert opened[0] == pytest.approx(d.door_open_rad, abs=0.03), "pushed flat"
    q = station.GetOutputPort("panda.position_measured").Eval(ctx)
    plan = P.close_door(cell.bind(opened, hand_may_touch=True, moved="door"), q, ctx.get_time(), opened[0])
    # every posture inside a real arm's envelope (its stops less the margin), with room
    assert P.joint_margin_rad(plan) >= P.DOOR_MARGIN_RAD > panda.JOINT_MARGIN_RAD
    lifted = []
    motions.run_waypoints(sim, station, plan, monitor=lambda c: lifted.append(state.Eval(c)[0]))
    sim.AdvanceTo(ctx.get_time() + 1.0)
    end = np.array(state.Eval(ctx)[:3])
    assert min(lifted) < 1.0, "lifted by its handle"
    assert end[0] == pytest.approx(0.0, abs=0.02), f"shut: the door is at {end[0]:.3f} rad"
    assert np.allclose(end[1:], 0.0, atol=1e-3), "both racks stayed in"


@pytest.mark.slow
@pytest.mark.parametrize("bottom_out_m", [0.0, 0.2])
def test_a_door_swung_shut_stops_against_a_rack_left_part_way_out(bottom_out_m):
    """The door and the racks collide (the rest of the dishwasher does not): swung shut with
    the bottom rack 0.2 m out, the door meets the rack's front wall at about 70 deg and goes no
    further (it had passed through it and been reported shut); with the rack in it shuts."""
    s = Scenario(dishwasher=DishwasherInit(door_rad=1.2, bottom_rack_m=bottom_out_m))
    s.cameras, s.dishes = [], []
    station, sim, ctx = _sim(s)
    plant = station_plant(station)
    door = plant.GetJointByName("door_hinge")
    door.set_angular_rate(plant.GetMyMutableContextFromRoot(ctx), -8.0)
    least = math.inf
    for t in np.arange(0.01, 1.5, 0.01):
        sim.AdvanceTo(t)
        least = min(least, station.GetOutputPort("dishwasher.state").Eval(ctx)[0])
    door_rad, _, bottom_m = station.GetOutputPort("dishwasher.state").Eval(ctx)[:3]
    if bottom_out_m == 0.0:
        assert door_rad == pytest.approx(0.0, abs=0.02)
    else:
        assert math.radians(45) < least < math.radians(80), math.degrees(least)
        assert door_rad > least
        assert bottom_m == pytest.approx(bottom_out_m, abs=0.03), "the rack stood, mostly"


def test_default_dishes_are_within_reach():
    """A top-down pinch on each default dish's wall (or rim) has an IK solution."""
    s = load_scenario()
    m = motions.arm_model()
    q = np.array(s.panda.q0)
    for d in s.dishes:
        c = d.X_WO.GetDeterministicValue().translation()
        p = _grasp_points(d.category, c) if d.category in ("cup", "glass", "small_plate",
                                                            "big_plate") else None
        if p is None:  # bowls: the wall's top at the -y side
            hx, hy, hz = category(d.category).half_extents_m
            p = np.array([c[0], c[1] - min(hx, hy) + WALL_M / 2, c[2] + hz - 0.02])
        for dz in (0.0, 0.12):  # the grasp and its pre-grasp
            motions.solve_ik(m, RigidTransform(motions.R_WG_DOWN_Y, p + [0, 0, dz]), q)


def _non_loopback_ipv4() -> str | None:
    import socket

    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.connect(("192.0.2.1", 9))  # no packet is sent: this only picks a local address
            ip = s.getsockname()[0]
    except OSError:
        return None
    return None if ip.startswith("127.") else ip


def test_meshcat_listens_on_loopback_only():
    import socket

    meshcat = make_meshcat()
    port = meshcat.port()
    with socket.create_connection(("127.0.0.1", port), timeout=2):
        pass
    ip = _non_loopback_ipv4()
    if ip is None:
        pytest.skip("no non-loopback interface to try")
    with pytest.raises(OSError):
        socket.create_connection((ip, port), timeout=2).close()


@pytest.mark.slow
def test_random_counter_layout_from_the_scenario_rests():
    s = Scenario(random_dishes=RandomDishes(count=8, seed=3))
    station, sim, ctx = _sim(s)
    dishes = station_dishes(station)
    assert len(dishes) == 8
    start = dish_poses(station, ctx)
    c = layout.COUNTER
    for X in start.values():
        x, y, _ = X.translation()
        assert c.x_min < x < c.x_max and c.y_min < y < c.y_max
    sim.AdvanceTo(1.0)
    end = dish_poses(station, ctx)
    for name, X in start.items():
        assert np.linalg.norm(end[name].translation() - X.translation()) < 0.002, name
    # The same seed gives the same layout.
    again = station_dishes(MakeStation(s))
    assert [(d.category, tuple(d.X_WO.translation())) for d in again] == [
        (d.category, tuple(d.X_WO.translation())) for d in dishes]


@pytest.mark.slow
def test_cup_placed_at_a_rack_candidate_rests_there():
    """Pick a cup from the counter, put it down at the top rack's first (back) candidate: it
    stands upright where the task domain's pose says."""
    cat = "cup"
    hx, hy, hz = category(cat).half_extents_m
    c = np.array([0.35, -0.85, layout.COUNTER_TOP_Z_M + hz])
    s = Scenario(dishes=[_spawn(cat, c)],
                 dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad,
                                           top_rack_m=layout.rack("top").travel_m))
    station, sim, ctx = _sim(s)
    m = motions.arm_model()
    R = motions.R_WG_DOWN_Y
    off = _grasp_points(cat, c) - c  # the pinch, relative to the cup's box centre
    goal = layout.dish_in_rack_pose_W(layout.candidates("top", cat)[0], True)[:3]
    q0 = np.array(s.panda.q0)
    g = c + off
    q_pre = motions.solve_ik(m, RigidTransform(R, g + [0, 0, 0.12]), q0)
    q_g = motions.solve_ik(m, RigidTransform(R, g), q_pre)
    lift = motions.straight_line(m, RigidTransform(R, g), RigidTransform(R, g + [0, 0, 0.15]),
                                 q_g, 3.6, 4.6, 0.0)
    above, low = goal + off + [0, 0, 0.15], goal + off + [0, 0, 0.01]
    q_above = motions.solve_ik(m, RigidTransform(R, above), lift[-1].q)
    down = motions.straight_line(m, RigidTransform(R, above), RigidTransform(R, low), q_above,
                                 6.6, 7.6, 0.0)
    up = motions.straight_line(m, RigidTransform(R, low), RigidTransform(R, above), down[-1].q,
                               8.4, 9.4, 0.08)
    motions.run_waypoints(
        sim, station,
        [W(0, q0, 0.08), W(1.5, q_pre, 0.08), W(2.5, q_g, 0.08), W(3.2, q_g, 0.0),
         W(3.6, q_g, 0.0)] + lift[1:] + [W(6.6, q_above, 0.0)] + down[1:]
        + [W(8.0, down[-1].q, 0.08), W(8.4, down[-1].q, 0.08)] + up[1:]
        + [W(10.0, up[-1].q, 0.08)])
    X = dish_poses(station, ctx)[station_dishes(station)[0].name]
    assert np.linalg.norm(X.translation() - goal) < 0.01, (X.translation(), goal)
    z = X.rotation().matrix()[:, 2]
    assert z[2] > np.cos(0.05), "upright"
    yaw = math.atan2(X.rotation().matrix()[1, 0], X.rotation().matrix()[0, 0])
    assert abs(yaw) < 0.1, "its handle along the rack's x, as the candidate's footprint assumes"


@pytest.mark.slow
@pytest.mark.parametrize("rack", layout.RACKS)
def test_on_edge_dishes_stand_at_their_rack_candidates(rack):
    """A tray stands on its own wall; small and big plates, in the four slots of the tine zone,
    lean a few degrees onto a row of tines and stay standing."""
    # small plates: back of slot 1, front of slot 4; big plates: back of slot 2, front of slot 3
    picks = [("tray", 3), ("small_plate", 0), ("small_plate", 19), ("big_plate", 1), ("big_plate", 6)]
    spawns = []
    for cat, i in picks:
        p = layout.dish_in_rack_pose_W(layout.candidates(rack, cat)[i], False)
        spawns.append(_spawn(cat, p[:3], quat=p[3:]))
    station, sim, ctx = _sim(Scenario(dishes=spawns))
    names = [d.name for d in station_dishes(station)]
    X0 = dish_poses(station, ctx)
    sim.AdvanceTo(1.5)
    X1 = dish_poses(station, ctx)
    assert len({layout.candidates(rack, c)[i].xy_m for c, i in picks}) == len(picks)
    for (cat, _), n in zip(picks, names):
        moved = np.linalg.norm(X1[n].translation() - X0[n].translation())
        lean = np.degrees((X1[n].rotation().inverse() @ X0[n].rotation()).ToAngleAxis().angle())
        if cat == "tray":
            assert moved < 0.002 and lean < 0.6, (n, moved, lean)
        else:  # settles onto the rim's flats, leans onto the tines 4.5 mm away
            assert moved < 0.015 and lean < 8.0, (n, moved, lean)
            assert X1[n].rotation().matrix()[2, 1] > np.cos(np.radians(8)), f"{n} is not on edge"


@pytest.mark.slow
@pytest.mark.parametrize("cat", ["small_plate", "big_plate"])
def test_a_plate_goes_into_its_slot_between_the_tines(cat):
    """A plate picked and carried over the bottom rack by the closed loop's own primitive
    arrives over its slot where the placement expects it across the slot (its held pose,
    `primitives.held_X_OG`: turned by its rim's lean and slid down between the pads, to 3 mm;
    the slot has 4.5 mm of play), goes down between the tines and stands there, leaning on
    them."""
    from ttp_drake.manipulation import grasps as G
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.actions import rack_target_W
    from ttp_drake.manipulation.reach import Workcell

    hz = category(cat).half_extents_m[2]
    pose = np.array([0.58, -1.06, layout.COUNTER_TOP_Z_M + hz, 1.0, 0.0, 0.0, 0.0])
    out = P.RACK_PULL_M
    s = Scenario(dishes=[_spawn(cat, pose[:3])],
                 dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad, bottom_rack_m=out))
    station, sim, ctx = _sim(s)
    name = station_dishes(station)[0].name
    model = Workcell().bind((layout.DISHWASHER.door_open_rad, 0.0, out))
    q0 = np.array(s.panda.q0)
    target = rack_target_W("bottom", layout.candidates("bottom", cat)[1], out)
    g = G.select_grasps(model, cat, pose, q0)[0]
    for v in P.place_variants(cat):
        try:
            plan = P.pick_and_place(model, q0, 0.0, g, cat, pose, target, v)
            break
        except P.CannotExecute:
            continue
    X_place, X_OG = P.place_pose(cat, pose, g.X_WG, target, v)
    above = P.place_approach(X_place, X_OG.inverse(), cat, P.PLACE_ABOVE_M)[0]
    m = motions.arm_model()
    gaps = [float(np.linalg.norm(motions.tcp_pose(m, w.q).translation() - above.translation())) for w in plan]
    k = int(np.argmin(gaps))
    assert gaps[k] < 3e-3
    motions.run_waypoints(sim, station, plan[:k + 1])
    plant = station_plant(station)
    X_WT = plant.GetFrameByName("panda_hand_tcp").CalcPoseInWorld(plant.GetMyContextFromRoot(ctx))
    X_GO = X_WT.inverse() @ dish_poses(station, ctx)[name]
    # Along the hand's approach the plate goes across its slot, within its play (4.5 mm): the
    # small plate arrived 2.4 mm off on the carry that keeps it upright (0.3 mm for the big one).
    assert abs(X_GO.translation()[2] - X_OG.inverse().translation()[2]) < 0.003
    motions.run_waypoints(sim, station, plan[k:] + [W(plan[-1].t_s + 1.0, plan[-1].q, P.OPEN_M)])
    X = dish_poses(station, ctx)[name]
    # In its slot (across it, to within the plate's lean on the tines); it may roll along it.
    off = X.translation() - target[:3]
    assert abs(off[1]) < 0.015 and abs(off[0]) < 0.05, off
    face = X.rotation().matrix()[:, 2]
    assert abs(face[1]) > np.cos(np.radians(20)), f"not standing in its slot: face normal {face}"


@pytest.mark.slow
def test_two_trays_set_down_side_by_side_stand_where_the_expert_puts_them():
    """Two trays picked from the counter and set on edge by the closed loop's own planner at
    the bottom rack's first two free candidates (the second 5 mm beside the first): both stand
    within 1 cm of their candidate (let go 1 cm up, a tray slid 10-14 mm as it landed, into
    its neighbour's place), on edge (the second, brought straight down from above the first,
    leaned in the pads onto the first's top and pushed it over 5 degrees)."""
    from ttp_drake.manipulation import grasps as G
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.actions import plan_place, rack_target_W
    from ttp_drake.manipulation.reach import Workcell
    from ttp_drake.task.state import Action, Dish, State

    cat, out = "tray", P.RACK_PULL_M
    hz = category(cat).half_extents_m[2]
    spawns = [(0.58, -1.06), (0.30, -0.98)]
    s = Scenario(dishes=[_spawn(cat, (x, y, layout.COUNTER_TOP_Z_M + hz)) for x, y in spawns],
                 dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad, bottom_rack_m=out))
    station, sim, ctx = _sim(s)
    sim.AdvanceTo(1.0)
    model = Workcell().bind((layout.DISHWASHER.door_open_rad, 0.0, out))
    state = State(dishes=[Dish(0, cat), Dish(1, cat)], door_open=True,
                  rack_out={"top": False, "bottom": True})
    q, t = np.array(s.panda.q0), 1.0
    placed = []
    for i, d in enumerate(station_dishes(station)):
        X = dish_poses(station, ctx)[d.name]
        pose = np.r_[X.translation(), X.rotation().ToQuaternion().wxyz()]
        cand = state.remaining_candidates("bottom", cat)[0]
        state.apply(Action("place", i, "bottom", cand.index))
        grasps = G.select_grasps(model, cat, pose, q, top_k=12)
        # The trays already in the rack, as the closed loop passes its perceived neighbours.
        half, X_W = np.asarray(category(cat).half_extents_m), dish_poses(station, ctx)
        beside = [(X_W[n].translation(), np.abs(X_W[n].rotation().matrix()) @ half) for n, _ in placed]
        _, plan = plan_place(model, cat, pose, rack_target_W("bottom", cand, out), q, t, grasps, "bottom",
                             beside)
        plan = motions.retime(plan)
        motions.run_waypoints(sim, station, plan + [W(plan[-1].t_s + 1.0, plan[-1].q, P.OPEN_M)])
        q, t = plan[-1].q, plan[-1].t_s + 1.0
        placed.append((d.name, cand))
    for name, cand in placed:
        X = dish_poses(station, ctx)[name]
        off = X.translation() - rack_target_W("bottom", cand, out)[:3]
        assert abs(off[1]) < 0.01 and abs(off[0]) < 0.03 and abs(off[2]) < 0.005, (name, off)
        assert abs(X.rotation().matrix()[1, 2]) > np.cos(np.radians(3)), f"{name} is not on edge"


def test_a_plan_is_fed_to_the_station_at_every_step_of_its_plant():
    """The station differentiates panda.position once a plant step: a command held over
    several steps would jolt the arm at every change (fed every 10 ms, it shook a held plate)."""
    s = load_scenario()
    station, sim, ctx = _sim(s)
    q0 = np.array(s.panda.q0)
    commanded = []
    port = station.GetInputPort("panda.position")
    motions.run_waypoints(sim, station, [W(0.0, q0, 0.08), W(0.2, q0 + 0.05, 0.08)],
                          monitor=lambda c: commanded.append(port.Eval(c).copy()))
    assert len(commanded) == round(0.2 / s.plant.time_step)
    assert all(np.any(b != a) for a, b in zip(commanded, commanded[1:]))


@pytest.mark.slow
def test_three_big_plates_stand_in_their_bottom_rack_slots(tmp_path):
    """`ttp-drake bench placements`: three big plates set down one after the other in the
    bottom rack's first slots by the closed loop's planner and plan player stand in their
    slots (the third, behind the first in its row, came down on the first's top before the
    carry ended above every dish the rack may hold), turned less than 2 degrees in the pads."""
    import json

    from ttp_drake.cli import main

    out = tmp_path / "placements.json"
    assert main(["bench", "placements", "--category", "big_plate", "--rack", "bottom", "--dishes", "3",
                 "--yaws", "0", "--json", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["in_place"] == 3, [r["offset_mm"] for r in report["rows"]]
    assert max(abs(r["twist_deg"]) for r in report["rows"]) < 2.0


@pytest.mark.slow
def test_a_big_plate_that_comes_down_on_a_tine_is_set_down_again_in_its_slot(monkeypatch):
    """Two big plates from these counter spots into the bottom rack's first slots: the second
    comes down on a tine's top (traced in the episode benchmark: pinched 45 degrees round its
    rim, 5.5 mm across its slot, the hand stopped 7.6 cm high and the plate fell over when let
    go). The closed loop's seat check (measured joints at the release) sets it down again to
    one side, and it stands. (The second spot has moved as planning changed and its plan from
    there went straight in: from (0.71, -0.97) when carried dishes were checked against the
    arm's own links, from (0.65, -0.97) when on-edge dishes came down over their place from
    above.)"""
    from ttp_drake.bench import placements

    monkeypatch.setattr(placements, "COUNTER_XY_M", ((-0.03, -1.03), (0.65, -1.02)))
    rows = placements.run_sequence("big_plate", "bottom", 2, 180.0)
    assert [r["in_place"] for r in rows] == [True, True], [r.get("offset_mm") for r in rows]
    assert rows[0]["set_down_again"] == 0 and rows[1]["set_down_again"] >= 1
