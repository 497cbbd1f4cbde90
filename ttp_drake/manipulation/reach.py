"""The reach audit: can the arm serve every place of the workcell with a collision-free posture?

For each set of hand poses the episode needs (counter spawn cells, each rack's placement
candidates per category, the door's handle over the part of its swing the arm pulls and over
its lift when closing, the push that shuts it, the rack handles over their travel, the sink
drop), the fraction for which the arm has an IK solution
(`scene.motions.solve_ik`, tried from several seeds) whose links and hand keep clear of the
kitchen and the dishwasher, as a `SceneGraphCollisionChecker` on a plant holding exactly the
station's furniture says, with the dishwasher's joints where the episode has them then.
A pose counts as reached when the pose and its approach (pre-grasp, or the pose above a
placement) are both reached. The poses are the primitives' own (`manipulation.primitives`,
`manipulation.grasps`), so the audit checks what the arm will be asked to do.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from pydrake.geometry import Box
from pydrake.math import RigidTransform

from ttp_drake.manipulation import grasps as G
from ttp_drake.manipulation import primitives as P
from ttp_drake.scene import motions, panda
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category
from ttp_drake.task.scenes import counter_pose

ENV_PADDING_M = 0.005  # links and hand keep this far from the furniture
EDGE_STEP_RAD = 0.05
HELD_GROUP = "held dish"
COUNTER_DISHES_GROUP = "counter dishes"  # the other dishes, which a carried dish keeps clear of
HELD_SHRINK_M = 0.01  # the held dish's box, this far inside its bounding box
COUNTER_PROBES = ("cup", "big_plate")  # the shortest rim and the widest dish


@dataclass
class ReachSet:
    """One set of places: each with a label, a world point (for the plot) and whether reached."""

    name: str
    labels: list[str] = field(default_factory=list)
    points_W: list[tuple[float, float, float]] = field(default_factory=list)
    reached: list[bool] = field(default_factory=list)

    @property
    def fraction(self) -> float:
        return float(np.mean(self.reached)) if self.reached else float("nan")

    def missed(self) -> list[str]:
        return [lab for lab, ok in zip(self.labels, self.reached) if not ok]


class Workcell:
    """The arm's IK model and a collision checker on the kitchen + dishwasher + arm + hand; plans
    keep to the joint ranges q_min..q_max (the simulated Panda's by default)."""

    def __init__(self, q_min=panda.Q_MIN, q_max=panda.Q_MAX):
        from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

        from ttp_drake.resources import model_path

        self.model = motions.arm_model(q_min, q_max)
        b = RobotDiagramBuilder(time_step=0.0)
        plant = b.plant()
        b.parser().AddModels(str(model_path("kitchen/kitchen.sdf")))
        (self._dw,) = b.parser().AddModels(str(model_path("dishwasher/dishwasher.sdf")))
        arm, hand = panda.add_panda(plant)
        plant.Finalize()
        self._plant, self._arm, self._hand = plant, arm, hand
        diagram = b.Build()
        robot = [plant.get_body(i) for inst in (arm, hand) for i in plant.GetBodyIndices(inst)]
        kitchen = plant.GetBodyByName("kitchen")
        hand_bodies = [plant.get_body(i) for i in plant.GetBodyIndices(hand)]
        moving = [plant.GetBodyByName(n, self._dw) for n in ("door", "top_rack", "bottom_rack")]

        upper_arm = [plant.GetBodyByName(f"panda_link{i}", arm) for i in range(5)]
        self._hand_body = plant.GetBodyByName("panda_hand", hand)

        def checker(hand_may_touch: bool, moved: str | None = None, holding: bool = False):
            c = SceneGraphCollisionChecker(
                model=diagram, robot_model_instances=[arm, hand], edge_step_size=0.05,
                env_collision_padding=ENV_PADDING_M, self_collision_padding=0.0)
            # As in the station: nothing inside the robot collides (its capsules overlap at
            # the joints), and the arm's base stands on the pedestal.
            for i, a in enumerate(robot):
                for b_ in robot[i + 1:]:
                    c.SetCollisionFilteredBetween(a, b_, True)
            for name in ("panda_link0", "panda_link1"):
                c.SetCollisionFilteredBetween(plant.GetBodyByName(name, arm), kitchen, True)
            if holding:
                # The held dish's box rides on the hand: against the arm up to the elbow's
                # forearm link it is checked (a tray carried on edge met link 4 and was knocked
                # 11 cm along in the fingers, then hit the top rack: episode benchmark --seed 4
                # scene 15). The hand with it: the full reach audit's figures stayed the same.
                for link in upper_arm:
                    c.SetCollisionFilteredBetween(self._hand_body, link, False)
            if hand_may_touch:  # the door and rack primitives grip handles and push faces
                # A rack's primitive touches that rack only: the hand that hooked the other
                # rack's handle on its way to this one dragged it out (and then the door
                # could not shut).
                racks = ("top_rack", "bottom_rack")
                touched = [plant.GetBodyByName(moved, self._dw)] if moved in racks else moving
                for h in hand_bodies:
                    for m in touched:
                        c.SetCollisionFilteredBetween(h, m, True)
            if moved is not None:  # it moves with the hand: its joint in the check is stale
                for r in robot:
                    c.SetCollisionFilteredBetween(r, plant.GetBodyByName(moved, self._dw), True)
            return c

        self._make_checker = checker
        self._X_HT = plant.GetFrameByName("panda_hand_tcp", hand).GetFixedPoseInBodyFrame()
        self._checkers: dict[tuple, object] = {}
        self._held: dict[tuple, tuple] = {}  # what each holding checker has in the hand
        self.checker = self._get(False, None)
        self._ctx = plant.CreateDefaultContext()

    def _get(self, hand_may_touch: bool, moved: str | None, held=None, dishes: tuple = ()):
        # A checker per kind of move; the held dish and the counter dishes are shapes added to
        # the checkers that carry or reach among them, replaced when they change.
        among = held is not None or bool(dishes)
        key = (hand_may_touch, moved, held is not None, among)
        if key not in self._checkers:
            self._checkers[key] = self._make_checker(hand_may_touch, moved, held is not None)
        c = self._checkers[key]
        if among and self._held.get(key) != (held, dishes):
            c.RemoveAllAddedCollisionShapes(HELD_GROUP)
            if held is not None:
                category_name, X_GO = held
                # The dish's box, a little inside its bounding box: it leaves its rest (a
                # rack's wires, the counter) within the padding.
                size = [2 * max(h - HELD_SHRINK_M, 0.005) for h in category(category_name).half_extents_m]
                c.AddCollisionShapeToBody(HELD_GROUP, self._hand_body, Box(*size), self._X_HT @ X_GO)
            # A plate swung over the counter on its way to the rack knocked a big bowl 23 cm
            # into another (in physics, episode benchmark scene 19): the cameras then saw the
            # two as one cluster too large for a dish, and the episode ended with both left.
            # The empty hand on its way to a glass swept another glass into it (scene 14).
            # Against a carried dish's shrunk box the other dishes grow by as much: a big bowl
            # carried off grazed a glass's top by 3 mm and knocked it over (scene 13 of --seed 4).
            grow_m = HELD_SHRINK_M if held is not None else 0.0
            c.RemoveAllAddedCollisionShapes(COUNTER_DISHES_GROUP)
            for centre, half in dishes:
                c.AddCollisionShapeToFrame(COUNTER_DISHES_GROUP, self._plant.world_frame(),
                                           Box(*(2.0 * (np.asarray(half, float) + grow_m))),
                                           RigidTransform(centre))
            self._held[key] = (held, dishes)
        return c

    def collision_free(self, q_arm, width_m: float, dishwasher_q: Sequence[float],
                       hand_may_touch: bool = False, moved: str | None = None, held=None,
                       dishes: tuple = ()) -> bool:
        c = self._get(hand_may_touch, moved, held, dishes)
        return bool(c.CheckConfigCollisionFree(self._full_q(q_arm, width_m, dishwasher_q)))

    def _full_q(self, q_arm, width_m: float, dishwasher_q: Sequence[float]) -> np.ndarray:
        p, ctx = self._plant, self._ctx
        p.SetPositions(ctx, self._arm, np.asarray(q_arm, float))
        p.SetPositions(ctx, self._hand, [width_m / 2, width_m / 2])
        door, top, bottom = (float(v) for v in dishwasher_q[:3])
        p.GetJointByName("door_hinge", self._dw).set_angle(ctx, door)
        p.GetJointByName("top_rack_slide", self._dw).set_translation(ctx, top)
        p.GetJointByName("bottom_rack_slide", self._dw).set_translation(ctx, bottom)
        return p.GetPositions(ctx).copy()

    def edge_free(self, q_a, q_b, width_m: float, dishwasher_q: Sequence[float],
                  hand_may_touch: bool = False, moved: str | None = None, held=None,
                  dishes: tuple = ()) -> bool:
        """Whether the straight joint move from q_a to q_b keeps clear, checked every
        EDGE_STEP_RAD of the largest joint's travel. A move that starts in contact (the hand
        still at a handle it let go of) may leave it: it must be clear once it is. `held`:
        (category, X_GO) of a dish in the hand, checked with it and with `dishes` (boxes of
        the dishes on the counter)."""
        c = self._get(hand_may_touch, moved, held, dishes)
        q_a, q_b = np.asarray(q_a, float), np.asarray(q_b, float)
        n = max(1, int(np.ceil(np.max(np.abs(q_b - q_a)) / EDGE_STEP_RAD)))
        left = False
        for s in np.linspace(0.0, 1.0, n + 1):
            free = c.CheckConfigCollisionFree(self._full_q((1 - s) * q_a + s * q_b, width_m, dishwasher_q))
            if free:
                left = True
            elif left or s > 0.25:
                return False
        return left

    def bind(self, dishwasher_q: Sequence[float], hand_may_touch: bool = False,
             moved: str | None = None, width_m: float = P.OPEN_M,
             dishes: Sequence[tuple[np.ndarray, np.ndarray]] = ()) -> motions.ArmModel:
        """The IK model, its postures and joint moves checked against the kitchen with the
        dishwasher's joints at `dishwasher_q` (the hand `width_m` open); with `hand_may_touch`
        the hand may touch the door and the racks (it grips their handles), the arm may not;
        `moved` (door, top_rack, bottom_rack) is the part the primitive moves, left out.
        `dishes`: boxes (centre, half-extents) of the other dishes on the counter, which the
        arm and the dish it carries keep clear of (`holding`), and the empty hand on its way
        to a dish (`reaching`)."""
        dw = tuple(float(v) for v in dishwasher_q[:3])
        boxes = tuple((tuple(float(v) for v in c), tuple(float(v) for v in h)) for c, h in dishes)
        self.model.clear = lambda q: self.collision_free(q, width_m, dw, hand_may_touch, moved)
        self.model.edge_clear = lambda a, b: self.edge_free(a, b, width_m, dw, hand_may_touch, moved)
        self.model.rebind = lambda door_rad, moved=None: self.bind(
            (door_rad, *dw[1:]), hand_may_touch, moved, width_m)

        def among(held) -> motions.ArmModel:
            return replace(self.model, holding=None, reaching=None,
                           clear=lambda q: self.collision_free(q, width_m, dw, hand_may_touch, moved, held,
                                                               boxes),
                           edge_clear=lambda a, b: self.edge_free(a, b, width_m, dw, hand_may_touch, moved,
                                                                  held, boxes))

        self.model.holding = lambda category_name, X_GO: among((category_name, X_GO))
        self.model.reaching = (lambda: among(None)) if boxes else None
        self.model.untouched = lambda: replace(
            self.model, holding=None, reaching=None, untouched=None,
            clear=lambda q: self.collision_free(q, width_m, dw),
            edge_clear=lambda a, b: self.edge_free(a, b, width_m, dw))
        return self.model

    def solve(self, X_WG: RigidTransform, dishwasher_q, width_m: float = P.OPEN_M,
              seeds: Iterable = (), hand_may_touch: bool = False) -> np.ndarray | None:
        """A collision-free IK solution for the hand at X_WG, or None."""
        self.model.clear = self.model.edge_clear = self.model.rebind = self.model.holding = None
        self.model.reaching = self.model.untouched = None
        tried: list[np.ndarray] = []
        for seed in (*seeds, panda.HOME_Q, *motions.RESTARTS):
            try:
                q = motions.solve_ik(self.model, X_WG, seed)
            except motions.IkFailed:
                continue
            if any(np.allclose(q, t, atol=1e-3) for t in tried):
                continue
            tried.append(q)
            if self.collision_free(q, width_m, dishwasher_q, hand_may_touch):
                return q
        return None

    def reaches(self, path: Sequence[RigidTransform], dishwasher_q, width_m: float = P.OPEN_M,
                hand_may_touch: bool = False) -> bool:
        """Whether every pose of a short path (approach first) has a collision-free solution,
        each seeded from the one before."""
        q = None
        for X in path:
            q = self.solve(X, dishwasher_q, width_m, () if q is None else (q,), hand_may_touch)
            if q is None:
                return False
        return True


DOOR_OPEN_Q = (layout.DISHWASHER.door_open_rad, 0.0, 0.0)


def _rack_out_q(rack_name: str) -> tuple[float, float, float]:
    return (layout.DISHWASHER.door_open_rad, P.RACK_PULL_M if rack_name == "top" else 0.0,
            P.RACK_PULL_M if rack_name == "bottom" else 0.0)


def counter_cells(spacing_m: float) -> list[tuple[float, float]]:
    """The cells of a grid over the counter where `random_scene` may put a dish's centre."""
    c = layout.COUNTER
    xs = np.arange(c.x_min + spacing_m / 2, c.x_max, spacing_m)
    ys = np.arange(c.y_min + spacing_m / 2, c.y_max, spacing_m)
    return [(float(x), float(y)) for x in xs for y in ys if layout.spawn_reachable(x, y)]


def _any_pinch(cell: Workcell, category_name: str, pose_W, dishwasher_q) -> bool:
    for X in G.pinch_poses(category_name, pose_W):
        X_pre = RigidTransform(X.rotation(), X.translation() + [0, 0, G.PRE_GRASP_M])
        if cell.reaches([X_pre, X], dishwasher_q):
            return True
    return False


def audit_counter(cell: Workcell, spacing_m: float) -> ReachSet:
    out = ReachSet("counter spawn cells")
    for x, y in counter_cells(spacing_m):
        ok = True
        for cat in COUNTER_PROBES:  # every yaw the generator makes is a turn of these pinches
            ok = ok and _any_pinch(cell, cat, counter_pose(x, y, 0.0, cat), DOOR_OPEN_Q)
        out.labels.append(f"({x:.2f}, {y:.2f})")
        out.points_W.append((x, y, layout.COUNTER_TOP_Z_M))
        out.reached.append(ok)
    return out


# Where a dish is picked for the rack audit: the middle of the spawn area, near the arm.
_PICK_XY = (layout.ROBOT_BASE_XYZ_M[0], layout.ROBOT_BASE_XYZ_M[1] - 0.35)


def place_paths(category_name: str, cand: layout.Candidate) -> list[list[RigidTransform]]:
    """For each pinch of a dish picked on the counter, the hand's path onto the candidate
    (as `primitives.pick_and_place` computes it), approach first."""
    pose = counter_pose(*_PICK_XY, 0.0, category_name)
    target = layout.dish_in_rack_pose_W(cand, True)
    target[0] += layout.rack(cand.rack).travel_m - P.RACK_PULL_M
    out = []
    for X_WG in G.pinch_poses(category_name, pose):
        for v in P.place_variants(category_name):  # as `actions.plan_action` tries them
            try:
                X_place, X_OG = P.place_pose(category_name, pose, X_WG, target, v)
                out.append(P.place_approach(X_place, X_OG.inverse(), category_name,
                                            P.PLACE_ABOVE_M))
            except P.CannotExecute:
                continue
    return out


def plans_place(cell: Workcell, category_name: str, cand: layout.Candidate) -> bool:
    """Whether the closed loop's own planner (`actions.plan_place`: every pinch and place
    variant, chains of straight segments from other IK branches) carries a dish picked on the
    counter onto the candidate: what the single poses of `place_paths` cannot show."""
    from ttp_drake.manipulation.actions import plan_place

    pose = counter_pose(*_PICK_XY, 0.0, category_name)
    target = layout.dish_in_rack_pose_W(cand, True)
    target[0] += layout.rack(cand.rack).travel_m - P.RACK_PULL_M
    model = cell.bind(_rack_out_q(cand.rack))
    grasps = G.select_grasps(model, category_name, pose, panda.HOME_Q, top_k=12)
    try:
        plan_place(model, category_name, pose, target, panda.HOME_Q, 0.0, grasps, cand.rack)
        return True
    except P.CannotExecute:
        return False


def audit_rack(cell: Workcell, rack_name: str, category_name: str, stride: int = 1) -> ReachSet:
    out = ReachSet(f"{rack_name} rack: {category_name}")
    for c in layout.candidates(rack_name, category_name)[::stride]:
        p = layout.dish_in_rack_pose_W(c, True)
        ok = any(cell.reaches(path, _rack_out_q(rack_name), width_m=0.0)
                 for path in place_paths(category_name, c)) or plans_place(cell, category_name, c)
        out.labels.append(f"candidate {c.index}")
        out.points_W.append(tuple(float(v) for v in p[:3]))
        out.reached.append(ok)
    return out


def audit_rack_handle(cell: Workcell, rack_name: str, steps: int) -> ReachSet:
    out = ReachSet(f"{rack_name} rack handle over its travel")
    for out_m in np.linspace(0.0, P.RACK_PULL_M, steps):
        q = list(_rack_out_q(rack_name))
        q[1 if rack_name == "top" else 2] = float(out_m)
        ok = False
        for pulling in (True, False):  # gripping it to pull, the fingertips on it to push
            ok = any(cell.reaches(P.rack_handle_poses(rack_name, float(out_m), pulling, r)[::-1], q,
                                  width_m=P.BAR_OPEN_M, hand_may_touch=True) for r in P.HANDLE_REACHES_M)
            if not ok:
                break
        out.labels.append(f"{out_m:.2f} m out")
        out.points_W.append(tuple(float(v) for v in P.rack_bar_W(rack_name, float(out_m))))
        out.reached.append(ok)
    return out


def audit_door(cell: Workcell, steps: int) -> ReachSet:
    out = ReachSet("door handle over its pull")
    for theta in np.linspace(0.0, P.DOOR_PULL_RAD, steps):
        X = P.door_handle_pose(float(theta))
        out.labels.append(f"{math.degrees(theta):.0f} deg")
        out.points_W.append(tuple(float(v) for v in X.translation()))
        out.reached.append(cell.reaches([X], (float(theta), 0.0, 0.0), width_m=P.BAR_OPEN_M,
                                        hand_may_touch=True))
    return out


def audit_door_closing(cell: Workcell, steps: int) -> ReachSet:
    """The closing primitive (`primitives.close_door`: the handle pinched from above and lifted,
    let go, the outer face pushed shut) planned from each angle between open and its release,
    as the closed loop plans it from the door's measured angle."""
    out = ReachSet("door closing over its swing")
    for theta in np.linspace(layout.DISHWASHER.door_open_rad, P.DOOR_RELEASE_RAD, steps):
        model = cell.bind((float(theta), 0.0, 0.0), hand_may_touch=True, moved="door")
        try:
            P.close_door(model, panda.HOME_Q, 0.0, float(theta))
            ok = True
        except P.CannotExecute:
            ok = False
        out.labels.append(f"closing from {math.degrees(theta):.0f} deg")
        out.points_W.append(tuple(float(v) for v in P.door_lift_pose(float(theta)).translation()))
        out.reached.append(ok)
    return out


def audit_sink(cell: Workcell) -> ReachSet:
    out = ReachSet("sink drop")
    for cat in CATEGORY_NAMES:
        pose = counter_pose(*_PICK_XY, 0.0, cat)
        ok = False
        for X_WG in G.pinch_poses(cat, pose):
            X_drop = P.sink_drop_pose(pose, X_WG)
            if cell.reaches([X_drop], DOOR_OPEN_Q, width_m=0.0):
                ok = True
                break
        out.labels.append(cat)
        out.points_W.append(layout.SINK_DROP_XYZ_M)
        out.reached.append(ok)
    return out


def audit(spacing_m: float = 0.05, swing_steps: int = 7,
          progress: Callable[[ReachSet], None] | None = None, candidate_stride: int = 1) -> list[ReachSet]:
    """Every set of the workcell; `spacing_m` is the counter grid's, `swing_steps` the number
    of door angles and rack positions checked, `candidate_stride` 1 for every rack candidate
    (k: every k-th)."""
    cell = Workcell()
    jobs: list[Callable[[], ReachSet]] = [lambda: audit_counter(cell, spacing_m)]
    for r in layout.RACKS:
        for cat in CATEGORY_NAMES:
            if layout.candidates(r, cat):
                jobs.append(lambda r=r, cat=cat: audit_rack(cell, r, cat, candidate_stride))
    jobs += [lambda: audit_door(cell, swing_steps), lambda: audit_door_closing(cell, swing_steps)]
    jobs += [lambda r=r: audit_rack_handle(cell, r, swing_steps) for r in layout.RACKS]
    jobs.append(lambda: audit_sink(cell))
    out = []
    for job in jobs:
        s = job()
        out.append(s)
        if progress:
            progress(s)
    return out


def plot_top_view(sets: list[ReachSet], path) -> None:
    """A top view of the counter, the pulled-out racks and the sink, each place coloured by
    whether the arm reaches it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle

    fig, ax = plt.subplots(figsize=(7, 7))
    for box, colour, label in ((layout.COUNTER, "#d8c3a5", "counter"), (layout.SINK, "#b0c4de", "sink")):
        ax.add_patch(Rectangle((box.x_min, box.y_min), *box.size, color=colour, alpha=0.6, label=label))
    r = layout.rack("top")
    cx = r.center_x_m(True) + r.travel_m - P.RACK_PULL_M
    ax.add_patch(Rectangle((cx - r.inner_size_m[0] / 2, -r.inner_size_m[1] / 2), *r.inner_size_m,
                           fill=False, lw=1.5, label="racks (pulled out)"))
    bx, by, _ = layout.ROBOT_BASE_XYZ_M
    ax.add_patch(Circle((bx, by), 0.11, color="#444444", label="arm base"))
    for s in sets:
        pts = np.array(s.points_W)
        ok = np.array(s.reached)
        ax.scatter(pts[ok, 0], pts[ok, 1], s=14, c="#2e8b57", marker="o")
        ax.scatter(pts[~ok, 0], pts[~ok, 1], s=30, c="#d62728", marker="x")
    ax.scatter([], [], c="#2e8b57", label="reached")
    ax.scatter([], [], c="#d62728", marker="x", label="not reached")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("ttp-drake reach: top view of the workcell")
    ax.legend(loc="upper right", fontsize=8)
    ax.autoscale()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
