"""The seven dish models: thin-walled primitives at the task domain's sizes, colours, masses.

Body frame: the centre of the category's bounding box (`categories.half_extents_m`, z up), so
a task-domain pose of a dish is the pose of this body. Walls are rings of thin boxes (4 mm),
four small sphere feet carry the dish (walls and base end 1 mm above them: few contacts, a
stable rest under point contact), plates have a steep rim to pinch, the cup a handle on +x.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ttp_drake.scene.sdf import Link, Part, composite_inertia, link_sdf, model_sdf, ring
from ttp_drake.task.categories import category

WALL_M = 0.004  # wall thickness of every dish
FOOT_R_M = 0.003  # four small spheres carry a resting dish (few contacts: a fast, stable rest)
LIFT_M = 0.001  # walls and bases end this far above the feet's bottom
RING_N = 16  # boxes in a round wall
RING_N_BIG = 24  # ... of the big plate
DISH_MU = 0.8  # friction of dish surfaces (glazed ceramic on rubber pads is about this)


def _rgba(name: str) -> tuple[float, float, float, float]:
    return (*category(name).rgb, 1.0)


def _feet(c, r: float, z0: float, center=(0.0, 0.0), square: tuple[float, float] | None = None):
    """Four spheres touching z0 from above, at radius r (or at the corners of a rectangle)."""
    if square is not None:
        spots = [(sx * square[0], sy * square[1]) for sx in (-1, 1) for sy in (-1, 1)]
    else:
        spots = [(r, 0.0), (0.0, r), (-r, 0.0), (0.0, -r)]
    return [
        Part(f"foot{i}", "sphere", (FOOT_R_M,), (center[0] + x, center[1] + y, z0 + FOOT_R_M),
             rgba=c, mu=DISH_MU, visual=False, massive=False)
        for i, (x, y) in enumerate(spots)
    ]


def pinched_wall(name: str) -> tuple[float, float, float, float]:
    """(inner radius at its bottom, inner radius at its top, z of its bottom, z of its top), in
    the body frame, of the round wall that a rim pinch holds: a bowl's wall, a plate's rim,
    a glass's wall (vertical)."""
    hx, hy, hz = category(name).half_extents_m
    r_top = min(hx, hy) - WALL_M
    r_bot = {"small_bowl": 0.6 * r_top, "big_bowl": 0.6 * r_top,
             "small_plate": r_top - 0.006, "big_plate": r_top - 0.006}.get(name, r_top)
    return r_bot, r_top, -hz + LIFT_M, hz


def wall_flare_rad(name: str) -> float:
    """How far the pinched wall leans outwards from vertical (0 for a glass or a cup)."""
    r_bot, r_top, z_bot, z_top = pinched_wall(name)
    return math.atan2(r_top - r_bot, z_top - z_bot)


def dish_parts(name: str) -> list[Part]:
    """The primitives of one category's dish in its body frame."""
    hx, hy, hz = category(name).half_extents_m
    c = _rgba(name)
    t = WALL_M
    z0, z1 = -hz, hz
    zw = z0 + LIFT_M  # bottom of walls and bases
    if name == "cup":
        r_out = hy  # the body is round; the handle makes the x extent larger
        cx = -hx + r_out  # body axis, so that body + handle fill the bounding box
        wall = [
            Part(p.name, p.shape, p.size, (p.xyz[0] + cx, p.xyz[1], p.xyz[2]), p.rpy,
                 rgba=c, mu=DISH_MU)
            for p in ring("wall", r_out - t, r_out - t, zw, z1, t, RING_N, c, DISH_MU)
        ]
        handle_x0 = cx + r_out - 0.002
        grip_len = hx - handle_x0  # from the wall to the bounding box edge
        return wall + _feet(c, r_out - 0.012, z0, (cx, 0.0)) + [
            Part("base", "cylinder", (r_out - t, 0.005), (cx, 0.0, zw + 0.0025), rgba=c,
                 mu=DISH_MU),
            Part("handle_top", "box", (grip_len, 0.012, 0.008),
                 (handle_x0 + grip_len / 2, 0.0, 0.5 * z1), rgba=c, mu=DISH_MU),
            Part("handle_bottom", "box", (grip_len, 0.012, 0.008),
                 (handle_x0 + grip_len / 2, 0.0, 0.5 * z0 + 0.01), rgba=c, mu=DISH_MU),
            Part("handle_grip", "box", (0.008, 0.012, 0.5 * (z1 - z0) - 0.01 + 0.008),
                 (hx - 0.004, 0.0, 0.25 * (z1 + z0) + 0.005), rgba=c, mu=DISH_MU),
        ]
    if name == "glass":
        _, r, _, _ = pinched_wall(name)
        return ring("wall", r, r, zw, z1, t, RING_N, c, DISH_MU) + _feet(c, r - 0.008, z0) + [
            Part("base", "cylinder", (r, 0.008), (0.0, 0.0, zw + 0.004), rgba=c, mu=DISH_MU)
        ]
    if name in ("small_bowl", "big_bowl"):
        r_bot, r_top, _, _ = pinched_wall(name)
        return ring("wall", r_bot, r_top, zw, z1, t, RING_N, c, DISH_MU) + _feet(
            c, r_bot - 0.005, z0) + [
            Part("base", "cylinder", (r_bot + 0.002, 0.004), (0.0, 0.0, zw + 0.002),
                 rgba=c, mu=DISH_MU)
        ]
    if name in ("small_plate", "big_plate"):
        r_bot, r_top, _, _ = pinched_wall(name)  # a steep rim, pinched between the fingers
        n = RING_N if name == "small_plate" else RING_N_BIG
        return ring("rim", r_bot, r_top, zw, z1, t, n, c, DISH_MU) + _feet(
            c, r_bot - 0.01, z0) + [
            Part("base", "cylinder", (r_bot + 0.002, 0.004), (0.0, 0.0, zw + 0.002),
                 rgba=c, mu=DISH_MU)
        ]
    if name == "tray":
        h = z1 - zw
        zc = 0.5 * (z1 + zw)
        return _feet(c, 0.0, z0, square=(hx - 0.012, hy - 0.012)) + [
            Part("floor", "box", (2 * hx - 2 * t, 2 * hy - 2 * t, 0.005),
                 (0.0, 0.0, zw + 0.0025), rgba=c, mu=DISH_MU),
            Part("wall_xp", "box", (t, 2 * hy, h), (hx - t / 2, 0.0, zc), rgba=c, mu=DISH_MU),
            Part("wall_xn", "box", (t, 2 * hy, h), (-hx + t / 2, 0.0, zc), rgba=c, mu=DISH_MU),
            Part("wall_yp", "box", (2 * hx - 2 * t, t, h), (0.0, hy - t / 2, zc), rgba=c,
                 mu=DISH_MU),
            Part("wall_yn", "box", (2 * hx - 2 * t, t, h), (0.0, -hy + t / 2, zc), rgba=c,
                 mu=DISH_MU),
        ]
    raise KeyError(name)


def com_O(name: str) -> np.ndarray:
    """A category's centre of mass in its body frame (the model's, as the plant has it)."""
    return _com_O(name).copy()


@functools.cache
def _com_O(name: str) -> np.ndarray:
    return np.asarray(composite_inertia(dish_parts(name), category(name).mass_kg)[0], float)


def dish_link(name: str) -> Link:
    return Link(name="body", parts=dish_parts(name), mass_kg=category(name).mass_kg)


def dish_sdf(name: str) -> str:
    cat = category(name)
    return model_sdf(
        name,
        link_sdf(dish_link(name)),
        comment=(
            f"{name}: generated by ttp_drake/scene/dishes.py from ttp_drake/task/categories.py "
            f"(half-extents {cat.half_extents_m} m, {cat.mass_kg} kg). Primitives only; ours."
        ),
    )
