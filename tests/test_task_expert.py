import numpy as np
import pytest

from ttp_drake.task import preferences as P
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import record_expert


def _placed_order(session, rack):
    return [session.steps[i].state.dish(a.target).category
            for i, a in enumerate(session.actions) if a.kind == "place" and a.rack == rack]


@pytest.mark.parametrize("setting", ["full", "dynamic"])
@pytest.mark.parametrize("pref", list(P.training()) + list(P.unseen_test()[:5]),
                         ids=lambda p: p.canonical_name)
def test_expert_follows_the_preference(setting, pref):
    rng = np.random.default_rng(7)
    s = record_expert(random_scene(rng, 12), pref, setting, rng)
    final = s.final_state
    assert final.is_done() and not final.hidden_dishes()
    for rack in ("top", "bottom"):
        assert all(pref.rack_of(d.category) == rack for d in final.in_rack(rack))
        if setting == "full":  # categories are loaded in the preference's order
            order = [pref.order(rack).index(c) for c in _placed_order(s, rack)]
            assert order == sorted(order)
    # a dish goes to the sink only when its rack had no room for it
    for i, a in enumerate(s.actions):
        if a.kind == "sink":
            st = s.steps[i].state
            rack = pref.rack_of(st.dish(a.target).category)
            assert rack is None or not st.remaining_candidates(rack, st.dish(a.target).category)
    if setting == "full":  # the first rack opened is the preference's first rack
        first = next(a.target for a in s.actions if a.kind == "toggle" and a.target != "door")
        assert first == pref.first_rack


def test_dynamic_setting_shows_40_percent_first():
    rng = np.random.default_rng(3)
    s = record_expert(random_scene(rng, 10), P.training()[0], "dynamic", rng)
    assert sum(d.visible for d in s.initial_state.dishes) == 4
    assert len(s.steps) <= 50


def test_expert_is_deterministic_for_a_seed():
    a = record_expert(random_scene(np.random.default_rng(1), 9), P.training()[1], "full",
                      np.random.default_rng(1))
    b = record_expert(random_scene(np.random.default_rng(1), 9), P.training()[1], "full",
                      np.random.default_rng(1))
    assert a.to_json() == b.to_json()
