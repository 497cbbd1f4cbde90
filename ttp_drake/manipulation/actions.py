"""From the planner's action and what perception saw to an arm primitive: which grasp, which
primitive, where the dish goes (the rack as measured, not as commanded)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ttp_drake.manipulation import grasps as G
from ttp_drake.manipulation import primitives as P
from ttp_drake.perception.observation import Perceived
from ttp_drake.scene import motions
from ttp_drake.task import layout
from ttp_drake.task.categories import category
from ttp_drake.task.state import Action


def obstacles(perceived: Perceived, ref: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Boxes (centre, half-extents) of the other perceived counter dishes, for the fingers."""
    out = []
    for od in perceived.observation.dishes:
        if od.ref != ref and od.on_counter:
            hx, hy, hz = category(od.category).half_extents_m
            r = max(hx, hy)
            out.append((np.asarray(od.pose_W[:3]), np.array([r, r, hz])))
    return out


def in_rack(perceived: Perceived, rack_name: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """Boxes (centre, half-extents: the dish's box turned as it is seen, axis-aligned) of the
    perceived dishes in a rack, for the palm of a hand placing among them."""
    out = []
    for od, det in zip(perceived.observation.dishes, perceived.detections):
        if not od.on_counter and det.area == rack_name:
            R = G.rotation_of(od.pose_W).matrix()
            out.append((np.asarray(od.pose_W[:3], float),
                        np.abs(R) @ np.asarray(category(od.category).half_extents_m)))
    return out


def action_model(cell, action: Action, perceived: Perceived, dishwasher_q) -> motions.ArmModel:
    """The workcell's (`reach.Workcell`) model to plan `action` on: a toggle's hand may touch
    the door or rack it moves, which the checks leave out; a dish's carry keeps the arm and
    the dish clear of the other dishes on the counter (`obstacles`)."""
    if action.kind == "toggle":
        part = "door" if action.target == "door" else f"{action.target}_rack"
        return cell.bind(dishwasher_q, hand_may_touch=True, moved=part)
    return cell.bind(dishwasher_q, dishes=obstacles(perceived, int(action.target)))


def rack_target_W(rack_name: str, cand: layout.Candidate, out_m: float) -> np.ndarray:
    """The candidate's pose with the rack `out_m` out (as measured, not as commanded)."""
    pose = layout.dish_in_rack_pose_W(cand, True)
    pose[0] += layout.rack(rack_name).travel_m - out_m
    return pose


def plan_action(model: motions.ArmModel, action: Action, perceived: Perceived, q_now: np.ndarray,
                dishwasher_q: np.ndarray, t0_s: float, skip_grasps: int = 0,
                grasps: list[G.Grasp] | None = None) -> tuple[str, list[motions.Waypoint]]:
    """The primitive (its name and joint plan, retimed within the joints' speed limits:
    `motions.retime`) that carries out `action`; CannotExecute if none.
    `skip_grasps`: how many of the best grasps of this dish already missed (tried last).
    `grasps`: those the point-cloud selector found on the dish (`GraspSelectorSystem`), tried
    after the category pinches on its perceived pose."""
    name, plan, fraction = _plan_action(model, action, perceived, q_now, dishwasher_q, t0_s,
                                        skip_grasps, grasps)
    return name, motions.retime(plan, fraction)


def _plan_action(model: motions.ArmModel, action: Action, perceived: Perceived, q_now: np.ndarray,
                 dishwasher_q: np.ndarray, t0_s: float, skip_grasps: int,
                 grasps: list[G.Grasp] | None) -> tuple[str, list[motions.Waypoint], float]:
    """(name, plan, the fraction of the joints' speed limits it may be played at: a plate is
    carried slower, `primitives.CARRY_SPEED_FRACTION`)."""
    fast = motions.PLAN_SPEED_FRACTION
    door, top, bottom = (float(v) for v in dishwasher_q[:3])
    if action.kind == "toggle":
        if action.target == "door":
            if door < 0.5 * layout.DISHWASHER.door_open_rad:
                return "open door", P.open_door(model, q_now, t0_s), fast
            return "close door", P.close_door(model, q_now, t0_s, door), fast
        out = {"top": top, "bottom": bottom}[action.target]
        goal = 0.0 if out > 0.5 * layout.rack(action.target).travel_m else P.RACK_PULL_M
        verb = "push in" if goal == 0.0 else "pull out"
        return (f"{verb} the {action.target} rack", P.move_rack(model, q_now, t0_s, action.target, out, goal),
                fast)
    od = next(o for o in perceived.observation.dishes if o.ref == int(action.target))
    # The category pinches first: in physics they picked 12 of 12 dishes where the cloud's
    # antipodal grasps picked 10 (`ttp-drake bench grasps`); the cloud's follow them.
    cands = G.select_grasps(model, od.category, od.pose_W, q_now, obstacles(perceived, od.ref),
                            top_k=12) + list(grasps or [])
    k = skip_grasps % len(cands) if cands else 0
    cands = cands[k:] + cands[:k]
    if not cands:
        raise P.CannotExecute(f"no reachable, collision-free pinch of the {od.category} at "
                              f"{np.round(od.pose_W[:3], 3).tolist()}")
    if action.kind == "sink":
        return (*plan_sink(model, od.category, od.pose_W, q_now, t0_s, cands), fast)
    cand = layout.candidates(action.rack, od.category)[action.candidate]
    target = rack_target_W(action.rack, cand, {"top": top, "bottom": bottom}[action.rack])
    return (*plan_place(model, od.category, od.pose_W, target, q_now, t0_s, cands, action.rack,
                        in_rack(perceived, action.rack)),
            P.carry_speed_fraction(od.category))


def plan_place(model: motions.ArmModel, category_name: str, pose_W, target_W, q_now, t0_s: float,
               grasps: list[G.Grasp], rack_name: str,
               beside: list[tuple[np.ndarray, np.ndarray]] | None = None
               ) -> tuple[str, list[motions.Waypoint]]:
    """The first grasp and place variant (`primitives.place_variants`) with a plan that
    carries the dish from `pose_W` to the rack pose `target_W`, the palm clear of the dishes
    `beside` it (`in_rack`), else the first without that (a place the palm cannot keep clear
    of its neighbours is still tried); CannotExecute naming why each failed."""
    passes = [beside, ()] if beside else [()]
    return f"{category_name} to the {rack_name} rack", _first_plan(
        [lambda g=g, v=v, b=b: P.pick_and_place(model, q_now, t0_s, g, category_name, pose_W, target_W, v, b)
         for b in passes for g in grasps for v in P.place_variants(category_name)], len(grasps))


def plan_sink(model: motions.ArmModel, category_name: str, pose_W, q_now, t0_s: float,
              grasps: list[G.Grasp]) -> tuple[str, list[motions.Waypoint]]:
    """The first grasp with a plan that drops the dish in the sink."""
    return f"{category_name} to the sink", _first_plan(
        [lambda g=g: P.pick_and_drop_in_sink(model, q_now, t0_s, g, category_name, pose_W)
         for g in grasps], len(grasps))


def _first_plan(builds: list[Callable[[], list[motions.Waypoint]]], n_grasps: int
                ) -> list[motions.Waypoint]:
    why: list[str] = []
    for build in builds:
        try:
            return build()
        except P.CannotExecute as e:
            if str(e) not in why:
                why.append(str(e))
    raise P.CannotExecute(f"none of {n_grasps} grasps works: " + "; ".join(why))
