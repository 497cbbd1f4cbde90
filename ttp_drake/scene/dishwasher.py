"""The dishwasher and the kitchen as SDFormat, built from `ttp_drake.task.layout` only.

Dishwasher: a tub (welded to the world), a door on a revolute joint at the hinge line
(0 closed, `door_open_rad` lying flat, opening towards the robot), and two racks on prismatic
joints along -x (0 pushed in, `travel_m` pulled out). Each rack frame is the centre of its
floor's top surface when pushed in, so `layout.dish_in_rack_pose_W` is a pose in the real rack.
Door and rack have a handle bar on standoffs with a gap a finger pad fits into; each rack has
rows of tines over its tine zone, for plates to lean on. Model frames
are the world frame; every number comes from the layout module.
"""

from __future__ import annotations

from ttp_drake.scene.sdf import Link, Part, link_sdf, model_sdf
from ttp_drake.task import layout

WALL_M = 0.02
RACK_WIRE_M = 0.006
HANDLE_BAR_M = 0.012
HANDLE_GAP_M = 0.03  # standoff length: the bar's distance from the surface it is mounted on
HANDLE_LEN_M = 0.16
TINE_SPACING_M = 0.05  # between the tines of a row
# The bottom rack's bar stands higher on its posts, within the Panda's reach when pushed in.
DOOR_HANDLE_GAP_M = 0.04  # above the door's top edge: the fingers around it clear the tub's top
RACK_HANDLE_GAP_M = {"top": HANDLE_GAP_M, "bottom": 0.09}
DOOR_DAMPING = 2.0  # N m s / rad: the door stays where it is left
# N s / m: a rack rolls in its rails against this much; at 10 a dish lowered into a rack
# nudged it in by 5-8 cm as it was placed, and its candidates with it.
RACK_DAMPING = 60.0
FURNITURE_MU = 0.6

_STEEL = (0.75, 0.76, 0.78, 1.0)
_DARK = (0.25, 0.25, 0.27, 1.0)
_RACK = (0.55, 0.57, 0.62, 1.0)


def _box(name, size, xyz, rgba=_STEEL) -> Part:
    return Part(name, "box", tuple(size), tuple(xyz), rgba=rgba, mu=FURNITURE_MU)


def tub_parts() -> list[Part]:
    d = layout.DISHWASHER
    x0, x1 = d.front_x_m, d.front_x_m + d.depth_m
    w, h, t = d.width_m, d.height_m, WALL_M
    xc = 0.5 * (x0 + x1)
    return [
        _box("floor", (d.depth_m, w, d.hinge_z_m), (xc, 0, d.hinge_z_m / 2)),
        _box("top", (d.depth_m, w, t), (xc, 0, h - t / 2)),
        _box("back", (t, w, h), (x1 - t / 2, 0, h / 2)),
        _box("left", (d.depth_m, t, h), (xc, w / 2 - t / 2, h / 2)),
        _box("right", (d.depth_m, t, h), (xc, -w / 2 + t / 2, h / 2)),
    ]


def _handle(prefix: str, base_xyz, outward: str, rgba=_DARK, gap_m: float = HANDLE_GAP_M
            ) -> list[Part]:
    """A bar along y on two standoffs, `gap_m` from the mounting point along `outward`
    ("-x" or "+z"), centred on base_xyz."""
    bx, by, bz = base_xyz
    g, b, half = gap_m, HANDLE_BAR_M, HANDLE_LEN_M / 2 - 0.01
    if outward == "-x":
        bar = _box(f"{prefix}_bar", (b, HANDLE_LEN_M, b), (bx - g, by, bz), rgba)
        posts = [_box(f"{prefix}_post{i}", (g, b, b), (bx - g / 2, by + s * half, bz), rgba)
                 for i, s in enumerate((-1, 1))]
    else:
        bar = _box(f"{prefix}_bar", (b, HANDLE_LEN_M, b), (bx, by, bz + g), rgba)
        posts = [_box(f"{prefix}_post{i}", (b, b, g), (bx, by + s * half, bz + g / 2), rgba)
                 for i, s in enumerate((-1, 1))]
    return [bar, *posts]


def door_parts() -> list[Part]:
    """In the hinge frame (x towards the tub when closed, z up the door)."""
    d = layout.DISHWASHER
    t, L = d.door_thickness_m, d.door_length_m
    # The handle runs along the door's top edge, as on many dishwashers: the hand takes it from
    # above both to pull the door open and, with the door lying open, to lift it shut.
    return [_box("panel", (t, d.width_m, L), (-t / 2, 0, L / 2))] + _handle(
        "handle", (-t / 2, 0, L), "+z", gap_m=DOOR_HANDLE_GAP_M
    )


def rack_parts(name: str) -> list[Part]:
    """In the rack frame: origin at the centre of the floor's top surface."""
    s = layout.rack(name)
    dx, dy = s.inner_size_m
    w, h = RACK_WIRE_M, s.wall_height_m
    parts = [
        # A wire-thin floor: a tray on edge in the bottom rack (27.6 cm tall) came 4 mm short
        # of a 1 cm slab under the top rack, was wedged under it as the rack went in, and
        # pushed the rack back out after the hand.
        _box("floor", (dx + 2 * w, dy + 2 * w, w), (0, 0, -w / 2), _RACK),
        _box("wall_front", (w, dy + 2 * w, h), (-dx / 2 - w / 2, 0, h / 2), _RACK),
        _box("wall_back", (w, dy + 2 * w, h), (dx / 2 + w / 2, 0, h / 2), _RACK),
        _box("wall_left", (dx, w, h), (0, dy / 2 + w / 2, h / 2), _RACK),
        _box("wall_right", (dx, w, h), (0, -dy / 2 - w / 2, h / 2), _RACK),
    ]
    return parts + tine_parts(name) + _handle("handle", (-dx / 2 - w / 2, 0, h), "+z",
                                              gap_m=RACK_HANDLE_GAP_M[name])


def tine_parts(name: str) -> list[Part]:
    """Rows of upright tines along the rack's depth (x), at `layout.tine_rows_y`: a plate
    standing in a slot between two rows leans a few degrees onto one of them."""
    zone = layout.tine_zone(name)
    w, h = layout.TINE_WIDTH_M, layout.TINE_HEIGHT_M
    n = int(round((zone.x_max - zone.x_min) / TINE_SPACING_M))
    xs = [zone.x_min + (i + 0.5) * (zone.x_max - zone.x_min) / n for i in range(n)]
    return [_box(f"tine_{r}_{i}", (w, w, h), (x, y, h / 2), _RACK)
            for r, y in enumerate(layout.tine_rows_y(name)) for i, x in enumerate(xs)]


def dishwasher_sdf() -> str:
    d = layout.DISHWASHER
    links = [link_sdf(Link("tub", tub_parts(), 30.0))]
    links.append(link_sdf(Link("door", door_parts(), 4.0, (d.front_x_m, 0, d.hinge_z_m))))
    joints = [
        '    <joint name="tub_weld" type="fixed"><parent>world</parent><child>tub</child></joint>',
        _joint("door_hinge", "revolute", "door", "0 -1 0", 0.0, d.door_open_rad, DOOR_DAMPING),
    ]
    for name in ("top", "bottom"):
        s = layout.rack(name)
        links.append(link_sdf(Link(f"{name}_rack", rack_parts(name), 2.0,
                                   (s.center_in_x_m, 0, s.floor_z_m))))
        joints.append(_joint(f"{name}_rack_slide", "prismatic", f"{name}_rack", "-1 0 0", 0.0,
                             s.travel_m, RACK_DAMPING))
    return model_sdf(
        "dishwasher",
        "\n".join(links + joints),
        comment="dishwasher: generated by ttp_drake/scene/dishwasher.py from "
        "ttp_drake/task/layout.py. Primitives only; ours.",
    )


def _joint(name, kind, child, axis, lo, hi, damping) -> str:
    return (
        f'    <joint name="{name}" type="{kind}"><parent>tub</parent><child>{child}</child>'
        f"<axis><xyz>{axis}</xyz><limit><lower>{lo:.9g}</lower><upper>{hi:.9g}</upper>"
        f"<effort>0</effort></limit><dynamics><damping>{damping:.9g}</damping></dynamics>"
        f"</axis></joint>"
    )


PEDESTAL_HALF_M = 0.12
_WOOD = (0.80, 0.72, 0.60, 1.0)
_WHITE = (0.93, 0.93, 0.92, 1.0)
_FLOOR = (0.55, 0.55, 0.52, 1.0)


def kitchen_parts() -> list[Part]:
    c, s = layout.COUNTER, layout.SINK
    top = layout.COUNTER_TOP_Z_M
    bx, by, bz = layout.ROBOT_BASE_XYZ_M
    sink_floor = top - layout.SINK_DEPTH_M
    t = 0.02
    (sx, sy), (lx, ly) = s.center, s.size
    parts = [
        _box("floor", (4.0, 4.0, 0.02), (0.5, 0, -0.01), _FLOOR),
        _box("counter", (*c.size, top), (*c.center, top / 2), _WOOD),
        _box("pedestal", (2 * PEDESTAL_HALF_M, 2 * PEDESTAL_HALF_M, bz), (bx, by, bz / 2), _DARK),
        _box("sink_cabinet", (lx, ly, sink_floor), (sx, sy, sink_floor / 2), _WHITE),
        *_sink_walls(s, sink_floor, t),
    ]
    return parts


def _sink_walls(s: layout.Box2, floor_z: float, t: float) -> list[Part]:
    h = layout.SINK_DEPTH_M
    (sx, sy), (lx, ly) = s.center, s.size
    z = floor_z + h / 2
    return [
        _box("sink_front", (t, ly, h), (s.x_min + t / 2, sy, z), _STEEL),
        _box("sink_back", (t, ly, h), (s.x_max - t / 2, sy, z), _STEEL),
        _box("sink_left", (lx, t, h), (sx, s.y_max - t / 2, z), _STEEL),
        _box("sink_right", (lx, t, h), (sx, s.y_min + t / 2, z), _STEEL),
    ]


def kitchen_sdf() -> str:
    return model_sdf(
        "kitchen",
        link_sdf(Link("kitchen", kitchen_parts(), 0.0))
        + '\n    <joint name="kitchen_weld" type="fixed"><parent>world</parent>'
        "<child>kitchen</child></joint>",
        comment="kitchen (floor, counter, robot pedestal, sink): generated by "
        "ttp_drake/scene/dishwasher.py from ttp_drake/task/layout.py. Primitives only; ours.",
    )
