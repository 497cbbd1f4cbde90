"""The closed loop: cameras -> perception -> TTP decision -> grasp -> arm primitive -> physics.

`MakeClosedLoopDiagram` wires the whole diagram of docs/design.md §1: station ->
PointCloudFusion -> ObjectSegmenter -> Tokenizer -> TtpPlanner, and PlanPlayer ->
the station's `panda.position` / `hand.position`. `run_episode` drives it one decision at a
time: it reads the planner's decision on what the cameras see now, turns it into an arm
primitive (`ttp_drake.manipulation`) from the perceived dish and the dishwasher's measured
joints, puts that plan into the controller and simulates until the plan is done; then the
cameras look again. Dishes move only through contact with the fingers.

An action the arm cannot do (see `primitives.CannotExecute`) ends the episode with the reason;
so does a decision the rules forbid in the perceived state, and running out of steps. The
report says, from the plant's ground truth, where every dish ended, so a dish that slipped or
missed its rack is seen as such (the truth is for the report only; no decision reads it; a
hardware station, which has none, reports the steps only).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder

from ttp_drake.hardware.limits import robot_limits
from ttp_drake.manipulation import primitives as P
from ttp_drake.manipulation.actions import action_model, plan_action, rack_target_W
from ttp_drake.manipulation.grasps import rotation_of
from ttp_drake.manipulation.reach import Workcell
from ttp_drake.perception.free_space import empty_fraction
from ttp_drake.perception.observation import (
    MASK_RADIUS_M,
    DishMask,
    Perceived,
    PlacedDish,
    followed,
    state_from_observation,
    with_remembered,
    without_masked,
)
from ttp_drake.planning import add_planner
from ttp_drake.scenario import Scenario
from ttp_drake.scene import motions
from ttp_drake.station import MakeStation, dish_poses, station_dishes
from ttp_drake.step_checks import (
    DOOR_TOLERANCE_RAD,
    HELD_WIDTH_M,
    SLIDE_TOLERANCE_M,
    lumps_on_counter,
    placement_check,
    seen_fallen_at_place,
    seen_near,
    toggle_check,
)
from ttp_drake.systems.grasp_selector import GraspSelectorSystem
from ttp_drake.systems.perception import PerceptionSystems
from ttp_drake.systems.plan_player import Plan, PlanPlayer, command_lead_s
from ttp_drake.systems.ttp_planner import TtpPlanner
from ttp_drake.task import layout
from ttp_drake.task.policy import Policy, Prompt
from ttp_drake.task.state import Action, InfeasibleAction

SETTLE_S = 0.5  # simulated after each primitive, before the cameras look again
MAX_GRASP_ATTEMPTS = 3  # a dish still seen where it was after this many picks is left out
MAX_TOGGLE_ATTEMPTS = 3  # a door or rack that did not move after this many tries ends the episode


@dataclass
class ClosedLoopDiagram:
    diagram: Diagram
    station: Diagram
    perception: PerceptionSystems
    planner: TtpPlanner
    grasps: GraspSelectorSystem
    controller: PlanPlayer
    workcell: Workcell  # the arm's IK and its collision checks against the kitchen


def MakeClosedLoopDiagram(scenario: Scenario, policy: Policy, prompt: Prompt, meshcat=None,
                          station: Diagram | None = None) -> ClosedLoopDiagram:
    """The whole diagram on `scenario`'s station (simulated, or hardware drivers when the
    scenario says `hardware: true`), or on a station built already (`station`)."""
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", station or MakeStation(scenario, meshcat))
    perception, planner = add_planner(builder, station, scenario, policy, prompt)
    # Plans keep to the joint ranges of the robot the scenario names (a Panda's or an FR3's).
    limits = robot_limits(scenario.driver.robot)
    workcell = Workcell(*motions.joint_range(limits.q_min, limits.q_max))
    # Grasps on the decided dish from the fused cloud; its IK is the workcell's (checked
    # against the kitchen with the dishwasher's joints of each decision).
    grasps = builder.AddSystem(GraspSelectorSystem(workcell.model))
    builder.Connect(perception.fusion.GetOutputPort("point_cloud"), grasps.GetInputPort("point_cloud"))
    builder.Connect(perception.tokenizer.GetOutputPort("observation"), grasps.GetInputPort("observation"))
    builder.Connect(planner.GetOutputPort("decision"), grasps.GetInputPort("decision"))
    for name in ("dishwasher.state", "panda.position_measured"):
        builder.Connect(station.GetOutputPort(name), grasps.GetInputPort(name))
    builder.ExportOutput(grasps.GetOutputPort("grasps"), "grasps")
    controller = builder.AddSystem(PlanPlayer(scenario.panda.q0, scenario.panda.hand_width0_m,
                                              command_lead_s(station)))
    for name in ("panda.position", "hand.position"):
        builder.Connect(controller.GetOutputPort(name), station.GetInputPort(name))
    for name in ("dishwasher.state", "panda.position_measured", "hand.state"):  # both kinds of station
        builder.ExportOutput(station.GetOutputPort(name), name)
    diagram = builder.Build()
    diagram.set_name("ttp_closed_loop")
    return ClosedLoopDiagram(diagram, station, perception, planner, grasps, controller, workcell)


@dataclass
class StepReport:
    timestep: int
    action: str
    primitive: str
    sim_time_s: float  # when the primitive ended
    ok: bool = True
    reason: str = ""
    dish: str = ""  # the station's dish instance moved (ground truth, for the report)
    ended_in: str = ""  # where that dish is after the step: counter, top, bottom, sink, ...
    error_m: float | None = None  # a placed dish's distance from its candidate pose
    note: str = ""  # how a check passed, where it is worth saying (a dish hidden from the cameras)


@dataclass
class EpisodeReport:
    steps: list[StepReport] = field(default_factory=list)
    failure: str | None = None
    complete: bool = False  # the perceived state is done: every dish loaded or in the sink, closed
    where: dict[str, str] = field(default_factory=dict)  # dish -> counter|top|bottom|sink|floor|hand
    left: list[tuple] = field(default_factory=list)  # (category, xy, why) of masked dishes
    sim_time_s: float = 0.0
    wall_s: float = 0.0
    door_closed: bool = False  # measured at the end (the dishwasher's state)

    def summary(self) -> dict:
        counts: dict[str, int] = {}
        for w in self.where.values():
            counts[w] = counts.get(w, 0) + 1
        return {"actions_executed": sum(s.ok for s in self.steps), "complete": self.complete,
                "failure": self.failure, "dishes_where": counts, "sim_time_s": self.sim_time_s,
                "dishes_left": [{"category": c, "xy_m": list(xy), "why": w} for c, xy, w in self.left]}


def where_is(p_W: np.ndarray) -> str:
    """Which part of the kitchen a dish's centre is in (for the report)."""
    x, y, z = p_W
    for r in layout.RACKS:
        s = layout.rack(r)
        if abs(y) < s.inner_size_m[1] / 2 + 0.02 and s.floor_z_m - 0.02 < z < s.floor_z_m + 0.3 \
                and x > s.center_in_x_m - s.travel_m - s.inner_size_m[0] / 2 - 0.02:
            return r
    sk = layout.SINK
    if sk.x_min < x < sk.x_max and sk.y_min < y < sk.y_max and z < layout.COUNTER_TOP_Z_M:
        return "sink"
    c = layout.COUNTER
    if c.x_min < x < c.x_max and c.y_min < y < c.y_max and abs(z - layout.COUNTER_TOP_Z_M) < 0.15:
        return "counter"
    return "floor" if z < 0.1 else "elsewhere"


class SimulationFailed(RuntimeError):
    """The physics could not go on (a non-finite state): the episode ends, reported."""


def _advance(simulator: Simulator, t_s: float) -> None:
    try:
        simulator.AdvanceTo(t_s)
    except RuntimeError as e:
        raise SimulationFailed(str(e).splitlines()[0]) from e


TOGGLE_TRIES = 3  # a slide whose grip slipped, or a door left ajar, is finished from where it stands


def finish_toggle(parts: ClosedLoopDiagram, simulator: Simulator, cell: Workcell, part: str,
                  closing: bool, name: str, settle_s: float) -> str:
    """Play the part's primitive again from where it stands while the measured joint is short
    of its goal: a rack's slide (`primitives.move_rack`: the handle gripped again), a door's
    closing (`primitives.close_door`: a door more shut than the lift's release angle is only
    pushed). The step's name with what that took; the step's check says whether it got there."""
    d, ctx = parts.diagram, simulator.get_mutable_context()
    i = {"door": 0, "top": 1, "bottom": 2}[part]
    door = part == "door"
    goal = 0.0 if closing else (layout.DISHWASHER.door_open_rad if door else P.RACK_PULL_M)
    tolerance, unit = (DOOR_TOLERANCE_RAD, "pushes") if door else (SLIDE_TOLERANCE_M, "strokes")
    tries = TOGGLE_TRIES if closing or not door else 1  # a door's opening has no re-try from part-way
    done = name
    for k in range(2, tries + 1):
        dw = d.GetOutputPort("dishwasher.state").Eval(ctx)
        now = float(dw[i])
        if abs(now - goal) <= tolerance:
            break
        q = d.GetOutputPort("panda.position_measured").Eval(ctx)
        model = cell.bind(dw, hand_may_touch=True, moved="door" if door else f"{part}_rack")
        try:
            plan = (P.close_door(model, q, ctx.get_time(), now) if door
                    else P.move_rack(model, q, ctx.get_time(), part, now, goal))
        except P.CannotExecute as e:  # left where it is; the step's check says so
            where = f"{np.degrees(now):.0f} deg open" if door else f"{now:.2f} m out"
            return f"{name} (stopped {where}: {e})"
        waypoints = motions.retime(plan)
        parts.controller.set_plan(parts.controller.GetMyMutableContextFromRoot(ctx), Plan(waypoints, name))
        _advance(simulator, waypoints[-1].t_s + settle_s)
        done = f"{name} ({k} {unit})"
    return done


def has_ground_truth(station) -> bool:
    """A simulated station has a plant to report from; a hardware station has none."""
    return station.HasSubsystemNamed("plant")


SAME_DISH_M = 0.05  # a dish of the same category seen this close to where one was tried is that one


class Tries(dict):
    """Failed tries per door, rack or perceived dish, across decisions (perception renumbers
    dishes): a dish is keyed by its category and where it was last tried, and a dish of that
    category seen within SAME_DISH_M of it is the same one, its place updated (a missed pinch
    pushes a glass a centimetre or so each time; keyed by a 2 cm cell, it was tried 31 times)."""

    def key(self, perceived: Perceived, a: Action) -> tuple:
        if a.kind == "toggle":
            return (a.kind, str(a.target))
        od = next(o for o in perceived.observation.dishes if o.ref == int(a.target))
        x, y = (float(v) for v in od.pose_W[:2])
        here = (od.category, x, y)
        same = next((k for k in self if k[0] == od.category
                     and math.hypot(k[1] - x, k[2] - y) <= SAME_DISH_M), None)
        if same is not None:
            self[here] = self.pop(same)
        return here


def _record_toggle(parts: ClosedLoopDiagram, ctx, perceived: Perceived, a: Action) -> None:
    """A hardware dishwasher has no joint sensors: its book-keeping takes what the primitive did."""
    book = parts.station.GetSubsystemByName("dishwasher_bookkeeping")
    flags = {"door": perceived.observation.door_open, **perceived.observation.rack_out}
    flags[str(a.target)] = not flags[str(a.target)]
    book.record(book.GetMyMutableContextFromRoot(ctx), door_open=flags["door"], top_out=flags["top"],
                bottom_out=flags["bottom"])


def _dish_at(parts: ClosedLoopDiagram, ctx, perceived: Perceived, a: Action) -> str | None:
    """The station's dish (ground truth) nearest the perceived dish an action moves."""
    if a.kind == "toggle" or not has_ground_truth(parts.station):
        return None
    od = next(o for o in perceived.observation.dishes if o.ref == int(a.target))
    truth = dish_poses(parts.station, ctx)
    same = [d.name for d in station_dishes(parts.station) if d.category == od.category]
    return min(same, default=None,
               key=lambda n: float(np.linalg.norm(truth[n].translation() - od.pose_W[:3])))


def seat_in_tines(simulator: Simulator, controller: PlanPlayer,
                  q_measured: Callable[[], np.ndarray], model, plan: list[motions.Waypoint],
                  category_name: str) -> tuple[list[motions.Waypoint], int, bool]:
    """At the release of a plate (the simulator there): while the arm's measured hand
    (`q_measured`) stands more than SEAT_STALL_M above where the plan sent it (the plate on a
    tine's top), set it down again a little to either side of the release
    (`primitives.reseat`). (The plan now playing, the number of times it was set down again,
    whether the plate went down where it was sent.)"""
    ctx = simulator.get_mutable_context()
    ctrl_ctx = controller.GetMyMutableContextFromRoot(ctx)
    q_held = motions.keyframe(plan, P.RELEASE).q
    X_release = X_goal = motions.tcp_pose(model, q_held)
    def stalled() -> bool:
        q_meas = np.asarray(q_measured(), float)
        return motions.tcp_pose(model, q_meas).translation()[2] - X_goal.translation()[2] >= P.SEAT_STALL_M

    for n, dy_m in enumerate(P.SEAT_SHIFTS_M):
        if not stalled():
            return plan, n, True
        try:
            plan = motions.retime(P.reseat(model, q_held, q_measured(), ctx.get_time(), X_release, dy_m),
                                  P.carry_speed_fraction(category_name))
        except P.CannotExecute:
            return plan, n, False
        controller.set_plan(ctrl_ctx, Plan(plan, "set down again"))
        release = motions.keyframe(plan, P.RELEASE)
        _advance(simulator, release.t_s)
        q_held = release.q
        X_goal = motions.tcp_pose(model, q_held)
    return plan, len(P.SEAT_SHIFTS_M), not stalled()


def put_back_plan(model, q_now: np.ndarray, t0_s: float, od, q_pinch) -> list[motions.Waypoint] | None:
    """The plan that takes a plate stuck on the tines back to where it was picked
    (`primitives.put_back`), or None where the arm cannot (it is then let go where it is)."""
    try:
        return motions.retime(P.put_back(model, q_now, t0_s, od.category, od.pose_W, q_pinch),
                              P.carry_speed_fraction(od.category))
    except P.CannotExecute:
        return None


def run_episode(parts: ClosedLoopDiagram, simulator: Simulator, max_steps: int = 60,
                settle_s: float = SETTLE_S, on_step: Callable[[StepReport], None] | None = None,
                wall_budget_s: float = 900.0, sim_budget_s: float = 900.0) -> EpisodeReport:
    """Decide, plan, execute, check, until the perceived episode is complete, or a budget
    (steps, wall or simulated time) runs out, or the door or a rack cannot be moved.

    Every step is checked from what a robot measures: a toggle by the dishwasher's joints, a
    pick by the cameras (the dish no longer seen where it was on the counter), a placement by
    the cameras (the dish seen at its candidate in the rack) or, for a dish they cannot see
    there, by the fingers (the dish in the hand until they opened, and seen nowhere else in the
    rack) and the depth images (they do not see through where it would stand): the episode
    remembers it in its place for the planner. A missed pick is retried up to
    MAX_GRASP_ATTEMPTS times (its best grasps tried last); a dish the arm cannot move is masked
    for the planner, which goes on with the others. The plant's ground truth is read only for
    the report."""
    d = parts.diagram
    ctx = simulator.get_mutable_context()
    ctrl_ctx = parts.controller.GetMyMutableContextFromRoot(ctx)
    cell = parts.workcell
    report = EpisodeReport()
    attempts = Tries()  # perceived dish or toggle -> failed tries so far
    masks: list[DishMask] = []
    placed: list[PlacedDish] = []  # in a rack by the placement checks, seen there or not
    wall0 = time.monotonic()
    d.GetInputPort("masked_dishes").FixValue(ctx, masks)
    d.GetInputPort("placed_dishes").FixValue(ctx, placed)
    d.GetInputPort("state_before_last").FixValue(ctx, None)
    simulator.AdvanceTo(ctx.get_time() + settle_s)

    def measured_q() -> np.ndarray:
        return d.GetOutputPort("panda.position_measured").Eval(ctx)

    def look(t: int) -> tuple[Perceived, Perceived]:
        """What the cameras see (less the masked dishes), and that with the placed dishes
        they do not see: what the planner decides on."""
        d.GetInputPort("timestep").FixValue(ctx, [t])
        d.GetInputPort("placed_dishes").FixValue(ctx, list(placed))
        raw = d.GetOutputPort("observation").Eval(ctx)
        masks[:] = followed(raw, masks)
        d.GetInputPort("masked_dishes").FixValue(ctx, list(masks))
        seen = without_masked(raw, masks)
        return seen, with_remembered(seen, placed)

    for t in range(max_steps):
        if time.monotonic() - wall0 > wall_budget_s or ctx.get_time() > sim_budget_s:
            report.failure = (f"out of time ({time.monotonic() - wall0:.0f} s wall, "
                              f"{ctx.get_time():.0f} s sim)")
            break
        seen, perceived = look(t)
        if state_from_observation(perceived).is_done():
            seg = parts.perception.segmenter
            lumps = lumps_on_counter(seg.GetOutputPort("detections").Eval(seg.GetMyContextFromRoot(ctx)))
            if lumps:  # done by what the cameras tell apart only
                report.failure = (f"step {t}: no dish seen left, but the cameras see {len(lumps)} "
                                  f"cluster(s) on the counter too large for one dish ({lumps[0].reason})")
                break
            report.complete = True
            break
        a = d.GetOutputPort("decision").Eval(ctx).action
        try:
            state_from_observation(perceived).check(a)
        except InfeasibleAction as e:
            report.failure = f"step {t}: {a}: infeasible in the perceived state: {e}"
            break
        key = attempts.key(perceived, a)
        od = None if a.kind == "toggle" else next(
            o for o in perceived.observation.dishes if o.ref == int(a.target))
        q = d.GetOutputPort("panda.position_measured").Eval(ctx)
        dw = np.array(d.GetOutputPort("dishwasher.state").Eval(ctx), float)
        model = action_model(cell, a, perceived, dw)
        try:
            grasps = None if a.kind == "toggle" else d.GetOutputPort("grasps").Eval(ctx)
            name, waypoints = plan_action(model, a, perceived, q, dw, ctx.get_time(), attempts.get(key, 0),
                                          grasps)
        except P.CannotExecute as e:
            step = StepReport(t, str(a), "-", ctx.get_time(), ok=False, reason=str(e))
            report.steps.append(step)
            if on_step:
                on_step(step)
            if od is None:
                report.failure = f"step {t}: {a}: cannot execute: {e}"
                break
            masks.append(DishMask(od.category, tuple(float(v) for v in od.pose_W[:2]), str(e)))
            d.GetInputPort("state_before_last").FixValue(ctx, None)
            continue
        moved = _dish_at(parts, ctx, perceived, a)
        was_open = (perceived.observation.door_open if a.target == "door"
                    else perceived.observation.rack_out.get(str(a.target), False))
        parts.controller.set_plan(ctrl_ctx, Plan(waypoints, name))
        held_m = None  # the fingers' width just before they open over the dish's place
        put_back = False  # a plate that would not go down into its slot, taken back to the counter
        release = None if a.kind == "toggle" else motions.keyframe(waypoints, P.RELEASE)
        try:
            if release is not None:
                _advance(simulator, release.t_s)
                if a.kind == "place" and od.category in layout.IN_TINES:
                    q_pinch = motions.keyframe(waypoints, P.PINCH).q
                    waypoints, reseated, seated = seat_in_tines(simulator, parts.controller, measured_q,
                                                                model, waypoints, od.category)
                    if reseated:
                        name += f" (set down again {reseated}x)"
                    if not seated:
                        back = put_back_plan(model, measured_q(), ctx.get_time(), od, q_pinch)
                        if back is not None:
                            waypoints, put_back = back, True
                            parts.controller.set_plan(ctrl_ctx, Plan(waypoints, "put back"))
                held_m = float(d.GetOutputPort("hand.state").Eval(ctx)[0])
            _advance(simulator, waypoints[-1].t_s + settle_s)
            if a.kind == "toggle" and not has_ground_truth(parts.station):
                _record_toggle(parts, ctx, perceived, a)
            elif a.kind == "toggle":
                name = finish_toggle(parts, simulator, cell, str(a.target), was_open, name, settle_s)
        except SimulationFailed as e:
            report.failure = f"step {t}: {a}: the simulation failed: {e}"
            break
        step = StepReport(t, str(a), name, ctx.get_time())
        # The check, from what is measured.
        target = None
        missed = False  # the dish still seen where it was picked
        if a.kind == "toggle":
            dw_after = np.array(d.GetOutputPort("dishwasher.state").Eval(ctx), float)
            why = toggle_check(a, dw_after, was_open)
        else:
            after, _ = look(t)
            if a.kind == "place":
                cand = layout.candidates(a.rack, od.category)[a.candidate]
                # For the report: where the candidate is now (a rack the hand nudged while
                # placing took its dishes with it), from the slide measured after the step.
                out_m = float(d.GetOutputPort("dishwasher.state").Eval(ctx)[1 if a.rack == "top" else 2])
                target = rack_target_W(a.rack, cand, out_m)
            if put_back:
                why = (f"the {od.category} would not go down between the tines (set down "
                       f"{1 + len(P.SEAT_SHIFTS_M)} times): put back on the counter")
            elif seen_near(after, od.category, od.pose_W, MASK_RADIUS_M, on_counter=True):
                why, missed = f"the {od.category} is still seen where it was: the grasp missed", True
            elif a.kind == "place":
                fusion = parts.perception.fusion
                X_WO = RigidTransform(rotation_of(target), target[:3]).GetAsMatrix4()
                views = fusion.depth_views(fusion.GetMyContextFromRoot(ctx))
                empty = empty_fraction(od.category, X_WO, views)
                why, step.note = placement_check(seen, after, od.category, a, held_m, empty)
                # A dish fallen over at its place is still in the rack and takes its candidate:
                # forgotten, the planner sent the next dish onto it (a small bowl onto a cup
                # that leant 40 degrees on a tine, twice).
                if not why or seen_fallen_at_place(seen, after, od.category, a) is not None:
                    placed.append(PlacedDish(od.category, a.rack, a.candidate))
            elif held_m is not None and held_m < HELD_WIDTH_M:
                why = (f"the {od.category} was not in the hand when it opened over the sink "
                       f"({1000 * held_m:.1f} mm between the fingers)")
            else:
                why = ""
        if why:
            step.ok, step.reason = False, why
            attempts[key] = attempts.get(key, 0) + 1
        d.GetInputPort("state_before_last").FixValue(ctx, None if why else state_from_observation(perceived))
        if moved is not None:  # the truth, for the report only
            p = dish_poses(parts.station, ctx)[moved].translation()
            step.dish, step.ended_in = moved, where_is(p)
            if target is not None:
                step.error_m = float(np.linalg.norm(p - target[:3]))
        report.steps.append(step)
        if on_step:
            on_step(step)
        if why and od is None and attempts[key] >= MAX_TOGGLE_ATTEMPTS:
            report.failure = f"step {t}: {a}: {attempts[key]} tries failed ({why})"
            break
        if (missed or put_back) and attempts[key] >= MAX_GRASP_ATTEMPTS:  # still on the counter
            masks.append(DishMask(od.category, tuple(float(v) for v in od.pose_W[:2]),
                                  f"{attempts[key]} grasps missed" if not put_back
                                  else f"put back {attempts[key]} times"))
    else:
        report.failure = f"out of steps ({max_steps})"
    report.left = [(m.category, m.xy_m, m.reason) for m in masks]
    if has_ground_truth(parts.station):
        truth = dish_poses(parts.station, ctx)
        report.where = {d.name: where_is(truth[d.name].translation()) for d in station_dishes(parts.station)}
    report.sim_time_s = ctx.get_time()
    report.wall_s = time.monotonic() - wall0
    report.door_closed = float(d.GetOutputPort("dishwasher.state").Eval(ctx)[0]) < DOOR_TOLERANCE_RAD
    return report


def run_closed_loop(scenario: Scenario, policy: Policy, prompt: Prompt, max_steps: int = 60,
                    progress: bool = True, meshcat=None) -> EpisodeReport:
    """Build the closed-loop diagram for a scenario and run one episode; with `progress`, a
    line per step as the arm finishes it."""
    parts = MakeClosedLoopDiagram(scenario, policy, prompt, meshcat)
    simulator = Simulator(parts.diagram)
    return run_episode(parts, simulator, max_steps, on_step=print_step if progress else None)


def print_step(st: StepReport) -> None:
    """One line per step, as the arm finishes it."""
    what = st.primitive if st.ok else f"FAILED: {st.reason}"
    err = f", {1000 * st.error_m:.0f} mm from its candidate" if st.ok and st.error_m is not None else ""
    where = f" -> {st.ended_in}{err}" if st.ended_in else ""
    note = f" ({st.note})" if st.note else ""
    print(f"  {st.timestep + 1:2d}. [{st.sim_time_s:6.1f} s sim] {st.action}: {what}{note}{where}",
          flush=True)
