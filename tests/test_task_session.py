import json

import numpy as np
import pytest

from ttp_drake.errors import UserError
from ttp_drake.task import preferences as P
from ttp_drake.task.original import import_session
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import Session, record_expert


@pytest.fixture
def session():
    rng = np.random.default_rng(0)
    return record_expert(random_scene(rng, 8), P.training()[0], "dynamic", rng, seed=0)


def test_round_trip(tmp_path, session):
    path = session.save(tmp_path / "s.json")
    loaded = Session.load(path)
    assert loaded.to_json() == session.to_json()
    assert [p.name for p in tmp_path.iterdir()] == ["s.json"]  # no temporary file left behind


def _tamper(tmp_path, session, fn):
    d = session.to_json()
    fn(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(UserError) as e:
        Session.load(path)
    assert str(path) in str(e.value) and "\n" not in str(e.value)
    return str(e.value)


def test_bad_version_is_named(tmp_path, session):
    msg = _tamper(tmp_path, session, lambda d: d.update(version=7))
    assert "version: 7" in msg


def test_bad_category_is_named(tmp_path, session):
    msg = _tamper(tmp_path, session, lambda d: d["initial_state"]["dishes"][0].update(category="mug"))
    assert "initial_state.dishes[0]: category: 'mug'" in msg


def test_infeasible_recorded_action_is_named(tmp_path, session):
    def swap(d):  # racks before the door: forbidden
        d["steps"][0]["action"] = {"kind": "toggle", "target": "top"}
    msg = _tamper(tmp_path, session, swap)
    assert "steps[0].action" in msg and "door open" in msg


def test_state_that_does_not_follow_is_named(tmp_path, session):
    msg = _tamper(tmp_path, session, lambda d: d["steps"][3]["state"].update(door_open=False))
    assert "steps[3].state" in msg


def test_not_json_is_one_line(tmp_path):
    p = tmp_path / "x.json"
    p.write_text("{nope")
    with pytest.raises(UserError, match="not valid JSON"):
        Session.load(p)


ORIGINAL = ["full_visibility/sess_0.json", "full_visibility/sess_1.json",
            "partial_visibility/sess_0.json", "partial_visibility/sess_1.json"]


@pytest.mark.parametrize("name", ORIGINAL)
def test_original_sessions_round_trip(original_sessions, tmp_path, name):
    src = original_sessions / name
    raw = json.loads(src.read_text())["session"]
    acts = [a for a in raw["userActions"] if a["actionType"] != "init"]
    s = Session.load(import_session(src).save(tmp_path / "s.json"))
    assert len(s.steps) == len(acts)
    kinds = {"toggle-0": ("toggle", "bottom"), "toggle-1": ("toggle", "door"),
             "toggle-2": ("toggle", "top"), "drop": ("sink", None),
             "pickplace-True": ("place", "top"), "pickplace-False": ("place", "bottom")}
    prefix = {"frl_apartment_cup_02_": "cup", "frl_apartment_kitchen_utensil_06_": "glass",
              "ktc_clutter_tray_": "tray", "frl_apartment_bowl_07_small_": "small_bowl",
              "frl_apartment_bowl_03_": "big_bowl", "frl_apartment_plate_01_small_": "small_plate",
              "frl_apartment_plate_01_": "big_plate"}
    for step, a in zip(s.steps, acts):
        kind, where = kinds[a["actionType"]]
        assert step.action.kind == kind
        if kind == "toggle":
            assert step.action.target == where
        else:
            assert step.state.dish(step.action.target).category == prefix[a["rigidObj"].split(":")[0]]
            assert step.action.rack == where
    assert s.setting == ("dynamic" if "partial" in name else "full")
    assert s.preference.first_rack == ("top" if raw["preference"]["load_top_rack_first"] else "bottom")
    assert s.preference.top == tuple(prefix[n] for n in raw["preference"]["category_order_top_rack"])
