import json

import numpy as np
import pytest

from ttp_drake.errors import UserError
from ttp_drake.perception import demo
from ttp_drake.task import preferences
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import record_expert


@pytest.fixture(scope="module")
def session():
    pref = list(preferences.training())[0]
    return record_expert(random_scene(np.random.default_rng(4), 7), pref, "full", np.random.default_rng(4))


def snapshots_of(session):
    states = [s.state for s in session.steps] + [session.final_state]
    return [demo.snapshot_from_state(s) for s in states]


def test_actions_inferred_from_snapshots_are_the_sessions(session):
    states, actions = demo.steps_from_snapshots(snapshots_of(session))
    assert actions == session.actions
    assert [s.to_json() for s in states] == [st.state.to_json() for st in session.steps]


def test_prompt_from_snapshots_file_equals_prompt_from_session_file(session, tmp_path):
    sess_path = session.save(tmp_path / "session.json")
    snap_path = demo.save_snapshots(tmp_path / "snaps.json", snapshots_of(session))
    a, b = demo.load_prompt(sess_path), demo.load_prompt(snap_path)
    assert len(a.steps) == len(b.steps) == len(session.steps)
    for x, y in zip(a.steps, b.steps):
        assert x.pick_index == y.pick_index and x.place_index == y.place_index
        assert np.allclose(x.pick.pose, y.pick.pose) and np.array_equal(x.pick.marker, y.pick.marker)


def test_noisy_positions_still_give_the_same_actions(session):
    rng = np.random.default_rng(0)
    snaps = snapshots_of(session)
    for s in snaps:
        for d in s.dishes:
            d.pose_W = d.pose_W + np.r_[rng.normal(0, 0.004, 3), np.zeros(4)]
    _, actions = demo.steps_from_snapshots(snaps)
    assert actions == session.actions


def test_two_dishes_gone_at_once_is_an_error_naming_the_snapshot(session):
    snaps = snapshots_of(session)
    k = next(i for i, s in enumerate(session.steps) if s.action.kind == "place")
    del snaps[k + 1]  # the next snapshot is missing: two dishes moved between two snapshots
    with pytest.raises(UserError, match=r"snapshots\[\d+\]"):
        demo.steps_from_snapshots(snaps, "demo.json")


def test_bad_snapshot_files(tmp_path):
    f = tmp_path / "s.json"
    f.write_text(json.dumps({"format": demo.FORMAT, "version": 1, "snapshots": [
        {"door_open": False, "rack_out": {"top": False, "bottom": False},
         "dishes": [{"category": "spoon", "pose_W": [0] * 7, "area": "counter"}]}] * 2}))
    with pytest.raises(UserError, match=r"snapshots\[0\]\.dishes\[0\]\.category.*spoon"):
        demo.load_snapshots(f)
    f.write_text(json.dumps({"format": "other"}))
    with pytest.raises(UserError, match="format"):
        demo.load_snapshots(f)
    f.write_text(json.dumps({"format": demo.FORMAT, "version": 1, "snapshots": [
        {"door_open": False, "rack_out": {"top": False, "bottom": False}, "dishes": 3}] * 2}))
    with pytest.raises(UserError, match=r"snapshots\[0\]\.dishes: 3"):
        demo.load_snapshots(f)
