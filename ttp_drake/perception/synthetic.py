"""Synthetic coloured clouds with known answers: dishes as the cameras would see them.

Each dish is its category's box filled the way the Drake models are shaped: a round wall
(cup, glass, bowls, plates; the cup with a handle on +x) or a rectangular wall (tray), plus a
base, in the palette colour; only the parts a camera looking down could see are sampled
(walls and the inside floor, never the bottom). Supports are dense grids in a neutral colour.
For unit tests and for checking the pipeline without a renderer; nothing here is used by the
pipeline itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ttp_drake.perception.fusion import WORK_AREA_NAMES, Cloud, crop_to_work_areas, work_areas
from ttp_drake.task.categories import category

WOOD_RGB = (0.80, 0.72, 0.60)
STEEL_RGB = (0.55, 0.57, 0.62)


@dataclass
class SynthDish:
    category: str
    p_WO: tuple[float, float, float]  # box centre
    yaw_rad: float = 0.0
    on_edge: bool = False  # plates/trays standing in a rack (face normal along world y)
    rgb: tuple[float, float, float] | None = None  # default: the palette colour


def _rot(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def dish_points_O(name: str, spacing_m: float, rng: np.random.Generator) -> np.ndarray:
    """Surface points (N, 3) of a category's shape in its body frame (box centre, z up)."""
    hx, hy, hz = category(name).half_extents_m
    n_z = max(2, int(2 * hz / spacing_m) + 1)
    zs = np.linspace(-hz, hz, n_z)

    def ring(r: float, cx: float = 0.0) -> np.ndarray:
        n = max(12, int(2 * math.pi * r / spacing_m))
        t = np.linspace(0, 2 * math.pi, n, endpoint=False)
        a, z = np.meshgrid(t, zs)
        return np.stack([cx + r * np.cos(a).ravel(), r * np.sin(a).ravel(), z.ravel()], axis=1)

    def disc(r: float, z: float, cx: float = 0.0) -> np.ndarray:
        g = np.arange(-r, r + 1e-9, spacing_m)
        x, y = np.meshgrid(g, g)
        keep = x ** 2 + y ** 2 <= r ** 2
        return np.stack([cx + x[keep], y[keep], np.full(keep.sum(), z)], axis=1)

    if name == "cup":
        r = hy
        cx = -hx + r
        handle_x = np.arange(cx + r, hx + 1e-9, spacing_m)
        hz_g = np.arange(-0.5 * hz, 0.5 * hz, spacing_m)
        hxg, hzg = np.meshgrid(handle_x, hz_g)
        handle = np.stack([hxg.ravel(), np.zeros(hxg.size), hzg.ravel()], axis=1)
        pts = np.concatenate([ring(r, cx), disc(r, -hz + 0.005, cx), handle])
    elif name == "tray":
        gx = np.arange(-hx, hx + 1e-9, spacing_m)
        gy = np.arange(-hy, hy + 1e-9, spacing_m)
        walls = []
        for z in zs:
            walls += [np.stack([gx, np.full_like(gx, s * hy), np.full_like(gx, z)], 1) for s in (-1, 1)]
            walls += [np.stack([np.full_like(gy, s * hx), gy, np.full_like(gy, z)], 1) for s in (-1, 1)]
        x, y = np.meshgrid(gx, gy)
        floor = np.stack([x.ravel(), y.ravel(), np.full(x.size, -hz + 0.006)], axis=1)
        pts = np.concatenate(walls + [floor])
    else:
        r = min(hx, hy)
        pts = np.concatenate([ring(r), disc(r, -hz + 0.005)])
    return pts + rng.normal(0.0, 1e-4, pts.shape)


def dish_cloud_W(d: SynthDish, spacing_m: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    p_O = dish_points_O(d.category, spacing_m, rng)
    if d.on_edge:  # +90 deg about x: body z -> world -y, body y -> world z
        p_O = p_O @ np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], dtype=float)
    p_W = p_O @ _rot(d.yaw_rad).T + np.asarray(d.p_WO)
    rgb = np.asarray(d.rgb if d.rgb is not None else category(d.category).rgb, dtype=float)
    shade = rng.uniform(0.6, 1.0, (len(p_W), 1))  # the shading a renderer would add
    return p_W, np.clip(rgb[None, :] * shade, 0.0, 1.0)


def plane_points(x: tuple[float, float], y: tuple[float, float], z: float, spacing_m: float
                 ) -> np.ndarray:
    gx, gy = np.meshgrid(np.arange(x[0], x[1], spacing_m), np.arange(y[0], y[1], spacing_m))
    return np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)], axis=1)


def scene_cloud(dishes: list[SynthDish], spacing_m: float = 0.004, seed: int = 0,
                supports: bool = True, noise_m: float = 0.0) -> Cloud:
    """A cropped, labelled world cloud of dishes on the work areas' supports."""
    rng = np.random.default_rng(seed)
    xyz, rgb = [], []
    if supports:
        for name in WORK_AREA_NAMES:
            a = work_areas()[name]
            p = plane_points((a.lo[0], a.hi[0]), (a.lo[1], a.hi[1]), a.support_z_m, spacing_m)
            xyz.append(p)
            col = WOOD_RGB if name == "counter" else STEEL_RGB
            rgb.append(np.tile(col, (len(p), 1)))
    for d in dishes:
        p, c = dish_cloud_W(d, spacing_m, rng)
        xyz.append(p)
        rgb.append(c)
    xyz = np.concatenate(xyz) if xyz else np.zeros((0, 3))
    if noise_m > 0:
        xyz = xyz + rng.normal(0.0, noise_m, xyz.shape)
    rgb = np.concatenate(rgb) if rgb else np.zeros((0, 3))
    return crop_to_work_areas(Cloud(xyz, rgb, np.full(len(xyz), -1, dtype=np.int8)))
