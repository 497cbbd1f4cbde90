import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ttp_drake.task import preferences as P
from ttp_drake.task.metrics import (
    Trace,
    category_accuracy,
    episode_metrics,
    inverse_edit_distance,
    levenshtein,
    packing_efficiency,
    temporal_efficiency,
)
from ttp_drake.task.policy import ExpertPolicy, Prompt, RandomFeasiblePolicy
from ttp_drake.task.rollout import rollout_batch
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.state import Dish, State

PREF = P.make("top", ["cup", "glass"], ["big_plate", "tray", "big_bowl", "small_bowl", "small_plate"])


def _final(top, bottom):
    dishes = [Dish(i, c, "top", candidate=0) for i, c in enumerate(top)]
    dishes += [Dish(100 + i, c, "bottom", candidate=0) for i, c in enumerate(bottom)]
    return State(dishes=dishes)


def test_packing_efficiency_hand_worked():
    expert = _final(["cup", "cup", "glass", "glass"], ["tray", "big_plate"])
    # top: 3 of 4 (the big_bowl on top does not count); bottom: 1 of 2 -> (0.75 + 0.5) / 2
    policy = _final(["cup", "glass", "glass", "big_bowl"], ["tray", "cup"])
    assert packing_efficiency(PREF, expert, policy) == pytest.approx(0.625)
    assert packing_efficiency(PREF, expert, expert) == 1.0


def test_edit_distance_hand_worked():
    assert levenshtein("kitten", "sitting") == 3
    e = ["door", "top_rack", "cup", "glass", "top_rack", "door"]
    p = ["door", "top_rack", "glass", "cup", "top_rack", "door"]
    assert inverse_edit_distance(e, p) == pytest.approx(1 - 2 / 6)
    assert inverse_edit_distance([], []) == 1.0
    assert inverse_edit_distance(["cup"], []) == 0.0


def test_temporal_efficiency_hand_worked():
    assert temporal_efficiency(0.8, 10, 20) == pytest.approx(0.4)
    assert temporal_efficiency(0.8, 10, 5) == pytest.approx(0.8)  # never above PE


def test_category_accuracy():
    assert category_accuracy(["cup", "tray", "cup"], ["cup", "cup", "cup"]) == pytest.approx(2 / 3)
    with pytest.raises(ValueError):
        category_accuracy(["cup"], [])


def rollout(policy, pref, scene, setting, appear_seed):
    (result,) = rollout_batch(policy, [Prompt([], pref)], [scene], setting, [appear_seed])
    return result.trace


def _episode(seed, n):
    rng = np.random.default_rng(seed)
    return random_scene(rng, n), P.space()[seed % len(P.space())]


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(2, 12), setting=st.sampled_from(["full", "dynamic"]))
def test_expert_against_itself_scores_one_and_random_stays_in_range(seed, n, setting):
    scene, pref = _episode(seed, n)
    expert = rollout(ExpertPolicy(), pref, scene, setting, seed)
    assert expert.failure is None
    assert all(v == 1.0 for v in episode_metrics(pref, expert, expert).values())
    rand = rollout(RandomFeasiblePolicy(seed + 1), pref, scene, setting, seed)
    m = episode_metrics(pref, expert, rand)
    assert all(0.0 <= v <= 1.0 for v in m.values())
    assert m["temporal_efficiency"] <= m["packing_efficiency"] + 1e-12


def test_random_policy_scores_lower_than_the_expert():
    scores = []
    for seed in range(20):
        scene, pref = _episode(seed, 10)
        expert = rollout(ExpertPolicy(), pref, scene, "full", seed)
        rand = rollout(RandomFeasiblePolicy(seed), pref, scene, "full", seed)
        scores.append(episode_metrics(pref, expert, rand))
    for k in ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency"):
        assert np.mean([s[k] for s in scores]) < 0.7, k


@given(a=st.lists(st.sampled_from("abc"), max_size=8), b=st.lists(st.sampled_from("abc"), max_size=8))
def test_inverse_edit_distance_in_unit_interval(a, b):
    v = inverse_edit_distance(a, b)
    assert 0.0 <= v <= 1.0 and (v == 1.0) == (a == b)


def test_failed_trace_still_scores():
    scene, pref = _episode(1, 6)
    expert = rollout(ExpertPolicy(), pref, scene, "full", 1)
    m = episode_metrics(pref, expert, Trace(symbols=[], final_state=scene))
    assert m["packing_efficiency"] == 0.0 and m["temporal_efficiency"] == 0.0
