"""Closed-loop evaluation: the same code path for TTP, GNN-IL, expert and random."""

import json

import numpy as np
import pytest
from learning_fixtures import make_data, tiny_config

from ttp_drake import cli
from ttp_drake.learning import evaluate as E
from ttp_drake.learning.train import Trainer
from ttp_drake.task import preferences
from ttp_drake.task.demonstrations import PROMPT_DISHES
from ttp_drake.task.policy import Decision, ExpertPolicy, RandomFeasiblePolicy
from ttp_drake.task.state import Action
from ttp_drake.task.tokens import observe, pick_tokens


@pytest.fixture(scope="module")
def cases():
    return E.make_cases(list(preferences.unseen_test()[:2]), 2, "unseen_preferences", 0)


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory):
    root = tmp_path_factory.mktemp("ev")
    data = make_data(root / "data", 2, 3)
    Trainer(data, root / "ck", tiny_config(max_updates=10, val_every=5), progress=False).run()
    return root / "ck"


def test_prompt_scene_shows_every_category(cases):
    for c in cases:
        dishes = [s for s in c.prompt.steps if not isinstance(s.pick.refs[s.pick_index], str)]
        assert len(dishes) == PROMPT_DISHES
        shapes = {tuple(np.round(s.pick.extents[s.pick_index], 4)) for s in dishes}
        assert len(shapes) == 7


def test_expert_policy_scores_one_random_scores_less(cases):
    ex = E.evaluate_policy(ExpertPolicy(), cases, "unseen_preferences")
    for k in ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency", "category_accuracy"):
        assert ex[k] == 1.0
    assert ex["failure_rate"] == 0.0
    rnd = E.evaluate_policy(RandomFeasiblePolicy(0), cases, "unseen_preferences")
    assert rnd["inverse_edit_distance"] < 0.8 and rnd["temporal_efficiency"] < 0.8
    assert rnd["invalid_rate"] == 0.0  # random-feasible never chooses an infeasible action


class AlwaysTopRack:
    """Pulls the top rack with the door closed: an invalid action on the first step."""

    name = "bad"

    def act(self, prompts, histories):
        out = []
        for h in histories:
            t = pick_tokens(observe(h.state), h.timestep)
            i = t.refs.index("top")
            out.append(Decision(Action("toggle", "top"), t, i, np.eye(len(t))[i]))
        return out


def test_invalid_action_is_a_reported_failure_not_fixed(cases):
    r = E.evaluate_policy(AlwaysTopRack(), cases, "unseen_preferences")
    assert r["invalid_rate"] == 1.0 and r["failure_rate"] == 1.0
    assert all("invalid action" in row["failure"] for row in r["episodes_detail"])
    assert all(row["policy_actions"] == 0 for row in r["episodes_detail"])


def test_dynamic_cases_give_expert_and_policy_the_same_appearances():
    cs = E.make_cases([preferences.unseen_test()[0]], 1, "dynamic", 1)
    ex = E.evaluate_policy(ExpertPolicy(), cs, "dynamic")
    assert ex["packing_efficiency"] == 1.0 and ex["inverse_edit_distance"] == 1.0


def test_learned_policy_returns_probabilities(ckpt, cases):
    pol = E.LearnedPolicy.load(ckpt)
    from ttp_drake.task.policy import History

    ds = pol.act([c.prompt for c in cases], [History(c.situation) for c in cases])
    for d in ds:
        assert d.pick_probs.sum() == pytest.approx(1.0, abs=1e-5)
        assert d.pick_probs[d.pick_index] == d.pick_probs.max()
        assert d.pick.pickable[d.pick_probs > 0].all()


def test_learned_policy_never_toggles_straight_back_to_the_scene_before(ckpt, cases):
    from ttp_drake.task.policy import History, returning_toggles

    s0 = cases[0].situation.copy()
    s0.apply(Action("toggle", "door"))
    s1 = s0.copy()
    s1.apply(Action("toggle", "bottom"))
    assert returning_toggles(History(s1, 2, before_last=s0)) == {"bottom"}
    assert returning_toggles(History(s1, 2)) == set()
    appeared = s0.copy()  # a dish came into view after the rack was pulled out: not a return
    appeared.dishes[0].visible = False
    assert returning_toggles(History(s1, 2, before_last=appeared)) == set()
    loaded = s1.copy()  # a dish set in the rack, the rack pushed in: the cameras lose the dish
    loaded.apply(next(a for a in loaded.feasible_actions() if a.kind == "place" and a.rack == "bottom"))
    pushed = loaded.copy()
    pushed.apply(Action("toggle", "bottom"))
    assert returning_toggles(History(pushed, 4, before_last=loaded)) == {"bottom"}
    pushed.dishes[[d.location for d in pushed.dishes].index("bottom")].visible = False  # as perceived
    assert returning_toggles(History(pushed, 4, before_last=loaded)) == {"bottom"}
    pol = E.LearnedPolicy.load(ckpt)
    (free,) = pol.act([cases[0].prompt], [History(s1, 2)])
    (kept,) = pol.act([cases[0].prompt], [History(s1, 2, before_last=s0)])
    b = kept.pick.refs.index("bottom")
    assert free.pick_probs[b] > 0 and kept.pick_probs[b] == 0.0
    assert kept.pick_probs.sum() == pytest.approx(1.0, abs=1e-5)


def test_evaluate_command_writes_the_report(ckpt, tmp_path):
    out = tmp_path / "r.json"
    rc = cli.main(["evaluate", "--checkpoint", str(ckpt), "--setting", "more_objects", "--num-preferences",
                   "2", "--episodes", "1", "--baselines", "--json", str(out), "--no-progress",
                   "--update-card",
                   "--gnn-checkpoint", str(tmp_path / "no-gnn"),
                   "--gnn-rl-checkpoint", str(tmp_path / "no-gnn-rl")])
    assert rc == 0
    rep = json.loads(out.read_text())
    for k in ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency", "category_accuracy"):
        assert 0.0 <= rep[k] <= 1.0
    assert set(rep["policies"]) == {"ttp", "expert", "random"}
    assert rep["policies"]["expert"]["packing_efficiency"] == 1.0
    assert rep["policies"]["expert"]["consistent_inverse_edit_distance"] == 1.0
    # next to the paper's number, never instead of it; never below it (the expert's own prompts)
    assert rep["consistent_inverse_edit_distance"] >= rep["inverse_edit_distance"]
    assert len(rep["per_preference"]) == 2 and rep["preferences_trained_on"] == 0
    card = json.loads((ckpt / "card.json").read_text())
    assert "more_objects" in card["evaluations"]
    md = (ckpt / "card.md").read_text()
    assert "more_objects" in md and "| inverse_edit_distance | consistent_inverse_edit_distance |" in md


def test_evaluate_any_preference_file(ckpt, tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("name: mine\nfirst_rack: top\ntop: [cup]\nbottom: [tray, big_plate]\n")
    rep = E.evaluate(ckpt, "unseen_preferences", str(f), episodes=1, progress=False)
    assert rep["num_preferences"] == 1 and rep["per_preference"][0]["preference"] == "top-Tc-BtP"


def test_bad_checkpoint_is_a_user_error(tmp_path, capsys):
    assert cli.main(["evaluate", "--checkpoint", str(tmp_path), "--setting", "seen"]) == 2
    assert "not a checkpoint" in capsys.readouterr().err


def test_bench_policy_reports_a_30_step_prompt(ckpt, tmp_path):
    out = tmp_path / "p.json"
    argv = ["bench", "policy", "--checkpoint", str(ckpt), "--decisions", "5", "--json", str(out)]
    assert cli.main(argv) == 0
    rep = json.loads(out.read_text())
    assert rep["prompt_steps"] == 30 and rep["threads"] == 1 and rep["decisions_timed"] == 5
    assert rep["ms_per_decision"] > 0


def test_bench_training_runs_the_recipe_with_closed_loop_checks(tmp_path):
    from learning_fixtures import tiny_config

    from ttp_drake.learning import config as C

    prefs = tmp_path / "p.yaml"
    prefs.write_text(preferences.dump(list(preferences.training(2))))
    cfg = tmp_path / "c.yaml"
    cfg.write_text(C.to_yaml(tiny_config(max_updates=6, val_every=3)))
    out = tmp_path / "t.json"
    assert cli.main(["bench", "training", "--preferences", str(prefs), "--config", str(cfg),
                     "--sessions-per-preference", "3", "--dynamic-sessions-per-preference", "0",
                     "--eval-preferences", "1", "--eval-episodes", "1",
                     "--workers", "1", "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    assert rep["updates"] <= 6 and rep["sessions"] == 6 and len(rep["checks"]) >= 1
    assert rep["targets_met"] == (rep["updates_to_targets"] > 0)
