"""Per-object estimates and the cloud -> detections pipeline.

Position. The token pose of a dish is the centre of its bounding box. The cameras see a
dish's top and the sides that face them, never its bottom, so the mean of the points (the
paper's estimator, docs/paper.md §4) is pulled towards the cameras and up towards the rim. We use instead:
- horizontal: the mid-range of the points in the dish's own yaw frame, between the 1st and
  99th percentiles (robust to stray points, unbiased when the rim is seen all round, which
  three cameras looking down on the work areas give); for a cup, whose handle tip is a few
  points a percentile trims, the back of its round body plus half the cup's length along
  the yaw;
- height: the support plane's height (fitted by RANSAC) plus the category's half height as
  the dish stands, since the bottom is hidden and the top is a thin rim. For an unknown
  category, the middle between the support and the highest point.
The mean is still reported (`mean_W`), and the tests compare both.

Orientation, where the category needs one (the rest are round: identity):
- cup: the handle is the part of the cup farthest from its centroid, so the yaw is the
  direction from the centroid to the mean of the farthest 5 % of its points (the cup's
  body frame has the handle on +x);
- tray: the long axis of the smallest rectangle around its footprint (the long side is the
  body's y axis), a yaw known up to a half turn, which a tray's symmetry makes irrelevant;
- plates and trays in a rack stand on edge: the rack's on-edge orientation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ttp_drake.perception import classify
from ttp_drake.perception.classify import UNKNOWN_CATEGORY, ColourConfig
from ttp_drake.perception.fusion import WORK_AREA_NAMES, Cloud, work_areas
from ttp_drake.perception.segmentation import (
    Rejected,
    SegmentationConfig,
    min_area_rect,
    segment,
)
from ttp_drake.task.categories import CATEGORY_NAMES
from ttp_drake.task.layout import STAND_ON_EDGE

ON_EDGE_Q = (math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0)  # layout's on-edge rotation (wxyz)


@dataclass
class Detection:
    """One object seen: its category (or `unknown`), its pose, how it was measured."""

    category: str
    pose_W: np.ndarray  # (7,) xyz + wxyz, centre of the category's box
    area: str  # counter, top, bottom or sink
    points: int
    median_rgb: np.ndarray  # (3,)
    extents_m: np.ndarray  # measured: the footprint's smallest rectangle (long, short), height
    mean_W: np.ndarray  # mean of the points, for comparison
    reason: str = ""  # why the category is unknown
    # The cluster's points: indices into the cloud it was detected in (the fused cloud of the
    # same evaluation), so the grasp stage works on the very points this dish was seen as.
    indices: np.ndarray | None = None
    # The category its colour says, where the size ruled that out (unknown): a tray fallen
    # over in a rack is too wide for a tray on edge.
    colour_says: str = ""

    @property
    def p_WO(self) -> np.ndarray:
        return self.pose_W[:3]


@dataclass
class DetectionResult:
    detections: list[Detection] = field(default_factory=list)
    rejected: list[Rejected] = field(default_factory=list)
    planes: list = field(default_factory=list)


def yaw_quaternion(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def estimate_yaw(category: str, xy: np.ndarray) -> float:
    """Yaw (rad) of a dish about z from its points' horizontal coordinates (N, 2)."""
    xy = np.asarray(xy, dtype=float)
    if category == "cup" and len(xy) >= 10:
        c = xy.mean(axis=0)
        r = np.linalg.norm(xy - c, axis=1)
        far = xy[r >= np.percentile(r, 95)]
        d = far.mean(axis=0) - c
        return float(math.atan2(d[1], d[0]))
    if category == "tray" and len(xy) >= 10:
        major = min_area_rect(xy)[0][:, 0]
        # The tray's long side is its body y axis: yaw turns body y onto the major axis.
        yaw = math.atan2(major[1], major[0]) - math.pi / 2
        return float((yaw + math.pi / 2) % math.pi - math.pi / 2)
    return 0.0


def midrange_xy(xy: np.ndarray, yaw: float, q: float = 1.0) -> np.ndarray:
    """Centre (2,) of the percentile box of points (N, 2) in a frame turned by `yaw`."""
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    local = np.asarray(xy) @ R
    lo, hi = np.percentile(local, [q, 100.0 - q], axis=0)
    return R @ (0.5 * (lo + hi))


def estimate_pose(category: str, xyz: np.ndarray, support_z_m: float, in_rack: bool
                  ) -> tuple[np.ndarray, np.ndarray]:
    """(pose_W (7,), measured extents (3,)) of one cluster; see the module docstring."""
    xyz = np.asarray(xyz, dtype=float)
    known = category in CATEGORY_NAMES
    if in_rack and category in STAND_ON_EDGE:
        yaw, q = 0.0, np.array(ON_EDGE_Q)
    else:
        yaw = estimate_yaw(category, xyz[:, :2]) if known else 0.0
        q = yaw_quaternion(yaw)
    p_xy = midrange_xy(xyz[:, :2], yaw)
    if category == "cup":
        # The handle's tip is a few points that a percentile trims; the back of the round
        # body is well seen, and the box reaches the cup's half length beyond it.
        Rc = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
        local = xyz[:, :2] @ Rc
        u = np.percentile(local[:, 0], 1.0) + classify.standing_extents_m("cup", False)[0] / 2
        v = 0.5 * sum(np.percentile(local[:, 1], [1.0, 99.0]))
        p_xy = Rc @ np.array([u, v])
    footprint = min_area_rect(xyz[:, :2])[1]  # long, short: the size check needs no yaw
    top = float(np.percentile(xyz[:, 2], 99.0))
    height = top - support_z_m
    if known:
        z = support_z_m + 0.5 * classify.standing_extents_m(category, in_rack)[2]
    else:
        z = support_z_m + 0.5 * height
    return np.array([p_xy[0], p_xy[1], z, *q]), np.array([footprint[0], footprint[1], height])


@dataclass(frozen=True)
class DetectorConfig:
    colour: ColourConfig = ColourConfig()
    segmentation: SegmentationConfig = SegmentationConfig()
    size_tol_m: float = 0.02


def detect(cloud: Cloud, cfg: DetectorConfig = DetectorConfig(), areas: dict | None = None
           ) -> DetectionResult:
    """A fused, cropped cloud -> detections (category, pose) and the rejected clusters."""
    areas = areas or work_areas()
    seg = segment(cloud.xyz, cloud.rgb, cloud.area, areas, WORK_AREA_NAMES,
                  lambda rgb: classify.colour_labels(rgb, cfg.colour), cfg.segmentation)
    out = DetectionResult(rejected=list(seg.rejected), planes=list(seg.planes))
    for cl in seg.clusters:
        xyz = cloud.xyz[cl.indices]
        median = np.median(cloud.rgb[cl.indices], axis=0)
        in_rack = cl.area in ("top", "bottom")
        name = classify.classify_colour(median, cfg.colour)
        reason, colour_says = "", ""
        if name == "neutral":  # the points' labels agreed on a hue, their median did not
            name, reason = UNKNOWN_CATEGORY, "median colour has no hue"
        elif name == UNKNOWN_CATEGORY:
            reason = "colour matches no palette entry"
        pose, ext = estimate_pose(name, xyz, cl.support_z_m, in_rack)
        if name != UNKNOWN_CATEGORY:
            ok, why = classify.size_consistent(name, ext, in_rack, cfg.size_tol_m)
            if not ok:
                near = classify.nearest_known_object(ext, in_rack)
                colour_says = name
                name, reason = UNKNOWN_CATEGORY, f"{why}; its size is nearest a {near}"
                pose, ext = estimate_pose(name, xyz, cl.support_z_m, in_rack)
        out.detections.append(Detection(name, pose, cl.area, len(cl.indices), median, ext,
                                        xyz.mean(axis=0), reason, np.asarray(cl.indices), colour_says))
    # A stable order (by area, then x, then y) so that refs repeat from frame to frame.
    out.detections.sort(key=lambda d: (WORK_AREA_NAMES.index(d.area), round(d.pose_W[0], 3),
                                       round(d.pose_W[1], 3)))
    return out
