"""The articulated-object annotation: its types, its file format, and its checks.

An object is two files side by side: a MuJoCo model (a full ``<mujoco>`` document
the world includes) and an annotation (JSON, or YAML when PyYAML is installed)
that says which joint moves, where the handle and panel are, and the
ground-truth articulation information ``alpha``. ``docs/objects.md`` describes
the format for a person writing one by hand.

Everything here is pure data and geometry (no MuJoCo); the checks against the
compiled model live in :mod:`openheart.objects_model`. Every problem raises
:class:`~openheart.errors.ObjectFileError` whose message names the file, the
field and what is wrong.

Frames and conventions (world frame, closed state): the object's front (handle
side) faces −x, the robot stands at x < 0 looking along +x, so the robot's left
is +y. ``alpha`` points from the handle centre (the centre of the handle cuboid)
to the joint axis; a door "opening left" has its hinge on the left, so its alpha
points along +y. Prismatic parts (drawers) open "out" (towards −x) and their
alpha is the downward unit vector.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from openheart.errors import ObjectFileError

#: The format tag every annotation carries (bumped on incompatible changes).
FORMAT = "openheart-object/1"

JOINT_TYPES = ("revolute", "prismatic")
OPENING_DIRECTIONS = ("left", "right", "up", "down", "out")
HANDLE_TYPES = ("bar", "handle", "knob")
#: The five articulation types of the paper, as (joint_type, opening_direction).
ARTICULATION_TYPES: tuple[tuple[str, str], ...] = (
    ("revolute", "left"),
    ("revolute", "right"),
    ("revolute", "up"),
    ("revolute", "down"),
    ("prismatic", "out"),
)
#: Unit vector (world) that alpha points along, per opening direction.
ALPHA_DIRECTION: dict[str, tuple[float, float, float]] = {
    "left": (0.0, 1.0, 0.0),
    "right": (0.0, -1.0, 0.0),
    "up": (0.0, 0.0, 1.0),
    "down": (0.0, 0.0, -1.0),
    "out": (0.0, 0.0, -1.0),
}
#: The direction a handle moves when its part starts to open: towards the robot.
OPENING_MOTION_WORLD = (-1.0, 0.0, 0.0)
#: Geoms of the moving part whose names start with this are the handle (default).
HANDLE_GEOM_PREFIX = "handle"

_NAME = re.compile(r"^[A-Za-z0-9_.\-]+$")
#: Tolerances of the checks.
CUBOID_TOL_M = 2e-3  # corners may deviate this much from an exact rectangular box
HANDLE_ON_PANEL_MARGIN_M = 0.01  # handle centre may overhang the panel face by this much
ALPHA_PERP_TOL = 0.02  # |cos| between alpha and the joint axis
MIN_ALPHA_NORM_M = 0.02  # a revolute handle this close to its axis cannot be levered


@dataclass(frozen=True, eq=False)
class Cuboid:
    """An oriented box: ``centre`` (3,) [m], ``rotation`` (3, 3) (columns = box axes), ``half_extents`` (3,) [m].

    The axes are sorted by decreasing half extent, so column 0 is the longest side.
    """

    centre: np.ndarray
    rotation: np.ndarray
    half_extents: np.ndarray

    def contains(self, points: np.ndarray, tol_m: float = 0.0) -> np.ndarray:
        """Boolean (n,): which of ``points`` (n, 3) lie inside (grown by ``tol_m``)."""
        local = (np.atleast_2d(points) - self.centre) @ self.rotation
        return np.all(np.abs(local) <= self.half_extents + tol_m, axis=1)

    def corners(self) -> np.ndarray:
        """(8, 3) corners in the canonical order (signs of axes 0, 1, 2 as in ``itertools.product``)."""
        signs = np.array(list(itertools.product((-1.0, 1.0), repeat=3)))
        return self.centre + (signs * self.half_extents) @ self.rotation.T


def box_corners(lo: Sequence[float], hi: Sequence[float]) -> np.ndarray:
    """(8, 3) corners of the axis-aligned box [lo, hi], canonical order (x slowest, z fastest)."""
    lo_a, hi_a = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return np.array([[(lo_a, hi_a)[s][k] for k, s in enumerate(idx)] for idx in itertools.product((0, 1), repeat=3)])


def cuboid_of(corners: np.ndarray, what: str = "corners", tol_m: float = CUBOID_TOL_M) -> Cuboid:
    """Recover the box from its 8 corners (any order); raises ``ValueError`` naming the flaw."""
    c = np.asarray(corners, dtype=float)
    centre = c.mean(axis=0)
    if np.min(np.linalg.norm(c[:, None, :] - c[None, :, :], axis=2) + np.eye(8)) < 1e-6:
        raise ValueError(f"{what}: two corners coincide (a cuboid needs 8 distinct corners)")
    # A box has three mutually perpendicular edges at corner 0, and every corner is
    # corner 0 plus a subset of them; try each triple of the other corners.
    for triple in itertools.combinations(range(1, 8), 3):
        edges = c[list(triple)] - c[0]
        lengths = np.linalg.norm(edges, axis=1)
        units = edges / lengths[:, None]
        if np.abs(units @ units.T - np.eye(3)).max() > 0.02:
            continue
        expected = np.array([c[0] + np.array(s) @ edges for s in itertools.product((0.0, 1.0), repeat=3)])
        gaps = np.linalg.norm(c[:, None, :] - expected[None, :, :], axis=2)
        if gaps.min(axis=1).max() <= tol_m and gaps.min(axis=0).max() <= tol_m:
            break
    else:
        raise ValueError(f"{what}: the 8 points do not form a rectangular cuboid (tolerance {tol_m * 1e3:.0f} mm)")
    idx = np.argsort(-lengths)
    rot = units[idx].T
    if np.linalg.det(rot) < 0:
        rot[:, 2] = -rot[:, 2]
    return Cuboid(centre=centre, rotation=rot, half_extents=lengths[idx] / 2.0)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=np.float64)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class JointAnnotation:
    """The one joint that moves the part.

    Attributes:
        name: MuJoCo joint name.
        type: ``"revolute"`` (hinge) or ``"prismatic"`` (slide).
        body: MuJoCo name of the moving part's body (the joint's body).
        axis_world: (3,) unit joint axis in the world at the closed state.
        limits: (lower, upper) [rad] or [m], the model's joint range.
        closed: joint position of the closed state (one of the limits) [rad] or [m].
    """

    name: str
    type: str
    body: str
    axis_world: np.ndarray
    limits: tuple[float, float]
    closed: float

    @property
    def open_sign(self) -> float:
        """+1 when opening increases the joint position, −1 otherwise."""
        return 1.0 if math.isclose(self.closed, self.limits[0], abs_tol=1e-9) else -1.0

    @property
    def range_of_motion(self) -> float:
        return float(self.limits[1] - self.limits[0])


@dataclass(frozen=True, eq=False)
class ObjectAnnotation:
    """Everything known about an object besides its model (world frame, closed state).

    Attributes:
        name: the object's name (unique in the set).
        model_file: the MuJoCo model, resolved to an absolute path.
        joint: the moving joint.
        handle_corners_world: (8, 3) enveloping cuboid of the handle [m].
        panel_corners_world: (8, 3) enveloping cuboid of the panel (door leaf or drawer front) [m].
        alpha_world: (3,) ground-truth articulation information at the closed state [m] (revolute)
            or the downward unit vector (prismatic).
        opening_direction: ``left`` / ``right`` / ``up`` / ``down`` (revolute) or ``out`` (prismatic).
        handle_type: ``bar`` / ``handle`` / ``knob``.
        handle_geoms: names of the handle's geoms (the robot grasps these).
        panel_geom: name of the panel's geom, if it is a single geom.
        grasp_point_world: (3,) where the grip's centre is (the pinch point of a grasp), if known.
        placement: where the handle sits on the panel, e.g. ``"top-right"`` (informative).
        extra: any further fields of the file (generator parameters, provenance), untouched.
    """

    name: str
    model_file: Path
    joint: JointAnnotation
    handle_corners_world: np.ndarray
    panel_corners_world: np.ndarray
    alpha_world: np.ndarray
    opening_direction: str
    handle_type: str
    handle_geoms: tuple[str, ...] = ()
    panel_geom: str | None = None
    grasp_point_world: np.ndarray | None = None
    placement: str | None = None
    extra: Mapping[str, Any] = field(default_factory=dict)

    @property
    def joint_type(self) -> str:
        return self.joint.type

    @property
    def handle_center_world(self) -> np.ndarray:
        """(3,) centre of the handle cuboid at the closed state [m]."""
        return self.handle_corners_world.mean(axis=0)

    @property
    def axis_point_world(self) -> np.ndarray:
        """(3,) a point on the revolute axis (the foot of alpha); for prismatic, the handle centre."""
        if self.joint.type == "revolute":
            return self.handle_center_world + self.alpha_world
        return self.handle_center_world

    @property
    def handle_cuboid(self) -> Cuboid:
        return cuboid_of(self.handle_corners_world)

    @property
    def panel_cuboid(self) -> Cuboid:
        return cuboid_of(self.panel_corners_world)


# -- reading ------------------------------------------------------------------------


def _contains_non_number(v: Any) -> bool:
    """Whether a nested list holds anything but ints and floats (JSON's numbers)."""
    if isinstance(v, (list, tuple)):
        return any(_contains_non_number(x) for x in v)
    return isinstance(v, bool) or not isinstance(v, (int, float))


def read_annotation_file(path: Path) -> dict[str, Any]:
    """The raw mapping in an annotation file (JSON, or YAML with PyYAML)."""
    if not path.is_file():
        raise ObjectFileError(f"{path}: annotation file not found")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ObjectFileError(f"{path}: not a UTF-8 text file ({e.reason} at byte {e.start})") from e
    if path.suffix.lower() in (".yaml", ".yml"):
        try:
            import yaml
        except ImportError as e:
            raise ObjectFileError(f"{path}: reading YAML needs PyYAML (pip install pyyaml), or write JSON") from e
        try:
            raw = yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise ObjectFileError(f"{path}: not valid YAML: {e}") from e
    else:
        try:
            raw = json.loads(text)
        except json.JSONDecodeError as e:
            raise ObjectFileError(f"{path}: not valid JSON: {e.msg} (line {e.lineno}, column {e.colno})") from e
    if not isinstance(raw, dict):
        raise ObjectFileError(f"{path}: the top level must be a mapping (JSON object), got {type(raw).__name__}")
    return raw


class _Fields:
    """Typed access to a raw mapping; every failure names the dotted field."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, where: str, problem: str) -> ObjectFileError:
        return ObjectFileError(f"{self.source}: {where}: {problem}")

    def get(self, raw: Mapping[str, Any], key: str, where: str, required: bool = True) -> Any:
        if not isinstance(raw, Mapping):
            raise self.fail(where.rsplit(".", 1)[0] or where, "must be a mapping")
        if key not in raw or raw[key] is None:
            if required:
                raise self.fail(where, "missing (required)")
            return None
        return raw[key]

    def string(self, raw: Mapping[str, Any], key: str, where: str, required: bool = True) -> str | None:
        v = self.get(raw, key, where, required)
        if v is None:
            return None
        if not isinstance(v, str) or not v:
            raise self.fail(where, f"must be a non-empty string, got {v!r}")
        return v

    def choice(self, raw: Mapping[str, Any], key: str, where: str, options: Sequence[str]) -> str:
        v = self.string(raw, key, where)
        assert v is not None
        if v not in options:
            raise self.fail(where, f"must be one of {', '.join(options)}; got {v!r}")
        return v

    def array(self, v: Any, shape: tuple[int, ...], where: str) -> np.ndarray:
        if _contains_non_number(v):
            raise self.fail(where, f"must be numbers of shape {_shape(shape)} (not strings or booleans)")
        try:
            a = np.array(v, dtype=np.float64)
        except (TypeError, ValueError):
            raise self.fail(where, f"must be numbers of shape {_shape(shape)}") from None
        if a.shape != shape:
            raise self.fail(where, f"must have shape {_shape(shape)}, got {_shape(a.shape)}")
        if not np.all(np.isfinite(a)):
            raise self.fail(where, "contains a non-finite number (nan or inf)")
        return a

    def number(self, v: Any, where: str) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(where, f"must be a number, got {v!r}")
        if not math.isfinite(v):
            raise self.fail(where, "must be finite")
        return float(v)


def _shape(s: tuple[int, ...]) -> str:
    return "×".join(str(n) for n in s) if s else "scalar"


def parse_annotation(raw: Mapping[str, Any], source: str, base_dir: Path) -> ObjectAnnotation:
    """Validate a raw annotation and build the frozen :class:`ObjectAnnotation`.

    Args:
        raw: the file's content.
        source: how to name the file in messages.
        base_dir: folder the ``model`` path is relative to.
    """
    f = _Fields(source)
    fmt = f.string(raw, "format", "format")
    if fmt != FORMAT:
        raise f.fail("format", f"unknown format {fmt!r}; expected {FORMAT!r}")
    name = f.string(raw, "name", "name")
    assert name is not None
    if not _NAME.match(name):
        raise f.fail("name", f"use only letters, digits, '_', '-', '.'; got {name!r}")
    model_rel = f.string(raw, "model", "model")
    assert model_rel is not None
    model_file = (base_dir / model_rel).resolve()
    if not model_file.is_file():
        raise f.fail("model", f"model file not found: {model_file}")

    category = f.get(raw, "category", "category")
    if not isinstance(category, Mapping):
        raise f.fail("category", "must be a mapping with opening_direction and handle_type")
    direction = f.choice(category, "opening_direction", "category.opening_direction", OPENING_DIRECTIONS)
    handle_type = f.choice(category, "handle_type", "category.handle_type", HANDLE_TYPES)
    placement = f.string(category, "placement", "category.placement", required=False)

    joint = _parse_joint(f, raw)
    if joint.type == "prismatic" and direction != "out":
        raise f.fail("category.opening_direction", f"a prismatic joint opens 'out', got {direction!r}")
    if joint.type == "revolute" and direction == "out":
        raise f.fail(
            "category.opening_direction", "'out' is for prismatic joints; a revolute one opens left/right/up/down"
        )

    handle = f.get(raw, "handle", "handle")
    if not isinstance(handle, Mapping):
        raise f.fail("handle", "must be a mapping with corners_world")
    handle_corners = _corners(f, f.get(handle, "corners_world", "handle.corners_world"), "handle.corners_world")
    geoms_raw = f.get(handle, "geoms", "handle.geoms", required=False)
    handle_geoms: tuple[str, ...] = ()
    if geoms_raw is not None:
        if not isinstance(geoms_raw, list) or not geoms_raw or not all(isinstance(g, str) and g for g in geoms_raw):
            raise f.fail("handle.geoms", "must be a non-empty list of geom names")
        handle_geoms = tuple(geoms_raw)
    grasp_raw = f.get(handle, "grasp_point_world", "handle.grasp_point_world", required=False)
    grasp = None if grasp_raw is None else f.array(grasp_raw, (3,), "handle.grasp_point_world")

    panel = f.get(raw, "panel", "panel")
    if not isinstance(panel, Mapping):
        raise f.fail("panel", "must be a mapping with corners_world")
    panel_corners = _corners(f, f.get(panel, "corners_world", "panel.corners_world"), "panel.corners_world")
    panel_geom = f.string(panel, "geom", "panel.geom", required=False)

    alpha = f.array(f.get(raw, "alpha_world", "alpha_world"), (3,), "alpha_world")
    known = {"format", "name", "model", "category", "joint", "handle", "panel", "alpha_world"}
    ann = ObjectAnnotation(
        name=name,
        model_file=model_file,
        joint=joint,
        handle_corners_world=_frozen(handle_corners),
        panel_corners_world=_frozen(panel_corners),
        alpha_world=_frozen(alpha),
        opening_direction=direction,
        handle_type=handle_type,
        handle_geoms=handle_geoms,
        panel_geom=panel_geom,
        grasp_point_world=None if grasp is None else _frozen(grasp),
        placement=placement,
        extra={k: v for k, v in raw.items() if k not in known},
    )
    check_geometry(ann, f)
    return ann


def _parse_joint(f: _Fields, raw: Mapping[str, Any]) -> JointAnnotation:
    j = f.get(raw, "joint", "joint")
    if not isinstance(j, Mapping):
        raise f.fail("joint", "must be a mapping with name, type, body, axis, limits")
    name = f.string(j, "name", "joint.name")
    jtype = f.choice(j, "type", "joint.type", JOINT_TYPES)
    body = f.string(j, "body", "joint.body")
    axis = f.array(f.get(j, "axis", "joint.axis"), (3,), "joint.axis")
    norm = float(np.linalg.norm(axis))
    if norm < 1e-9:
        raise f.fail("joint.axis", "is the zero vector")
    limits = f.array(f.get(j, "limits", "joint.limits"), (2,), "joint.limits")
    if not limits[0] < limits[1]:
        raise f.fail("joint.limits", f"must be [lower, upper] with lower < upper, got {limits.tolist()}")
    closed_raw = j.get("closed", float(limits[0]))
    closed = f.number(closed_raw, "joint.closed")
    if not (math.isclose(closed, limits[0], abs_tol=1e-6) or math.isclose(closed, limits[1], abs_tol=1e-6)):
        raise f.fail("joint.closed", f"the closed position {closed} must be one of the limits {limits.tolist()}")
    assert name is not None and body is not None
    return JointAnnotation(
        name=name,
        type=jtype,
        body=body,
        axis_world=_frozen(axis / norm),
        limits=(float(limits[0]), float(limits[1])),
        closed=closed,
    )


def _corners(f: _Fields, v: Any, where: str) -> np.ndarray:
    c = f.array(v, (8, 3), where)
    try:
        cuboid_of(c, where)
    except ValueError as e:
        raise f.fail(where, str(e).split(": ", 1)[1]) from None
    return c


def check_geometry(ann: ObjectAnnotation, f: _Fields | None = None) -> None:
    """Consistency of the annotation with itself (no model needed)."""
    f = f or _Fields(ann.name)
    handle, panel = ann.handle_cuboid, ann.panel_cuboid
    # The handle sits on the panel's face: its centre projects inside the face,
    # and lies outside the panel, on the front (−x) side.
    local = (handle.centre - panel.centre) @ panel.rotation
    thin = int(np.argmin(panel.half_extents))
    lateral = [k for k in range(3) if k != thin]
    over = np.abs(local[lateral]) - panel.half_extents[lateral]
    if np.any(over > HANDLE_ON_PANEL_MARGIN_M):
        raise f.fail(
            "handle.corners_world",
            f"the handle centre lies {over.max() * 1e3:.0f} mm outside the panel's face (handle outside panel)",
        )
    normal = panel.rotation[:, thin] * np.sign(local[thin] or 1.0)
    if abs(local[thin]) <= panel.half_extents[thin]:
        raise f.fail("handle.corners_world", "the handle centre lies inside the panel; it must stand in front of it")
    if normal @ np.array(OPENING_MOTION_WORLD) < 0.5:
        raise f.fail(
            "handle.corners_world",
            "the handle is not on the panel's front (−x) side; objects face −x, towards the robot",
        )

    alpha = ann.alpha_world
    expect = np.array(ALPHA_DIRECTION[ann.opening_direction])
    if ann.joint.type == "prismatic":
        if np.linalg.norm(alpha - expect) > 1e-3:
            raise f.fail(
                "alpha_world", f"a prismatic joint's alpha is the downward unit vector [0, 0, -1], got {alpha}"
            )
        motion = ann.joint.open_sign * ann.joint.axis_world
        if motion @ np.array(OPENING_MOTION_WORLD) < 0.9:
            raise f.fail("joint.axis", "opening the drawer must move it towards −x (out of the object, to the robot)")
        return
    norm = float(np.linalg.norm(alpha))
    if norm < MIN_ALPHA_NORM_M:
        raise f.fail("alpha_world", f"is {norm * 1e3:.1f} mm long; the handle must be away from the hinge axis")
    axis = ann.joint.axis_world
    if abs(alpha @ axis) / norm > ALPHA_PERP_TOL:
        raise f.fail(
            "alpha_world", "is not perpendicular to joint.axis (alpha runs from the handle centre to the axis)"
        )
    if alpha @ expect / norm < 0.7:
        raise f.fail(
            "alpha_world",
            f"points along {np.round(alpha / norm, 2).tolist()}, but category.opening_direction "
            f"{ann.opening_direction!r} needs it along {list(expect)}",
        )
    # The handle moves with velocity  s * axis × (handle − axis point) = s * axis × (−alpha).
    motion = ann.joint.open_sign * np.cross(axis, -alpha) / norm
    if motion @ np.array(OPENING_MOTION_WORLD) < 0.5:
        raise f.fail(
            "joint.axis",
            "opening along this axis moves the handle into the object; flip the axis or the closed limit",
        )


def annotation_to_dict(ann: ObjectAnnotation, model_rel: str) -> dict[str, Any]:
    """The JSON-ready mapping of an annotation (``model_rel``: the model path relative to the file)."""
    j = ann.joint
    out: dict[str, Any] = {
        "format": FORMAT,
        "name": ann.name,
        "model": model_rel,
        "category": {"opening_direction": ann.opening_direction, "handle_type": ann.handle_type},
        "joint": {
            "name": j.name,
            "type": j.type,
            "body": j.body,
            "axis": _round(j.axis_world),
            "limits": [round(j.limits[0], 6), round(j.limits[1], 6)],
            "closed": round(j.closed, 6),
        },
        "handle": {"corners_world": _round(ann.handle_corners_world)},
        "panel": {"corners_world": _round(ann.panel_corners_world)},
        "alpha_world": _round(ann.alpha_world),
    }
    if ann.placement is not None:
        out["category"]["placement"] = ann.placement
    if ann.handle_geoms:
        out["handle"]["geoms"] = list(ann.handle_geoms)
    if ann.grasp_point_world is not None:
        out["handle"]["grasp_point_world"] = _round(ann.grasp_point_world)
    if ann.panel_geom is not None:
        out["panel"]["geom"] = ann.panel_geom
    out.update(dict(ann.extra))
    return out


def _round(a: np.ndarray) -> Any:
    return np.round(np.asarray(a, dtype=float), 6).tolist()
