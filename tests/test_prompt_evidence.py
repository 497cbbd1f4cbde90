"""What a demonstration shows of its preference (`task.evidence`), and the evaluation's
consistent inverse edit distance built on it."""

import itertools

import numpy as np

from ttp_drake.learning import evaluate as E
from ttp_drake.task import demonstrations as D
from ttp_drake.task import evidence as EV
from ttp_drake.task import preferences
from ttp_drake.task.original import import_dir
from ttp_drake.task.policy import ExpertPolicy, Prompt, RandomFeasiblePolicy
from ttp_drake.task.session import Session, record_expert

PREFS = list(preferences.unseen_test()[:5])
SPACE = preferences.space()


def evidence_of(session):
    return EV.shown([st.state for st in session.steps], session.actions)


def in_order(order):
    return set(itertools.combinations(order, 2))


def test_a_full_demonstration_shows_the_preference_of_every_category_it_places():
    whole = 0
    for i, p in enumerate(PREFS):
        rng = np.random.default_rng(i)
        demo = record_expert(D.scene_with_every_category(rng), p, "full", rng)
        placed = {st.state.dish(st.action.target).category for st in demo.steps if st.action.kind == "place"}
        ev = evidence_of(demo)
        assert ev.first_rack == p.first_rack
        assert dict(ev.racks) == {c: p.rack_of(c) for c in placed}
        assert ev.before == in_order([c for c in p.top if c in placed]) | in_order(
            [c for c in p.bottom if c in placed])
        ok = EV.consistent(ev, SPACE)
        assert p in ok and {EV.situation_key(q, placed) for q in ok} == {EV.situation_key(p, placed)}
        whole += ok == [p]
    assert whole >= 2  # where every category was placed: the preference itself


def test_the_demonstrators_own_preference_always_agrees_with_what_they_show():
    for style in ("expert_full", "dynamic", "crowded", "person"):
        for i in range(12):
            p = PREFS[i % len(PREFS)]
            ev = evidence_of(D.demonstrate(style, p, np.random.default_rng([i, 7])))
            assert EV.admits(ev, p), (style, i)


def test_dishes_handed_over_one_at_a_time_leave_orders_unshown():
    sizes = []
    for i, p in enumerate(PREFS):
        rng = np.random.default_rng(i)
        ev = evidence_of(record_expert(D.scene_with_every_category(rng), p, "dynamic", rng))
        assert ev.before <= in_order(p.top) | in_order(p.bottom)
        sizes.append(len(EV.consistent(ev, SPACE)))
    assert max(sizes) > 1  # some order was not shown, so other preferences fit too


def test_an_order_shown_both_ways_is_not_shown():
    rng = np.random.default_rng(3)
    p = PREFS[0]
    q = preferences.make(p.first_rack, tuple(reversed(p.top)), p.bottom)
    a = record_expert(D.scene_with_every_category(rng), p, "full", rng)
    b = record_expert(D.scene_with_every_category(rng), q, "full", rng)
    ev = EV.shown([st.state for st in a.steps + b.steps], a.actions + b.actions)
    assert ev.before == in_order(p.bottom)  # the top rack's order was contradicted
    ok = EV.consistent(ev, SPACE)
    assert p in ok and q in ok and all(r.bottom == p.bottom for r in ok)
    assert len(ok) == len(list(itertools.permutations(p.top)))


def test_the_situation_key_merges_preferences_that_plan_alike():
    bottom = ["big_plate", "tray", "big_bowl", "small_plate"]
    p = preferences.make("top", ["cup", "glass", "small_bowl"], bottom)
    q = preferences.make("bottom", ["glass", "cup", "small_bowl"], [bottom[1], bottom[0], *bottom[2:]])
    assert EV.situation_key(p, {"cup", "small_bowl"}) == EV.situation_key(q, {"cup", "small_bowl"})
    assert EV.situation_key(p, {"cup", "glass"}) != EV.situation_key(q, {"cup", "glass"})
    assert EV.situation_key(p, {"cup", "tray"}) != EV.situation_key(q, {"cup", "tray"})  # rack order


def test_consistent_edit_distance_does_not_count_an_unshown_order_against_the_planner():
    cases = E.make_cases(PREFS[:3], 3, "unseen_preferences", 0, "person")
    ex = E.evaluate_policy(ExpertPolicy(), cases, "unseen_preferences")
    assert ex["inverse_edit_distance"] == ex["consistent_inverse_edit_distance"] == 1.0
    assert ex["consistent_preferences"] > 1
    # the expert of another preference the prompt cannot rule out: wrong for the paper's metric,
    # right for the consistent one
    swapped = 0
    for c in cases:
        ev = evidence_of_prompt_case(c)
        other = next((q for q in EV.consistent(ev, SPACE)
                      if EV.situation_key(q, {d.category for d in c.situation.dishes})
                      != EV.situation_key(c.preference, {d.category for d in c.situation.dishes})), None)
        if other is not None:
            c.prompt = Prompt(c.prompt.steps, other)
            swapped += 1
    assert swapped >= 3
    r = E.evaluate_policy(ExpertPolicy(), cases, "unseen_preferences")
    assert r["consistent_inverse_edit_distance"] == 1.0 > r["inverse_edit_distance"]
    rnd = E.evaluate_policy(RandomFeasiblePolicy(0), cases, "unseen_preferences")
    assert rnd["consistent_inverse_edit_distance"] < 0.8
    for row in rnd["episodes_detail"]:  # the recorded preference is among the consistent ones
        assert row["consistent_inverse_edit_distance"] >= row["inverse_edit_distance"]


def evidence_of_prompt_case(case):
    """The evidence of the demonstration a case's prompt was drawn from (make_cases' draws)."""
    import zlib

    rng = np.random.default_rng([0, zlib.crc32(case.preference.canonical_name.encode()), case.episode, 991])
    return evidence_of(D.demonstrate("person", case.preference, rng))


def test_the_authors_sessions_show_what_they_show(original_sessions, tmp_path):
    shown = {p.relative_to(tmp_path).as_posix(): evidence_of(Session.load(p))
             for p in import_dir(original_sessions, tmp_path)}
    label = Session.load(tmp_path / "full_visibility" / "sess_0.json").preference
    full = shown["full_visibility/sess_0.json"]
    assert full.first_rack == label.first_rack == "bottom"
    assert len(EV.consistent(full, SPACE)) == 8  # small plates never placed: their place is free
    # partial_visibility/sess_0 places a small bowl while a glass waits, the glass later: that
    # person showed small bowl before glass, against the order written in their own session
    part = shown["partial_visibility/sess_0.json"]
    assert ("small_bowl", "glass") in part.before and part.first_rack is None
    assert not EV.admits(part, label) and EV.consistent(part, SPACE)
