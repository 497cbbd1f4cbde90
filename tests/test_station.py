"""The station in real physics: resting dishes, racks sliding with dishes, grasps, pushes,
cameras that see the dishes where the plant has them, and a Meshcat recording that renders."""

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
from ttp_drake.scene import motions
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
    qa = motions.solve_ik(m, RigidTransform(R, [0.42, 0, 0.45]), q0)
    # Down to 5 mm below the flat door's inner face: the hinge's limit must stop it.
    qb = motions.solve_ik(m, RigidTransform(R, [0.42, 0, layout.DISHWASHER.hinge_z_m]), qa)
    seen = []
    motions.run_waypoints(
        sim, station, [W(0, q0, 0.08), W(0.5, q0, 0.0), W(2.0, qa, 0.0), W(4.0, qb, 0.0),
                       W(4.5, qb, 0.0)],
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
@pytest.mark.parametrize("rack, pitch_deg", [("top", 0.0), ("bottom", 15.0)])
def test_hand_pulls_a_rack_out_by_its_handle(rack, pitch_deg):
    """Fingers closing across the handle bar (a firm 60 N grip), the hand pulls straight back
    40 cm."""
    from ttp_drake.scene.dishwasher import RACK_HANDLE_GAP_M, RACK_WIRE_M

    s = Scenario(dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad))
    s.panda.hand_force_N = 60.0
    station, sim, ctx = _sim(s)
    m = motions.arm_model()
    r = layout.rack(rack)
    bar = np.array([r.center_in_x_m - r.inner_size_m[0] / 2 - RACK_WIRE_M / 2, 0.0,
                    r.floor_z_m + r.wall_height_m + RACK_HANDLE_GAP_M[rack]])
    # Hand pointing forward (tilted down by pitch_deg), fingers closing across the bar, the
    # wrist below the hand (clear of the rack above).
    R = RotationMatrix.MakeYRotation(np.radians(pitch_deg)) @ RotationMatrix(
        np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]])) @ RotationMatrix.MakeZRotation(np.pi)
    approach = R.matrix()[:, 2]
    grip = bar + 0.015 * approach  # the bar in the middle of the pads
    q0 = np.array(s.panda.q0)
    qa = motions.solve_ik(m, RigidTransform(R, grip - 0.10 * approach), q0)
    qb = motions.solve_ik(m, RigidTransform(R, grip), qa)
    pull = motions.straight_line(m, RigidTransform(R, grip), RigidTransform(R, grip - [0.40, 0, 0]),
                                 qb, 3.8, 5.8, 0.0)
    motions.run_waypoints(sim, station, [W(0, q0, 0.08), W(0.5, q0, 0.03), W(2.0, qa, 0.03),
                                         W(3.0, qb, 0.03), W(3.5, qb, 0.0), W(3.8, qb, 0.0)]
                          + pull[1:] + [W(6.1, pull[-1].q, 0.0)])
    q = station.GetOutputPort("dishwasher.state").Eval(ctx)[:3]
    width = station.GetOutputPort("hand.state").Eval(ctx)[0]
    i, other = (1, 2) if rack == "top" else (2, 1)
    assert 0.33 < q[i] <= r.travel_m + 1e-3, f"the {rack} rack came out {q[i]:.3f} m"
    assert q[other] == pytest.approx(0.0, abs=1e-6)
    assert 0.008 < width < 0.016, "still holding the 12 mm bar"


@pytest.mark.slow
def test_hand_opens_the_closed_door_by_its_handle():
    """Pinch the door's handle bar and pull it 0.3 rad open, let go, reach over the top edge
    and push the door's inner face down along its arc until the hinge's limit stops it."""
    from ttp_drake.scene.dishwasher import HANDLE_GAP_M

    d = layout.DISHWASHER
    s = Scenario()
    station, sim, ctx = _sim(s)
    m = motions.arm_model()
    R_fwd = RotationMatrix(np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]]))  # close along z
    R_down = motions.R_WG_DOWN_X

    def X_WD(theta):  # the door's hinge frame at opening angle theta
        return RigidTransform(RotationMatrix.MakeYRotation(-theta), [d.front_x_m, 0, d.hinge_z_m])

    p_D_bar = np.array([-d.door_thickness_m - HANDLE_GAP_M, 0, d.door_length_m - 0.06])
    X_DG = X_WD(0).inverse() @ RigidTransform(R_fwd, (X_WD(0) @ p_D_bar) + [0.015, 0, 0])

    def on_inner_face(theta, s_m=0.45, depth_m=0.01):  # TCP with the fingertips on the face
        u = np.array([-np.sin(theta), 0, np.cos(theta)])
        n = np.array([np.cos(theta), 0, np.sin(theta)])
        tip = np.array([d.front_x_m, 0, d.hinge_z_m]) + s_m * u - depth_m * n
        return RigidTransform(R_down, tip + [0, 0, 0.01])

    q0 = np.array(s.panda.q0)
    X_grip = X_WD(0) @ X_DG
    qa = motions.solve_ik(m, RigidTransform(R_fwd, X_grip.translation() - [0.10, 0, 0]), q0)
    qb = motions.solve_ik(m, X_grip, qa)
    plan = [W(0, q0, 0.08), W(1.5, qa, 0.03), W(2.5, qb, 0.03), W(3.3, qb, 0.0), W(3.8, qb, 0.0)]
    th_pull, q = 0.3, qb
    for i in range(1, 9):  # the grasp rides the door's rotation
        q = motions.solve_ik(m, X_WD(th_pull * i / 8) @ X_DG, q)
        plan.append(W(3.8 + 2.0 * motions.smooth_time(i / 8), q, 0.0, smooth=False))
    X_rel = X_WD(th_pull) @ X_DG
    plan.append(W(6.3, q, 0.03))  # let go
    top_edge = X_WD(th_pull) @ np.array([0, 0, d.door_length_m])
    X_back = RigidTransform(R_fwd, X_rel.translation() - [0.06, 0, 0])
    X_up = RigidTransform(R_fwd, [X_back.translation()[0], 0, top_edge[2] + 0.12])
    X_touch = on_inner_face(th_pull, depth_m=0.0)
    X_above = RigidTransform(R_down, [X_touch.translation()[0], 0, X_up.translation()[2]])
    t = 6.3
    plan += motions.straight_line(m, X_rel, X_back, q, t, t + 0.7, 0.03)[1:]
    plan += motions.straight_line(m, X_back, X_up, plan[-1].q, t + 0.7, t + 1.7, 0.03)[1:]
    q_turn = motions.solve_ik(m, RigidTransform(R_down, X_up.translation()), plan[-1].q)
    plan.append(W(t + 2.7, q_turn, 0.0))
    plan += motions.straight_line(m, RigidTransform(R_down, X_up.translation()), X_above, q_turn,
                                  t + 2.7, t + 3.7, 0.0)[1:]
    plan += motions.straight_line(m, X_above, X_touch, plan[-1].q, t + 3.7, t + 4.7, 0.0)[1:]
    q, t = plan[-1].q, t + 4.7
    for i in range(1, 17):  # push along the arc, down to flat
        q = motions.solve_ik(m, on_inner_face(th_pull + (1.5 - th_pull) * i / 16), q)
        plan.append(W(t + 3.0 * motions.smooth_time(i / 16), q, 0.0, smooth=False))
    plan.append(W(t + 3.5, q, 0.0))
    seen = []
    motions.run_waypoints(
        sim, station, plan,
        monitor=lambda c: seen.append(station.GetOutputPort("dishwasher.state").Eval(c)[:3]))
    seen = np.array(seen)
    times = np.arange(1, len(seen) + 1) * 0.01
    assert seen[times <= 3.8, 0].max() < 0.01, "the door stayed shut until pulled"
    assert seen[np.abs(times - 6.3) < 0.05, 0].min() > 0.2, "pulled open by the handle"
    assert seen[-1, 0] == pytest.approx(d.door_open_rad, abs=0.03), "pushed flat"
    assert seen[:, 0].max() < d.door_open_rad + 1e-3 and seen[:, 0].min() > -1e-3
    assert np.allclose(seen[:, 1:], 0.0, atol=1e-6), "the racks did not move"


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
    assert X.rotation().ToAngleAxis().angle() < 0.05, "upright"


@pytest.mark.slow
def test_every_rack_candidate_is_within_reach():
    """The hand can be put top-down over the top centre of a dish at any placement candidate
    of either pulled-out rack (some yaw of the hand; IK only)."""
    from ttp_drake.task.categories import CATEGORY_NAMES

    m = motions.arm_model()
    q0 = np.array(Scenario().panda.q0)
    missing = []
    for rack in layout.RACKS:
        for cat in CATEGORY_NAMES:
            for cand in layout.candidates(rack, cat):
                p = layout.dish_in_rack_pose_W(cand, True)[:3] + [0, 0, cand.half_extents_m[2]]
                for yaw in (0.0, np.pi / 2, np.pi, -np.pi / 2):
                    R = motions.R_WG_DOWN_Y @ RotationMatrix.MakeZRotation(yaw)
                    try:
                        motions.solve_ik(m, RigidTransform(R, p), q0)
                        break
                    except motions.IkFailed:
                        continue
                else:
                    missing.append((rack, cat, cand.index))
    assert not missing, missing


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
