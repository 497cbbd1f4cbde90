import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ttp_drake.errors import UserError
from ttp_drake.perception import real2sim
from ttp_drake.perception.real2sim import HeightEntry, Real2SimMaps, WorkAreaMap


def test_design_matrix_is_equation_5():
    Z = real2sim.design_matrix([[2.0, 3.0], [5.0, 7.0]])
    assert np.array_equal(Z, [[2, 0, 1, 0], [0, 3, 0, 1], [5, 0, 1, 0], [0, 7, 0, 1]])


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_fit_recovers_a_random_scale_offset_map_from_noisy_points_within_1mm(seed):
    rng = np.random.default_rng(seed)
    scale = rng.uniform(0.5, 2.0, 2) * rng.choice([-1, 1], 2)
    offset = rng.uniform(-1.0, 1.0, 2)
    hw = rng.uniform([-0.5, 0.2], [0.8, 1.2], (40, 2))
    sim = hw * scale + offset + rng.normal(0, 0.0005, hw.shape)  # 0.5 mm measurement noise
    A = real2sim.fit_work_area(hw, sim)
    assert A.shape == (3, 3) and np.array_equal(A[2], [0, 0, 1]) and A[0, 1] == 0 and A[1, 0] == 0
    probe = rng.uniform([-0.5, 0.2], [0.8, 1.2], (200, 2))  # anywhere in the work area
    err = np.linalg.norm(real2sim.apply_xz(A, probe) - (probe * scale + offset), axis=1)
    assert err.max() < 0.001


def test_fit_is_the_normal_equations_solution():
    rng = np.random.default_rng(3)
    hw, sim = rng.normal(size=(10, 2)), rng.normal(size=(10, 2))
    Z = real2sim.design_matrix(hw)
    a = np.linalg.solve(Z.T @ Z, Z.T @ sim.reshape(-1))
    A = real2sim.fit_work_area(hw, sim)
    assert np.allclose([A[0, 0], A[1, 1], A[0, 2], A[1, 2]], a)


def test_fit_needs_spread_points():
    with pytest.raises(ValueError):
        real2sim.fit_work_area([[0, 0], [0, 1]], [[0, 0], [0, 1]])
    with pytest.raises(ValueError):
        real2sim.fit_work_area([[0, 0], [1, 1]], [[0, 0]])


def test_to_sim_maps_horizontal_by_A_and_height_by_the_table():
    area = WorkAreaMap(np.array([[2.0, 0, 0.1], [0, 0.5, -0.2], [0, 0, 1]]),
                       [HeightEntry(0.8, 0.9), HeightEntry(0.4, 0.45)])
    p = real2sim.to_sim(np.array([[1.0, 2.0, 0.6], [0.0, 0.0, 0.2], [0.0, 0.0, 1.0]]), area)
    assert np.allclose(p[:, :2], [[2.1, 0.8], [0.1, -0.2], [0.1, -0.2]])
    assert np.allclose(p[:, 2], [0.675, 0.225, 1.125])  # interpolated, extrapolated below and above
    assert real2sim.to_sim([1.0, 2.0, 0.6], area).shape == (3,)


def test_simulation_maps_are_the_identity_on_the_same_code_path():
    maps = real2sim.identity_maps()
    p = np.array([[0.3, 0.7, 0.5], [0.6, 0.0, 0.12]])
    for area in real2sim.AREAS:
        assert np.allclose(maps.to_sim(p, area), p)
    assert maps.is_identity
    with pytest.raises(KeyError):
        maps.to_sim(p, "floor")


def test_maps_round_trip_through_yaml(tmp_path):
    maps = Real2SimMaps({"counter": WorkAreaMap(np.array([[1.1, 0, 0.2], [0, 0.9, -0.05], [0, 0, 1]]),
                                                [HeightEntry(0.4, 0.45)]),
                         "top": WorkAreaMap()})
    path = maps.save(tmp_path / "maps.yaml")
    back = Real2SimMaps.load(path)
    p = np.array([0.3, 0.5, 0.41])
    for area in ("counter", "top", "bottom"):
        assert np.allclose(back.to_sim(p, area), maps.to_sim(p, area))


@pytest.mark.parametrize("text, where", [
    ("areas:\n  counter:\n    B: []\n", "B"),
    ("areas:\n  floor:\n    heights: []\n", "floor"),
    ("areas:\n  counter:\n    A: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]\n", "areas.counter.A"),
    ("areas:\n  counter:\n    A: [[1, 0], [0, 1]]\n", "areas.counter.A"),
])
def test_bad_map_files_name_the_field(tmp_path, text, where):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(UserError, match=where) as e:
        Real2SimMaps.load(f)
    assert str(f) in str(e.value)


def test_calibrate_from_points_file_and_residuals(tmp_path):
    rng = np.random.default_rng(0)
    hw = rng.uniform(0, 1, (6, 2))
    sim = hw * [1.2, 0.8] + [0.1, 0.3]
    pts = (f"areas:\n  counter:\n    hw: {hw.tolist()}\n    sim: {sim.tolist()}\n"
           "    heights: [{hw: 0.7, sim: 0.45}]\n")
    f = tmp_path / "points.yaml"
    f.write_text(pts)
    maps, res = real2sim.calibrate(real2sim.load_points(f))
    assert res[0].area == "counter" and res[0].points == 6 and res[0].max_m < 1e-9
    assert np.allclose(maps.to_sim([0.5, 0.5, 0.7], "counter"), [0.7, 0.7, 0.45])


def test_points_file_errors(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("areas:\n  counter:\n    hw: [[0, 0], [1, 1]]\n    sim: [[0, 0]]\n")
    with pytest.raises(UserError, match="areas.counter.sim"):
        real2sim.load_points(f)
    with pytest.raises(UserError, match="no such"):
        real2sim.load_points(tmp_path / "missing.yaml")
    f.write_text("areas:\n  counter:\n    hw: [[0, 0], [1, 1]]\n    sim: [[0, 0], [1, 1]]\n"
                 "    heights: [{hw: 0.7, sim: 0.45}, {hw: 0.7, sim: 0.5}]\n")
    with pytest.raises(UserError, match="areas.counter.heights.*repeated"):
        real2sim.load_points(f)
