"""Draw :class:`~assets.params.ObjectParams` from seeded ranges.

Each range is ``(train_lo, train_hi, test_lo, test_hi)`` with the test interval
containing the training one. A training object draws every value from the
training interval. A test object names some parameter groups (``size``,
``handle``, ``placement``) to extrapolate, and draws those groups' values from
the bands of the test interval that lie *outside* the training interval; the
rest it draws from the training interval with its own seed.

Reach: handle centres stay between 0.2 m and 0.95 m above the floor (the arm's
shoulder is about 0.5 m high and reaches about 0.65 m), and the static force to
hold any part open is at most :data:`MAX_HOLD_FORCE_N`.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from assets.build import static_opening_force_n
from assets.params import HandleParams, JointParams, ObjectParams
from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES

#: The largest static force [N] along the handle's motion any object needs.
MAX_HOLD_FORCE_N = 8.0
#: Handle centre heights [m]: training objects, and the test band around it.
HANDLE_Z_TRAIN = (0.22, 0.92)
HANDLE_Z_TEST = (0.2, 0.95)
GROUPS = ("size", "handle", "placement")

Range = tuple[float, float, float, float]

# -- handles: (train lo, train hi, test lo, test hi) ---------------------------------
BAR_LENGTH: Range = (0.22, 0.40, 0.16, 0.52)
BAR_DIAMETER: Range = (0.016, 0.022, 0.014, 0.025)
BAR_STANDOFF: Range = (0.042, 0.055, 0.038, 0.062)
U_LENGTH: Range = (0.10, 0.16, 0.085, 0.20)
U_WIDTH: Range = (0.014, 0.020, 0.012, 0.024)
U_DEPTH: Range = (0.010, 0.016, 0.008, 0.018)
U_STANDOFF: Range = (0.040, 0.050, 0.036, 0.058)
KNOB_DIAMETER: Range = (0.030, 0.042, 0.026, 0.048)
KNOB_THICKNESS: Range = (0.012, 0.016, 0.010, 0.018)
KNOB_STANDOFF: Range = (0.036, 0.044, 0.035, 0.050)
#: Handle centre's distance from a door's free edge [m].
EDGE_INSET: Range = (0.04, 0.07, 0.035, 0.13)
#: Lateral offset of a horizontal door/drawer handle from the panel centre, as a fraction of the half width.
LATERAL_OFFSET: Range = (0.0, 0.0, 0.25, 0.6)

_WOODS = (
    (0.76, 0.60, 0.42, 1.0),
    (0.55, 0.38, 0.24, 1.0),
    (0.90, 0.88, 0.84, 1.0),
    (0.35, 0.36, 0.38, 1.0),
    (0.62, 0.70, 0.66, 1.0),
    (0.80, 0.74, 0.62, 1.0),
)
_PANELS = (
    (0.95, 0.95, 0.93, 1.0),
    (0.70, 0.52, 0.34, 1.0),
    (0.36, 0.46, 0.58, 1.0),
    (0.58, 0.64, 0.50, 1.0),
    (0.86, 0.80, 0.70, 1.0),
    (0.50, 0.30, 0.28, 1.0),
)
_METALS = ((0.15, 0.15, 0.16, 1.0), (0.72, 0.72, 0.74, 1.0), (0.72, 0.56, 0.25, 1.0))


class Draw:
    """A seeded source of values that knows which groups to extrapolate."""

    def __init__(self, rng: np.random.Generator, split: str, ood: tuple[str, ...] = ()) -> None:
        self.rng = rng
        self.split = split
        self.ood = ood

    def value(self, r: Range, group: str) -> float:
        train_lo, train_hi, test_lo, test_hi = r
        if self.split != "test" or group not in self.ood:
            return float(self.rng.uniform(train_lo, train_hi))
        below, above = train_lo - test_lo, test_hi - train_hi
        if below + above <= 0.0:
            return float(self.rng.uniform(train_lo, train_hi))
        if self.rng.uniform(0.0, below + above) < below:
            return float(self.rng.uniform(test_lo, train_lo))
        return float(self.rng.uniform(train_hi, test_hi))

    def uniform(self, lo: float, hi: float) -> float:
        return float(self.rng.uniform(lo, hi))

    def pick(self, options: tuple[Any, ...], weights: tuple[float, ...] | None = None) -> Any:
        p = None if weights is None else np.array(weights) / sum(weights)
        return options[int(self.rng.choice(len(options), p=p))]


def _mm(x: float) -> float:
    """Round to 0.1 mm so files read cleanly."""
    return round(x, 4)


def sample_handle(d: Draw, handle_type: str, orientation: str, y: float, z: float, max_length: float) -> HandleParams:
    """A handle centred at (y, z) on the panel, at most ``max_length`` long."""
    if handle_type == "knob":
        diameter = d.value(KNOB_DIAMETER, "handle")
        return HandleParams(
            type="knob",
            orientation="none",
            length_m=0.0,
            thickness_m=_mm(diameter),
            depth_m=_mm(d.value(KNOB_THICKNESS, "handle")),
            standoff_m=_mm(d.value(KNOB_STANDOFF, "handle")),
            post_radius_m=_mm(min(0.006, diameter / 2.0 - 0.008)),
            post_inset_m=0.0,
            y_m=_mm(y),
            z_m=_mm(z),
            mass_kg=0.05,
        )
    if handle_type == "bar":
        length = min(d.value(BAR_LENGTH, "handle"), max_length)
        diameter = d.value(BAR_DIAMETER, "handle")
        return HandleParams(
            type="bar",
            orientation=orientation,
            length_m=_mm(length),
            thickness_m=_mm(diameter),
            depth_m=_mm(diameter),
            standoff_m=_mm(d.value(BAR_STANDOFF, "handle")),
            post_radius_m=_mm(min(0.0065, diameter / 2.0 - 0.001)),
            post_inset_m=_mm(d.uniform(0.02, 0.035)),
            y_m=_mm(y),
            z_m=_mm(z),
            mass_kg=_mm(0.1 + 0.3 * length),
        )
    length = min(d.value(U_LENGTH, "handle"), max_length)
    return HandleParams(
        type="handle",
        orientation=orientation,
        length_m=_mm(length),
        thickness_m=_mm(d.value(U_WIDTH, "handle")),
        depth_m=_mm(d.value(U_DEPTH, "handle")),
        standoff_m=_mm(d.value(U_STANDOFF, "handle")),
        post_radius_m=_mm(d.uniform(0.005, 0.007)),
        post_inset_m=0.0,
        y_m=_mm(y),
        z_m=_mm(z),
        mass_kg=0.08,
    )


def _handle_reach(h: HandleParams) -> float:
    """Half the handle's extent along its grip (how close to an edge its centre may be) [m]."""
    return h.thickness_m / 2.0 if h.type == "knob" else h.length_m / 2.0


def sample_object(
    name: str, split: str, seed: int, joint_type: str, direction: str, handle_type: str, ood: tuple[str, ...] = ()
) -> ObjectParams:
    """Draw one object of the given articulation and handle type (deterministic in ``seed``)."""
    rng = np.random.default_rng(seed)
    d = Draw(rng, split, ood)
    z_lo, z_hi = HANDLE_Z_TEST if split == "test" else HANDLE_Z_TRAIN
    for _ in range(200):
        p = _try_object(d, name, split, seed, joint_type, direction, handle_type, ood)
        if p is not None and z_lo <= p.handle.z_m <= z_hi:
            return _limit_force(p)
    raise RuntimeError(f"{name}: no valid object in 200 draws (seed {seed}); widen the ranges")


def cycled_type(k: int) -> tuple[str, str, str]:
    """The ``k``-th (joint type, opening direction, handle type) of a generated set that cycles
    over the 5 articulation types first, then the 3 handle types (15 in all)."""
    joint_type, direction = ARTICULATION_TYPES[k % len(ARTICULATION_TYPES)]
    return joint_type, direction, HANDLE_TYPES[(k // len(ARTICULATION_TYPES)) % len(HANDLE_TYPES)]


def _colours(d: Draw) -> dict[str, Any]:
    return {"body_rgba": d.pick(_WOODS), "panel_rgba": d.pick(_PANELS), "handle_rgba": d.pick(_METALS)}


def _try_object(
    d: Draw, name: str, split: str, seed: int, joint_type: str, direction: str, handle_type: str, ood: tuple[str, ...]
) -> ObjectParams | None:
    thickness = _mm(d.value((0.016, 0.022, 0.014, 0.026), "size"))
    common: dict[str, Any] = {
        "name": name,
        "split": split,
        "seed": seed,
        "joint_type": joint_type,
        "opening_direction": direction,
        "ood": ood,
    }
    if joint_type == "prismatic":
        return _drawer(d, common, thickness, handle_type)
    if direction in ("left", "right"):
        return _side_door(d, common, thickness, handle_type, direction)
    return _flap_door(d, common, thickness, handle_type, direction)


def _side_door(
    d: Draw, common: dict[str, Any], thickness: float, handle_type: str, direction: str
) -> ObjectParams | None:
    mount = d.pick(("floor", "wall", "doorway"), (0.55, 0.3, 0.15))
    if mount == "floor":
        width, height = d.value((0.30, 0.50, 0.26, 0.60), "size"), d.value((0.45, 0.75, 0.40, 0.85), "size")
        bottom = d.uniform(0.06, 0.12)
        mass = d.uniform(1.0, 2.5)
        rom = d.value((1.4, 1.9, 1.25, 2.0), "size")
    elif mount == "wall":
        width, height = d.value((0.30, 0.45, 0.26, 0.55), "size"), d.value((0.35, 0.55, 0.30, 0.62), "size")
        bottom = d.uniform(0.45, 0.60)
        mass = d.uniform(0.8, 1.8)
        rom = d.value((1.4, 1.9, 1.25, 2.0), "size")
    else:
        width, height = d.value((0.50, 0.65, 0.45, 0.72), "size"), d.value((1.20, 1.50, 1.10, 1.70), "size")
        bottom = 0.012
        mass = d.uniform(3.0, 6.0)
        rom = min(d.value((1.4, 1.55, 1.3, 1.6), "size"), 1.6)  # beyond ~1.6 rad the leaf meets the wall
    depth = d.value((0.30, 0.50, 0.25, 0.58), "size") if mount != "doorway" else 0.1
    horizontal = "placement" in common["ood"] and handle_type != "knob" and d.uniform(0, 1) < 0.7
    orientation = "horizontal" if horizontal else "vertical"
    # Handle height: near the top of a base cabinet, near the bottom of an upper one,
    # mid-height (door-handle height) on a doorway door, or anywhere reachable.
    if mount == "doorway":
        z = d.uniform(0.80, 0.92)
    elif mount == "wall":
        z = bottom + d.uniform(0.06, 0.14) if d.uniform(0, 1) < 0.7 else bottom + height / 2.0
    else:
        z = bottom + height - d.uniform(0.08, 0.16) if d.uniform(0, 1) < 0.6 else bottom + height / 2.0
    free_sign = -1.0 if direction == "left" else 1.0  # the handle sits on the edge away from the hinge
    along = height if orientation == "vertical" else width
    handle = sample_handle(d, handle_type, orientation, 0.0, z, max_length=min(along - 0.1, 0.6 * along))
    inset = max(d.value(EDGE_INSET, "placement"), (handle.thickness_m if handle.type == "knob" else 0.03) + 0.01)
    if orientation == "horizontal":
        inset = max(inset, handle.length_m / 2.0 + 0.02)
    y = free_sign * (width / 2.0 - inset)
    handle = replace(handle, y_m=_mm(y))
    reach = _handle_reach(handle) if orientation == "vertical" or handle.type == "knob" else handle.thickness_m
    z_min, z_max = bottom + reach + 0.02, bottom + height - reach - 0.02
    if z_min > z_max:
        return None
    handle = replace(handle, z_m=_mm(min(max(z, z_min), z_max)))
    stiffness = d.uniform(0.0, 0.5)
    joint = JointParams(
        range=_mm(rom),
        damping=_mm(d.uniform(0.05, 0.4) * (3.0 if mount == "doorway" else 1.0)),
        frictionloss=_mm(d.uniform(0.3, 0.9) * (1.6 if mount == "doorway" else 1.0)),
        stiffness=_mm(stiffness),
        preload=_mm(d.uniform(0.02, 0.1)),
        armature=0.01,
    )
    return _door(d, common, mount, width, height, thickness, bottom, depth, mass, joint, handle)


def _flap_door(
    d: Draw, common: dict[str, Any], thickness: float, handle_type: str, direction: str
) -> ObjectParams | None:
    """A door hinged at its top (opens up, on an upper cabinet) or bottom (opens down)."""
    width = d.value((0.40, 0.70, 0.34, 0.80), "size")
    height = d.value((0.28, 0.42, 0.24, 0.50), "size")
    depth = d.value((0.30, 0.45, 0.26, 0.55), "size")
    if direction == "up":
        mount = "wall"
        bottom = d.uniform(0.50, 0.62)
        rom = d.value((1.2, 1.7, 1.1, 1.85), "size")
    else:
        mount = d.pick(("floor", "wall"), (0.6, 0.4))
        bottom = d.uniform(0.10, 0.22) if mount == "floor" else d.uniform(0.38, 0.52)
        rom = d.value((1.2, 1.5, 1.1, 1.55), "size")
    handle = sample_handle(d, handle_type, "horizontal", 0.0, 0.0, max_length=min(width - 0.12, 0.6 * width))
    edge = d.value(EDGE_INSET, "placement")
    edge = max(edge, (handle.thickness_m if handle.type == "knob" else handle.thickness_m / 2.0) + 0.02)
    z = bottom + edge if direction == "up" else bottom + height - edge
    offset = d.value(LATERAL_OFFSET, "placement") * (1.0 if d.uniform(0, 1) < 0.5 else -1.0)
    y = offset * (width / 2.0 - _handle_reach(handle) - 0.02)
    handle = replace(handle, y_m=_mm(y), z_m=_mm(z))
    mass = d.uniform(0.6, 1.4)
    # The spring holds a drop-down door shut against its own weight (k > m g r_com).
    gravity_k = 9.81 * mass * height / 2.0
    stiffness = d.uniform(0.0, 0.3) if direction == "up" else gravity_k * d.uniform(1.2, 1.5)
    joint = JointParams(
        range=_mm(rom),
        damping=_mm(d.uniform(0.05, 0.3)),
        frictionloss=_mm(d.uniform(0.15, 0.5)),
        stiffness=_mm(stiffness),
        preload=_mm(d.uniform(0.0, 0.05) if direction == "up" else d.uniform(0.08, 0.18)),
        armature=0.01,
    )
    return _door(d, common, mount, width, height, thickness, bottom, depth, mass, joint, handle)


def _door(
    d: Draw,
    common: dict[str, Any],
    mount: str,
    width: float,
    height: float,
    thickness: float,
    bottom: float,
    depth: float,
    mass: float,
    joint: JointParams,
    handle: HandleParams,
) -> ObjectParams:
    """A hinged door's parameters: the cabinet body spans the door, with no face margin (its
    colours are the last draws, as for every object)."""
    return ObjectParams(
        **common,
        mount=mount,
        width_m=_mm(width),
        height_m=_mm(height),
        thickness_m=thickness,
        bottom_m=_mm(bottom),
        depth_m=_mm(depth),
        body_bottom_m=_mm(bottom),
        body_top_m=_mm(bottom + height),
        face_margin_m=0.0,
        mass_kg=_mm(mass),
        joint=joint,
        handle=handle,
        **_colours(d),
    )


def _drawer(d: Draw, common: dict[str, Any], thickness: float, handle_type: str) -> ObjectParams | None:
    """One working drawer in a chest; its height in the chest sets the handle height."""
    width = d.value((0.35, 0.60, 0.30, 0.70), "size")
    height = d.value((0.12, 0.24, 0.10, 0.28), "size")
    depth = d.value((0.35, 0.50, 0.30, 0.58), "size")
    body_bottom = d.uniform(0.05, 0.10)
    margin = d.uniform(0.02, 0.05)
    handle = sample_handle(d, handle_type, "horizontal", 0.0, 0.0, max_length=min(width - 0.12, 0.7 * width))
    vertical = d.pick(("centre", "top"), (0.7, 0.3))
    # Drawers sit low more often than high; the chest grows to hold the drawer where its handle lands.
    low = d.uniform(0.0, 1.0) < 0.5
    z_target = d.uniform(HANDLE_Z_TRAIN[0], 0.45) if low else d.uniform(0.45, HANDLE_Z_TRAIN[1])
    dz = 0.0 if vertical == "centre" else height / 2.0 - max(0.03, handle.thickness_m / 2.0 + 0.015)
    bottom = max(z_target - dz - height / 2.0, body_bottom + 0.003)
    z = bottom + height / 2.0 + dz
    body_top = max(body_bottom + d.uniform(0.35, 0.95), bottom + height + d.uniform(0.003, 0.3))
    offset = d.value(LATERAL_OFFSET, "placement") * (1.0 if d.uniform(0, 1) < 0.5 else -1.0)
    y = offset * (width / 2.0 - _handle_reach(handle) - 0.02)
    if abs(z - (bottom + height / 2.0)) + (handle.thickness_m / 2.0) > height / 2.0 - 0.01:
        return None
    handle = replace(handle, y_m=_mm(y), z_m=_mm(z))
    travel_max = depth - 0.12
    travel = min(d.value((0.20, 0.32, 0.16, 0.40), "size"), travel_max)
    if travel < 0.14:
        return None
    joint = JointParams(
        range=_mm(travel),
        damping=_mm(d.uniform(2.0, 6.0)),
        frictionloss=_mm(d.uniform(1.5, 4.0)),
        stiffness=_mm(d.uniform(0.0, 8.0)),
        preload=_mm(d.uniform(0.005, 0.02)),
        armature=0.05,
    )
    return ObjectParams(
        **common,
        mount="chest",
        width_m=_mm(width),
        height_m=_mm(height),
        thickness_m=thickness,
        bottom_m=_mm(bottom),
        depth_m=_mm(depth),
        body_bottom_m=_mm(body_bottom),
        body_top_m=_mm(body_top),
        face_margin_m=_mm(margin),
        mass_kg=_mm(d.uniform(1.0, 3.0)),
        joint=joint,
        handle=handle,
        **_colours(d),
    )


def _limit_force(p: ObjectParams) -> ObjectParams:
    """Scale the spring down until holding the part open needs at most MAX_HOLD_FORCE_N."""
    for _ in range(30):
        if static_opening_force_n(p) <= MAX_HOLD_FORCE_N:
            return p
        j = p.joint
        mass = max(0.4, p.mass_kg * 0.85)
        stiffness = j.stiffness * 0.85
        if p.opening_direction == "down":  # the spring must still outweigh the leaf
            stiffness = max(stiffness, 1.15 * 9.81 * mass * p.height_m / 2.0)
        p = replace(
            p,
            joint=replace(j, stiffness=_mm(stiffness), frictionloss=_mm(j.frictionloss * 0.85)),
            mass_kg=_mm(mass),
        )
    if static_opening_force_n(p) > MAX_HOLD_FORCE_N + 1e-9:
        raise RuntimeError(f"{p.name}: needs {static_opening_force_n(p):.1f} N to open; revise its ranges")
    return p


def ood_groups(rng: np.random.Generator) -> tuple[str, ...]:
    """Which groups a test object extrapolates: a non-empty subset three times in four, else none."""
    if rng.uniform() < 0.25:
        return ()
    while True:
        chosen = tuple(g for g in GROUPS if rng.uniform() < 0.5)
        if chosen:
            return chosen


def handle_height_ok(p: ObjectParams) -> bool:
    return HANDLE_Z_TEST[0] - 1e-9 <= p.handle.z_m <= HANDLE_Z_TEST[1] + 1e-9 and math.isfinite(p.handle.z_m)
