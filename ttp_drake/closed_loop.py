"""The closed loop: cameras -> perception -> TTP decision -> grasp -> arm primitive -> physics.

`MakeClosedLoopDiagram` wires the whole diagram of the architecture (section 1): station ->
PointCloudFusion -> ObjectSegmenter -> Tokenizer -> TtpPlanner, and PickPlaceController ->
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

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder

from ttp_drake.manipulation import grasps as G
from ttp_drake.manipulation import primitives as P
from ttp_drake.perception.observation import Perceived, state_from_observation
from ttp_drake.planning import add_planner
from ttp_drake.scenario import Scenario
from ttp_drake.scene import motions
from ttp_drake.station import MakeStation, dish_poses, station_dishes
from ttp_drake.systems.perception import PerceptionSystems
from ttp_drake.systems.pick_place_controller import PickPlaceController, Plan
from ttp_drake.systems.ttp_planner import TtpPlanner
from ttp_drake.task import layout
from ttp_drake.task.categories import category
from ttp_drake.task.policy import Policy, Prompt
from ttp_drake.task.state import Action, InfeasibleAction

SETTLE_S = 0.5  # simulated after each primitive, before the cameras look again
MAX_MISSES = 3  # the planner decides again after a missed grasp; this many misses in a row end it


@dataclass
class ClosedLoopDiagram:
    diagram: Diagram
    station: Diagram
    perception: PerceptionSystems
    planner: TtpPlanner
    controller: PickPlaceController


def MakeClosedLoopDiagram(scenario: Scenario, policy: Policy, prompt: Prompt, meshcat=None,
                          station: Diagram | None = None) -> ClosedLoopDiagram:
    """The whole diagram on `scenario`'s station (simulated, or hardware drivers when the
    scenario says `hardware: true`), or on a station built already (`station`)."""
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", station or MakeStation(scenario, meshcat))
    perception, planner = add_planner(builder, station, scenario, policy, prompt)
    controller = builder.AddSystem(PickPlaceController(scenario.panda.q0, scenario.panda.hand_width0_m))
    for name in ("panda.position", "hand.position"):
        builder.Connect(controller.GetOutputPort(name), station.GetInputPort(name))
    for name in ("dishwasher.state", "panda.position_measured"):  # ports of both kinds of station
        builder.ExportOutput(station.GetOutputPort(name), name)
    diagram = builder.Build()
    diagram.set_name("ttp_closed_loop")
    return ClosedLoopDiagram(diagram, station, perception, planner, controller)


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


@dataclass
class EpisodeReport:
    steps: list[StepReport] = field(default_factory=list)
    failure: str | None = None
    complete: bool = False  # the perceived state is done: every dish loaded or in the sink, closed
    where: dict[str, str] = field(default_factory=dict)  # dish -> counter|top|bottom|sink|floor|hand
    sim_time_s: float = 0.0

    def summary(self) -> dict:
        counts: dict[str, int] = {}
        for w in self.where.values():
            counts[w] = counts.get(w, 0) + 1
        return {"actions_executed": sum(s.ok for s in self.steps), "complete": self.complete,
                "failure": self.failure, "dishes_where": counts, "sim_time_s": self.sim_time_s}


def obstacles(perceived: Perceived, ref: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Boxes (centre, half-extents) of the other perceived counter dishes, for the fingers."""
    out = []
    for od in perceived.observation.dishes:
        if od.ref != ref and od.on_counter:
            hx, hy, hz = category(od.category).half_extents_m
            r = max(hx, hy)
            out.append((np.asarray(od.pose_W[:3]), np.array([r, r, hz])))
    return out


def rack_target_W(rack_name: str, cand: layout.Candidate, out_m: float) -> np.ndarray:
    """The candidate's pose with the rack `out_m` out (as measured, not as commanded)."""
    pose = layout.dish_in_rack_pose_W(cand, True)
    pose[0] += layout.rack(rack_name).travel_m - out_m
    return pose


def plan_action(model: motions.ArmModel, action: Action, perceived: Perceived, q_now: np.ndarray,
                dishwasher_q: np.ndarray, t0_s: float, skip_grasps: int = 0
                ) -> tuple[str, list[motions.Waypoint]]:
    """The primitive (its name and joint plan) that carries out `action`; CannotExecute if none.
    `skip_grasps`: how many of the best grasps of this dish already missed (tried last)."""
    door, top, bottom = (float(v) for v in dishwasher_q[:3])
    if action.kind == "toggle":
        if action.target == "door":
            if door < 0.5 * layout.DISHWASHER.door_open_rad:
                return "open door", P.open_door(model, q_now, t0_s)
            return "close door", P.close_door(model, q_now, t0_s)
        out = {"top": top, "bottom": bottom}[action.target]
        goal = 0.0 if out > 0.5 * layout.rack(action.target).travel_m else P.RACK_PULL_M
        verb = "push in" if goal == 0.0 else "pull out"
        return f"{verb} the {action.target} rack", P.move_rack(model, q_now, t0_s, action.target, out, goal)
    od = next(o for o in perceived.observation.dishes if o.ref == int(action.target))
    cands = G.select_grasps(model, od.category, od.pose_W, q_now, obstacles(perceived, od.ref), top_k=8)
    k = skip_grasps % len(cands) if cands else 0
    cands = cands[k:] + cands[:k]
    if not cands:
        raise P.CannotExecute(f"no reachable, collision-free pinch of the {od.category} at "
                              f"{np.round(od.pose_W[:3], 3).tolist()}")
    why: list[str] = []
    for g in cands:
        try:
            if action.kind == "sink":
                return (f"{od.category} to the sink",
                        P.pick_and_drop_in_sink(model, q_now, t0_s, g, od.category, od.pose_W))
            cand = layout.candidates(action.rack, od.category)[action.candidate]
            target = rack_target_W(action.rack, cand, {"top": top, "bottom": bottom}[action.rack])
            return (f"{od.category} to the {action.rack} rack",
                    P.pick_and_place(model, q_now, t0_s, g, od.category, od.pose_W, target))
        except P.CannotExecute as e:
            if str(e) not in why:
                why.append(str(e))
    raise P.CannotExecute(f"none of {len(cands)} grasps works: " + "; ".join(why))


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


RACK_STROKES = 3  # a slide whose grip slipped is finished by gripping the handle again
SLIDE_TOLERANCE_M = 0.02


def _finish_slide(parts: ClosedLoopDiagram, simulator: Simulator, model, rack_name: str, name: str,
                  settle_s: float) -> str:
    """Grip the handle again and slide on while the measured slide is short of the goal."""
    d, ctx = parts.diagram, simulator.get_mutable_context()
    i = 1 if rack_name == "top" else 2
    goal = 0.0 if name.startswith("push") else P.RACK_PULL_M
    for stroke in range(2, RACK_STROKES + 1):
        out = float(d.GetOutputPort("dishwasher.state").Eval(ctx)[i])
        if abs(out - goal) <= SLIDE_TOLERANCE_M:
            break
        q = d.GetOutputPort("panda.position_measured").Eval(ctx)
        try:
            waypoints = P.move_rack(model, q, ctx.get_time(), rack_name, out, goal)
        except P.CannotExecute as e:  # left where it is; a placement there says if it matters
            return f"{name.split(' (')[0]} (stopped {out:.2f} m out: {e})"
        parts.controller.set_plan(parts.controller.GetMyMutableContextFromRoot(ctx), Plan(waypoints, name))
        simulator.AdvanceTo(waypoints[-1].t_s + settle_s)
        name = f"{name.split(' (')[0]} ({stroke} strokes)"
    return name


def has_ground_truth(station) -> bool:
    """A simulated station has a plant to report from; a hardware station has none."""
    return station.HasSubsystemNamed("plant")


def _dish_key(perceived: Perceived, a: Action) -> tuple:
    """A perceived dish across decisions (perception renumbers them): category and place."""
    if a.kind == "toggle":
        return ()
    od = next(o for o in perceived.observation.dishes if o.ref == int(a.target))
    return (od.category, *np.round(np.asarray(od.pose_W[:2]) / 0.02).astype(int).tolist())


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


def run_episode(parts: ClosedLoopDiagram, simulator: Simulator, max_steps: int = 40,
                settle_s: float = SETTLE_S, on_step: Callable[[StepReport], None] | None = None
                ) -> EpisodeReport:
    """Decide, plan, execute until the perceived episode is complete or a step fails."""
    d = parts.diagram
    ctx = simulator.get_mutable_context()
    ctrl_ctx = parts.controller.GetMyMutableContextFromRoot(ctx)
    model = motions.arm_model()
    report = EpisodeReport()
    misses: dict[tuple, int] = {}  # perceived dish (category, where) -> grasps that missed it
    simulator.AdvanceTo(ctx.get_time() + settle_s)
    for t in range(max_steps):
        d.GetInputPort("timestep").FixValue(ctx, [t])
        perceived = d.GetOutputPort("observation").Eval(ctx)
        if state_from_observation(perceived).is_done():
            report.complete = True
            break
        decision = d.GetOutputPort("decision").Eval(ctx)
        a = decision.action
        try:
            state_from_observation(perceived).check(a)
        except InfeasibleAction as e:
            report.failure = f"step {t}: {a}: infeasible in the perceived state: {e}"
            break
        q = d.GetOutputPort("panda.position_measured").Eval(ctx)
        dw = d.GetOutputPort("dishwasher.state").Eval(ctx)
        try:
            name, waypoints = plan_action(model, a, perceived, q, dw, ctx.get_time(),
                                          misses.get(_dish_key(perceived, a), 0))
        except P.CannotExecute as e:
            step = StepReport(t, str(a), "-", ctx.get_time(), ok=False, reason=str(e))
            report.steps.append(step)
            report.failure = f"step {t}: {a}: cannot execute: {e}"
            if on_step:
                on_step(step)
            break
        moved = _dish_at(parts, ctx, perceived, a)
        before = where_is(dish_poses(parts.station, ctx)[moved].translation()) if moved else ""
        target = None
        if a.kind == "place":
            cat = next(o.category for o in perceived.observation.dishes if o.ref == int(a.target))
            target = rack_target_W(a.rack, layout.candidates(a.rack, cat)[a.candidate],
                                   float(dw[1 if a.rack == "top" else 2]))
        parts.controller.set_plan(ctrl_ctx, Plan(waypoints, name))
        simulator.AdvanceTo(waypoints[-1].t_s + settle_s)
        if a.kind == "toggle" and not has_ground_truth(parts.station):
            _record_toggle(parts, ctx, perceived, a)
        elif a.kind == "toggle" and a.target in layout.RACKS:
            name = _finish_slide(parts, simulator, model, a.target, name, settle_s)
        step = StepReport(t, str(a), name, ctx.get_time())
        if moved is not None:
            p = dish_poses(parts.station, ctx)[moved].translation()
            step.dish, step.ended_in = moved, where_is(p)
            if target is not None:
                step.error_m = float(np.linalg.norm(p - target[:3]))
            if step.ended_in == before:
                step.ok, step.reason = False, f"the {step.dish} is still on the {before}: the grasp missed"
                key = _dish_key(perceived, a)
                misses[key] = misses.get(key, 0) + 1
        report.steps.append(step)
        if on_step:
            on_step(step)
        if len(report.steps) >= MAX_MISSES and not any(s.ok for s in report.steps[-MAX_MISSES:]):
            report.failure = f"step {t}: {a}: {MAX_MISSES} attempts in a row failed ({step.reason})"
            break
    else:
        report.failure = f"out of steps ({max_steps})"
    if has_ground_truth(parts.station):
        truth = dish_poses(parts.station, ctx)
        report.where = {d.name: where_is(truth[d.name].translation()) for d in station_dishes(parts.station)}
    report.sim_time_s = ctx.get_time()
    return report


def run_closed_loop(scenario: Scenario, policy: Policy, prompt: Prompt, max_steps: int = 40,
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
    print(f"  {st.timestep + 1:2d}. [{st.sim_time_s:6.1f} s sim] {st.action}: {what}{where}", flush=True)
