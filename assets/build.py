"""Turn :class:`~assets.params.ObjectParams` into a MuJoCo model and its annotation.

The fixed body's geoms sit in the world body (static); the moving part is one
body, placed at its joint anchor with world-aligned axes, so its joint axis in the
body frame is its world axis at the closed state. Every name carries the ``obj_``
prefix, except the handle's geoms, which start with ``handle`` so a grasp check
can find them. All geoms are boxes and cylinders with the environment's collision
bits; every gap between the part and the fixed body is at least 2 mm.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from assets.params import HandleParams, ObjectParams
from openheart.objects_format import JointAnnotation, ObjectAnnotation, box_corners
from robots.description import ENV_CONAFFINITY, ENV_CONTYPE

#: Carcass board thickness [m].
BOARD_M = 0.018
#: Gap between the panel's back face and the fixed body's front [m].
FRONT_GAP_M = 0.003
#: Drawer tray board thickness [m] and its clearance to the carcass [m].
TRAY_BOARD_M = 0.01
TRAY_CLEARANCE_M = 0.004
#: Gap around a drawer front in the chest's face frame [m].
FACE_GAP_M = 0.003
#: Friction of the object's surfaces (sliding, torsional, rolling).
FRICTION = "0.6 0.005 0.0001"

PART_BODY = "obj_part"
JOINT_NAME = "obj_joint"
PANEL_GEOM = "obj_panel"


@dataclass(frozen=True)
class Geom:
    """A primitive in world coordinates at the closed state."""

    name: str
    type: str  # "box" | "cylinder"
    material: str
    lo: np.ndarray | None = None  # box: min corner
    hi: np.ndarray | None = None  # box: max corner
    p0: np.ndarray | None = None  # cylinder: end points and radius
    p1: np.ndarray | None = None
    radius: float = 0.0

    def aabb(self) -> tuple[np.ndarray, np.ndarray]:
        if self.type == "box":
            assert self.lo is not None and self.hi is not None
            return self.lo, self.hi
        assert self.p0 is not None and self.p1 is not None
        axis = (self.p1 - self.p0) / np.linalg.norm(self.p1 - self.p0)
        grow = self.radius * np.sqrt(np.clip(1.0 - axis**2, 0.0, 1.0))
        return np.minimum(self.p0, self.p1) - grow, np.maximum(self.p0, self.p1) + grow


def _box(name: str, lo: tuple[float, ...], hi: tuple[float, ...], material: str) -> Geom:
    lo_a, hi_a = np.array(lo, dtype=float), np.array(hi, dtype=float)
    assert np.all(hi_a > lo_a), (name, lo, hi)
    return Geom(name, "box", material, lo=lo_a, hi=hi_a)


def _cyl(name: str, p0: tuple[float, ...], p1: tuple[float, ...], radius: float, material: str) -> Geom:
    return Geom(name, "cylinder", material, p0=np.array(p0, dtype=float), p1=np.array(p1, dtype=float), radius=radius)


# -- the handle -----------------------------------------------------------------------


def handle_geoms(h: HandleParams) -> tuple[list[Geom], np.ndarray]:
    """The handle's geoms and its grasp point (world, closed state)."""
    m = "obj_mat_handle"
    y, z = h.y_m, h.z_m
    if h.type == "knob":
        stem_len = h.standoff_m - h.depth_m / 2.0
        head_r = h.thickness_m / 2.0
        geoms = [
            _cyl("handle_stem", (0.0, y, z), (-stem_len, y, z), h.post_radius_m, m),
            _cyl("handle_head", (-stem_len, y, z), (-stem_len - h.depth_m, y, z), head_r, m),
        ]
        return geoms, np.array([-h.standoff_m, y, z])
    along = np.array([0.0, 0.0, 1.0]) if h.orientation == "vertical" else np.array([0.0, 1.0, 0.0])
    across = np.array([0.0, 1.0, 0.0]) if h.orientation == "vertical" else np.array([0.0, 0.0, 1.0])
    centre = np.array([-h.standoff_m, y, z])
    half = h.length_m / 2.0
    if h.type == "bar":
        r = h.thickness_m / 2.0
        geoms = [_cyl("handle_bar", tuple(centre - half * along), tuple(centre + half * along), r, m)]
        for k, sgn in enumerate((-1.0, 1.0)):
            c = centre + sgn * (half - h.post_inset_m) * along
            geoms.append(_cyl(f"handle_post_{k}", (0.0, c[1], c[2]), tuple(c), h.post_radius_m, m))
        return geoms, centre
    # U-shaped handle: a rectangular grip and two end legs reaching back to the panel.
    grip_half = np.abs(half * along + (h.thickness_m / 2.0) * across) + np.array([h.depth_m / 2.0, 0, 0])
    geoms = [_box("handle_grip", tuple(centre - grip_half), tuple(centre + grip_half), m)]
    leg = h.post_radius_m
    for k, sgn in enumerate((-1.0, 1.0)):
        c = centre + sgn * (half - leg) * along
        leg_half = np.abs(leg * along + (h.thickness_m / 2.0) * across)
        lo = c - leg_half
        hi = c + leg_half
        lo[0], hi[0] = -h.standoff_m, 0.0
        geoms.append(_box(f"handle_leg_{k}", tuple(lo), tuple(hi), m))
    return geoms, centre


# -- the fixed body -------------------------------------------------------------------


def _carcass(p: ObjectParams, lo_z: float, hi_z: float, half_w: float) -> list[Geom]:
    """An open-front box behind the panel: two sides, top, bottom, back."""
    m = "obj_mat_body"
    x0 = p.thickness_m + FRONT_GAP_M
    x1 = x0 + p.depth_m
    b = BOARD_M
    return [
        _box("obj_carcass_left", (x0, half_w - b, lo_z), (x1, half_w, hi_z), m),
        _box("obj_carcass_right", (x0, -half_w, lo_z), (x1, -half_w + b, hi_z), m),
        _box("obj_carcass_bottom", (x0, -half_w + b, lo_z), (x1, half_w - b, lo_z + b), m),
        _box("obj_carcass_top", (x0, -half_w + b, hi_z - b), (x1, half_w - b, hi_z), m),
        _box("obj_carcass_back", (x1 - b, -half_w + b, lo_z + b), (x1, half_w - b, hi_z - b), m),
    ]


def fixed_geoms(p: ObjectParams) -> list[Geom]:
    """The static body: carcass and plinth, wall plate, or doorway frame."""
    m = "obj_mat_body"
    x0 = p.thickness_m + FRONT_GAP_M
    x1 = x0 + p.depth_m
    w2 = p.width_m / 2.0
    top = p.bottom_m + p.height_m
    if p.mount == "doorway":
        reach = 0.45
        head = top + 0.3
        return [
            _box("obj_wall_left", (x0, w2 - 0.03, 0.0), (x0 + 0.1, w2 + reach, head), m),
            _box("obj_wall_right", (x0, -w2 - reach, 0.0), (x0 + 0.1, -w2 + 0.03, head), m),
            _box("obj_wall_lintel", (x0, -w2 + 0.03, top - 0.03), (x0 + 0.1, w2 - 0.03, head), m),
        ]
    if p.mount == "chest":
        half_w = w2 + p.face_margin_m
        geoms = _carcass(p, p.body_bottom_m, p.body_top_m, half_w)
        b = BOARD_M
        open_lo, open_hi = drawer_opening(p)
        inner = (x0, -half_w + b)
        if open_lo - b > p.body_bottom_m + b + 1e-4:
            geoms.append(_box("obj_divider_low", (inner[0], inner[1], open_lo - b), (x1 - b, half_w - b, open_lo), m))
        if open_hi + b < p.body_top_m - b - 1e-4:
            geoms.append(_box("obj_divider_high", (inner[0], inner[1], open_hi), (x1 - b, half_w - b, open_hi + b), m))
        # The face frame around the drawer front, in the panel's plane.
        t = p.thickness_m
        gap = FACE_GAP_M
        geoms += [
            _box("obj_face_left", (0.0, w2 + gap, p.body_bottom_m), (t, half_w, p.body_top_m), m),
            _box("obj_face_right", (0.0, -half_w, p.body_bottom_m), (t, -w2 - gap, p.body_top_m), m),
        ]
        if p.bottom_m - gap - p.body_bottom_m > 0.005:
            geoms.append(_box("obj_face_low", (0.0, -w2 - gap, p.body_bottom_m), (t, w2 + gap, p.bottom_m - gap), m))
        if p.body_top_m - top - gap > 0.005:
            geoms.append(_box("obj_face_high", (0.0, -w2 - gap, top + gap), (t, w2 + gap, p.body_top_m), m))
        geoms.append(_plinth(p, half_w, p.body_bottom_m))
        return geoms
    geoms = _carcass(p, p.bottom_m, top, w2)
    if p.mount == "floor":
        geoms.append(_plinth(p, w2, p.bottom_m))
    else:  # wall: the cabinet hangs on a wall plate behind it
        geoms.append(_box("obj_wall", (x1, -w2 - 0.35, 0.0), (x1 + 0.03, w2 + 0.35, max(top + 0.35, 1.4)), m))
    return geoms


def _plinth(p: ObjectParams, half_w: float, height: float) -> Geom:
    x0 = p.thickness_m + FRONT_GAP_M
    return _box(
        "obj_plinth", (x0 + 0.05, -half_w + 0.02, 0.0), (x0 + p.depth_m - 0.02, half_w - 0.02, height), "obj_mat_plinth"
    )


def drawer_opening(p: ObjectParams) -> tuple[float, float]:
    """Heights (low, high) of the chest's opening the drawer tray runs in."""
    lo = max(p.body_bottom_m + BOARD_M, p.bottom_m + 0.012)
    hi = min(p.body_top_m - BOARD_M, p.bottom_m + p.height_m - 0.012)
    return lo, hi


def tray_geoms(p: ObjectParams) -> list[Geom]:
    """The drawer's box behind its front: bottom, two sides, back."""
    m = "obj_mat_body"
    b = TRAY_BOARD_M
    open_lo, open_hi = drawer_opening(p)
    inner_half = p.width_m / 2.0 + p.face_margin_m - BOARD_M
    half = min(inner_half - TRAY_CLEARANCE_M, p.width_m / 2.0)
    z0, z1 = open_lo + TRAY_CLEARANCE_M, open_hi - TRAY_CLEARANCE_M
    x0 = p.thickness_m
    x1 = tray_back_x(p)
    return [
        _box("obj_tray_bottom", (x0, -half, z0), (x1, half, z0 + b), m),
        _box("obj_tray_left", (x0, half - b, z0 + b), (x1, half, z1), m),
        _box("obj_tray_right", (x0, -half, z0 + b), (x1, -half + b, z1), m),
        _box("obj_tray_back", (x1 - b, -half + b, z0 + b), (x1, half - b, z1), m),
    ]


def tray_back_x(p: ObjectParams) -> float:
    """x of the drawer tray's back face at the closed state (20 mm before the carcass back)."""
    return p.thickness_m + FRONT_GAP_M + p.depth_m - BOARD_M - 0.02


# -- the joint ------------------------------------------------------------------------


def joint_frame(p: ObjectParams) -> tuple[np.ndarray, np.ndarray]:
    """(anchor, axis) of the joint in the world; positive motion opens the part."""
    t, w2 = p.thickness_m, p.width_m / 2.0
    zc = p.bottom_m + p.height_m / 2.0
    if p.joint_type == "prismatic":
        return np.array([t, 0.0, zc]), np.array([-1.0, 0.0, 0.0])
    # The hinge runs along the panel's back edge on the opening side.
    frames = {
        "left": ((t, w2, zc), (0.0, 0.0, -1.0)),
        "right": ((t, -w2, zc), (0.0, 0.0, 1.0)),
        "up": ((t, 0.0, p.bottom_m + p.height_m), (0.0, 1.0, 0.0)),
        "down": ((t, 0.0, p.bottom_m), (0.0, -1.0, 0.0)),
    }
    anchor, axis = frames[p.opening_direction]
    return np.array(anchor), np.array(axis)


def part_geoms(p: ObjectParams) -> tuple[list[Geom], list[Geom], np.ndarray]:
    """(panel and tray geoms, handle geoms, grasp point) of the moving part, world frame."""
    panel = _box(
        PANEL_GEOM,
        (0.0, -p.width_m / 2.0, p.bottom_m),
        (p.thickness_m, p.width_m / 2.0, p.bottom_m + p.height_m),
        "obj_mat_panel",
    )
    body = [panel] + (tray_geoms(p) if p.joint_type == "prismatic" else [])
    handle, grasp = handle_geoms(p.handle)
    return body, handle, grasp


def _inertia(geoms: list[Geom], masses: list[float], origin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(CoM, full inertia 6-vector ixx iyy izz ixy ixz iyz) about the CoM, body frame at ``origin``.

    Each geom is taken as a solid box filling its bounding box.
    """
    total = sum(masses)
    centres = [0.5 * (g.aabb()[0] + g.aabb()[1]) - origin for g in geoms]
    com = sum(m * c for m, c in zip(masses, centres)) / total
    inertia = np.zeros((3, 3))
    for g, m, c in zip(geoms, masses, centres):
        size = g.aabb()[1] - g.aabb()[0]
        own = np.diag(m / 12.0 * (np.sum(size**2) - size**2))
        d = c - com
        inertia += own + m * (d @ d * np.eye(3) - np.outer(d, d))
    return com, np.array([inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]])


# -- emitting ---------------------------------------------------------------------------


def _f(x: float) -> str:
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _v(a: np.ndarray | tuple[float, ...]) -> str:
    return " ".join(_f(float(x)) for x in a)


def _rgba(c: tuple[float, ...]) -> str:
    return " ".join(_f(x) for x in c)


def _emit_geom(parent: ET.Element, g: Geom, origin: np.ndarray) -> None:
    attrs = {
        "name": g.name,
        "type": g.type,
        "material": g.material,
        "contype": str(ENV_CONTYPE),
        "conaffinity": str(ENV_CONAFFINITY),
        "friction": FRICTION,
    }
    if g.type == "box":
        assert g.lo is not None and g.hi is not None
        attrs["pos"] = _v(0.5 * (g.lo + g.hi) - origin)
        attrs["size"] = _v(0.5 * (g.hi - g.lo))
    else:
        assert g.p0 is not None and g.p1 is not None
        attrs["fromto"] = _v(np.concatenate([g.p0 - origin, g.p1 - origin]))
        attrs["size"] = _f(g.radius)
    ET.SubElement(parent, "geom", attrs)


def build(p: ObjectParams) -> tuple[str, ObjectAnnotation]:
    """The MJCF text of the object and its annotation (model path: ``<name>.xml``, same folder)."""
    anchor, axis = joint_frame(p)
    fixed = fixed_geoms(p)
    body_geoms, handle, grasp = part_geoms(p)

    root = ET.Element("mujoco", model=p.name)
    # Radians and explicit inertias, whatever the including file uses.
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    asset = ET.SubElement(root, "asset")
    for name, rgba in (
        ("obj_mat_body", p.body_rgba),
        ("obj_mat_panel", p.panel_rgba),
        ("obj_mat_handle", p.handle_rgba),
        ("obj_mat_plinth", (*(0.6 * c for c in p.body_rgba[:3]), 1.0)),
    ):
        ET.SubElement(asset, "material", name=name, rgba=_rgba(rgba), specular="0.3", shininess="0.3")
    world = ET.SubElement(root, "worldbody")
    for g in fixed:
        _emit_geom(world, g, np.zeros(3))
    part = ET.SubElement(world, "body", name=PART_BODY, pos=_v(anchor))
    parts = body_geoms + handle
    masses = _part_masses(p, body_geoms, handle)
    com, full = _inertia(parts, masses, anchor)
    ET.SubElement(part, "inertial", pos=_v(com), mass=_f(sum(masses)), fullinertia=_v(full))
    j = p.joint
    ET.SubElement(
        part,
        "joint",
        name=JOINT_NAME,
        type="hinge" if p.joint_type == "revolute" else "slide",
        pos="0 0 0",
        axis=_v(axis),
        range=f"0 {_f(j.range)}",
        damping=_f(j.damping),
        frictionloss=_f(j.frictionloss),
        stiffness=_f(j.stiffness),
        springref=_f(-j.preload),
        armature=_f(j.armature),
    )
    for g in parts:
        _emit_geom(part, g, anchor)
    ET.indent(root, space="  ")
    xml = ET.tostring(root, encoding="unicode") + "\n"
    return xml, annotation(p, handle, grasp, anchor, axis)


def _part_masses(p: ObjectParams, body: list[Geom], handle: list[Geom]) -> list[float]:
    """Split the part's mass: the handle's share over its geoms, the rest by volume."""
    vol = [float(np.prod(g.aabb()[1] - g.aabb()[0])) for g in body]
    hvol = [float(np.prod(g.aabb()[1] - g.aabb()[0])) for g in handle]
    rest = p.mass_kg - p.handle.mass_kg
    return [rest * v / sum(vol) for v in vol] + [p.handle.mass_kg * v / sum(hvol) for v in hvol]


def annotation(
    p: ObjectParams, handle: list[Geom], grasp: np.ndarray, anchor: np.ndarray, axis: np.ndarray
) -> ObjectAnnotation:
    """Cuboids, joint and alpha, computed from the same geometry as the model."""
    lo = np.min([g.aabb()[0] for g in handle], axis=0)
    hi = np.max([g.aabb()[1] for g in handle], axis=0)
    handle_corners = box_corners(lo, hi)
    panel_corners = box_corners(
        (0.0, -p.width_m / 2.0, p.bottom_m), (p.thickness_m, p.width_m / 2.0, p.bottom_m + p.height_m)
    )
    centre = handle_corners.mean(axis=0)
    if p.joint_type == "revolute":
        foot = anchor + ((centre - anchor) @ axis) * axis
        alpha = foot - centre
    else:
        alpha = np.array([0.0, 0.0, -1.0])
    return ObjectAnnotation(
        name=p.name,
        model_file=Path(f"{p.name}.xml"),
        joint=JointAnnotation(
            name=JOINT_NAME,
            type=p.joint_type,
            body=PART_BODY,
            axis_world=axis,
            limits=(0.0, p.joint.range),
            closed=0.0,
        ),
        handle_corners_world=handle_corners,
        panel_corners_world=panel_corners,
        alpha_world=alpha,
        opening_direction=p.opening_direction,
        handle_type=p.handle.type,
        handle_geoms=tuple(g.name for g in handle),
        panel_geom=PANEL_GEOM,
        grasp_point_world=grasp,
        placement=placement(p),
        extra={"generator": {"module": "assets.generate", "seed": p.seed, "split": p.split, "params": p.to_dict()}},
    )


def placement(p: ObjectParams) -> str:
    """Where the handle sits on the panel: ``<vertical>-<lateral>`` (top/centre/bottom, left/centre/right)."""
    h = p.handle
    u = h.y_m / (p.width_m / 2.0)  # +1 at the panel's left edge (robot's view)
    v = (h.z_m - p.bottom_m - p.height_m / 2.0) / (p.height_m / 2.0)
    lateral = "left" if u > 1.0 / 3.0 else "right" if u < -1.0 / 3.0 else "centre"
    vertical = "top" if v > 1.0 / 3.0 else "bottom" if v < -1.0 / 3.0 else "centre"
    return f"{vertical}-{lateral}"


def static_opening_force_n(p: ObjectParams, samples: int = 41) -> float:
    """Largest force [N] at the handle, along its motion, that holds the part open anywhere in its range.

    Spring, preload, friction and gravity; damping and inertia are left out (they
    vanish when pulling slowly).
    """
    j = p.joint
    q = np.linspace(0.0, j.range, samples)
    if p.joint_type == "prismatic":
        return float(np.max(j.stiffness * (q + j.preload) + j.frictionloss))
    anchor, axis = joint_frame(p)
    body, handle, _ = part_geoms(p)
    masses = _part_masses(p, body, handle)
    com, _ = _inertia(body + handle, masses, anchor)
    centre = np.mean([0.5 * (g.aabb()[0] + g.aabb()[1]) for g in handle], axis=0) - anchor
    radius = float(np.linalg.norm(centre - (centre @ axis) * axis))
    weight = np.array([0.0, 0.0, -9.81 * p.mass_kg])
    worst = 0.0
    for th in q:
        com_now = _rotate(com, axis, th)
        gravity = float(np.cross(com_now, weight) @ axis)  # > 0 helps opening
        worst = max(worst, (j.stiffness * (th + j.preload) + j.frictionloss - gravity) / radius)
    return worst


def _rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation of ``v`` about unit ``axis`` by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return v * c + np.cross(axis, v) * s + axis * (axis @ v) * (1.0 - c)
