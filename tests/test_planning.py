"""The perception-to-decision diagram: station cameras -> perception -> TtpPlanner."""

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from ttp_drake.planning import MakePlanningDiagram
from ttp_drake.scenario import DishwasherInit, load_scenario
from ttp_drake.task import layout
from ttp_drake.task import preferences as P
from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import record_expert

PREF = P.make("top", ["small_bowl", "glass", "cup"], ["big_bowl", "tray", "big_plate", "small_plate"])


class CountingExpert(ExpertPolicy):
    calls = 0

    def act(self, prompts, histories):
        self.calls += 1
        return super().act(prompts, histories)


def _prompt():
    rng = np.random.default_rng(0)
    s = record_expert(random_scene(rng, 10), PREF, "full", rng)
    return prompt_from_steps([st.state for st in s.steps], s.actions, PREF)


def _run(scenario, policy):
    parts = MakePlanningDiagram(scenario, policy, _prompt())
    sim = Simulator(parts.diagram)
    ctx = sim.get_mutable_context()
    d = parts.diagram
    d.GetInputPort("timestep").FixValue(ctx, [0])
    d.GetInputPort("panda.position").FixValue(ctx, scenario.panda.q0)
    d.GetInputPort("hand.position").FixValue(ctx, [0.08])
    sim.AdvanceTo(0.3)
    return d, ctx


def _top_rack_out():
    return dataclasses.replace(
        load_scenario(),
        dishwasher=DishwasherInit(door_rad=layout.DISHWASHER.door_open_rad,
                                  top_rack_m=layout.rack("top").travel_m))


@pytest.mark.slow
def test_closed_dishwasher_first_opens_the_door():
    policy = CountingExpert()
    d, ctx = _run(load_scenario(), policy)
    obs = d.GetOutputPort("observation").Eval(ctx)
    assert sorted(o.category for o in obs.observation.dishes) == sorted(
        s.category for s in load_scenario().dishes)
    decision = d.GetOutputPort("decision").Eval(ctx)
    assert (decision.action.kind, decision.action.target) == ("toggle", "door")
    d.GetOutputPort("decision").Eval(ctx)
    assert policy.calls == 1, "the decision is cached, not recomputed per evaluation"


@pytest.mark.slow
def test_open_rack_gets_the_preferred_category_from_what_the_cameras_saw():
    d, ctx = _run(_top_rack_out(), ExpertPolicy())
    decision = d.GetOutputPort("decision").Eval(ctx)
    obs = d.GetOutputPort("observation").Eval(ctx)
    assert obs.observation.door_open and obs.observation.rack_out == {"top": True, "bottom": False}
    assert decision.action.kind == "place" and decision.action.rack == "top"
    chosen = next(o for o in obs.observation.dishes if o.ref == decision.action.target)
    assert chosen.category == "small_bowl"  # first of the top rack's order present on the counter
    assert decision.place_probs[decision.place_index] == 1.0


@pytest.mark.slow
def test_demo_command_with_the_expert(tmp_path):
    r = subprocess.run([sys.executable, "-m", "ttp_drake.cli", "demo", "--policy", "expert",
                        "--max-steps", "2", "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "perceived 6 of 6 dishes" in r.stdout and "carrying the plan out with the arm" in r.stdout
    report = json.loads((tmp_path / "report.json").read_text())
    steps = report["execution"]["steps"]
    assert [s["primitive"].split(" (")[0] for s in steps] == ["open door", "pull out the top rack"]
    assert all(s["ok"] for s in steps) and report["execution"]["failure"] == "out of steps (2)"
    assert report["first_decision"] == "toggle door" and report["failure"] is None
    assert report["packing_efficiency"] == 1.0
    assert all(row["category"] == row["true_category"] for row in report["perceived"])
    assert max(row["position_error_m"] for row in report["perceived"]) < 0.01


@pytest.mark.slow
def test_the_planner_does_not_push_back_a_rack_it_just_pulled_out():
    from ttp_drake.learning.evaluate import LearnedPolicy
    from ttp_drake.perception.observation import state_from_observation
    from ttp_drake.resources import TTP_CHECKPOINT

    d, ctx = _run(_top_rack_out(), LearnedPolicy.load(TTP_CHECKPOINT))
    free = d.GetOutputPort("decision").Eval(ctx)
    top = free.pick.refs.index("top")
    before = state_from_observation(d.GetOutputPort("observation").Eval(ctx)).copy()
    before.rack_out["top"] = False  # the scene the rack was pulled out in
    d.GetInputPort("state_before_last").FixValue(ctx, before)
    kept = d.GetOutputPort("decision").Eval(ctx)
    assert free.pick_probs[top] > 0 and kept.pick_probs[top] == 0.0
