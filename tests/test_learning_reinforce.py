"""GNN-RL: the paper's reward on hand-worked states, the estimator's arithmetic, a real (small)
REINFORCE run that beats the random-feasible policy, resume, and the evaluation path."""

import json
import sys

import numpy as np
import pytest
import torch
from learning_fixtures import tiny_checkpoint

from ttp_drake import cli
from ttp_drake.errors import UserError
from ttp_drake.learning import config as C
from ttp_drake.learning import evaluate as E
from ttp_drake.learning import reinforce as R
from ttp_drake.task import preferences
from ttp_drake.task.policy import ExpertPolicy, RandomFeasiblePolicy
from ttp_drake.task.state import Action, Dish, State

PREF = preferences.make("top", ["cup", "glass"], ["big_plate", "tray"])  # small_bowl: neither list


def _state(*cats: str, door=True, top=True, bottom=False) -> State:
    return State([Dish(i, c) for i, c in enumerate(cats)], door, {"top": top, "bottom": bottom})


def _place(s: State, dish: int, rack: str) -> Action:
    return Action("place", dish, rack, s.remaining_candidates(rack, s.dish(dish).category)[0].index)


# ------------------------------------------------------------------------------ reward
def test_reward_pays_the_next_category_on_its_rack_only():
    s = _state("glass", "cup", "big_plate", "small_bowl", bottom=True)
    assert R.next_categories(s, PREF) == {"cup"}
    assert R.step_reward(s, _place(s, 1, "top"), PREF) == 1.0  # cup first, top rack
    assert R.step_reward(s, _place(s, 1, "bottom"), PREF) == 0.0  # right category, wrong rack
    assert R.step_reward(s, Action("sink", 1), PREF) == 0.0  # the top rack has room
    assert R.step_reward(s, _place(s, 0, "top"), PREF) == 0.0  # glass before cup: out of order
    assert R.step_reward(s, _place(s, 2, "bottom"), PREF) == 0.0  # bottom before top is done
    for part in ("door", "top", "bottom"):
        assert R.step_reward(s, Action("toggle", part), PREF) == 0.0


def test_reward_follows_the_order_as_dishes_leave_the_counter():
    s = _state("glass", "cup", "big_plate", "small_bowl", "tray", bottom=True)
    for dish, rack in [(1, "top"), (0, "top"), (2, "bottom"), (4, "bottom")]:  # cup, glass, plate, tray
        if dish == 2:
            assert R.step_reward(s, _place(s, 4, "bottom"), PREF) == 0.0  # tray before big plate
        a = _place(s, dish, rack)
        assert R.step_reward(s, a, PREF) == 1.0, (dish, rack)
        s.apply(a)
    assert R.next_categories(s, PREF) == {"small_bowl"}  # in neither list: the sink is preferred
    assert R.preferred_destination(s, PREF, "small_bowl") == "sink"
    assert R.step_reward(s, _place(s, 3, "top"), PREF) == 0.0
    assert R.step_reward(s, Action("sink", 3), PREF) == 1.0


def test_bottom_first_preference_and_hidden_dishes():
    bottom_first = preferences.make("bottom", PREF.top, PREF.bottom)
    s = _state("cup", "tray", bottom=True)
    assert R.next_categories(s, bottom_first) == {"tray"}
    assert R.step_reward(s, _place(s, 1, "bottom"), bottom_first) == 1.0
    assert R.step_reward(s, _place(s, 0, "top"), bottom_first) == 0.0
    s.dish(1).visible = False  # the dynamic setting: a dish not seen yet is not waiting
    assert R.next_categories(s, bottom_first) == {"cup"}


def test_full_rack_makes_the_sink_preferred():
    s = _state(*["cup"] * 12)
    placed = 0
    while s.remaining_candidates("top", "cup"):
        s.apply(_place(s, placed, "top"))
        placed += 1
    assert 1 <= placed <= 8 and s.counter_dishes()
    cup = s.counter_dishes()[0].id
    assert R.preferred_destination(s, PREF, "cup") == "sink"
    assert R.step_reward(s, Action("sink", cup), PREF) == 1.0


def test_expert_earns_one_per_dish_and_the_bonus():
    rng = np.random.default_rng(3)
    cfg = C.ReinforceConfig(min_dishes=6, max_dishes=14, dynamic_fraction=0.5)
    specs = R.draw_specs(rng, list(preferences.training(7)), 6, 1, cfg)
    assert {s.setting for s in specs} == {"full", "dynamic"}
    for e in R.play(ExpertPolicy(), specs, done_bonus=0.5):
        assert e.paper_reward == e.num_dishes and e.done and not e.invalid
        assert e.rewards.sum() == pytest.approx(e.num_dishes + 0.5)
        assert e.rewards[-1] == 0.5  # closing the door: only the bonus
    rnd = R.summarize(R.play(RandomFeasiblePolicy(0), specs, done_bonus=0.5))
    assert rnd["reward_fraction"] < 0.5 and rnd["invalid_rate"] == 0.0


# ------------------------------------------------------------------------------ estimator
def test_discounted_returns():
    assert R.discounted_returns([1.0, 0.0, 1.0], 0.5) == pytest.approx([1.25, 0.5, 1.0])
    assert R.discounted_returns([], 0.9).shape == (0,)


def test_group_advantages_leave_one_out_per_step():
    rets = [np.array([2.0, 1.0]), np.array([0.0]), np.array([1.0, 1.0, 1.0]), np.array([1.0])]
    raw = np.array([2.0, 1.0, -2.0, 0.0, 1.0, 1.0, 0.0])  # G_t minus the other's G_t (0 after its end)
    adv = R.group_advantages(rets, 2)
    assert np.concatenate(adv) == pytest.approx(raw / raw.std())
    whole = R.group_advantages([np.array([3.0]), np.array([1.0])], 1)  # baseline: the other episode
    assert np.concatenate(whole) == pytest.approx([1.0, -1.0])
    with pytest.raises(ValueError):
        R.group_advantages(rets, 3)


# ------------------------------------------------------------------------------ training
def _rl_config(**r) -> C.RLConfig:
    base = dict(episodes_per_update=8, group_size=4, min_dishes=3, max_dishes=3, max_updates=4,
                val_every=2, val_episodes=4, lr=1e-3, entropy_coef=0.01)
    base.update(r)
    return C.RLConfig(C.ModelConfig(kind="gnn", gnn_hidden=32), C.ReinforceConfig(**base))


def _write_config(path, cfg: C.RLConfig):
    path.write_text(C.to_yaml(cfg))
    return str(path)


@pytest.fixture(scope="module")
def one_pref(tmp_path_factory):
    f = tmp_path_factory.mktemp("rlp") / "p.yaml"
    f.write_text(preferences.dump([preferences.training(1)[0]]))
    return str(f)


@pytest.fixture(scope="module")
def rl_ckpt(tmp_path_factory, one_pref):
    out = tmp_path_factory.mktemp("rl") / "gnn_rl"
    cfg = _write_config(out.parent / "c.yaml", _rl_config())
    argv = ["train", "--algorithm", "reinforce", "--out", str(out), "--config", cfg,
            "--preferences", one_pref, "--no-progress"]
    with pytest.MonkeyPatch.context() as m:  # the card records the command as typed
        m.setattr(sys, "argv", ["ttp-drake", *argv])
        assert cli.main(argv) == 0
    return out


def test_checkpoint_contract_and_card(rl_ckpt, one_pref):
    for f in ("model.safetensors", "config.yaml", "card.md", "card.json", "trainer_state.pt",
              "history.csv", "curves.png"):
        assert (rl_ckpt / f).is_file(), f
    card = json.loads((rl_ckpt / "card.json").read_text())
    assert card["training"]["algorithm"] == "reinforce" and card["training"]["updates"] == 4
    assert card["data"]["train_preferences"] == [preferences.training(1)[0].canonical_name]
    assert card["data"]["preference_vocabulary"] == card["data"]["train_preferences"]
    assert card["data"]["episodes"] == 32
    assert card["commands"] == [f"ttp-drake train --algorithm reinforce --out {rl_ckpt} --config "
                                f"{rl_ckpt.parent / 'c.yaml'} --preferences {one_pref} --no-progress"]
    assert "reward" in card and "x (the fraction of the dishes rewarded)" in card["reward"]["shaping"]
    md = (rl_ckpt / "card.md").read_text()
    assert "REINFORCE" in md and "random-feasible" in md
    hist = (rl_ckpt / "history.csv").read_text().splitlines()
    assert len(hist) == 3 and hist[0] == ",".join(R.HISTORY_FIELDS)
    assert C.load_model_config(rl_ckpt / "config.yaml").kind == "gnn"
    pol = E.LearnedPolicy.load(rl_ckpt)
    assert pol.name == "gnn_rl" and list(pol.vocab) == card["data"]["train_preferences"]


def test_resumed_run_matches_an_uninterrupted_one(tmp_path, one_pref):
    prefs = R.training_preferences(one_pref)
    R.ReinforceTrainer(tmp_path / "full", _rl_config(max_updates=4), prefs, progress=False).run()
    R.ReinforceTrainer(tmp_path / "part", _rl_config(max_updates=2), prefs, progress=False).run()
    R.ReinforceTrainer(tmp_path / "part", _rl_config(max_updates=4), prefs, resume=True, progress=False).run()
    a = torch.load(tmp_path / "full" / "trainer_state.pt", weights_only=True)
    b = torch.load(tmp_path / "part" / "trainer_state.pt", weights_only=True)
    assert a["update"] == b["update"] == 4 and a["episodes"] == b["episodes"] == 32
    for k in a["model"]:
        assert torch.allclose(a["model"][k], b["model"][k], atol=1e-6), k
    assert [r["val_return"] for r in a["history"]] == pytest.approx([r["val_return"] for r in b["history"]])
    with pytest.raises(UserError, match="--resume"):
        R.ReinforceTrainer(tmp_path / "full", _rl_config(), prefs, progress=False).run()
    other = list(preferences.training(2))
    with pytest.raises(UserError, match="--preferences"):
        R.ReinforceTrainer(tmp_path / "full", _rl_config(), other, resume=True, progress=False,
                           preferences_given=True).run()


@pytest.mark.slow
def test_reinforce_beats_the_random_feasible_policy(tmp_path, one_pref):
    cfg = C.RLConfig(C.ModelConfig(kind="gnn", gnn_hidden=64),
                     C.ReinforceConfig(episodes_per_update=16, group_size=4, min_dishes=3, max_dishes=4,
                                       max_updates=120, val_every=40, val_episodes=16, lr=1e-3,
                                       entropy_coef=0.01, done_bonus=0.0))
    res = R.ReinforceTrainer(tmp_path / "ck", cfg, R.training_preferences(one_pref), progress=False).run()
    rnd = res["random_val"]["val_reward_fraction"]
    best = res["best_val"]["val_reward_fraction"]
    print(f"greedy validation reward per dish {best:.3f}, random-feasible {rnd:.3f}")
    assert rnd < 0.15
    assert best >= rnd + 0.25, (best, rnd)


# ------------------------------------------------------------------------------ commands
def test_command_errors_name_the_flag(tmp_path, capsys, one_pref):
    assert cli.main(["train", "--algorithm", "reinforce", "--data", str(tmp_path), "--out",
                     str(tmp_path / "o")]) == 2
    assert "--data" in capsys.readouterr().err
    assert cli.main(["train", "--out", str(tmp_path / "o")]) == 2
    assert "--data: required" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("train: {lr: 0.1}\n")
    assert cli.main(["train", "--algorithm", "reinforce", "--out", str(tmp_path / "o"), "--config",
                     str(bad), "--preferences", one_pref]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "train" in err and "unknown section" in err
    bad.write_text("reinforce: {episodes_per_update: 10, group_size: 4}\n")
    with pytest.raises(UserError, match="reinforce.group_size"):
        C.load_rl(bad)


@pytest.fixture(scope="module")
def ttp_ckpt(tmp_path_factory):
    return tiny_checkpoint(tmp_path_factory.mktemp("ttp"), num_prefs=1, updates=4)


def test_evaluate_baselines_include_gnn_rl(ttp_ckpt, rl_ckpt, tmp_path):
    out = tmp_path / "r.json"
    argv = ["evaluate", "--checkpoint", str(ttp_ckpt), "--setting", "unseen_preferences",
            "--num-preferences", "1", "--episodes", "1", "--baselines", "--json", str(out), "--no-progress",
            "--gnn-checkpoint", str(tmp_path / "none"), "--gnn-rl-checkpoint", str(rl_ckpt)]
    assert cli.main(argv) == 0
    rep = json.loads(out.read_text())
    assert set(rep["policies"]) == {"ttp", "expert", "random", "gnn_rl"}
    g = rep["policies"]["gnn_rl"]
    assert g["episodes"] == 1 and 0.0 <= g["packing_efficiency"] <= 1.0
    with pytest.raises(UserError, match="a second gnn_rl"):
        E.evaluate(ttp_ckpt, "unseen_preferences", num_preferences=1, episodes=1, baselines=True,
                   gnn_checkpoint=rl_ckpt, gnn_rl_checkpoint=rl_ckpt, progress=False)
