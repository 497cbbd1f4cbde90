"""Every demonstration the project writes is a prompt: the authors' sessions through
`import-original`, the generator's sessions, and snapshots files; what cannot be used is one
line naming the file, the step and why."""

import numpy as np
import pytest

from ttp_drake.errors import UserError
from ttp_drake.perception import demo
from ttp_drake.task import metrics as M
from ttp_drake.task import preferences
from ttp_drake.task.generate import generate, session_files
from ttp_drake.task.original import import_dir
from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
from ttp_drake.task.rollout import rollout_batch
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import Session
from ttp_drake.task.state import Action


def symbols(states, actions):
    return [M.action_symbol(s, a) for s, a in zip(states, actions)]


def snapshots_of(session):
    return [demo.snapshot_from_state(s) for s in [st.state for st in session.steps] + [session.final_state]]


def test_every_original_session_is_a_prompt(original_sessions, tmp_path):
    written = import_dir(original_sessions, tmp_path)
    assert len(written) == 4
    replaced = 0
    for path in written:
        s = Session.load(path)
        p = demo.load_prompt(path)
        assert len(p.steps) == len(s.steps)
        for st, a, ps in zip(s.steps, s.actions, p.steps):
            assert ps.pick.refs[ps.pick_index] == a.target
            if a.kind == "place":
                # the place token chosen is the candidate the session placed on
                assert ps.place.refs[ps.place_index] == a
                replaced += st.state.dish(a.target).location != "counter"
    # full_visibility/sess_1 re-places a small plate inside the pulled-out bottom rack (the
    # step that used to end in "not among the place options")
    assert replaced >= 1


def test_original_prompts_drive_the_planner(original_sessions, tmp_path):
    from ttp_drake.learning.evaluate import LearnedPolicy
    from ttp_drake.resources import TTP_CHECKPOINT

    policy = LearnedPolicy.load(TTP_CHECKPOINT)
    prompts = [demo.load_prompt(f) for f in import_dir(original_sessions, tmp_path)]
    scenes = [random_scene(np.random.default_rng(i), 10) for i in range(len(prompts))]
    res = rollout_batch(policy, prompts, scenes, "full", [0] * len(prompts))
    assert [r.invalid for r in res] == [False] * len(prompts)
    # how well it follows them is the evaluation's business (README: imported prompt style);
    # here every prompt drives the planner to load dishes into the racks
    for r in res:
        assert sum(d.location in ("top", "bottom") for d in r.trace.final_state.dishes) >= 3


def test_the_planner_does_not_loop_on_a_session_that_toggles_racks_around_sink_drops(original_sessions,
                                                                                 tmp_path):
    """partial_visibility/sess_1 pushes a rack in and pulls it out again around sink drops and
    dishes that came into view; prompted with it, the shipped TTP used to toggle the bottom
    rack back and forth (up to 17 times in an episode, 35 actions where 20 do). Nothing comes
    into view in a full-visibility scene, so a part toggled twice in a row is a return to the
    scene before, which `task.policy.returning_toggles` rules out."""
    from ttp_drake.learning.evaluate import LearnedPolicy, situation_of
    from ttp_drake.resources import TTP_CHECKPOINT

    (f,) = [f for f in import_dir(original_sessions, tmp_path) if f.parent.name == "partial_visibility"
            and f.name == "sess_1.json"]
    scenes = [situation_of("unseen_preferences", np.random.default_rng(i)) for i in range(6)]
    res = rollout_batch(LearnedPolicy.load(TTP_CHECKPOINT), [demo.load_prompt(f)] * len(scenes), scenes,
                        "full", [0] * len(scenes))
    for r in res:
        sym = r.trace.symbols
        assert r.trace.failure is None and len(sym) <= 30, sym
        assert not [i for i in range(1, len(sym))
                    if sym[i] == sym[i - 1] and sym[i] in ("door", "top_rack", "bottom_rack")], sym


@pytest.mark.parametrize("setting", ["full", "dynamic"])
def test_generated_sessions_and_their_snapshots_are_the_same_prompt(setting, tmp_path):
    generate(tmp_path, list(preferences.training(2)), 2, setting, seed=3, workers=1, progress=False)
    files = [f for fs in session_files(tmp_path).values() for f in fs]
    assert len(files) == 4
    for f in files:
        s = Session.load(f)
        a = demo.load_prompt(f)
        snap = demo.save_snapshots(tmp_path / f"snaps_{f.parent.name}_{f.stem}.json", snapshots_of(s))
        b = demo.load_prompt(snap)
        # in `dynamic` the dishes appear between snapshots (new ids, so compare what was done)
        states, actions = demo.steps_from_snapshots(demo.load_snapshots(snap))
        assert symbols(states, actions) == symbols([st.state for st in s.steps], s.actions)
        assert [x.kind for x in actions] == [x.kind for x in s.actions]
        assert len(a.steps) == len(b.steps) == len(s.steps)
        for x, y in zip(a.steps, b.steps):
            assert x.place_index == y.place_index
            assert np.allclose(x.pick.pose[x.pick_index], y.pick.pose[y.pick_index], atol=1e-6)


def test_expert_loads_a_scene_from_an_original_prompt(original_sessions, tmp_path):
    path = import_dir(original_sessions, tmp_path)[0]
    p = demo.load_prompt(path)
    res = rollout_batch(ExpertPolicy(), [p], [random_scene(np.random.default_rng(0), 8)], "full", [0])
    assert res[0].trace.failure is None


def test_a_step_that_cannot_be_a_prompt_names_the_file_and_the_step():
    s = random_scene(np.random.default_rng(0), 6)
    states = [s, s]
    actions = [Action("toggle", "door"), Action("place", 0, "top", 0)]  # top rack not out
    line = (r"^demo\.json: steps\[1\]: place dish 0 in top rack at candidate 0: "
            r"cannot be a prompt step: the top rack is loaded only when pulled out$")
    with pytest.raises(UserError, match=line):
        prompt_from_steps(states, actions, where="demo.json")


def test_a_snapshot_without_change_is_skipped_and_nothing_at_all_is_one_line(tmp_path):
    pref = preferences.training()[0]
    from ttp_drake.task.session import record_expert

    s = record_expert(random_scene(np.random.default_rng(1), 6), pref, "full", np.random.default_rng(1))
    snaps = snapshots_of(s)
    doubled = [x for snap in snaps for x in (snap, snap)]
    _, actions = demo.steps_from_snapshots(doubled)
    assert actions == s.actions
    with pytest.raises(UserError, match=r"^d\.json: snapshots: no step"):
        demo.steps_from_snapshots([snaps[0], snaps[0]], "d.json")
