"""Random initial scenes: dishes on the counter, none overlapping, the dishwasher closed."""

from __future__ import annotations

import math

import numpy as np

from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category
from ttp_drake.task.state import Dish, State

MAX_PER_CATEGORY = 5  # as in the original generator
DISHES_RANGE = {"full": (6, 14), "dynamic": (6, 14), "more_objects": (15, 20)}
_YAWS = (0.0, math.pi / 2, math.pi, -math.pi / 2)


def counter_pose(x: float, y: float, yaw: float, category_name: str) -> tuple[float, ...]:
    z = layout.COUNTER_TOP_Z_M + category(category_name).half_extents_m[2]
    return (x, y, z, *layout.yaw_quaternion(yaw))


def random_scene(rng: np.random.Generator, num_dishes: int, margin_m: float = 0.01) -> State:
    """`num_dishes` dishes (at most 5 per category) at free, axis-aligned spots on the counter."""
    if not 1 <= num_dishes <= MAX_PER_CATEGORY * len(CATEGORY_NAMES):
        raise ValueError(f"num_dishes must be 1..{MAX_PER_CATEGORY * len(CATEGORY_NAMES)}")
    pool = [c for c in CATEGORY_NAMES for _ in range(MAX_PER_CATEGORY)]
    for _attempt in range(100):
        cats = [pool[i] for i in rng.choice(len(pool), size=num_dishes, replace=False)]
        # Large dishes first: they are the hard ones to fit.
        order = sorted(range(num_dishes), key=lambda i: -np.prod(category(cats[i]).footprint_half_m))
        boxes: list[layout.Box2] = []
        poses: dict[int, tuple[float, ...]] = {}
        for i in order:
            placed = False
            for _try in range(200):
                yaw = _YAWS[rng.integers(4)]
                hx, hy = category(cats[i]).footprint_half_m
                if abs(math.sin(yaw)) > 0.5:
                    hx, hy = hy, hx
                c = layout.COUNTER
                x = rng.uniform(c.x_min + hx + margin_m, c.x_max - hx - margin_m)
                y = rng.uniform(c.y_min + hy + margin_m, c.y_max - hy - margin_m)
                box = layout.Box2(x - hx, x + hx, y - hy, y + hy)
                if not any(layout.overlaps(box, b, margin_m) for b in boxes):
                    boxes.append(box)
                    poses[i] = counter_pose(x, y, yaw, cats[i])
                    placed = True
                    break
            if not placed:
                break
        else:
            dishes = [Dish(id=i, category=cats[i], pose_counter=poses[i]) for i in range(num_dishes)]
            return State(dishes=dishes)
    raise RuntimeError(f"could not fit {num_dishes} dishes on the counter")
