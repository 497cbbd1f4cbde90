"""The paired-session dataset: same-preference pairs, streamed, deterministic by seed."""

import numpy as np
import pytest
from learning_fixtures import make_data

from ttp_drake.errors import UserError
from ttp_drake.learning import data as D
from ttp_drake.learning import tensors as T
from ttp_drake.task.tokens import MARKER_OBJECT, MARKER_PLACE, MARKER_SEEN


@pytest.fixture(scope="module")
def samples(tmp_path_factory):
    return D.load_samples(make_data(tmp_path_factory.mktemp("d"), 3, 4), progress=False)


def test_samples_hold_every_decision_with_one_target(samples):
    s = samples[sorted(samples)[0]][0]
    picks = [d for d in s.decisions if d["is_pick"][0]]
    places = [d for d in s.decisions if not d["is_pick"][0]]
    assert len(picks) + len(places) == len(s.decisions) and places
    for d in s.decisions:
        assert d["target"].any() and not (d["target"] & ~d["choosable"]).any()
    for d in places:
        assert d["target"].sum() == 1
    # the prompt: every dish as it comes into view (all at the first step in full visibility),
    # then one chosen token per pick and per place, in order of timestep
    seen = s.prompt["marker"] == MARKER_SEEN
    assert seen.sum() == len(places)  # every dish is seen once and placed (or sunk) once
    assert (s.prompt["timestep"][seen] == 0).all() and seen[: seen.sum()].all()
    assert (~seen).sum() == len(picks) + len(places)
    assert (np.diff(s.prompt["timestep"]) >= 0).all()
    assert set(s.prompt["marker"][~seen]) <= {MARKER_OBJECT, MARKER_PLACE}
    assert s.prompt["counter"][seen].all()
    assert not s.prompt["counter"][s.prompt["marker"] == MARKER_PLACE].any()
    assert s.prompt["counter"].sum() == 2 * len(places)  # seen, then picked


def test_stream_pairs_sessions_of_the_same_preference_and_is_deterministic(samples):
    a = D.PairStream(samples, seed=5, batch_pairs=4, decisions_per_pair=3)
    b = D.PairStream(samples, seed=5, batch_pairs=4, decisions_per_pair=3)
    other = D.PairStream(samples, seed=6, batch_pairs=4, decisions_per_pair=3)
    for u in range(6):
        pa, pb = a.batch(u), b.batch(u)
        assert [(p.prompt.path, p.situation.path, p.decisions) for p in pa] == \
               [(p.prompt.path, p.situation.path, p.decisions) for p in pb]
        for p in pa:
            assert p.prompt.preference == p.situation.preference
            assert p.prompt.path != p.situation.path
            assert len(p.decisions) == 3
    assert [p.situation.path for p in a.batch(0)] != [p.situation.path for p in other.batch(0)]


def test_an_epoch_visits_every_session_once_as_situation(samples):
    s = D.PairStream(samples, seed=1, batch_pairs=1, decisions_per_pair=1)
    seen = [s.pair_at(i).situation.path for i in range(len(s))]
    assert sorted(seen) == sorted(x.path for v in samples.values() for x in v)


def test_batch_tensors(samples):
    s = D.PairStream(samples, seed=0, batch_pairs=3, decisions_per_pair=4)
    b = D.make_batch(s.batch(0), {p: i for i, p in enumerate(sorted(samples))})
    assert b.prompt.extents.shape[0] == 3 and b.decisions.extents.shape[0] == 12
    assert b.pair_index.tolist() == [0] * 4 + [1] * 4 + [2] * 4
    assert (b.pref_index >= 0).all()
    d = b.decisions
    assert (d.marker[d.valid] > 0).all() and (d.marker[~d.valid] == 0).all()
    assert b.decisions.act_index.tolist() == (b.decisions.valid.sum(1) - 1).tolist()


def test_split_by_sessions_and_by_preferences(samples):
    tr, va = D.split(samples, "sessions", 0.25, 0)
    assert set(tr) == set(samples) and all(len(tr[p]) == 3 and len(va[p]) == 1 for p in samples)
    with pytest.raises(UserError, match="seen-test"):  # the paper's seven never go to validation
        D.split(samples, "preferences", 0.34, 0)
    renamed = {f"pref{i}": v for i, v in enumerate(samples.values())}
    tr, va = D.split(renamed, "preferences", 0.34, 0)
    assert not set(tr) & set(va) and set(tr) | set(va) == set(renamed) and len(va) == 1


def test_missing_data_dir_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="no session files"):
        D.session_files(tmp_path)
    with pytest.raises(UserError, match="does not exist"):
        D.session_files(tmp_path / "nope")


def test_prompt_tokens_come_from_the_chosen_indices(samples):
    from ttp_drake.task.policy import prompt_from_steps
    from ttp_drake.task.session import Session

    path = samples[sorted(samples)[0]][0].path
    sess = Session.load(path)
    pr = prompt_from_steps([s.state for s in sess.steps], sess.actions)
    st = pr.steps[0]
    assert st.pick.refs[st.pick_index] == sess.actions[0].target
    seq = T.prompt_seq(pr)
    first = int((seq["marker"] == MARKER_SEEN).sum())  # the dishes in view come first
    assert np.allclose(seq["pose"][first], st.pick.pose[st.pick_index])
    assert seq["marker"][first] == MARKER_OBJECT and seq["timestep"][first] == 0


def test_prompts_show_the_situations_categories_when_the_data_allows(samples):
    for ss in samples.values():
        for i, s in enumerate(ss):
            cands = D.prompt_candidates(ss, i)
            assert i not in cands and cands
            best = max(len(s.categories & ss[j].categories) for j in range(len(ss)) if j != i)
            assert all(len(s.categories & ss[j].categories) == best for j in cands)


def test_person_sessions_are_prompts_only_and_shifted_prompts_are_deterministic(tmp_path):
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    prefs = list(preferences.training(2))
    generate(tmp_path, prefs, 3, "full", 0, workers=1, progress=False)
    generate(tmp_path / "person", prefs, 3, "person", 0, workers=1, progress=False)
    assert generate(tmp_path / "person", prefs, 3, "person", 0, workers=1, progress=False).written == 0
    samples = D.load_samples(tmp_path, progress=False)
    assert sum(not s.situation for ss in samples.values() for s in ss) == 6
    a = D.PairStream(samples, seed=3, batch_pairs=4, decisions_per_pair=2, shift_m=1.5, shift_fraction=0.5)
    b = D.PairStream(samples, seed=3, batch_pairs=4, decisions_per_pair=2, shift_m=1.5, shift_fraction=0.5)
    pairs = [p for u in range(10) for p in a.batch(u)]
    assert all(p.situation.situation for p in pairs)  # situations are the expert's
    assert any(not p.prompt.situation for p in pairs)  # a person's sessions prompt them
    assert [p.prompt_shift_m for p in pairs] == [p.prompt_shift_m for u in range(10) for p in b.batch(u)]
    shifted = [p for p in pairs if any(p.prompt_shift_m)]
    assert 0 < len(shifted) < len(pairs)
    p = shifted[0]
    batch = D.make_batch([p], {})
    seq = p.prompt.prompt
    n = len(seq["marker"])
    moved = batch.prompt.pose[0, :n, :3].numpy() - seq["pose"][:, :3]
    assert np.allclose(moved[seq["counter"]], np.array(p.prompt_shift_m, np.float32), atol=1e-5)
    assert np.allclose(moved[~seq["counter"]], 0.0)
    assert abs(p.prompt_shift_m[2]) <= 0.75 and max(abs(v) for v in p.prompt_shift_m[:2]) <= 1.5
