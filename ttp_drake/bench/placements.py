"""Dishes on edge set down in their slots, in physics: how far they turn in the pads on the way.

For each on-edge category (`--category`), each rack that holds it (`--rack`) and each yaw of
the dishes on the counter (`--yaws`): a fresh station with the door open and that rack pulled
out, `--dishes` dishes of the category lying on the counter, set down one after the other
where the expert would put them (each at the first candidate still free: each but the first
has the ones before it as neighbours). Each is planned by the closed loop's own planner
(`manipulation.actions.plan_place`, the category pinches on the dish's true pose: this
benchmark isolates carrying and setting down from perception), retimed to the closed loop's
carry speed (`primitives.carry_speed_fraction`, or `--speed-fraction`) and played by its own plan player
(`PlanPlayer`); the dishes move by contact only.

Per dish, read from the plant's ground truth (what the benchmark measures, not what the
robot knows): `twist_deg`, how far the dish turned in the pads about the closing axis
between the start of the carry (the hand first turning away from its pick orientation) and
the end of the descent over its slot, just before the hand opens; `hand_turn_about_axis_rad`,
how far the hand itself turned about that axis over that span; `set_down_again` (plates), how
many times the closed loop's seat check (`closed_loop.seat_in_tines`, on the measured joints)
set the plate down again because it sat on a tine's top, and `seated`, whether it then went
down where it was sent (the closed loop puts a plate that did not back on the counter; here
it is let go where it is); `error_mm` and `offset_mm`,
the dish from its candidate pose 1 s after the release; `ended_in` (`closed_loop.where_is`);
`in_place`: in the rack within IN_PLACE_M of its candidate (a plate standing in its slot
leans on a tine: 8-21 mm). A slot leaves a big plate about 2 degrees of twist.
"""

from __future__ import annotations

import time

import numpy as np

IN_PLACE_M = 0.025  # in the rack this close to its candidate: in its place (on the tines' tops: 31 mm)
COUNTER_XY_M = ((0.58, -1.06), (0.30, -0.98), (0.05, -0.90))  # where the dishes lie, nearest the arm first
CARRY_START_RAD = np.radians(2.0)  # the hand turned this far from its pick orientation: carrying


def add_arguments(p) -> None:
    from ttp_drake.cli_types import float_in, int_in
    from ttp_drake.task import layout

    p.add_argument("--category", choices=(*layout.STAND_ON_EDGE, "all"), default="all",
                   help="the dish set down on edge (default: every on-edge category)")
    p.add_argument("--rack", choices=(*layout.RACKS, "both"), default="both", help="the rack (default both)")
    p.add_argument("--dishes", type=int_in(1, len(COUNTER_XY_M)), default=2, metavar="N",
                   help=f"dishes set down one after the other, 1-{len(COUNTER_XY_M)} (default 2)")
    p.add_argument("--yaws", default="0,7.5", metavar="DEG,...",
                   help="yaws of the dishes on the counter, degrees (default 0,7.5)")
    p.add_argument("--speed-fraction", type=float_in(0.05, 1.0), default=None, metavar="F",
                   help="play the plans at this fraction of the joints' speed limits (default: the "
                        "closed loop's, primitives.carry_speed_fraction)")


def parse_yaws(text: str) -> list[float]:
    from ttp_drake.errors import UserError

    try:
        yaws = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        yaws = []
    if not yaws:
        raise UserError(f"--yaws: {text!r} is not a comma-separated list of degrees")
    return yaws


class _Carry:
    """Watches one held dish while the plan plays: its turn in the pads about the closing axis
    from the start of the carry, and the hand's own turn about that axis."""

    def __init__(self, plant, plant_context, dish_body):
        self._plant, self._ctx, self._dish = plant, plant_context, dish_body
        self._tcp = plant.GetFrameByName("panda_hand_tcp")
        self._R_pick = self._ref = self._last = None
        self.hand_turn_rad = 0.0

    def watch(self, dt_s: float) -> None:
        X_WG = self._tcp.CalcPoseInWorld(self._ctx)
        R_GO = (X_WG.inverse() @ self._dish.EvalPoseInWorld(self._ctx)).rotation()
        if self._R_pick is None:
            self._R_pick = X_WG.rotation()
        if self._ref is None:
            if (self._R_pick.inverse() @ X_WG.rotation()).ToAngleAxis().angle() > CARRY_START_RAD:
                self._ref = R_GO
            return
        y_W = X_WG.rotation().matrix()[:, 1]  # the closing axis
        w_W = self._tcp.CalcSpatialVelocityInWorld(self._ctx).rotational()
        self.hand_turn_rad += abs(float(w_W @ y_W)) * dt_s
        self._last = R_GO

    def twist_deg(self) -> float:
        if self._last is None:
            return 0.0
        aa = (self._last @ self._ref.inverse()).ToAngleAxis()  # in the hand's frame
        return float(np.degrees(aa.angle() * aa.axis()[1]))


def run_sequence(category_name: str, rack_name: str, dishes: int, yaw_deg: float,
                 speed_fraction: float | None = None) -> list[dict]:
    """`dishes` dishes from the counter to the rack, one after the other where the expert
    would put them (a row per dish, see the module docstring)."""
    from pydrake.common.schema import Transform
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.closed_loop import seat_in_tines, where_is
    from ttp_drake.manipulation import grasps as G
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.actions import plan_place, rack_target_W
    from ttp_drake.manipulation.reach import Workcell
    from ttp_drake.scenario import DishSpawn, DishwasherInit, Scenario
    from ttp_drake.scene import motions
    from ttp_drake.station import MakeStation, dish_poses, station_dishes, station_plant
    from ttp_drake.systems.plan_player import Plan, PlanPlayer
    from ttp_drake.task import layout
    from ttp_drake.task.categories import category
    from ttp_drake.task.state import Action, Dish, State

    hz = category(category_name).half_extents_m[2]
    spawns = []
    for xy in COUNTER_XY_M[:dishes]:
        X = Transform()
        X.translation = [*xy, layout.COUNTER_TOP_Z_M + hz]
        X.set_rotation_rpy_deg([0.0, 0.0, yaw_deg])
        spawns.append(DishSpawn(category_name, X))
    out_m = P.RACK_PULL_M
    dw = [layout.DISHWASHER.door_open_rad, 0.0, 0.0]
    dw[1 if rack_name == "top" else 2] = out_m
    scenario = Scenario(dishes=spawns, dishwasher=DishwasherInit(dw[0], dw[1], dw[2]))
    builder = DiagramBuilder()
    station = builder.AddSystem(MakeStation(scenario))
    controller = builder.AddSystem(PlanPlayer(scenario.panda.q0, scenario.panda.hand_width0_m))
    for port in ("panda.position", "hand.position"):
        builder.Connect(controller.GetOutputPort(port), station.GetInputPort(port))
    sim = Simulator(builder.Build())
    ctx = sim.get_mutable_context()
    sim.AdvanceTo(0.5)
    plant = station_plant(station)
    pctx = plant.GetMyContextFromRoot(ctx)
    cell = Workcell()
    arm = plant.GetModelInstanceByName("panda")
    hx, hy, _ = category(category_name).half_extents_m
    half = np.array([max(hx, hy), max(hx, hy), hz])  # as actions.obstacles has a counter dish
    speed = speed_fraction or P.carry_speed_fraction(category_name)
    # The candidates the expert would fill, in its order: each the first still free.
    state = State(dishes=[Dish(i, category_name) for i in range(dishes)], door_open=True,
                  rack_out={r: r == rack_name for r in layout.RACKS})
    rows = []
    dishes = station_dishes(station)
    for i, dish in enumerate(dishes):
        X_WO = dish_poses(station, ctx)[dish.name]
        model = cell.bind(tuple(dw), dishes=[(dish_poses(station, ctx)[d.name].translation(), half)
                                             for d in dishes[i + 1:]])
        pose = np.r_[X_WO.translation(), X_WO.rotation().ToQuaternion().wxyz()]
        cand = state.remaining_candidates(rack_name, category_name)[0]
        state.apply(Action("place", i, rack_name, cand.index))
        target = rack_target_W(rack_name, cand, out_m)
        row = {"category": category_name, "rack": rack_name, "candidate": cand.index, "yaw_deg": yaw_deg}
        q = plant.GetPositions(pctx, arm)
        try:
            grasps = G.select_grasps(model, category_name, pose, q, top_k=12)
            _, plan = plan_place(model, category_name, pose, target, q, ctx.get_time(), grasps, rack_name)
        except P.CannotExecute as e:
            rows.append({**row, "outcome": "cannot_execute", "reason": str(e)})
            continue
        plan = motions.retime(plan, speed)
        t_release = motions.keyframe(plan, P.RELEASE).t_s
        controller.set_plan(controller.GetMyMutableContextFromRoot(ctx), Plan(plan, "place"))
        carry = _Carry(plant, pctx, plant.GetBodyByName("body", plant.GetModelInstanceByName(dish.name)))
        sim.AdvanceTo(motions.keyframe(plan, P.PINCH).t_s)
        dt_s = 0.01
        while ctx.get_time() < t_release - 1e-9:
            sim.AdvanceTo(min(ctx.get_time() + dt_s, t_release))
            carry.watch(dt_s)
        twist = carry.twist_deg()
        if category_name in layout.IN_TINES:
            plan, row["set_down_again"], row["seated"] = seat_in_tines(
                sim, controller, lambda: plant.GetPositions(pctx, arm), model, plan, category_name)
        sim.AdvanceTo(plan[-1].t_s + 1.0)
        p = dish_poses(station, ctx)[dish.name].translation()
        err = float(np.linalg.norm(p - target[:3]))
        ended = where_is(p)
        rows.append({**row, "outcome": "set_down", "twist_deg": twist,
                     "hand_turn_about_axis_rad": carry.hand_turn_rad, "error_mm": 1000.0 * err,
                     "offset_mm": [round(1000.0 * float(v), 1) for v in p - target[:3]], "ended_in": ended,
                     "in_place": bool(ended == rack_name and err < IN_PLACE_M)})
    return rows


def run(args) -> dict:
    from ttp_drake.task import layout

    cats = layout.STAND_ON_EDGE if args.category == "all" else (args.category,)
    racks = layout.RACKS if args.rack == "both" else (args.rack,)
    yaws = parse_yaws(args.yaws)
    t0 = time.perf_counter()
    rows = []
    for c in cats:
        for r in racks:
            for y in yaws:
                for row in run_sequence(c, r, args.dishes, y, args.speed_fraction):
                    rows.append(row)
                    what = (f"twist {row['twist_deg']:+.1f} deg, {row['error_mm']:.0f} mm off, "
                            f"in {row['ended_in']}" if row["outcome"] == "set_down"
                            else f"cannot execute: {row['reason']}")
                    print(f"  {c} -> {r} rack, candidate {row['candidate']}, yaw {y:g}: {what}", flush=True)
    set_down = [r for r in rows if r["outcome"] == "set_down"]
    report: dict = {"dishes": len(rows), "set_down": len(set_down),
                    "in_place": sum(r["in_place"] for r in set_down), "wall_s": time.perf_counter() - t0}
    for c in cats:
        for r in racks:
            mine = [x for x in set_down if x["category"] == c and x["rack"] == r]
            if mine:
                report[f"{c}_{r}_in_place"] = f"{sum(x['in_place'] for x in mine)} of {len(mine)}"
                twist = np.abs([x["twist_deg"] for x in mine])
                report[f"{c}_{r}_median_abs_twist_deg"] = float(np.median(twist))
                report[f"{c}_{r}_max_abs_twist_deg"] = float(np.max(twist))
                report[f"{c}_{r}_median_error_mm"] = float(np.median([x["error_mm"] for x in mine]))
    report["rows"] = rows
    return report
