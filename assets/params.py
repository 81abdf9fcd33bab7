"""Parameters of one generated articulated object (all lengths [m], angles [rad], masses [kg]).

World frame at the closed state: the panel's front face is the plane x = 0 and the
panel occupies 0 <= x <= thickness; the body (carcass or wall) lies behind it
(x > thickness); the handle stands in front (x < 0); the object is centred on
y = 0 and stands on the floor z = 0.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

#: Where the body that carries the part stands.
MOUNTS = ("floor", "wall", "doorway", "chest")


@dataclass(frozen=True)
class HandleParams:
    """The handle, on the panel's front face.

    Attributes:
        type: ``bar`` (long round bar on two posts), ``handle`` (U-shaped pull: a
            rectangular grip on two end legs) or ``knob`` (round head on a stem).
        orientation: ``vertical`` or ``horizontal`` grip (a knob ignores it).
        length_m: grip length (bar, handle); 0 for a knob.
        thickness_m: grip diameter (bar), grip width across the grasp (handle),
            head diameter (knob).
        depth_m: grip depth along x (handle); head thickness (knob); = thickness (bar).
        standoff_m: panel front face to the grip's centre line (bar, handle) or to
            the head's centre (knob), along −x.
        post_radius_m: radius of the bar's posts, the handle's leg half-width along
            the grip, the knob's stem radius.
        post_inset_m: bar only: post distance from the bar's ends.
        y_m, z_m: world position of the handle centre in the panel plane.
        mass_kg: mass of the handle (part of the moving part's mass).
    """

    type: str
    orientation: str
    length_m: float
    thickness_m: float
    depth_m: float
    standoff_m: float
    post_radius_m: float
    post_inset_m: float
    y_m: float
    z_m: float
    mass_kg: float


@dataclass(frozen=True)
class JointParams:
    """Dynamics of the part's joint (units: revolute [rad], [N m]; prismatic [m], [N]).

    The closing spring (``stiffness``) pulls the part towards ``-preload``, one
    ``preload`` beyond the closed limit, so the closed part is pressed shut like a
    soft-close hinge or a latch: opening it first needs ``stiffness * preload +
    frictionloss`` of effort.
    """

    range: float
    damping: float
    frictionloss: float
    stiffness: float
    preload: float
    armature: float


@dataclass(frozen=True)
class ObjectParams:
    """One object: a fixed body (carcass, wall frame or chest) and one moving part.

    Attributes:
        name: unique name (also the file stem).
        split: ``train`` or ``test``.
        seed: the seed it was drawn with.
        joint_type, opening_direction: the articulation type.
        mount: ``floor`` (base cabinet on a plinth), ``wall`` (upper cabinet on a
            wall), ``doorway`` (door in a wall frame) or ``chest`` (drawer chest).
        width_m, height_m, thickness_m: the panel (door leaf or drawer front).
        bottom_m: height of the panel's lower edge.
        depth_m: depth of the carcass along +x.
        body_bottom_m, body_top_m: vertical extent of the chest (drawers; else = the panel's).
        face_margin_m: chest frame beside the drawer front (drawers).
        mass_kg: moving part's mass, handle included.
        joint: joint dynamics.
        handle: the handle.
        body_rgba, panel_rgba, handle_rgba: colours.
        ood: which parameter groups were drawn outside the training ranges (test objects).
    """

    name: str
    split: str
    seed: int
    joint_type: str
    opening_direction: str
    mount: str
    width_m: float
    height_m: float
    thickness_m: float
    bottom_m: float
    depth_m: float
    body_bottom_m: float
    body_top_m: float
    face_margin_m: float
    mass_kg: float
    joint: JointParams
    handle: HandleParams
    body_rgba: tuple[float, float, float, float]
    panel_rgba: tuple[float, float, float, float]
    handle_rgba: tuple[float, float, float, float]
    ood: tuple[str, ...] = ()

    @property
    def handle_type(self) -> str:
        return self.handle.type

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["ood"] = list(self.ood)
        return d
