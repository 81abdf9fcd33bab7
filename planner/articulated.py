"""The articulated object as the planner's training and evaluation code sees it.

:class:`Articulated` is the small set of facts the rewards, ArtIEst targets and
success test need: the object's MJCF file, its joint (name, type, range), the
handle and panel cuboids at episode start, the ground-truth articulation
information ``alpha`` and which bodies move. It is built from the project's
object catalogue (``openheart.objects``) when present; :func:`procedural_objects`
generates a small set of cabinets and drawers (every articulation type and
handle type) with the same conventions, used by the tests and as a fallback.

Conventions (shared with ``openheart.objects``): objects face -x with their front
near x = 0, z up; the robot starts about 2 m in front (x ~ -2).

State helpers (pure functions of ``MjModel``/``MjData``):

* :func:`xi_norm`: the joint's motion normalised by its range, in [0, 1].
* :func:`alpha_now`: ground-truth ``alpha`` (world frame) at the current opening.
* :func:`handle_center_now`: handle cuboid centre at the current opening [m].
"""

from __future__ import annotations

import hashlib
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from openheart.errors import ConfigError, ObjectFileError
from openheart.rotations import axis_angle_matrix
from openheart.world import is_descendant
from robots import spec

REVOLUTE, PRISMATIC = "revolute", "prismatic"
#: Geoms of the moving part whose names start with this are the handle (when an object
#: does not list its handle geoms); the object format's convention.
HANDLE_GEOM_PREFIX = "handle"
OPENING_DIRECTIONS = ("left", "right", "up", "down", "pull")
HANDLE_TYPES = ("bar", "handle", "knob")


@dataclass(frozen=True)
class Articulated:
    """One articulated object.

    Attributes:
        name: object name.
        xml_path: MJCF file (a fragment ``<mujoco>`` with a worldbody) to include.
        joint_name: the object's joint in the MJCF.
        joint_type: ``"revolute"`` or ``"prismatic"``.
        joint_range: (lo, hi) [rad] or [m].
        handle_corners_world: (8, 3) handle cuboid at the closed pose [m].
        panel_corners_world: (8, 3) panel (door / drawer front) cuboid [m].
        alpha_world: (3,) articulation information at the closed pose (world frame):
            revolute: perpendicular vector from the handle centre to the joint axis [m];
            prismatic: (0, 0, -1).
        opening_direction: one of :data:`OPENING_DIRECTIONS`.
        handle_type: one of :data:`HANDLE_TYPES`.
        moving_body: name of the body carried by the joint (panel + handle).
        closed: joint position of the closed state (``None``: the lower limit).
        handle_geoms: names of the handle's geoms, the part a grasp must hold (empty: the
            moving part's geoms whose names start with :data:`HANDLE_GEOM_PREFIX`).
    """

    name: str
    xml_path: Path
    joint_name: str
    joint_type: str
    joint_range: tuple[float, float]
    handle_corners_world: np.ndarray
    panel_corners_world: np.ndarray
    alpha_world: np.ndarray
    opening_direction: str
    handle_type: str
    moving_body: str
    closed: float | None = None
    handle_geoms: tuple[str, ...] = ()

    @property
    def q_closed(self) -> float:
        """Joint position of the closed state (``closed``, else the lower limit)."""
        return self.joint_range[0] if self.closed is None else float(self.closed)

    @property
    def open_sign(self) -> float:
        """+1 when opening increases the joint position, -1 otherwise."""
        return 1.0 if abs(self.q_closed - self.joint_range[0]) < 1e-9 else -1.0

    @property
    def handle_center_world(self) -> np.ndarray:
        return self.handle_corners_world.mean(axis=0)


# -- state helpers --------------------------------------------------------------------


@dataclass(frozen=True)
class JointIndex:
    """Addresses of an object's joint in a compiled model."""

    joint: int
    qpos: int
    dof: int
    moving_body: int

    @classmethod
    def of(cls, model: mujoco.MjModel, obj: Articulated) -> JointIndex:
        j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, obj.joint_name)
        b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, obj.moving_body)
        if j < 0 or b < 0:
            raise ObjectFileError(f"{obj.name}: joint {obj.joint_name!r} or body {obj.moving_body!r} not in the model")
        return cls(j, int(model.jnt_qposadr[j]), int(model.jnt_dofadr[j]), b)


def subtree_geoms(model: mujoco.MjModel, ancestor: int) -> np.ndarray:
    """(ngeom,) bool: the geoms of ``ancestor``'s body and of its descendants."""
    return np.array([is_descendant(model, int(model.geom_bodyid[g]), ancestor) for g in range(model.ngeom)], dtype=bool)


def handle_geom_mask(model: mujoco.MjModel, obj: Articulated, idx: JointIndex) -> np.ndarray:
    """(ngeom,) bool: the handle's geoms (``obj.handle_geoms``, else the moving part's geoms named
    ``handle*``); a grasp is both fingers on these, not on the panel around them.

    Raises:
        ObjectFileError: a listed geom is missing or not on the moving part, or none is found.
    """
    moving = subtree_geoms(model, idx.moving_body)
    mask = np.zeros(model.ngeom, dtype=bool)
    if obj.handle_geoms:
        for name in obj.handle_geoms:
            g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if g < 0 or not moving[g]:
                raise ObjectFileError(f"{obj.name}: handle geom {name!r} is not on the moving part {obj.moving_body!r}")
            mask[g] = True
    else:
        names = [model.geom(g).name or "" for g in range(model.ngeom)]
        mask = moving & np.array([n.startswith(HANDLE_GEOM_PREFIX) for n in names])
    if not mask.any():
        raise ObjectFileError(
            f"{obj.name}: no handle geoms (list them, or name them {HANDLE_GEOM_PREFIX!r}...) on {obj.moving_body!r}"
        )
    return mask


class GraspContacts:
    """Which gripper parts touch an object's moving part, and whether each finger is on its handle.

    A grasp (the paper's ``1{grasp}``, the re-grasp count) needs both fingers on the handle's
    geoms (:func:`handle_geom_mask`); fingers pressed on the panel around the handle are none.
    """

    def __init__(self, model: mujoco.MjModel, obj: Articulated, idx: JointIndex) -> None:
        def bodies(names: tuple[str, ...]) -> np.ndarray:
            return np.isin(model.geom_bodyid, [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n) for n in names])

        self.gripper = bodies(spec.GRIPPER_BODIES)
        self.left = bodies((spec.LEFT_FINGER_BODY,))
        self.right = bodies((spec.RIGHT_FINGER_BODY,))
        self.moving = subtree_geoms(model, idx.moving_body)
        self.handle = handle_geom_mask(model, obj, idx)

    def classify(self, pairs: Iterable[tuple[int, int]]) -> tuple[bool, bool, bool]:
        """(left finger on the handle, right finger on the handle, any gripper part on the moving
        part) for contacts given as geom-id pairs (either order)."""
        left = right = grip = False
        for g1, g2 in pairs:
            for a, b in ((g1, g2), (g2, g1)):
                if self.gripper[a] and self.moving[b]:
                    grip = True
                    left |= bool(self.left[a] and self.handle[b])
                    right |= bool(self.right[a] and self.handle[b])
        return left, right, grip

    def __call__(self, data: mujoco.MjData) -> tuple[bool, bool, bool]:
        """:meth:`classify` of ``data``'s active contacts."""
        return self.classify((int(data.contact[i].geom1), int(data.contact[i].geom2)) for i in range(data.ncon))


def xi_norm(obj: Articulated, q_joint: float) -> float:
    """Opening normalised by the joint range (0 closed, 1 fully open), clipped to [0, 1]."""
    lo, hi = obj.joint_range
    return float(np.clip(obj.open_sign * (q_joint - obj.q_closed) / (hi - lo), 0.0, 1.0))


def motion_of(obj: Articulated, data: mujoco.MjData, idx: JointIndex) -> tuple[np.ndarray, np.ndarray]:
    """(R (3, 3), t (3,)): the rigid motion of the moving body since the closed pose (world frame)."""
    q = float(data.qpos[idx.qpos]) - obj.q_closed
    axis = np.array(data.xaxis[idx.joint])
    if obj.joint_type == REVOLUTE:
        rot = axis_angle_matrix(axis, q)
        anchor = np.array(data.xanchor[idx.joint])
        return rot, anchor - rot @ anchor
    return np.eye(3), axis / np.linalg.norm(axis) * q


def alpha_now(obj: Articulated, data: mujoco.MjData, idx: JointIndex) -> np.ndarray:
    """(3,) ground-truth alpha (world frame) at the current opening."""
    rot, _ = motion_of(obj, data, idx)
    if obj.joint_type == REVOLUTE:
        return rot @ obj.alpha_world
    return obj.alpha_world.copy()


def handle_center_now(obj: Articulated, data: mujoco.MjData, idx: JointIndex) -> np.ndarray:
    rot, t = motion_of(obj, data, idx)
    return rot @ obj.handle_center_world + t


def handle_long_axis_now(obj: Articulated, data: mujoco.MjData, idx: JointIndex) -> np.ndarray:
    """(3,) unit vector along the handle cuboid's longest side, current opening."""
    rot, _ = motion_of(obj, data, idx)
    return rot @ cuboid_axes(obj.handle_corners_world)[0][:, 0]


def cuboid_axes(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Axes of a cuboid from its 8 corners.

    Returns:
        (axes (3, 3) columns = unit edge directions sorted longest first,
        half_extents (3,) [m] in the same order, center (3,) [m]).
    """
    center = corners.mean(axis=0)
    d = corners - center
    # Principal axes of the corner cloud are the cuboid's edge directions.
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    axes = vt.T
    half = np.abs(d @ axes).max(axis=0)
    order = np.argsort(-half)
    return axes[:, order], half[order], center


def box_corners(center: np.ndarray, half: np.ndarray, rot: np.ndarray | None = None) -> np.ndarray:
    """(8, 3) corners of a box with half extents ``half`` rotated by ``rot``."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    r = np.eye(3) if rot is None else rot
    return center + (signs * half) @ r.T


# -- adapter from the object catalogue ---------------------------------------------------


def _get(a: object, *names: str) -> object:
    for n in names:
        if isinstance(a, dict) and n in a:
            return a[n]
        if hasattr(a, n):
            return getattr(a, n)
    raise ObjectFileError(f"object annotation lacks any of {names}")


def from_catalogue(obj: object) -> Articulated:
    """Adapt an ``openheart.objects.load_object`` result to :class:`Articulated`."""
    ann = _get(obj, "annotation", "ann")
    joint = _get(ann, "joint", "joint_info")
    jtype = str(_get(joint, "type", "joint_type", "kind")).lower()
    jtype = REVOLUTE if jtype in ("revolute", "hinge") else PRISMATIC
    lo, hi = (float(x) for x in _get(joint, "limits", "range", "joint_range"))  # type: ignore[attr-defined]
    closed = float(_get(joint, "closed")) if hasattr(joint, "closed") else lo  # type: ignore[arg-type]
    return Articulated(
        name=str(_get(obj, "name")),
        xml_path=Path(str(_get(obj, "xml_path"))),
        joint_name=str(_get(joint, "name", "joint_name")),
        joint_type=jtype,
        joint_range=(lo, hi),
        handle_corners_world=np.asarray(_get(ann, "handle_corners_world"), dtype=float),
        panel_corners_world=np.asarray(_get(ann, "panel_corners_world"), dtype=float),
        alpha_world=np.asarray(_get(ann, "alpha_world"), dtype=float),
        opening_direction=str(_get(ann, "opening_direction")),
        handle_type=str(_get(ann, "handle_type")),
        moving_body=str(_get(joint, "body", "child_body", "moving_body")),
        closed=closed,
        handle_geoms=tuple(str(n) for n in getattr(ann, "handle_geoms", ()) or ()),
    )


def list_objects(split: str) -> list[Articulated]:
    """Objects of ``split`` (``train`` / ``test``): the catalogue's when installed, else procedural."""
    try:
        from openheart import objects as catalogue  # type: ignore[attr-defined]
    except ImportError:
        return procedural_objects(split)
    try:
        infos = catalogue.list_objects(split)
        return [from_catalogue(catalogue.load_object(i.name)) for i in infos]
    except (ObjectFileError, AttributeError, TypeError, KeyError):
        return procedural_objects(split)


def select_directions(objects: list[Articulated], directions: tuple[str, ...]) -> list[Articulated]:
    """The objects whose opening direction is one of ``directions`` (all of them when empty).

    Raises:
        ConfigError: a direction no object has.
    """
    if not directions:
        return list(objects)
    have = sorted({o.opening_direction for o in objects})
    unknown = [d for d in directions if d not in have]
    if unknown:
        raise ConfigError(f"no objects open {', '.join(unknown)}; the split has {', '.join(have)}")
    return [o for o in objects if o.opening_direction in directions]


# -- procedural cabinets and drawers --------------------------------------------------------

_PANEL_T = 0.02  # panel thickness [m]
_HANDLE_STANDOFF = 0.045  # panel front face to handle axis [m]


@dataclass(frozen=True)
class CabinetSpec:
    """Parameters of one procedural object (all lengths in metres)."""

    name: str
    direction: str  # left/right/up/down (revolute, hinge side) or pull (drawer)
    handle_type: str
    panel_w: float
    panel_h: float
    bottom_z: float
    handle_len: float
    handle_offset: tuple[float, float]  # handle centre on the panel (y, z) from panel centre
    damping: float
    joint_hi: float


def _geom(
    pos: np.ndarray, size: tuple[float, ...], kind: str = "box", rgba: str = "0.6 0.5 0.4 1", extra: str = ""
) -> str:
    p = " ".join(f"{v:.5f}" for v in pos)
    s = " ".join(f"{v:.5f}" for v in size)
    return f'<geom type="{kind}" pos="{p}" size="{s}" rgba="{rgba}" contype="2" conaffinity="3" {extra}/>'


def _handle_geoms(cs: CabinetSpec, center: np.ndarray) -> tuple[list[str], np.ndarray]:
    """Handle geoms (in the moving body's frame = world at closed pose) and cuboid half extents."""
    vertical = cs.direction in ("left", "right")
    axis = np.array([0.0, 0.0, 1.0]) if vertical else np.array([0.0, 1.0, 0.0])
    rgba = "0.75 0.75 0.8 1"
    out = []
    if cs.handle_type == "knob":
        stem_c = center + np.array([_HANDLE_STANDOFF / 2, 0, 0])
        out.append(_geom(stem_c, (0.008, _HANDLE_STANDOFF / 2), "cylinder", rgba, 'name="handle_stem" zaxis="1 0 0"'))
        knob_c = center - np.array([0.005, 0, 0])
        out.append(_geom(knob_c, (0.02, 0.01), "cylinder", rgba, 'name="handle_head" zaxis="1 0 0"'))
        half = np.array([(_HANDLE_STANDOFF + 0.03) / 2, 0.02, 0.02])
        cub_c = center + np.array([_HANDLE_STANDOFF / 2 - 0.0075, 0, 0])
        return out, np.concatenate([cub_c, half])
    radius = 0.009 if cs.handle_type == "bar" else 0.011
    a, b = center - axis * cs.handle_len / 2, center + axis * cs.handle_len / 2
    ft = " ".join(f"{v:.5f}" for v in (*a, *b))
    g = f'rgba="{rgba}" contype="2" conaffinity="3"'
    out.append(f'<geom name="handle_bar" type="capsule" fromto="{ft}" size="{radius}" {g}/>')
    inset = 0.015 if cs.handle_type == "handle" else 0.03
    for k, end in enumerate((a + axis * inset, b - axis * inset)):
        ft = " ".join(f"{v:.5f}" for v in (*end, *(end + np.array([_HANDLE_STANDOFF, 0, 0]))))
        out.append(f'<geom name="handle_post_{k}" type="capsule" fromto="{ft}" size="0.006" {g}/>')
    half = np.abs(axis) * (cs.handle_len / 2 + radius) + (1 - np.abs(axis)) * radius
    half[0] = (_HANDLE_STANDOFF + radius) / 2
    cub_c = center + np.array([(_HANDLE_STANDOFF - radius) / 2, 0, 0])
    return out, np.concatenate([cub_c, half])


def build_procedural(cs: CabinetSpec, out_dir: Path) -> Articulated:
    """Write the MJCF of one procedural cabinet/drawer and return its :class:`Articulated`."""
    depth = 0.4
    pc = np.array([-_PANEL_T / 2, 0.0, cs.bottom_z + cs.panel_h / 2])  # panel centre
    handle_c = pc + np.array([-_PANEL_T / 2 - _HANDLE_STANDOFF, cs.handle_offset[0], cs.handle_offset[1]])
    handle_geoms, hc = _handle_geoms(cs, handle_c)
    panel_half = np.array([_PANEL_T / 2, cs.panel_w / 2, cs.panel_h / 2])
    carcass = _geom(
        np.array([depth / 2 + 0.001, 0.0, (cs.bottom_z + cs.panel_h + 0.02) / 2]),
        (depth / 2, cs.panel_w / 2 + 0.02, (cs.bottom_z + cs.panel_h + 0.02) / 2),
        rgba="0.45 0.35 0.3 1",
    )
    panel = _geom(pc, tuple(panel_half), rgba="0.7 0.6 0.45 1")
    jname, bname = f"{cs.name}_joint", f"{cs.name}_panel"
    # Hinge side: left door = hinge on the robot's left (+y); swinging out toward -x.
    if cs.direction == "pull":
        jtype, axis, anchor = "slide", np.array([-1.0, 0, 0]), pc
    elif cs.direction == "left":
        jtype, axis, anchor = "hinge", np.array([0, 0, -1.0]), pc + np.array([0.0, cs.panel_w / 2, 0])
    elif cs.direction == "right":
        jtype, axis, anchor = "hinge", np.array([0, 0, 1.0]), pc + np.array([0.0, -cs.panel_w / 2, 0])
    elif cs.direction == "up":
        jtype, axis, anchor = "hinge", np.array([0, 1.0, 0]), pc + np.array([0.0, 0, cs.panel_h / 2])
    else:  # down
        jtype, axis, anchor = "hinge", np.array([0, -1.0, 0]), pc + np.array([0.0, 0, -cs.panel_h / 2])
    anchor = anchor + np.array([-_PANEL_T / 2, 0, 0])
    hi = cs.joint_hi
    xml = f"""<mujoco model="{cs.name}">
  <worldbody>
    <body name="{cs.name}_carcass" pos="0 0 0">
      {carcass}
      <body name="{bname}" pos="0 0 0">
        <joint name="{jname}" type="{jtype}" axis="{" ".join(map(str, axis))}" pos="{" ".join(f"{v:.5f}" for v in anchor)}"
               range="0 {hi}" damping="{cs.damping}" frictionloss="0.05" armature="0.01"/>
        <inertial pos="{" ".join(f"{v:.5f}" for v in pc)}" mass="1.5" diaginertia="0.05 0.05 0.05"/>
        {panel}
        {"".join(handle_geoms)}
      </body>
    </body>
  </worldbody>
</mujoco>
"""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{cs.name}.xml"
    if not path.is_file() or path.read_text() != xml:
        path.write_text(xml)
    if jtype == "hinge":
        # Perpendicular from the handle centre to the joint axis.
        d = anchor - hc[:3]
        alpha = d - axis * (d @ axis)
    else:
        alpha = np.array([0.0, 0.0, -1.0])
    return Articulated(
        name=cs.name,
        xml_path=path,
        joint_name=jname,
        joint_type=REVOLUTE if jtype == "hinge" else PRISMATIC,
        joint_range=(0.0, hi),
        handle_corners_world=box_corners(hc[:3], hc[3:]),
        panel_corners_world=box_corners(pc, panel_half),
        alpha_world=alpha,
        opening_direction=cs.direction,
        handle_type=cs.handle_type,
        moving_body=bname,
    )


def procedural_specs(split: str) -> list[CabinetSpec]:
    """Deterministic parameters: train has 3 variants per (direction, handle), test 1 (disjoint sizes)."""
    if split not in ("train", "test"):
        raise ObjectFileError(f"unknown split {split!r}; use train or test")
    seed = 0 if split == "train" else 1
    per = 3 if split == "train" else 1
    rng = np.random.default_rng(seed)
    specs = []
    for direction in OPENING_DIRECTIONS:
        for handle in HANDLE_TYPES:
            for k in range(per):
                w = rng.uniform(0.35, 0.6)
                h = rng.uniform(0.3, 0.6) if direction in ("up", "down", "pull") else rng.uniform(0.45, 0.7)
                bottom = rng.uniform(0.15, 0.4)
                hl = {"bar": rng.uniform(0.18, 0.3), "handle": rng.uniform(0.1, 0.14), "knob": 0.0}[handle]
                if direction == "left":
                    off = (-w / 2 + 0.07, rng.uniform(-0.1, 0.1))
                elif direction == "right":
                    off = (w / 2 - 0.07, rng.uniform(-0.1, 0.1))
                elif direction == "up":
                    off = (rng.uniform(-0.05, 0.05), -h / 2 + 0.06)
                elif direction == "down":
                    off = (rng.uniform(-0.05, 0.05), h / 2 - 0.06)
                else:
                    off = (rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05))
                hi = 0.35 if direction == "pull" else float(rng.uniform(1.3, 1.6))
                if direction == "up":
                    hi = 1.2
                specs.append(
                    CabinetSpec(
                        name=f"proc_{split}_{direction}_{handle}_{k}",
                        direction=direction,
                        handle_type=handle,
                        panel_w=w,
                        panel_h=h,
                        bottom_z=bottom,
                        handle_len=hl,
                        handle_offset=off,
                        damping=float(rng.uniform(0.3, 1.0)),
                        joint_hi=hi,
                    )
                )
    return specs


def procedural_objects(split: str, out_dir: Path | None = None) -> list[Articulated]:
    """The procedural object set of ``split`` (files cached under a temp folder)."""
    specs = procedural_specs(split)
    if out_dir is None:
        key = hashlib.sha1(repr(specs).encode()).hexdigest()[:10]
        out_dir = Path(tempfile.gettempdir()) / f"openheart-procedural-{key}"
    return [build_procedural(cs, out_dir) for cs in specs]
