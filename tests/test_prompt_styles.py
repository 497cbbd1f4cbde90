"""Prompt styles: the person demonstrator shows the preference in any order within the rules,
and `ttp-drake evaluate --prompt-style` draws prompts of every style."""

import json
import math

import numpy as np
import pytest

from ttp_drake import cli
from ttp_drake.learning import evaluate as E
from ttp_drake.perception.demo import load_prompt
from ttp_drake.task import demonstrations as D
from ttp_drake.task import preferences
from ttp_drake.task.original import import_dir
from ttp_drake.task.policy import ExpertPolicy
from ttp_drake.task.scenes import random_scene

PREFS = list(preferences.unseen_test()[:6])


def racks_visited_in_order(session):
    """Per rack, the preference ranks of the categories placed there, in the order placed."""
    out = {"top": [], "bottom": []}
    for st in session.steps:
        a = st.action
        if a.kind == "place":
            out[a.rack].append(session.preference.order(a.rack).index(st.state.dish(a.target).category))
    return out


def test_person_demonstrations_follow_the_preference_and_vary_what_it_leaves_free():
    traits, lengths = [], []
    for i in range(60):
        pref = PREFS[i % len(PREFS)]
        rng = np.random.default_rng(i)
        t = D.PersonTraits.draw(rng)
        s = D.record_person(pref, rng, t)
        traits.append(t)
        lengths.append(len(s.initial_state.dishes))
        assert s.source == "person" and s.final_state.is_done()
        for st in s.steps:
            a = st.action
            if a.kind == "place":  # always the preference's rack
                assert a.rack == pref.rack_of(st.state.dish(a.target).category)
            if a.kind == "sink":  # only when that rack is full, to the rules or to the person
                r = pref.rack_of(st.state.dish(a.target).category)
                cat = st.state.dish(a.target).category
                assert (not st.state.remaining_candidates(r, cat)
                        or len(st.state.in_rack(r)) >= t.capacity[r])
        if t.setting == "full":  # every dish seen at once: categories in the preference's order
            for ranks in racks_visited_in_order(s).values():
                assert ranks == sorted(ranks)
    assert {t.setting for t in traits} == {"full", "dynamic"}
    assert any(t.random_dish for t in traits) and any(not t.random_dish for t in traits)
    assert any(t.random_candidate for t in traits) and any(t.both_racks_out for t in traits)
    assert any(min(t.capacity.values()) < 8 for t in traits)
    assert any(t.pose_noise_m > 0 for t in traits) and any(t.pose_noise_m == 0 for t in traits)
    assert min(lengths) <= 8 and 16 <= max(lengths) <= D.PERSON_DISHES[1] == 18


def test_pose_noise_is_millimetres_and_keeps_unit_quaternions():
    s = random_scene(np.random.default_rng(0), 14)
    n = D.with_pose_noise(s, 0.003, np.random.default_rng(1))
    err = np.array([np.subtract(b.pose_counter[:3], a.pose_counter[:3]) for a, b in zip(s.dishes, n.dishes)])
    assert 0.001 < np.abs(err).mean() < 0.005
    for d in n.dishes:
        assert math.isclose(float(np.linalg.norm(d.pose_counter[3:])), 1.0, abs_tol=1e-9)
    assert [d.pose_counter for d in D.with_pose_noise(s, 0.0, np.random.default_rng(1)).dishes] == \
        [d.pose_counter for d in s.dishes]


@pytest.mark.parametrize("style", D.STYLES)
def test_every_style_is_a_prompt_file(style, tmp_path):
    s = D.demonstrate(style, PREFS[0], np.random.default_rng(3))
    p = load_prompt(s.save(tmp_path / "s.json"))
    assert len(p.steps) == len(s.steps) > 0
    if style == "crowded":
        assert any(st.action.kind == "sink" for st in s.steps)  # racks filled to capacity
    if style == "dynamic":
        assert s.setting == "dynamic" and any(not d.visible for d in s.initial_state.dishes)


@pytest.mark.parametrize("style", D.STYLES)
def test_expert_scores_one_for_every_prompt_style(style):
    cases = E.make_cases(PREFS[:2], 2, "unseen_preferences", 0, style)
    assert len(cases) == 4
    r = E.evaluate_policy(ExpertPolicy(), cases, "unseen_preferences")
    assert r["packing_efficiency"] == r["inverse_edit_distance"] == r["temporal_efficiency"] == 1.0


def test_expert_full_style_is_the_evaluation_of_before():
    a = E.make_cases(PREFS[:1], 1, "dynamic", 4)[0]
    b = E.make_cases(PREFS[:1], 1, "dynamic", 4, "expert_full")[0]
    c = E.make_cases(PREFS[:1], 1, "dynamic", 4, "crowded")[0]
    assert a.situation.to_json() == b.situation.to_json() and a.appear_seed == b.appear_seed
    assert len(c.prompt.steps) > len(a.prompt.steps)


def test_imported_style_evaluates_each_session_on_the_categories_it_shows(original_sessions, tmp_path):
    d = tmp_path / "orig"
    import_dir(original_sessions, d)
    cases = E.make_cases([], 3, "more_objects", 0, f"imported:{d}")
    assert len(cases) == 12 and len({c.prompt_source for c in cases}) == 4
    for c in cases:
        shown = {st.pick.extents[st.pick_index].tobytes() for st in c.prompt.steps}
        from ttp_drake.task.categories import extents_m

        assert all(extents_m(x.category).astype(np.float32).tobytes() in shown for x in c.situation.dishes)
        assert c.preference.canonical_name == "bottom-Tgcs-BPtbp"
    r = E.evaluate_policy(ExpertPolicy(), cases, "more_objects")
    assert r["packing_efficiency"] == 1.0


def test_evaluate_command_prompt_style(tmp_path, capsys):
    from ttp_drake.scene.models import MODELS_DIR

    out = tmp_path / "r.json"
    assert cli.main(["evaluate", "--checkpoint", str(MODELS_DIR / "ttp"), "--setting", "unseen_preferences",
                     "--prompt-style", "dynamic", "--num-preferences", "2", "--episodes", "1",
                     "--json", str(out), "--no-progress"]) == 0
    rep = json.loads(out.read_text())
    assert rep["prompt_style"] == "dynamic" and rep["episodes"] == 2
    assert cli.main(["evaluate", "--setting", "seen", "--prompt-style", "sloppy"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--prompt-style: 'sloppy': must be one of" in err[0]
    assert cli.main(["evaluate", "--setting", "seen", "--prompt-style", f"imported:{tmp_path / 'none'}"]) == 2
    assert "is not a directory" in capsys.readouterr().err


def test_a_tidy_person_pushes_racks_in_before_a_sink_drop_and_still_shows_the_preference():
    from ttp_drake.task import evidence

    for i in range(4):  # without tidy_rate the traits of a seed are the same as always
        draw = D.PersonTraits.draw
        assert draw(np.random.default_rng(i)) == draw(np.random.default_rng(i), 0.0)
    toggled_around_sinks = 0
    for i in range(12):
        pref = PREFS[i % len(PREFS)]
        s = D.record_person(pref, np.random.default_rng(i), tidy_rate=1.0)
        assert s.final_state.is_done()
        for k, st in enumerate(s.steps):
            if st.action.kind == "sink":
                assert not any(st.state.rack_out.values())
                toggled_around_sinks += k > 0 and s.steps[k - 1].action.kind == "toggle"
        assert evidence.admits(evidence.shown([st.state for st in s.steps], s.actions), pref)
    assert toggled_around_sinks > 0


def test_generate_writes_tidy_person_sessions_and_resumes_them(tmp_path):
    from ttp_drake.task.generate import generate, session_files
    from ttp_drake.task.session import Session

    prefs = PREFS[:2]
    r = generate(tmp_path, prefs, 2, "person_tidy", 1, workers=1, progress=False)
    assert r.written == 4
    again = generate(tmp_path, prefs, 2, "person_tidy", 1, workers=1, progress=False)
    assert again.written == 0 and again.skipped == 4
    for paths in session_files(tmp_path).values():
        for f in paths:
            s = Session.load(f)
            assert s.source == "person_tidy"
            assert all(not any(st.state.rack_out.values()) for st in s.steps if st.action.kind == "sink")
