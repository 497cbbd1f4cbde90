"""Real-to-sim: the appendix's (A.3) per-work-area maps from hardware to simulation coordinates.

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
from ttp_drake.io import write_text_atomic

AREAS: tuple[str, ...] = ("counter", "top", "bottom", "sink")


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
        from pydrake.common.yaml import yaml_load_typed

        path = Path(path)
        if not path.is_file():
            raise UserError(f"{path}: no such real-to-sim map file")
        try:
            maps = yaml_load_typed(schema=Real2SimMaps, filename=str(path))
        except RuntimeError as e:
            raise UserError(f"{path}: {e}") from None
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
            if abs(A[0, 0]) < 1e-9 or abs(A[1, 1]) < 1e-9:
                raise field_error(path, f"areas.{name}.A", A.tolist(), "a scale is zero")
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


def load_points(path: str | Path) -> CalibrationPoints:
    from pydrake.common.yaml import yaml_load_typed

    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such calibration points file")
    try:
        pts = yaml_load_typed(schema=CalibrationPoints, filename=str(path))
    except RuntimeError as e:
        raise UserError(f"{path}: {e}") from None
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
        if len(a.hw) != len(a.sim):
            raise field_error(path, f"areas.{name}.sim", f"{len(a.sim)} points",
                              f"must match the {len(a.hw)} hardware points")
        hw = np.asarray(a.hw, dtype=float).reshape(-1, 2)
        if len(hw) < 2 or np.ptp(hw[:, 0]) <= 0 or np.ptp(hw[:, 1]) <= 0:
            raise field_error(path, f"areas.{name}.hw", hw.tolist(),
                              "need two or more points differing in x and in y")
        heights = [e.hw for e in a.heights]
        if len(set(heights)) != len(heights):
            raise field_error(path, f"areas.{name}.heights", heights, "repeated hardware heights")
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
