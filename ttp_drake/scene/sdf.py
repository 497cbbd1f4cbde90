"""Primitive parts and the SDFormat text of links made from them, with mass and inertia.

A link is a list of `Part`s (box / cylinder / sphere / capsule at a pose). Mass is spread over
the parts in proportion to their volume and the link's inertia is the exact composite of the
solid primitives, computed with Drake's `SpatialInertia` arithmetic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

Vec3 = tuple[float, float, float]

# Point-contact stiffness of every surface we model (two in contact act in series: 5e5 N/m):
# a 40 N squeeze sinks a pad 0.1 mm into a 4 mm dish wall. Drake's default, estimated from
# the plant's masses, is soft enough here for pads to sink through most of such a wall.
POINT_STIFFNESS_N_M = 1.0e6


@dataclass(frozen=True)
class Part:
    """One primitive in a link frame. `size`: box (x, y, z); cylinder/capsule (radius, length);
    sphere (radius,). `rpy` rotates the primitive (its axis is z for cylinders and capsules)."""

    name: str
    shape: str
    size: tuple[float, ...]
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)
    collision: bool = True
    visual: bool = True
    massive: bool = True  # counts towards the link's inertia
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    mu: float | None = None  # friction (static = dynamic); None: Drake's default

    def volume(self) -> float:
        s = self.size
        if self.shape == "box":
            return s[0] * s[1] * s[2]
        if self.shape == "cylinder":
            return math.pi * s[0] ** 2 * s[1]
        if self.shape == "sphere":
            return 4.0 / 3.0 * math.pi * s[0] ** 3
        if self.shape == "capsule":
            return math.pi * s[0] ** 2 * s[1] + 4.0 / 3.0 * math.pi * s[0] ** 3
        raise ValueError(f"unknown shape {self.shape!r}")


@dataclass
class Link:
    name: str
    parts: list[Part] = field(default_factory=list)
    mass_kg: float = 1.0
    xyz: Vec3 = (0.0, 0.0, 0.0)  # link pose in the model frame
    rpy: Vec3 = (0.0, 0.0, 0.0)


def _unit_inertia(p: Part):
    from pydrake.multibody.tree import UnitInertia

    s = p.size
    if p.shape == "box":
        return UnitInertia.SolidBox(*s)
    if p.shape == "cylinder":
        return UnitInertia.SolidCylinder(s[0], s[1], [0.0, 0.0, 1.0])
    if p.shape == "sphere":
        return UnitInertia.SolidSphere(s[0])
    if p.shape == "capsule":
        return UnitInertia.SolidCapsule(s[0], s[1], [0.0, 0.0, 1.0])
    raise ValueError(p.shape)


def composite_inertia(parts: list[Part], mass_kg: float) -> tuple[np.ndarray, np.ndarray]:
    """(p_LScm (3,), I_SScm_L (3, 3)): centre of mass and rotational inertia about it, in the
    link frame, of the massive parts as uniform solids sharing `mass_kg` by volume."""
    from pydrake.math import RigidTransform, RollPitchYaw
    from pydrake.multibody.tree import SpatialInertia

    massive = [p for p in parts if p.massive]
    total_v = sum(p.volume() for p in massive)
    M = SpatialInertia.Zero()
    for p in massive:
        m = mass_kg * p.volume() / total_v
        X_LP = RigidTransform(RollPitchYaw(*p.rpy), list(p.xyz))
        M_P = SpatialInertia(m, [0.0, 0.0, 0.0], _unit_inertia(p))  # about P's origin = centroid
        M_L = M_P.ReExpress(X_LP.rotation()).Shift(-X_LP.translation())
        M += M_L
    p_cm = M.get_com()
    I_cm = M.Shift(p_cm).CalcRotationalInertia().CopyToFullMatrix3()
    return np.asarray(p_cm), np.asarray(I_cm)


def _f(x: float) -> str:
    if abs(x) < 1e-12:
        return "0"
    s = f"{x:.9g}"
    return "0" if s == "-0" else s


def _v(xs) -> str:
    return " ".join(_f(float(x)) for x in xs)


def _geometry(p: Part) -> str:
    s = p.size
    if p.shape == "box":
        return f"<box><size>{_v(s)}</size></box>"
    if p.shape == "cylinder":
        return f"<cylinder><radius>{_f(s[0])}</radius><length>{_f(s[1])}</length></cylinder>"
    if p.shape == "sphere":
        return f"<sphere><radius>{_f(s[0])}</radius></sphere>"
    if p.shape == "capsule":
        return f"<capsule><radius>{_f(s[0])}</radius><length>{_f(s[1])}</length></capsule>"
    raise ValueError(p.shape)


def link_sdf(link: Link, indent: str = "    ") -> str:
    """The `<link>` element of `link`."""
    i1, i2, i3 = indent, indent * 2, indent * 3
    out = [f'{i1}<link name="{link.name}">', f"{i2}<pose>{_v(link.xyz)} {_v(link.rpy)}</pose>"]
    if link.mass_kg > 0 and any(p.massive for p in link.parts):
        p_cm, I = composite_inertia(link.parts, link.mass_kg)
        out += [
            f"{i2}<inertial>",
            f"{i3}<pose>{_v(p_cm)} 0 0 0</pose>",
            f"{i3}<mass>{_f(link.mass_kg)}</mass>",
            f"{i3}<inertia><ixx>{_f(I[0, 0])}</ixx><ixy>{_f(I[0, 1])}</ixy>"
            f"<ixz>{_f(I[0, 2])}</ixz><iyy>{_f(I[1, 1])}</iyy><iyz>{_f(I[1, 2])}</iyz>"
            f"<izz>{_f(I[2, 2])}</izz></inertia>",
            f"{i2}</inertial>",
        ]
    for p in link.parts:
        pose = f"<pose>{_v(p.xyz)} {_v(p.rpy)}</pose>"
        geom = f"<geometry>{_geometry(p)}</geometry>"
        if p.visual:
            rgba = _v(p.rgba)
            out.append(
                f'{i2}<visual name="{p.name}_visual">{pose}{geom}'
                f"<material><diffuse>{rgba}</diffuse></material></visual>"
            )
        if p.collision:
            props = ""
            if p.mu is not None:
                props = (
                    f"<drake:proximity_properties><drake:mu_dynamic>{_f(p.mu)}</drake:mu_dynamic>"
                    f"<drake:mu_static>{_f(p.mu)}</drake:mu_static>"
                    f"<drake:point_contact_stiffness>{_f(POINT_STIFFNESS_N_M)}"
                    f"</drake:point_contact_stiffness></drake:proximity_properties>"
                )
            out.append(f'{i2}<collision name="{p.name}">{pose}{geom}{props}</collision>')
    out.append(f"{i1}</link>")
    return "\n".join(out)


def model_sdf(name: str, body: str, comment: str = "") -> str:
    head = f"<!-- {comment} -->\n" if comment else ""
    return (
        '<?xml version="1.0"?>\n'
        + head
        + '<sdf version="1.9" xmlns:drake="http://drake.mit.edu">\n'
        + f'  <model name="{name}">\n'
        + body
        + "\n  </model>\n</sdf>\n"
    )


def ring(
    name: str,
    r_bottom: float,
    r_top: float,
    z_bottom: float,
    z_top: float,
    thickness: float,
    n: int,
    rgba,
    mu: float | None = None,
) -> list[Part]:
    """A (possibly conical) wall as `n` flat boxes around z: inner radius r_bottom at z_bottom
    rising to r_top at z_top. Boxes overlap slightly at their edges so the wall has no gaps."""
    parts = []
    # Lift the bottom so the outer lower corners of the leaning boxes end on z_bottom.
    z_bottom += thickness * math.sin(math.atan2(r_top - r_bottom, z_top - z_bottom))
    dr, dz = r_top - r_bottom, z_top - z_bottom
    slant = math.hypot(dr, dz)
    tilt = math.atan2(dr, dz)  # lean outwards from vertical
    r_mid = 0.5 * (r_bottom + r_top) + thickness / 2 * math.cos(tilt)
    z_mid = 0.5 * (z_bottom + z_top) - thickness / 2 * math.sin(tilt)
    width = 2 * (max(r_bottom, r_top) + thickness) * math.tan(math.pi / n) * 1.02
    for k in range(n):
        a = 2 * math.pi * k / n
        # Box frame: x radial (thickness), y tangential (width), z along the slant. Yaw by a,
        # then pitch by the tilt about the box's own y (tangent) axis: roll-pitch-yaw = (0, tilt, a).
        parts.append(
            Part(
                f"{name}{k}",
                "box",
                (thickness, width, slant),
                (r_mid * math.cos(a), r_mid * math.sin(a), z_mid),
                (0.0, tilt, a),
                rgba=rgba,
                mu=mu,
            )
        )
    return parts
