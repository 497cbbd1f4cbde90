"""Real-to-sim: the paper's per-work-area maps from hardware to simulation coordinates
(appendix A.3, docs/paper.md §4).

The paper works y-up, so its horizontal coordinates are (x, z) and its height is y. This
project's world is z-up (Drake): the horizontal coordinates are (x, y) and the height is z.
The names keep the paper's `xz` for "the horizontal pair"; in arrays they are world (x, y).

Per work area (counter, top rack, bottom rack; the sink too if wanted):
- A = [[a_x, 0, t_x], [0, a_z, t_z], [0, 0, 1]] maps homogeneous horizontal coordinates,
  fitted by least squares exactly as equation (5): Y_sim = Z_hw a, a = (a_x, a_z, t_x, t_z);
- the height from a look-up table on the hardware height (piecewise linear between its
  entries, linear beyond the ends);
- sizes are not measured: a detection's category (the nearest known object) gives the
  simulation's box, which the instance tokens read from the task domain.
In simulation every map is the identity, and the same code runs.

Maps are saved and loaded as YAML (pydrake's `yaml_load_typed`, so a misspelt key is an
error naming it).
"""

# No `from __future__ import annotations`: pydrake's yaml_load_typed reads the dataclass
# field types themselves, and postponed (string) annotations break it.
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ttp_drake.errors import UserError, field_error
from ttp_drake.io import read_checked_yaml_text, write_text_atomic
from ttp_drake.validate import number_in

AREAS: tuple[str, ...] = ("counter", "top", "bottom", "sink")
MAX_COORD_M = 100.0  # of a calibration point or an offset: beyond, a unit or a typo
MIN_SPREAD_M = 0.01  # calibration points closer than this in x or y fit no scale
MIN_SCALE = 1e-3  # of a map's scale (and 1 / MIN_SCALE at most): millimetres for metres


def design_matrix(hw_xz: np.ndarray) -> np.ndarray:
    """Z_hw (2N, 4) of equation (5): rows (x, 0, 1, 0) and (0, z, 0, 1) per point."""
    hw = np.asarray(hw_xz, dtype=float).reshape(-1, 2)
    Z = np.zeros((2 * len(hw), 4))
    Z[0::2, 0] = hw[:, 0]
    Z[0::2, 2] = 1.0
    Z[1::2, 1] = hw[:, 1]
    Z[1::2, 3] = 1.0
    return Z


def fit_work_area(hw_xz: np.ndarray, sim_xz: np.ndarray) -> np.ndarray:
    """The 3x3 scale-and-offset map A with X_sim = A X_hw, by least squares over
    corresponding horizontal points (N, 2) each. Needs two points that differ in each axis."""
    hw = np.asarray(hw_xz, dtype=float).reshape(-1, 2)
    sim = np.asarray(sim_xz, dtype=float).reshape(-1, 2)
    if hw.shape != sim.shape:
        raise ValueError(f"{len(hw)} hardware points but {len(sim)} simulation points")
    if len(hw) < 2 or np.ptp(hw[:, 0]) <= 0 or np.ptp(hw[:, 1]) <= 0:
        raise ValueError("need at least two points that differ in both horizontal coordinates")
    Z = design_matrix(hw)
    Y = sim.reshape(-1)  # (x1, z1, x2, z2, ...)
    a, *_ = np.linalg.lstsq(Z, Y, rcond=None)
    ax, az, tx, tz = a
    return np.array([[ax, 0.0, tx], [0.0, az, tz], [0.0, 0.0, 1.0]])


def apply_xz(A: np.ndarray, hw_xz: np.ndarray) -> np.ndarray:
    """Horizontal points (N, 2) through A (homogeneous, divided by the last row)."""
    hw = np.asarray(hw_xz, dtype=float).reshape(-1, 2)
    X = np.vstack([hw.T, np.ones(len(hw))])
    S = np.asarray(A, dtype=float) @ X
    return (S[:2] / S[2]).T


@dataclass
class HeightEntry:
    hw: float = 0.0
    sim: float = 0.0


@dataclass
class WorkAreaMap:
    """One work area's map: A (3x3, rows), and the height look-up table."""

    A: np.ndarray = field(default_factory=lambda: np.eye(3))
    heights: list[HeightEntry] = field(default_factory=list)  # empty: height unchanged

    def height(self, z_hw: np.ndarray) -> np.ndarray:
        z = np.asarray(z_hw, dtype=float)
        if not self.heights:
            return z.copy()
        h = sorted(self.heights, key=lambda e: e.hw)
        xs = np.array([e.hw for e in h])
        ys = np.array([e.sim for e in h])
        if len(h) == 1:
            return z + (ys[0] - xs[0])
        out = np.interp(z, xs, ys)
        lo = (ys[1] - ys[0]) / (xs[1] - xs[0])
        hi = (ys[-1] - ys[-2]) / (xs[-1] - xs[-2])
        out = np.where(z < xs[0], ys[0] + lo * (z - xs[0]), out)
        return np.where(z > xs[-1], ys[-1] + hi * (z - xs[-1]), out)


def to_sim(xyz_hw: np.ndarray, area: WorkAreaMap) -> np.ndarray:
    """Hardware world points (3,) or (N, 3) to simulation coordinates through one area's map."""
    p = np.asarray(xyz_hw, dtype=float)
    flat = p.reshape(-1, 3)
    xy = apply_xz(np.asarray(area.A), flat[:, :2])
    z = area.height(flat[:, 2])
    return np.column_stack([xy, z]).reshape(p.shape)


@dataclass
class Real2SimMaps:
    """The maps of every work area (identity for an area not listed)."""

    areas: dict[str, WorkAreaMap] = field(default_factory=dict)

    def area(self, name: str) -> WorkAreaMap:
        if name not in AREAS:
            raise KeyError(f"unknown work area {name!r}; known: {', '.join(AREAS)}")
        return self.areas.get(name, WorkAreaMap())

    def to_sim(self, xyz_hw: np.ndarray, area: str) -> np.ndarray:
        return to_sim(xyz_hw, self.area(area))

    def pose_to_sim(self, pose_W: np.ndarray, area: str) -> np.ndarray:
        """A 7-D pose: the position mapped, the orientation kept (the maps only scale and shift)."""
        out = np.array(pose_W, dtype=float)
        out[:3] = self.to_sim(out[:3], area)
        return out

    @property
    def is_identity(self) -> bool:
        return all(np.allclose(m.A, np.eye(3)) and all(e.hw == e.sim for e in m.heights)
                   for m in self.areas.values())

    def save(self, path: str | Path) -> Path:
        lines = ["# ttp-drake real-to-sim maps: per work area, X_sim = A X_hw on (x, y) in metres,",
                 "# and a height look-up table (hw -> sim, piecewise linear).", "areas:"]
        for name, m in self.areas.items():
            lines.append(f"  {name}:")
            lines.append("    A:")
            for row in np.asarray(m.A, dtype=float):
                lines.append("      - [" + ", ".join(f"{v:.12g}" for v in row) + "]")
            if m.heights:
                lines.append("    heights:")
                for e in m.heights:
                    lines.append(f"      - {{hw: {e.hw:.12g}, sim: {e.sim:.12g}}}")
            else:
                lines.append("    heights: []")
        if not self.areas:
            lines[-1] = "areas: {}"
        return write_text_atomic(path, "\n".join(lines) + "\n")

    @staticmethod
    def load(path: str | Path) -> "Real2SimMaps":
        path = Path(path)
        maps = _load_typed(path, Real2SimMaps, "real-to-sim map")
        for name, m in maps.areas.items():
            if name not in AREAS:
                raise field_error(path, "areas", name, f"unknown work area (known: {', '.join(AREAS)})")
            A = np.asarray(m.A, dtype=float)
            if A.shape != (3, 3):
                raise field_error(path, f"areas.{name}.A", A.tolist(), "must be 3 rows of 3 numbers")
            m.A = A
            if not np.allclose(A[2], [0, 0, 1]) or A[0, 1] != 0 or A[1, 0] != 0:
                raise field_error(path, f"areas.{name}.A", A.tolist(),
                                  "must be [[a_x, 0, t_x], [0, a_z, t_z], [0, 0, 1]]")
            for i in (0, 1):
                if not MIN_SCALE <= abs(A[i, i]) <= 1 / MIN_SCALE:
                    raise field_error(path, f"areas.{name}.A[{i}][{i}]", A[i, i],
                                      f"a scale must be in [{MIN_SCALE}, {1 / MIN_SCALE:g}] (sign either)")
                number_in(path, f"areas.{name}.A[{i}][2]", A[i, 2], -MAX_COORD_M, MAX_COORD_M)
            _check_heights(path, f"areas.{name}.heights", m.heights)
            hw = [e.hw for e in m.heights]
            if len(set(hw)) != len(hw):
                raise field_error(path, f"areas.{name}.heights", hw, "repeated hardware heights")
        return maps


def identity_maps() -> Real2SimMaps:
    """Simulation: every area's map is the identity (the same code path as on hardware)."""
    return Real2SimMaps({name: WorkAreaMap() for name in AREAS})


# --- calibration points ----------------------------------------------------------------------
@dataclass
class AreaPoints:
    hw: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (N, 2) horizontal x, y
    sim: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    heights: list[HeightEntry] = field(default_factory=list)


@dataclass
class CalibrationPoints:
    areas: dict[str, AreaPoints] = field(default_factory=dict)


@dataclass
class Residuals:
    area: str
    points: int
    rms_m: float
    max_m: float


def _load_typed(path: Path, schema, what: str):
    """A dataclass from a YAML file read and checked by `io` (pydrake's schema loader: a
    misspelt key or a wrong type is an error naming it)."""
    from pydrake.common.yaml import yaml_load_typed

    text = read_checked_yaml_text(path, what)
    try:
        return yaml_load_typed(schema=schema, data=text)
    except Exception as e:  # RuntimeError from Drake, ValueError from numpy on ragged rows
        raise UserError(f"{path}: not a {what} file: {' '.join(str(e).split())[:200]}") from None


def _check_heights(path: Path, where: str, heights: list[HeightEntry]) -> None:
    for j, e in enumerate(heights):
        number_in(path, f"{where}[{j}].hw", e.hw, -MAX_COORD_M, MAX_COORD_M)
        number_in(path, f"{where}[{j}].sim", e.sim, -MAX_COORD_M, MAX_COORD_M)


def load_points(path: str | Path) -> CalibrationPoints:
    path = Path(path)
    pts = _load_typed(path, CalibrationPoints, "calibration points")
    if not pts.areas:
        raise field_error(path, "areas", {}, "no work areas")
    for name, a in pts.areas.items():
        if name not in AREAS:
            raise field_error(path, "areas", name, f"unknown work area (known: {', '.join(AREAS)})")
        for key in ("hw", "sim"):
            v = np.asarray(getattr(a, key), dtype=float)
            if v.ndim != 2 or v.shape[1] != 2:
                raise field_error(path, f"areas.{name}.{key}", v.tolist(),
                                  "must be a list of [x, y] pairs")
            if np.abs(v).max(initial=0.0) > MAX_COORD_M:
                raise field_error(path, f"areas.{name}.{key}", v.tolist(),
                                  f"coordinates must be within {MAX_COORD_M} m")
        _check_heights(path, f"areas.{name}.heights", a.heights)
        if len(a.hw) != len(a.sim):
            raise field_error(path, f"areas.{name}.sim", f"{len(a.sim)} points",
                              f"must match the {len(a.hw)} hardware points")
        hw = np.asarray(a.hw, dtype=float).reshape(-1, 2)
        if len(hw) < 2 or np.ptp(hw[:, 0]) < MIN_SPREAD_M or np.ptp(hw[:, 1]) < MIN_SPREAD_M:
            raise field_error(path, f"areas.{name}.hw", hw.tolist(),
                              f"need two or more points differing by {MIN_SPREAD_M} m or more "
                              "in x and in y")
        heights = [e.hw for e in a.heights]
        if len(set(heights)) != len(heights):
            raise field_error(path, f"areas.{name}.heights", heights, "repeated hardware heights")
        A = fit_work_area(a.hw, a.sim)
        for i in (0, 1):
            if not MIN_SCALE <= abs(A[i, i]) <= 1 / MIN_SCALE:
                raise field_error(path, f"areas.{name}.sim", np.asarray(a.sim).tolist(),
                                  f"the fitted scale {A[i, i]:.4g} is no real-to-sim map (expected "
                                  "near 1); check the points' units and order")
    return pts


def calibrate(points: CalibrationPoints) -> tuple[Real2SimMaps, list[Residuals]]:
    """Fit every area's map; residuals are the horizontal distances sim - A hw."""
    maps, res = Real2SimMaps(), []
    for name, a in points.areas.items():
        A = fit_work_area(a.hw, a.sim)
        maps.areas[name] = WorkAreaMap(A, list(a.heights))
        r = np.linalg.norm(apply_xz(A, a.hw) - np.asarray(a.sim, dtype=float), axis=1)
        res.append(Residuals(name, len(r), float(np.sqrt(np.mean(r ** 2))), float(r.max())))
    return maps, res
