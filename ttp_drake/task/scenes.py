"""Random initial scenes: dishes on the counter, none overlapping, the dishwasher closed."""

from __future__ import annotations

import math

import numpy as np

from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category
from ttp_drake.task.state import Dish, State

MAX_PER_CATEGORY = 5  # as in the original generator
DISHES_RANGE = {"full": (6, 14), "dynamic": (6, 14), "more_objects": (15, 18)}
GRID_M = 0.02


def counter_pose(x: float, y: float, yaw: float, category_name: str) -> tuple[float, ...]:
    z = layout.COUNTER_TOP_Z_M + category(category_name).half_extents_m[2]
    return (x, y, z, *layout.yaw_quaternion(yaw))


def random_scene(rng: np.random.Generator, num_dishes: int, margin_m: float = 0.01,
                 categories=None) -> State:
    """`num_dishes` dishes (at most 5 per category; of `categories` only if given, then at most
    5 per category of them) at random free spots on the counter.

    Dishes are axis-aligned (yaw a multiple of 90 degrees); each takes a uniformly random
    spot among the free ones on a 2 cm grid, largest dishes first.
    """
    cats_in = CATEGORY_NAMES if categories is None else [c for c in CATEGORY_NAMES if c in set(categories)]
    if categories is not None:
        num_dishes = min(num_dishes, MAX_PER_CATEGORY * len(cats_in))
    if not 1 <= num_dishes <= MAX_PER_CATEGORY * len(cats_in):
        raise ValueError(f"num_dishes must be 1..{MAX_PER_CATEGORY * len(cats_in)}")
    pool = [c for c in cats_in for _ in range(MAX_PER_CATEGORY)]
    c = layout.COUNTER
    gx, gy = np.meshgrid(np.arange(c.x_min, c.x_max, GRID_M), np.arange(c.y_min, c.y_max, GRID_M))
    gx, gy = gx.ravel(), gy.ravel()
    for _attempt in range(50):
        cats = [pool[i] for i in rng.choice(len(pool), size=num_dishes, replace=False)]
        order = sorted(range(num_dishes), key=lambda i: -np.prod(category(cats[i]).footprint_half_m))
        boxes: list[tuple[float, float, float, float]] = []
        poses: dict[int, tuple[float, ...]] = {}
        for i in order:
            turn = int(rng.integers(4))
            yaw = (0.0, math.pi / 2, math.pi, -math.pi / 2)[turn]
            hx, hy = category(cats[i]).footprint_half_m
            if turn % 2:
                hx, hy = hy, hx
            ok = (gx - hx >= c.x_min + margin_m) & (gx + hx <= c.x_max - margin_m)
            ok &= (gy - hy >= c.y_min + margin_m) & (gy + hy <= c.y_max - margin_m)
            ok &= layout.spawn_reachable(gx, gy)
            for (bx0, bx1, by0, by1) in boxes:
                ok &= (gx + hx + margin_m <= bx0) | (bx1 + margin_m <= gx - hx) | \
                      (gy + hy + margin_m <= by0) | (by1 + margin_m <= gy - hy)
            free = np.flatnonzero(ok)
            if free.size == 0:
                break
            # Uniform over free spots; after many failures, pack tightly in rows from the
            # counter's back edge (the reachable area is a disc's segment: rows, then along x).
            k = free[rng.integers(free.size)] if _attempt < 10 else free[np.lexsort((gx[free], gy[free]))[0]]
            x, y = float(gx[k]), float(gy[k])
            boxes.append((x - hx, x + hx, y - hy, y + hy))
            poses[i] = counter_pose(x, y, yaw, cats[i])
        else:
            return State(dishes=[Dish(id=i, category=cats[i], pose_counter=poses[i])
                                 for i in range(num_dishes)])
    raise RuntimeError(f"could not fit {num_dishes} dishes on the counter")
