"""Perception accuracy and speed: rendered station scenes -> tokens, against the plant's ground truth.

Scenes (seeded): 1 to 12 dishes, each where some camera frames all of it, on the counter (40 %
of them pushed against a dish already there, so touching neighbours are common; yaw a multiple
of 90 degrees) and in a pulled-out rack (free candidates of the rack's rules, in front of the
tub, the part of a pulled-out rack the cameras can see; the bottom rack only with the top rack
in, since above it the top rack hides it), the dishwasher closed or open with one rack out.
One station is built with four dishes of each category; a scene puts the ones it uses at their
poses and parks the rest below the floor, out of every camera's view. The dishes are placed
resting, not simulated.

Each scene's three camera images are rendered by the station's RgbdSensors (RenderEngineVtk),
optionally through the depth noise model (`--noise`: Gaussian with a standard deviation growing
with the square of the depth, and dropout at depth edges and at random), and then run through
exactly the pipeline the planner uses: fusion, segmentation, classification, tokens.

Matching: each detection to the nearest true dish within 5 cm (horizontal), one to one,
greedily by distance. recall = matched true dishes / true dishes; precision = matched
detections / detections; category_accuracy = matched detections with the right category /
matched; median_position_error_m = median 3-D distance of matched detections (the detection's
own pose, before rack dishes are put on their candidate); ms_per_step = median wall time from
the three cameras' images to the pick tokens (rendering excluded; it is `render_ms`);
cpu_ms_per_step the CPU time of the same (all threads), which other work on a shared machine
inflates less than the wall time (the report gives the load average too).
"""

from __future__ import annotations

import math
import os
import time

import numpy as np

from ttp_drake.cli_types import COUNT, SEED, float_in, int_in

PER_CATEGORY = 4
MATCH_M = 0.05
PARK_Z_M = -3.0


def add_arguments(p) -> None:
    p.add_argument("--scenes", type=COUNT, default=50, metavar="N", help="random scenes (default 50)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S", help="seed of the random scenes")
    p.add_argument("--noise", action="store_true", help="add the depth noise model to the images")
    p.add_argument("--stride", type=int_in(1, 64), default=2,
                   help="use every n-th pixel row and column (default 2)")
    p.add_argument("--voxel-m", type=float_in(0.0, 0.1), default=0.005, metavar="M",
                   help="voxel size of the fused cloud, in metres (default 0.005)")
    p.add_argument("--min-dishes", type=int_in(0, 35), default=1, metavar="N",
                   help="dishes in a scene, at least")
    p.add_argument("--max-dishes", type=int_in(0, 35), default=12, metavar="N",
                   help="dishes in a scene, at most")


# --- scenes -----------------------------------------------------------------------------------
def in_view(views, lo, hi) -> bool:
    """Whether some camera's image holds all eight corners of the box [lo, hi] (occlusion
    aside): a dish no camera frames cannot be perceived, so scenes put none there."""
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    for v in views:
        T = np.linalg.inv(v.X_WC)
        p = corners @ T[:3, :3].T + T[:3, 3]
        if np.all(p[:, 2] > 0):
            uv = v.K.project(p)
            if np.all((uv >= 0) & (uv <= [v.K.width - 1, v.K.height - 1])):
                return True
    return False


def _counter_boxes(rng, cats: list[str], views, touch_p: float = 0.4):
    """Counter poses (x, y, yaw) for `cats`; returns a list aligned with cats (None: no room)."""
    from ttp_drake.task import layout
    from ttp_drake.task.categories import category

    c = layout.COUNTER
    placed: list[tuple[float, float, float, float]] = []
    out = []

    def free(b):
        m = 0.005
        if b[0] < c.x_min + m or b[1] > c.x_max - m or b[2] < c.y_min + m or b[3] > c.y_max - m:
            return False
        return all(b[1] <= o[0] or o[1] <= b[0] or b[3] <= o[2] or o[3] <= b[2] for o in placed)

    for name in cats:
        hx0, hy0 = category(name).footprint_half_m
        pose = None
        for attempt in range(200):
            turn = int(rng.integers(4))
            hx, hy = (hy0, hx0) if turn % 2 else (hx0, hy0)
            if placed and attempt < 100 and rng.random() < touch_p:
                o = placed[int(rng.integers(len(placed)))]
                gap = float(rng.uniform(0.0, 0.002))
                side = int(rng.integers(4))
                ox, oy = 0.5 * (o[0] + o[1]), 0.5 * (o[2] + o[3])
                x = (o[1] + hx + gap, o[0] - hx - gap, ox, ox)[side]
                y = (oy, oy, o[3] + hy + gap, o[2] - hy - gap)[side]
            else:
                x = float(rng.uniform(c.x_min + hx, c.x_max - hx))
                y = float(rng.uniform(c.y_min + hy, c.y_max - hy))
            b = (x - hx, x + hx, y - hy, y + hy)
            top = layout.COUNTER_TOP_Z_M + category(name).height_m
            if free(b) and in_view(views, (b[0], b[2], layout.COUNTER_TOP_Z_M), (b[1], b[3], top)):
                placed.append(b)
                pose = (x, y, turn * math.pi / 2)
                break
        out.append(pose)
    return out


def random_scene(rng, n: int, views):
    """(dishwasher q (3,), [(category, 7-D pose, location)]) for one benchmark scene."""
    from ttp_drake.task import layout
    from ttp_drake.task.categories import CATEGORY_NAMES, category
    from ttp_drake.task.state import State

    mode = int(rng.integers(3))  # 0 closed, 1 top rack out, 2 bottom rack out
    q = np.array([layout.DISHWASHER.door_open_rad if mode else 0.0,
                  layout.rack("top").travel_m if mode == 1 else 0.0,
                  layout.rack("bottom").travel_m if mode == 2 else 0.0])
    rack = {1: "top", 2: "bottom"}.get(mode)
    pool = [c for c in CATEGORY_NAMES for _ in range(PER_CATEGORY)]
    cats = [pool[i] for i in rng.choice(len(pool), size=n, replace=False)]
    dishes = []
    state = State(door_open=True, rack_out={"top": rack == "top", "bottom": rack == "bottom"})
    counter = []
    for name in cats:
        if rack is not None and rng.random() < 0.4:
            free = []
            for cand in state.remaining_candidates(rack, name):
                p = layout.dish_in_rack_pose_W(cand, True)
                h = np.asarray(cand.half_extents_m)
                if p[0] + h[0] < layout.DISHWASHER.front_x_m - 0.01 and in_view(views, p[:3] - h, p[:3] + h):
                    free.append(cand)
            if free:
                cand = free[int(rng.integers(len(free)))]
                from ttp_drake.task.state import Dish

                state.dishes.append(Dish(len(state.dishes), name, rack, candidate=cand.index))
                dishes.append((name, layout.dish_in_rack_pose_W(cand, True), rack))
                continue
        counter.append(name)
    for name, pose in zip(counter, _counter_boxes(rng, counter, views)):
        if pose is None:
            continue
        x, y, yaw = pose
        z = layout.COUNTER_TOP_Z_M + category(name).half_extents_m[2]
        dishes.append((name, np.array([x, y, z, *layout.yaw_quaternion(yaw)]), "counter"))
    return q, dishes


def touching_pairs(dishes, gap_m: float = 0.003) -> int:
    """Pairs of counter dishes whose footprints (yaw a multiple of 90 degrees) are within gap_m."""
    from ttp_drake.task.categories import category

    boxes = []
    for name, pose, where in dishes:
        if where != "counter":
            continue
        hx, hy = category(name).footprint_half_m
        yaw = 2 * math.atan2(pose[6], pose[3])
        if abs(math.sin(yaw)) > 0.5:
            hx, hy = hy, hx
        boxes.append((pose[0] - hx, pose[0] + hx, pose[1] - hy, pose[1] + hy))
    n = 0
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            a, b = boxes[i], boxes[j]
            dx = max(a[0] - b[1], b[0] - a[1], 0.0)
            dy = max(a[2] - b[3], b[2] - a[3], 0.0)
            n += math.hypot(dx, dy) <= gap_m
    return n


# --- depth noise -----------------------------------------------------------------------------
def noisy_depth(depth: np.ndarray, rng, sigma_at_1m: float = 0.0015, edge_m: float = 0.01,
                edge_dropout: float = 0.5, dropout: float = 0.005) -> np.ndarray:
    """A depth image through a stereo-camera-like noise model: Gaussian noise with standard
    deviation sigma_at_1m * z^2, pixels at depth edges (a neighbour more than edge_m away)
    lost with probability edge_dropout, any pixel lost with probability dropout."""
    d = np.array(depth, dtype=np.float32, copy=True)
    valid = np.isfinite(d)
    z = np.where(valid, d, 0.0)
    d = np.where(valid, d + rng.normal(0.0, 1.0, d.shape) * sigma_at_1m * z ** 2, d)
    edge = np.zeros(d.shape, dtype=bool)
    filled = np.where(valid, z, 1e3)
    for axis in (0, 1):
        jump = np.abs(np.diff(filled, axis=axis)) > edge_m
        if axis == 0:
            edge[1:] |= jump
            edge[:-1] |= jump
        else:
            edge[:, 1:] |= jump
            edge[:, :-1] |= jump
    lost = (edge & (rng.random(d.shape) < edge_dropout)) | (rng.random(d.shape) < dropout)
    d[lost] = np.inf
    return d.astype(np.float32)


# --- scoring ---------------------------------------------------------------------------------
def match(detections, truth, max_m: float = MATCH_M):
    """One-to-one greedy matching by horizontal distance: [(detection index, truth index)]."""
    pairs = []
    for i, d in enumerate(detections):
        for j, (_, pose, _) in enumerate(truth):
            dist = float(np.hypot(*(d.pose_W[:2] - pose[:2])))
            if dist <= max_m:
                pairs.append((dist, i, j))
    used_d, used_t, out = set(), set(), []
    for _, i, j in sorted(pairs):
        if i not in used_d and j not in used_t:
            used_d.add(i)
            used_t.add(j)
            out.append((i, j))
    return out


def run(args) -> dict:
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.common.schema import Transform
    from pydrake.math import RigidTransform

    from ttp_drake.errors import UserError
    from ttp_drake.perception.fusion import fuse
    from ttp_drake.perception.objects import detect
    from ttp_drake.perception.observation import (
        dishwasher_state,
        observation_from_detections,
        perceived_pick_tokens,
    )
    from ttp_drake.scenario import DishSpawn, load_scenario
    from ttp_drake.station import MakeStation, fix_commands, station_dishes, station_plant
    from ttp_drake.systems.point_cloud_fusion import camera_views
    from ttp_drake.task.categories import CATEGORY_NAMES

    if args.scenes < 1:
        raise UserError(f"--scenes: {args.scenes}: must be >= 1")
    if not 1 <= args.min_dishes <= args.max_dishes <= PER_CATEGORY * len(CATEGORY_NAMES):
        raise UserError(f"--min-dishes/--max-dishes: {args.min_dishes}/{args.max_dishes}: "
                        f"need 1 <= min <= max <= {PER_CATEGORY * len(CATEGORY_NAMES)}")
    scenario = load_scenario()
    scenario.random_dishes.count = 0
    scenario.dishes = []
    for k, name in enumerate(c for c in CATEGORY_NAMES for _ in range(PER_CATEGORY)):
        t = Transform()
        t.translation = [0.3 * k, 0.0, PARK_Z_M]
        scenario.dishes.append(DishSpawn(category=name, X_WO=t))
    station = MakeStation(scenario)
    plant = station_plant(station)
    ctx = station.CreateDefaultContext()
    fix_commands(station, ctx, scenario)
    pctx = plant.GetMyContextFromRoot(ctx)
    bodies: dict[str, list] = {c: [] for c in CATEGORY_NAMES}
    for k, info in enumerate(station_dishes(station)):
        body = plant.GetBodyByName("body", plant.GetModelInstanceByName(info.name))
        bodies[info.category].append((body, k))
    joints = [plant.GetJointByName(n) for n in ("door_hinge", "top_rack_slide", "bottom_rack_slide")]
    views = camera_views(scenario.cameras)
    names = [c.name for c in scenario.cameras]
    rng = np.random.default_rng(args.seed)
    noise_rng = np.random.default_rng(args.seed + 1)

    n_truth = n_det = n_match = n_correct = n_touching = n_rack = 0
    errors, step_ms, cpu_ms, render_ms, confusions = [], [], [], [], {}
    for _scene in range(args.scenes):
        q, dishes = random_scene(rng, int(rng.integers(args.min_dishes, args.max_dishes + 1)), views)
        for j, v in zip(joints, q):
            (j.set_angle if j.name() == "door_hinge" else j.set_translation)(pctx, float(v))
        used = {c: 0 for c in CATEGORY_NAMES}
        for name, pose, _where in dishes:
            body, _ = bodies[name][used[name]]
            used[name] += 1
            quat = Quaternion(pose[3:] / np.linalg.norm(pose[3:]))
            plant.SetFreeBodyPose(pctx, body, RigidTransform(quat, pose[:3]))
        for name in CATEGORY_NAMES:
            for body, k in bodies[name][used[name]:]:
                plant.SetFreeBodyPose(pctx, body, RigidTransform([0.3 * k, 0.0, PARK_Z_M]))
        t0 = time.perf_counter()
        images = []
        for n in names:
            depth = station.GetOutputPort(f"{n}.depth_image").Eval(ctx).data[..., 0]
            rgb = station.GetOutputPort(f"{n}.rgb_image").Eval(ctx).data
            images.append((noisy_depth(depth, noise_rng) if args.noise else np.array(depth), np.array(rgb)))
        t1, c1 = time.perf_counter(), time.process_time()
        result = detect(fuse(images, views, args.voxel_m, stride=args.stride))
        perceived = observation_from_detections(result.detections, dishwasher_state(q))
        perceived_pick_tokens(perceived, 0)
        t2, c2 = time.perf_counter(), time.process_time()
        render_ms.append(1000 * (t1 - t0))
        step_ms.append(1000 * (t2 - t1))
        cpu_ms.append(1000 * (c2 - c1))
        pairs = match(result.detections, dishes)
        n_truth += len(dishes)
        n_touching += touching_pairs(dishes)
        n_rack += sum(w != "counter" for _n, _p, w in dishes)
        n_det += len(result.detections)
        n_match += len(pairs)
        for i, j in pairs:
            d, (name, pose, _) = result.detections[i], dishes[j]
            n_correct += d.category == name
            if d.category != name:
                confusions[f"{name}->{d.category}"] = confusions.get(f"{name}->{d.category}", 0) + 1
            errors.append(float(np.linalg.norm(d.pose_W[:3] - pose[:3])))
    # The first scene pays for the renderer's start-up: leave it out of the render figure.
    return {
        "scenes": args.scenes,
        "seed": args.seed,
        "noise": bool(args.noise),
        "stride": args.stride,
        "voxel_m": args.voxel_m,
        "dishes": n_truth,
        "dishes_in_racks": n_rack,
        "touching_pairs": n_touching,
        "category_accuracy": n_correct / max(n_match, 1),
        "detection_recall": n_match / max(n_truth, 1),
        "detection_precision": n_match / max(n_det, 1),
        "median_position_error_m": float(np.median(errors)) if errors else float("nan"),
        "p95_position_error_m": float(np.percentile(errors, 95)) if errors else float("nan"),
        "ms_per_step": float(np.median(step_ms)),
        "ms_per_step_p95": float(np.percentile(step_ms, 95)),
        "cpu_ms_per_step": float(np.median(cpu_ms)),
        "load_average_1min": os.getloadavg()[0],
        "cpu_count": os.cpu_count(),
        "render_ms": float(np.median(render_ms[1:] or render_ms)),
        "confusions": confusions,
    }
