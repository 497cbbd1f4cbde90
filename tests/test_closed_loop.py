"""The closed loop in real physics: cameras -> perception -> planner -> grasp -> arm -> dishes
moved by the fingers."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from ttp_drake.closed_loop import MakeClosedLoopDiagram, run_episode
from ttp_drake.scenario import load_scenario
from ttp_drake.station import station_dishes
from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
from ttp_drake.task.preferences import Preference
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import record_expert


def _prompt(pref):
    demo = record_expert(random_scene(np.random.default_rng(0), 8), pref, "full", np.random.default_rng(0))
    return prompt_from_steps([s.state for s in demo.steps], demo.actions, pref)


@pytest.mark.slow
def test_the_arm_loads_a_cup_and_drops_a_glass_in_the_sink():
    """Expert decisions on what the cameras see, carried out by the arm: the door opened by its
    handle, the top rack pulled out, the cup pinched and set down at its candidate, the glass
    (in neither list) dropped in the sink, the rack pushed back in and the door lifted by its
    handle and pushed shut. Each step is checked from what is measured; a step reported done
    is one the ground truth agrees with."""
    s = load_scenario()
    s.dishes = [d for d in s.dishes if d.category in ("cup", "glass")]
    pref = Preference("cups-only", "top", ("cup",), ("big_bowl",))
    parts = MakeClosedLoopDiagram(s, ExpertPolicy(), _prompt(pref))
    sim = Simulator(parts.diagram)
    ctx = sim.get_mutable_context()
    rep = run_episode(parts, sim, max_steps=12)
    done = [st.primitive.split(" (")[0] for st in rep.steps if st.ok]
    assert done[:2] == ["open door", "pull out the top rack"], done
    assert "glass to the sink" in done
    assert "push in the top rack" in done and done[-1] == "close door"
    assert rep.complete and rep.failure is None and rep.door_closed, rep.failure
    names = {d.category: d.name for d in station_dishes(parts.station)}
    cup_steps = [st for st in rep.steps if st.primitive.startswith("cup")]
    assert cup_steps, rep.steps
    for st in cup_steps:  # a step said done is one the truth agrees with
        assert st.dish == names["cup"]
        if st.ok:
            assert st.ended_in == "top" and st.error_m < 0.06, st
        else:
            assert "the cup" in st.reason, st
    dropped = next(st for st in rep.steps if st.ok and st.primitive.startswith("glass"))
    assert dropped.ended_in == "sink" and rep.where[names["glass"]] == "sink", rep.steps
    dw = parts.diagram.GetOutputPort("dishwasher.state").Eval(ctx)
    assert dw[1] == pytest.approx(0.0, abs=0.02), "the top rack was pushed in"
    assert dw[0] == pytest.approx(0.0, abs=0.05), "the door was shut"
    # Final poses, after the push-in and the door: the cup stayed in the top rack.
    assert rep.where[names["cup"]] == "top", rep.where


@pytest.mark.slow
def test_the_arm_loads_six_dishes_into_both_racks_and_shuts_the_door():
    """The default scene's six dishes, expert decisions on what the cameras see: three into
    the top rack, three into the bottom one (plates on edge in the tines, bowls upright), both
    racks pushed back in and the door shut. Asserted on the final poses, after the pushes and
    the door."""
    s = load_scenario()
    pref = Preference("both-racks", "top", ("small_plate", "glass", "cup"),
                      ("small_bowl", "big_bowl", "big_plate"))
    parts = MakeClosedLoopDiagram(s, ExpertPolicy(), _prompt(pref))
    sim = Simulator(parts.diagram)
    rep = run_episode(parts, sim, max_steps=24)
    assert rep.complete and rep.failure is None and rep.door_closed, (rep.failure, rep.steps)
    for d in station_dishes(parts.station):
        assert rep.where[d.name] == pref.rack_of(d.category), (d.name, rep.where)
    placed = [st.error_m for st in rep.steps if st.ok and st.error_m is not None]
    assert len(placed) >= 6 and float(np.median(placed)) <= 0.02, placed


_EPISODE = """
import json, sys
import numpy as np
from pydrake.systems.analysis import Simulator
from ttp_drake.closed_loop import MakeClosedLoopDiagram, run_episode
from ttp_drake.scenario import load_scenario
from ttp_drake.station import dish_poses
from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
from ttp_drake.task.preferences import Preference
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import record_expert

s = load_scenario()
s.dishes = [d for d in s.dishes if d.category in ("cup", "glass")]
pref = Preference("cups-only", "top", ("cup",), ("big_bowl",))
demo = record_expert(random_scene(np.random.default_rng(0), 8), pref, "full", np.random.default_rng(0))
prompt = prompt_from_steps([x.state for x in demo.steps], demo.actions, pref)
parts = MakeClosedLoopDiagram(s, ExpertPolicy(), prompt)
sim = Simulator(parts.diagram)
rep = run_episode(parts, sim, max_steps=4)
poses = {n: X.translation().tolist() for n, X in dish_poses(parts.station, sim.get_context()).items()}
json.dump({"poses": poses, "steps": [st.primitive for st in rep.steps]}, sys.stdout)
"""


@pytest.mark.slow
def test_the_same_episode_ends_the_same_in_two_processes():
    """Scenario, prompt and seed fixed: two separate processes end with the same dish poses
    (within 1 mm) after the same steps (perception, IK, collision checks and physics are all
    repeatable)."""
    import json
    import subprocess
    import sys

    runs = [subprocess.Popen([sys.executable, "-c", _EPISODE], stdout=subprocess.PIPE, text=True)
            for _ in range(2)]
    outs = [json.loads(r.communicate(timeout=900)[0]) for r in runs]
    assert all(r.returncode == 0 for r in runs)
    a, b = outs
    assert a["steps"] == b["steps"] and len(a["steps"]) == 4, (a["steps"], b["steps"])
    for name, p in a["poses"].items():
        assert np.linalg.norm(np.subtract(p, b["poses"][name])) < 1e-3, name


def test_a_dish_pushed_a_little_by_each_missed_pinch_is_still_the_same_dish():
    """The failed tries of a dish are counted across decisions although perception renumbers
    the dishes and each missed pinch pushes it a centimetre: the bound on retries holds."""
    from ttp_drake.closed_loop import Tries
    from ttp_drake.perception.observation import Perceived
    from ttp_drake.task.state import Action
    from ttp_drake.task.tokens import Observation, ObservedDish

    tries = Tries()
    for i in range(5):
        glass = ObservedDish(7 - i, "glass", np.array([0.30 + 0.012 * i, -0.80, 0.52, 1, 0, 0, 0]), True)
        cup = ObservedDish(i, "cup", np.array([0.30 + 0.012 * i, -0.84, 0.50, 1, 0, 0, 0]), True)
        seen = Perceived(Observation([cup, glass], True, {"top": True, "bottom": False}), [])
        k = tries.key(seen, Action("place", glass.ref, "top", 0))
        tries[k] = tries.get(k, 0) + 1
    assert list(tries.values()) == [5]
    # Another glass farther away is another dish; the door is its own entry.
    other = ObservedDish(9, "glass", np.array([0.60, -1.0, 0.52, 1, 0, 0, 0]), True)
    seen = Perceived(Observation([other], True, {"top": True, "bottom": False}), [])
    assert tries.get(tries.key(seen, Action("place", 9, "top", 0)), 0) == 0
    assert tries.key(seen, Action("toggle", "door")) == ("toggle", "door")


def _seen_in_bottom_rack(*trays_at):
    from ttp_drake.perception import observation as O
    from ttp_drake.perception.objects import Detection
    from ttp_drake.task import layout
    dets = []
    for c in trays_at:
        pose = layout.dish_in_rack_pose_W(layout.candidates("bottom", "tray")[c], True)
        dets.append(Detection("tray", pose, "bottom", 200, np.zeros(3), np.zeros(3), pose[:3]))
    return O.observation_from_detections(dets, O.DishwasherState(True, {"top": False, "bottom": True}))


def test_a_placement_is_checked_on_the_dish_seen_new_in_the_rack_or_else_on_the_fingers():
    from ttp_drake.step_checks import placement_check
    from ttp_drake.task.state import Action
    before = _seen_in_bottom_rack(6)
    a = Action("place", 1, "bottom", 7)
    # seen at its place: passes
    assert placement_check(before, _seen_in_bottom_rack(6, 7), "tray", a, 0.004) == ("", "")
    # seen in the rack, far from its place: fails with the distance
    why, _ = placement_check(before, _seen_in_bottom_rack(6, 2), "tray", a, 0.004)
    assert why == "the tray is seen in the bottom rack 18 cm from its place"
    # the neighbour seen near the place before does not pass for the new dish; not seen at
    # all, it was placed if the fingers held it until they opened
    why, note = placement_check(before, _seen_in_bottom_rack(6), "tray", a, 0.004)
    assert why == "" and "hidden from the cameras" in note
    why, _ = placement_check(before, _seen_in_bottom_rack(6), "tray", a, 0.0003)
    assert "was not in the hand when it opened (0.3 mm between the fingers)" in why
    # held until released, but the cameras see through where it would stand: it is not there
    why, _ = placement_check(before, _seen_in_bottom_rack(6), "tray", a, 0.004, empty=0.9)
    assert why == ("the tray is not at its place in the bottom rack: the cameras see through 90% of "
                   "where it would stand")
    why, note = placement_check(before, _seen_in_bottom_rack(6), "tray", a, 0.004, empty=0.1)
    assert why == "" and "10% of where it stands seen through" in note


def test_dishes_the_cameras_cannot_tell_apart_on_the_counter_keep_the_episode_from_complete():
    from ttp_drake.perception.objects import DetectionResult
    from ttp_drake.perception.segmentation import TOO_FEW_POINTS, TOO_LARGE, Rejected
    from ttp_drake.step_checks import lumps_on_counter
    result = DetectionResult(rejected=[
        Rejected("counter", 2642, 0.351, TOO_LARGE, "too large (0.351 m > 0.34 m)"),
        Rejected("counter", 6, 0.021, TOO_FEW_POINTS, "too few points (6 < 60)"),
        Rejected("bottom", 900, 0.36, TOO_LARGE, "too large (0.360 m > 0.34 m)")])
    assert [r.points for r in lumps_on_counter(result)] == [2642]
    assert lumps_on_counter(DetectionResult()) == []


def test_the_benchmark_counts_dishes_of_one_category_as_interchangeable():
    from ttp_drake.bench.episode import dishes_right

    cats = ["small_bowl", "cup", "small_bowl"]
    # one small bowl to the rack, the other to the sink: right either way round
    assert dishes_right(cats, ["top", "top", "sink"], ["sink", "top", "top"]) == 3
    # both in the rack is one wrong, and a cup on the floor another
    assert dishes_right(cats, ["top", "top", "sink"], ["top", "floor", "top"]) == 1


def test_the_benchmark_prompt_shows_every_category_of_its_scene():
    import numpy as np

    from ttp_drake.bench.episode import prompt_session, scene_case, scene_pref
    from ttp_drake.task.scenes import random_scene

    for index in range(6):
        _, prompt, expected, _, categories = scene_case(3, index, 10)
        pref, scene_seed = scene_pref(3, index)
        spawned = sorted(random_scene(np.random.default_rng(scene_seed), 10).dishes, key=lambda d: d.id)
        assert categories == [d.category for d in spawned] and len(expected) == 10
        session = prompt_session(pref, index, 3, set(categories))
        assert set(categories) <= {d.category for d in session.initial_state.dishes}
        assert len(prompt.steps) == len(session.steps)


@pytest.mark.slow
def test_a_door_left_ajar_by_its_closing_is_pushed_shut_from_where_it_stands():
    """A closing that left the door 20 degrees open (seen in the 10-dish episode benchmark:
    16 degrees, read as shut by the planner) is finished by pushing the door on from there."""
    from ttp_drake.closed_loop import finish_toggle
    from ttp_drake.scenario import DishwasherInit
    from ttp_drake.step_checks import DOOR_TOLERANCE_RAD

    s = load_scenario()
    s.dishes = []
    s.dishwasher = DishwasherInit(door_rad=np.radians(20.0))
    pref = Preference("cups-only", "top", ("cup",), ("big_bowl",))
    parts = MakeClosedLoopDiagram(s, ExpertPolicy(), _prompt(pref))
    sim = Simulator(parts.diagram)
    sim.AdvanceTo(0.5)
    dw = parts.diagram.GetOutputPort("dishwasher.state")
    ajar = float(dw.Eval(sim.get_context())[0])
    assert ajar > DOOR_TOLERANCE_RAD, "the door stands ajar where it was set"
    name = finish_toggle(parts, sim, parts.workcell, "door", True, "close door", settle_s=0.5)
    assert name == "close door (2 pushes)", name
    assert float(dw.Eval(sim.get_context())[0]) <= DOOR_TOLERANCE_RAD


def test_a_dish_seen_fallen_over_at_its_place_fails_its_placement():
    """A cluster of the tray's colour too wide for a tray on edge, seen new near its place
    (a tray that caught the rack's handle bar and lay across the rack), fails the placement
    although the fingers held it until they opened, and is remembered at its candidate; one
    seen there before does not."""
    from ttp_drake.perception import observation as O
    from ttp_drake.perception.objects import UNKNOWN_CATEGORY, Detection
    from ttp_drake.step_checks import placement_check, seen_fallen_at_place
    from ttp_drake.task import layout
    from ttp_drake.task.state import Action

    a = Action("place", 1, "bottom", 7)
    goal = layout.dish_in_rack_pose_W(layout.candidates("bottom", "tray")[7], True)
    lying = Detection(UNKNOWN_CATEGORY, goal, "bottom", 300, np.zeros(3), np.array([0.27, 0.19, 0.12]),
                      goal[:3] + [0.04, 0.03, -0.05], "colour says tray but ...", colour_says="tray")
    state = O.DishwasherState(True, {"top": False, "bottom": True})
    before = _seen_in_bottom_rack(6)
    after = O.observation_from_detections(before.detections + [lying], state)
    why, _ = placement_check(before, after, "tray", a, 0.004)
    assert why == ("the tray is seen at its place in the bottom rack but not standing as it should: "
                   "27 x 19 cm across, 12 cm high")
    # It is in the rack and takes its candidate: remembered there, the planner sends no dish onto it.
    assert seen_fallen_at_place(before, after, "tray", a) is lying
    def trays_at(p):
        return sorted(d.candidate for d in O.state_from_observation(p).dishes if d.category == "tray")

    assert trays_at(after) == [6]
    placed = [O.PlacedDish("tray", "bottom", 6), O.PlacedDish("tray", "bottom", 7)]
    assert trays_at(O.with_remembered(after, placed)) == [6, 7]
    # Seen there before this placement (another dish's fall): the fingers' check decides.
    why, note = placement_check(after, after, "tray", a, 0.004)
    assert why == "" and "hidden from the cameras" in note
    # Of another colour: not this dish.
    other = O.observation_from_detections(
        before.detections + [Detection(UNKNOWN_CATEGORY, goal, "bottom", 300, np.zeros(3), np.zeros(3),
                                       goal[:3], "", colour_says="big_plate")], state)
    assert placement_check(before, other, "tray", a, 0.004)[0] == ""
