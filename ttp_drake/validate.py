"""Shared checks of values read from files: finite numbers in range, unit quaternions,
7-D poses inside the kitchen, boxes that do not interpenetrate. Each raises a `UserError`
naming the file (`where`), the field and the value."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ttp_drake.errors import field_error

QUAT_NORM_TOL = 1e-3  # printed poses keep 6+ digits; a typo or a zero quaternion is far off
# The kitchen's floor (models/kitchen/kitchen.sdf: 4 m x 4 m centred at x = 0.5) and a
# height no dish is ever at: a pose outside is a typo (or a unit in millimetres).
KITCHEN_MIN_M = (-1.5, -2.0, -0.05)
KITCHEN_MAX_M = (2.5, 2.0, 2.0)


def number(where: object, field: str, v: object) -> float:
    """A finite int or float (not a bool, not a string)."""
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise field_error(where, field, v, "must be a number")
    f = float(v)
    if not math.isfinite(f):
        raise field_error(where, field, v, "must be a finite number")
    return f


def number_in(where: object, field: str, v: object, lo: float, hi: float,
              lo_open: bool = False, hi_open: bool = False) -> float:
    """A finite number in [lo, hi] (an open end excluded)."""
    f = number(where, field, v)
    if f < lo or f > hi or (lo_open and f == lo) or (hi_open and f == hi):
        raise field_error(where, field, v,
                          f"must be in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}")
    return f


def integer_in(where: object, field: str, v: object, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
        raise field_error(where, field, v, "must be an integer")
    if not lo <= v <= hi:
        raise field_error(where, field, v, f"must be in {lo}..{hi}")
    return int(v)


def numbers(where: object, field: str, v: object, n: int | None = None) -> list[float]:
    """A list of finite numbers (of length n, if given)."""
    if not isinstance(v, (list, tuple)) or (n is not None and len(v) != n):
        raise field_error(where, field, v, f"must be a list of {n or 'some'} numbers")
    return [number(where, f"{field}[{i}]", x) for i, x in enumerate(v)]


def pose7(where: object, field: str, v: object, inside_kitchen: bool = True) -> tuple[float, ...]:
    """xyz + wxyz: 7 finite numbers, a quaternion of unit norm (within QUAT_NORM_TOL;
    normalised if it is off by more than rounding), a position inside the kitchen."""
    p = numbers(where, field, v, 7)
    q = np.asarray(p[3:])
    norm = math.hypot(*p[3:])  # inf, not a warning, for 1e308s
    if abs(norm - 1.0) > QUAT_NORM_TOL:
        raise field_error(where, field, v, f"the quaternion (w, x, y, z) has norm {norm:.4g}, not 1")
    if inside_kitchen:
        position_inside_kitchen(where, field, p[:3])
    return tuple(p) if abs(norm - 1.0) < 1e-9 else (*p[:3], *(q / norm).tolist())


def position_inside_kitchen(where: object, field: str, p: Sequence[float]) -> None:
    for axis, x, lo, hi in zip("xyz", p, KITCHEN_MIN_M, KITCHEN_MAX_M):
        if not lo <= x <= hi:
            raise field_error(where, field, [round(float(c), 4) for c in p],
                              f"{axis} = {x:g} m is outside the kitchen ([{lo}, {hi}] m)")


def box_corners(R: np.ndarray, p: np.ndarray, half: np.ndarray) -> np.ndarray:
    """The 8 corners (8, 3) of a box of half extents `half` at rotation R and centre p."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return p + (signs * half) @ R.T


def boxes_overlap(Ra: np.ndarray, pa: np.ndarray, ha: np.ndarray,
                  Rb: np.ndarray, pb: np.ndarray, hb: np.ndarray, tol: float) -> bool:
    """True if two oriented boxes interpenetrate by more than `tol` (the separating-axis test
    on the 15 axes of two boxes, each box shrunk by `tol`)."""
    ha, hb = np.maximum(ha - tol, 0.0), np.maximum(hb - tol, 0.0)
    d = pb - pa
    axes = [Ra[:, i] for i in range(3)] + [Rb[:, i] for i in range(3)]
    axes += [np.cross(Ra[:, i], Rb[:, j]) for i in range(3) for j in range(3)]
    for a in axes:
        n = np.linalg.norm(a)
        if n < 1e-9:
            continue
        a = a / n
        ra = np.sum(ha * np.abs(Ra.T @ a))
        rb = np.sum(hb * np.abs(Rb.T @ a))
        if abs(d @ a) > ra + rb:
            return False
    return True
