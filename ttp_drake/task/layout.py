"""The kitchen in metres, defined once: counter, sink, dishwasher, racks, placement candidates.

World frame W: z up, origin on the floor. The dishwasher's front face is at x = 0.72, its door
hinged at the bottom of that face (opening towards -x) and its two racks sliding along -x out
over the open door. The Panda stands beside it, as a person would: on a pedestal off the open
door's -y edge, half-way along the pulled-out racks, facing -x. On its right (+y) are the door
and the racks, on its left (-y) the counter, on its front-left the sink. Every place the arm
must serve is checked by `ttp-drake reach` (`ttp_drake.manipulation.reach`). The Drake scene
builds exactly these boxes, and a placement candidate here is a real pose inside a real rack.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np

from ttp_drake.task.categories import category

RACKS: tuple[str, ...] = ("top", "bottom")
# Plates and trays stand on edge (their face normal along the rack's y axis); cups, glasses
# and bowls stand upright. A tray (6.6 cm thick) stands on its own wall; a plate, 2-3 cm thick
# and as tall as it is wide, needs rows of tines to lean on, as in a real dishwasher.
STAND_ON_EDGE: tuple[str, ...] = ("small_plate", "big_plate", "tray")
IN_TINES: tuple[str, ...] = ("small_plate", "big_plate")
_ON_EDGE_Q = (math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0)  # +90 deg about x: face normal -> y
MAX_DISHES_PER_RACK = 8
# Each rack's +y side is a tine zone: TINE_SLOTS slots between rows of tines TINE_PITCH_M
# apart, the plates' only place; everything else stands in the rest of the rack. Four slots
# leave the rest wide enough for two columns of big bowls.
TINE_PITCH_M = 0.04
TINE_SLOTS = 4
TINE_WIDTH_M = 0.005
TINE_HEIGHT_M = 0.09
CLEARANCE_M = 0.005  # between neighbouring dishes, and between a dish and a tine
# A tray stands on its edge, 6.6 cm thick and 27.6 cm tall: one that arrives a few mm towards
# the rack's side wall comes down on the wall's top and tips (8 mm off in the hand was traced,
# against 2.2 mm of room when the grid ran up to the wall). Its row keeps this far from it.
ON_EDGE_WALL_CLEARANCE_M = 0.015


@dataclass(frozen=True)
class Box2:
    """An axis-aligned rectangle in the world xy plane."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float

    @property
    def center(self) -> tuple[float, float]:
        return 0.5 * (self.x_min + self.x_max), 0.5 * (self.y_min + self.y_max)

    @property
    def size(self) -> tuple[float, float]:
        return self.x_max - self.x_min, self.y_max - self.y_min


@dataclass(frozen=True)
class RackSpec:
    name: str
    inner_size_m: tuple[float, float]  # depth (x), width (y) of the loading area
    floor_z_m: float  # world height of the surface dishes stand on
    center_in_x_m: float  # rack centre x when pushed in
    travel_m: float  # slide distance from in to out (towards the robot, -x)
    wall_height_m: float

    def center_x_m(self, pulled_out: bool) -> float:
        return self.center_in_x_m - (self.travel_m if pulled_out else 0.0)


@dataclass(frozen=True)
class DishwasherSpec:
    front_x_m: float  # x of the front face (the door's hinge line)
    width_m: float  # along y, centred on y = 0
    depth_m: float  # along x
    height_m: float
    hinge_z_m: float
    door_length_m: float  # from the hinge up to the door's top edge when closed
    door_thickness_m: float
    door_open_rad: float  # the door lies horizontal when open


# The Panda stands beside the dishwasher, as a person would: on a pedestal off the open door's
# right edge (-y), half-way along the pulled-out racks, facing away from the tub (-x). Its
# right (+y) sweeps the open door and the racks, its left (-y) the counter and the sink.
ROBOT_BASE_XYZ_M = (0.43, -0.50, 0.40)
ROBOT_BASE_YAW_RAD = math.pi
COUNTER = Box2(x_min=-0.25, x_max=1.10, y_min=-1.25, y_max=-0.64)  # beside the dishwasher
# Dishes spawn on the counter only with their centre this close (horizontally) to the arm's
# base: `ttp-drake reach` audits that a dish there can be picked.
SPAWN_RADIUS_M = 0.76
COUNTER_TOP_Z_M = 0.45
SINK = Box2(x_min=-0.34, x_max=0.06, y_min=-0.68, y_max=-0.30)
SINK_DEPTH_M = 0.20
SINK_DROP_XYZ_M = (-0.14, -0.49, 0.55)  # where a dish is let go above the sink

# The tub stands on a 16 cm plinth, as real ones do: the open door lies that high, so the hand
# can take its side edge to close it, and the bottom rack rolls out above it.
DISHWASHER = DishwasherSpec(
    front_x_m=0.72,
    width_m=0.62,
    depth_m=0.60,
    height_m=0.82,
    hinge_z_m=0.16,
    door_length_m=0.66,  # its top edge flush with the tub's top
    door_thickness_m=0.03,
    door_open_rad=math.pi / 2,
)

_RACK_DEPTH, _RACK_WIDTH = 0.50, 0.56
_RACK_IN_X = DISHWASHER.front_x_m + 0.02 + _RACK_DEPTH / 2
# Pulled out, a rack clears the tub entirely, so the hand can reach its back row from above.
_RACK_TRAVEL = 0.58
RACK_SPECS: dict[str, RackSpec] = {
    # The bottom rack's floor 5 cm above the open door's inner face; 29 cm of headroom under
    # the top rack for a big plate on edge (26 cm).
    "bottom": RackSpec("bottom", (_RACK_DEPTH, _RACK_WIDTH), 0.21, _RACK_IN_X, _RACK_TRAVEL, 0.06),
    "top": RackSpec("top", (_RACK_DEPTH, _RACK_WIDTH), 0.50, _RACK_IN_X, _RACK_TRAVEL, 0.06),
}


def spawn_reachable(x_m, y_m):
    """Whether (arrays of) counter points are where a dish may spawn: within SPAWN_RADIUS_M of
    the arm's base."""
    bx, by, _ = ROBOT_BASE_XYZ_M
    return np.hypot(np.asarray(x_m) - bx, np.asarray(y_m) - by) <= SPAWN_RADIUS_M


def rack(name: str) -> RackSpec:
    try:
        return RACK_SPECS[name]
    except KeyError:
        raise KeyError(f"unknown rack {name!r}; known: top, bottom") from None


@dataclass(frozen=True)
class Candidate:
    """A placement pose for one category in one rack, in the rack frame (origin: floor centre)."""

    index: int
    rack: str
    category: str
    xy_m: tuple[float, float]

    @property
    def on_edge(self) -> bool:
        return self.category in STAND_ON_EDGE

    @property
    def half_extents_m(self) -> tuple[float, float, float]:
        """Half-extents along the rack's x, y, z as the dish stands there."""
        hx, hy, hz = category(self.category).half_extents_m
        return (hx, hz, hy) if self.on_edge else (hx, hy, hz)

    @property
    def footprint(self) -> Box2:
        hx, hy, _ = self.half_extents_m
        x, y = self.xy_m
        return Box2(x - hx, x + hx, y - hy, y + hy)


def _grid(lo: float, hi: float, half: float) -> list[float]:
    """Centres of a dish of half-width `half` inside [lo, hi], half a footprint (plus half the
    clearance) apart, so every other centre packs dishes side by side."""
    span = (hi - lo) / 2 - half
    if span < 0:
        return []
    stride = half + CLEARANCE_M / 2
    n = int(math.floor(2 * span / stride + 1e-9)) + 1
    offset = (2 * span - (n - 1) * stride) / 2  # centre the grid in the zone
    mid = (lo + hi) / 2
    return [mid - span + offset + i * stride for i in range(n)]


def tine_zone(rack_name: str) -> Box2:
    """The plates' part of a rack's floor, in the rack frame: its +y side, from the first row of
    tines to the side wall, TINE_SLOTS slots wide."""
    dx, dy = rack(rack_name).inner_size_m
    return Box2(-dx / 2, dx / 2, _wall_row_y(rack_name) - TINE_SLOTS * TINE_PITCH_M, dy / 2)


def _wall_row_y(rack_name: str) -> float:
    # The last row stands against the side wall, so every slot is one pitch wide (with the row
    # a pitch from the wall's inner face, the last slot was 2.5 mm narrower and off centre).
    return rack(rack_name).inner_size_m[1] / 2 - TINE_WIDTH_M / 2


def upright_zone(rack_name: str) -> Box2:
    """The rest of the floor, clear of the first row of tines: cups, glasses, bowls, trays."""
    dx, dy = rack(rack_name).inner_size_m
    edge = tine_zone(rack_name).y_min - TINE_WIDTH_M / 2 - CLEARANCE_M
    return Box2(-dx / 2, dx / 2, -dy / 2, edge)


def tine_rows_y(rack_name: str) -> tuple[float, ...]:
    """Rack-frame y of the rows of tines, one pitch apart: the zone's inner edge, between slots,
    and along the side wall (which is lower than a plate's lean)."""
    y0 = tine_zone(rack_name).y_min
    return tuple(y0 + k * TINE_PITCH_M for k in range(TINE_SLOTS + 1))


def tine_slots_y(rack_name: str) -> tuple[float, ...]:
    y0 = tine_zone(rack_name).y_min
    return tuple(y0 + (k + 0.5) * TINE_PITCH_M for k in range(TINE_SLOTS))


@cache
def candidates(rack_name: str, category_name: str) -> tuple[Candidate, ...]:
    """The placement candidates of a category in a rack, in the expert's raster order.

    Plates stand in the tine zone's slots, anywhere along a slot; every other category on a
    grid over the upright zone. Along a grid, neighbouring candidates overlap, so a placed
    dish removes several, as in the original code (no fixed places). Order: back of the rack
    first (far from the robot, +x), then left to right (-y to +y); the tine slots right to
    left (+y to -y): the hand sets a plate down from the slot on the plate's -y side (the
    arm's; from +y the wrist is out of reach over both racks), which must still be empty.
    """
    probe = Candidate(0, rack_name, category_name, (0.0, 0.0))
    hx, hy, _ = probe.half_extents_m
    if category_name in IN_TINES:
        zone = tine_zone(rack_name)
        ys = [y for y in reversed(tine_slots_y(rack_name)) if y + hy <= zone.y_max]
    else:
        zone = upright_zone(rack_name)
        y_min = zone.y_min + (ON_EDGE_WALL_CLEARANCE_M if probe.on_edge else 0.0)
        ys = _grid(y_min, zone.y_max, hy)
    xs = _grid(zone.x_min, zone.x_max, hx)
    poses = [(x, y) for x in sorted(xs, reverse=True) for y in ys]
    return tuple(Candidate(i, rack_name, category_name, p) for i, p in enumerate(poses))


def overlaps(a: Box2, b: Box2, clearance_m: float = CLEARANCE_M) -> bool:
    return not (
        a.x_max + clearance_m <= b.x_min
        or b.x_max + clearance_m <= a.x_min
        or a.y_max + clearance_m <= b.y_min
        or b.y_max + clearance_m <= a.y_min
    )


def yaw_quaternion(yaw_rad: float) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of a rotation by `yaw_rad` about z."""
    return (math.cos(yaw_rad / 2), 0.0, 0.0, math.sin(yaw_rad / 2))


def rack_pose_W(rack_name: str, pulled_out: bool) -> np.ndarray:
    """7-D pose (xyz + wxyz) of a rack's floor centre in the world."""
    spec = rack(rack_name)
    return np.array([spec.center_x_m(pulled_out), 0.0, spec.floor_z_m, 1.0, 0.0, 0.0, 0.0])


def dish_in_rack_pose_W(c: Candidate, pulled_out: bool) -> np.ndarray:
    """7-D world pose of a dish resting on candidate `c` (its centre, half its height up)."""
    spec = rack(c.rack)
    z = spec.floor_z_m + c.half_extents_m[2]
    x = spec.center_x_m(pulled_out) + c.xy_m[0]
    q = _ON_EDGE_Q if c.on_edge else (1.0, 0.0, 0.0, 0.0)
    return np.array([x, c.xy_m[1], z, *q])


def door_pose_W(is_open: bool) -> np.ndarray:
    """7-D pose of the door's hinge frame: rotation about -y by the opening angle."""
    angle = DISHWASHER.door_open_rad if is_open else 0.0
    # Opening swings the top edge towards the robot (-x): a rotation about -y.
    q = (math.cos(angle / 2), 0.0, -math.sin(angle / 2), 0.0)
    return np.array([DISHWASHER.front_x_m, 0.0, DISHWASHER.hinge_z_m, *q])


def sink_pose_W() -> np.ndarray:
    return np.array([*SINK_DROP_XYZ_M, 1.0, 0.0, 0.0, 0.0])


# Token extents of the dishwasher's parts, so the planner can tell them from dishes.
DOOR_EXTENTS_M = (DISHWASHER.door_thickness_m, DISHWASHER.width_m, DISHWASHER.door_length_m)
RACK_EXTENTS_M = (_RACK_DEPTH, _RACK_WIDTH, 0.06)
