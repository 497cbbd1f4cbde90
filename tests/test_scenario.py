"""Scenario files: the default loads; every mistake names the file, the key and the value."""

import textwrap

import numpy as np
import pytest

from ttp_drake.errors import UserError
from ttp_drake.resources import DEFAULT_SCENARIO
from ttp_drake.scenario import load_scenario, load_scenario_string
from ttp_drake.task import layout


def test_default_scenario():
    s = load_scenario()
    assert len(s.dishes) == 6
    assert [c.name for c in s.cameras] == ["camera0", "camera1", "camera2"]
    assert s.hardware is False
    assert s.plant.time_step > 0
    for d in s.dishes:
        p = d.X_WO.GetDeterministicValue().translation()
        c = layout.COUNTER
        assert c.x_min < p[0] < c.x_max and c.y_min < p[1] < c.y_max
        assert layout.spawn_reachable(p[0], p[1]), "where the reach audit says the arm picks"


def _write(tmp_path, body: str):
    path = tmp_path / "s.yaml"
    path.write_text(textwrap.dedent(body))
    return path


@pytest.mark.parametrize(
    "body, key, value",
    [
        ("default:\n  dishes:\n  - categry: cup\n", "categry", None),
        ("default:\n  dishes:\n  - category: mug\n", "dishes[0].category", "mug"),
        ("default:\n  dishwasher: {door_rad: 2.5}\n", "dishwasher.door_rad", "2.5"),
        ("default:\n  dishwasher: {top_rack_m: 0.2}\n", "dishwasher.top_rack_m", "0.2"),
        ("default:\n  panda: {q0: [0, 0, 0, 0, 0, 0, 0]}\n", "panda.q0[3]", "0"),
        ("default:\n  panda: {hand_width0_m: 0.2}\n", "panda.hand_width0_m", "0.2"),
        ("default:\n  random_dishes: {count: 99}\n", "random_dishes.count", "99"),
        ("default:\n  plant: {time_step: 0.0}\n", "plant.time_step", "0.0"),
        ("default:\n  hardware: true\n  driver: {relative_dynamics_factor: 2.0}\n",
         "driver.relative_dynamics_factor", "2.0"),
        ("default:\n  hardware: true\n  cameras: [{name: camera0}]\n", "driver.realsense_serials", "[]"),
    ],
)
def test_errors_name_file_key_and_value(tmp_path, body, key, value):
    path = _write(tmp_path, body)
    with pytest.raises(UserError) as e:
        load_scenario(path)
    msg = str(e.value)
    assert str(path) in msg and key in msg
    if value is not None:
        assert value in msg


def test_unknown_scenario_name_lists_the_known_ones(tmp_path):
    path = _write(tmp_path, "default: {}\nother: {}\n")
    with pytest.raises(UserError, match=r"'nope'.*default, other"):
        load_scenario(path, "nope")
    assert load_scenario(path, "other").dishes == []


def test_missing_file():
    with pytest.raises(UserError, match="no such scenario file"):
        load_scenario("/nonexistent/s.yaml")


def test_scenario_from_string_with_pose_and_random_dishes():
    s = load_scenario_string(textwrap.dedent("""\
        default:
          dishes:
          - category: tray
            X_WO: {translation: [0.3, 0.5, 0.483], rotation: !Rpy {deg: [0, 0, 90]}}
          random_dishes: {count: 3, seed: 8}  # seed 7 puts a big bowl into the tray: rejected
          dishwasher: {door_rad: 1.5707963, top_rack_m: 0.45}
        """))
    X = s.dishes[0].X_WO.GetDeterministicValue()
    assert X.translation()[2] == pytest.approx(0.483)
    assert s.random_dishes.count == 3 and s.dishwasher.top_rack_m == 0.45


def test_default_file_is_where_the_docs_say():
    assert DEFAULT_SCENARIO.name == "default.yaml"
    assert DEFAULT_SCENARIO.parent.name == "diagrams"
    implicit, explicit = load_scenario(), load_scenario(DEFAULT_SCENARIO)
    assert [d.category for d in implicit.dishes] == [d.category for d in explicit.dishes]
    assert len(implicit.dishes) == 6
    assert [c.name for c in implicit.cameras] == ["camera0", "camera1", "camera2"]


def test_dish_pose_in_a_rack_frame(tmp_path):
    from ttp_drake.station import MakeStation, station_dishes

    path = _write(tmp_path, """\
        default:
          dishwasher: {door_rad: 1.5707963, top_rack_m: 0.52}
          dishes:
          - category: cup
            X_WO: {base_frame: top_rack, translation: [0.1, -0.2, 0.055]}
        """)
    s = load_scenario(path)
    (d,) = station_dishes(MakeStation(s))
    spec = layout.rack("top")
    assert np.allclose(d.X_WO.translation(),
                       [spec.center_in_x_m - 0.52 + 0.1, -0.2, spec.floor_z_m + 0.055])


def test_unknown_base_frame(tmp_path):
    path = _write(tmp_path, "default:\n  dishes:\n  - {category: cup, X_WO: {base_frame: sink}}\n")
    with pytest.raises(UserError, match=r"dishes\[0\]\.X_WO\.base_frame: 'sink'"):
        load_scenario(path)


@pytest.mark.parametrize(
    "body, key, value",
    [
        ("default:\n  random_dishes: {count: abc}\n", "random_dishes.count", "abc"),
        ("default:\n  dishes:\n  - {category: cup, X_WO: {translation: [0, x, 0]}}\n",
         "dishes[0].X_WO.translation[1]", "x"),
    ],
)
def test_wrong_value_types_name_the_key(tmp_path, body, key, value):
    path = _write(tmp_path, body)
    with pytest.raises(UserError) as e:
        load_scenario(path)
    assert f"{path}[default]: {key}: {value!r}" in str(e.value)


def test_yaml_syntax_error_is_one_line(tmp_path):
    path = _write(tmp_path, "default:\n  dishes: [\n")
    with pytest.raises(UserError) as e:
        load_scenario(path)
    assert str(path) in str(e.value) and "\n" not in str(e.value)
