"""Articulated objects: the stored train/test set, user files, and per-episode state.

Load an object by name (from the stored set) or by path (a user's annotation or
model file), include its ``xml_path`` in a :class:`~openheart.world.World`, and
read its state with the helpers below::

    obj = load_object("train_00_left_bar")
    world = World(object_xml=obj.xml_path)
    track = ObjectTracker(obj, world.model)
    track.xi_norm(world.data)          # opening fraction in [0, 1]
    track.handle_corners_now(world.data)

The module-level helpers (``xi_norm(obj, model, data)`` …) do the same without
keeping a tracker. The object is fixed in the world where its annotation says,
so its current handle, panel and alpha follow from the one joint position.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from openheart.errors import ObjectFileError
from openheart.objects_format import (
    OPENING_MOTION_WORLD,
    ObjectAnnotation,
    parse_annotation,
    read_annotation_file,
)

#: An object counts as opening once it has moved this fraction of its range.
OPENING_XI = 0.01
SPLITS = ("train", "test")


def objects_dir() -> Path:
    """Folder of the stored set (``assets/objects``)."""
    import assets

    return Path(assets.__file__).resolve().parent / "objects"


@dataclass(frozen=True)
class ObjectInfo:
    """One entry of the stored set (from ``assets/objects/manifest.json``)."""

    name: str
    split: str
    joint_type: str
    opening_direction: str
    handle_type: str
    annotation_path: Path
    seed: int | None = None
    mount: str | None = None
    placement: str | None = None
    ood: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, object]:
        return {
            "name": self.name,
            "split": self.split,
            "joint_type": self.joint_type,
            "opening_direction": self.opening_direction,
            "handle_type": self.handle_type,
            "mount": self.mount,
            "placement": self.placement,
            "seed": self.seed,
            "ood": list(self.ood),
            "annotation": str(self.annotation_path),
        }


@dataclass(frozen=True, eq=False)
class ArticulatedObject:
    """An object ready to put in a world.

    Attributes:
        name: its name.
        split: ``train``, ``test`` or ``user``.
        xml_path: the MuJoCo model file (``World(object_xml=xml_path)``).
        annotation_path: the annotation file.
        annotation: the parsed annotation (joint, cuboids, alpha, category).
    """

    name: str
    split: str
    xml_path: Path
    annotation_path: Path
    annotation: ObjectAnnotation

    @property
    def joint_type(self) -> str:
        return self.annotation.joint.type

    @property
    def opening_direction(self) -> str:
        return self.annotation.opening_direction

    @property
    def handle_type(self) -> str:
        return self.annotation.handle_type

    @property
    def handle_corners_world(self) -> np.ndarray:
        """(8, 3) handle cuboid at the closed state [m]."""
        return self.annotation.handle_corners_world

    @property
    def panel_corners_world(self) -> np.ndarray:
        """(8, 3) panel cuboid at the closed state [m]."""
        return self.annotation.panel_corners_world

    @property
    def alpha_world(self) -> np.ndarray:
        """(3,) ground-truth alpha at the closed state."""
        return self.annotation.alpha_world


# -- the stored set -------------------------------------------------------------------


@lru_cache(maxsize=4)
def _manifest(path: Path) -> tuple[ObjectInfo, ...]:
    if not path.is_file():
        raise ObjectFileError(f"object manifest not found: {path}; run `openheart objects generate`")
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
        return tuple(
            ObjectInfo(
                name=e["name"],
                split=e["split"],
                joint_type=e["joint_type"],
                opening_direction=e["opening_direction"],
                handle_type=e["handle_type"],
                annotation_path=path.parent / e["annotation"],
                seed=e.get("seed"),
                mount=e.get("mount"),
                placement=e.get("placement"),
                ood=tuple(e.get("ood", ())),
            )
            for e in raw["objects"]
        )
    except (KeyError, TypeError, json.JSONDecodeError) as e:
        raise ObjectFileError(f"{path}: malformed manifest ({e}); run `openheart objects generate`") from e


def list_objects(split: str | None = None) -> list[ObjectInfo]:
    """The stored objects, train first; ``split`` = ``"train"`` / ``"test"`` / None (all)."""
    if split is not None and split not in SPLITS:
        raise ObjectFileError(f"unknown split {split!r}; use one of {', '.join(SPLITS)}")
    items = _manifest(objects_dir() / "manifest.json")
    return [o for o in items if split is None or o.split == split]


def load_object(name_or_path: str | Path) -> ArticulatedObject:
    """An object by stored name, or from a user's annotation (``.json``/``.yaml``) or model (``.xml``) path.

    For a model path, the annotation is the file beside it with the same stem.
    Raises ``ObjectFileError`` naming the file and field when anything is wrong.
    """
    text = str(name_or_path)
    looks_like_path = isinstance(name_or_path, Path) or "/" in text or text.endswith((".json", ".yaml", ".yml", ".xml"))
    if not looks_like_path:
        for info in list_objects():
            if info.name == text:
                return _load(info.annotation_path, info.split)
        raise ObjectFileError(f"no stored object named {text!r}; `openheart objects list` shows them")
    return _load(_annotation_path(Path(text)), None)


def _annotation_path(path: Path) -> Path:
    if path.suffix.lower() != ".xml":
        return path
    for suffix in (".json", ".yaml", ".yml"):
        candidate = path.with_suffix(suffix)
        if candidate.is_file():
            return candidate
    raise ObjectFileError(f"{path}: no annotation beside the model (expected {path.with_suffix('.json').name})")


def _load(annotation_path: Path, split: str | None) -> ArticulatedObject:
    path = annotation_path.resolve()
    raw = read_annotation_file(path)
    ann = parse_annotation(raw, str(path), path.parent)
    return ArticulatedObject(
        name=ann.name, split=split or "user", xml_path=ann.model_file, annotation_path=path, annotation=ann
    )


# -- state in a compiled world ---------------------------------------------------------------


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    return Rotation.from_rotvec(axis * angle).as_matrix()


class ObjectTracker:
    """The object's joint in one compiled model; reads the state from an ``MjData``.

    Args:
        obj: the object.
        model: a compiled model that includes it (a World's, or the object's own scene).
    """

    def __init__(self, obj: ArticulatedObject, model: mujoco.MjModel) -> None:
        ann = obj.annotation
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, ann.joint.name)
        if jid < 0:
            raise ObjectFileError(
                f"{obj.name}: joint {ann.joint.name!r} is not in this model; was the object included?"
            )
        self.obj = obj
        self.joint_id = jid
        self.qpos_adr = int(model.jnt_qposadr[jid])
        self.dof_adr = int(model.jnt_dofadr[jid])
        self.body_id = int(model.jnt_bodyid[jid])
        self._ann = ann
        self._axis = ann.joint.axis_world
        self._pivot = ann.axis_point_world
        self._range = ann.joint.range_of_motion
        self._sign = ann.joint.open_sign

    def opening(self, data: mujoco.MjData) -> float:
        """How far the part has opened from closed: angle [rad] or displacement [m], >= 0 when opening."""
        return self._sign * (float(data.qpos[self.qpos_adr]) - self._ann.joint.closed)

    def xi_norm(self, data: mujoco.MjData) -> float:
        """Opening fraction in [0, 1]: motion over the joint's range (the reward's xi_norm)."""
        return min(max(self.opening(data) / self._range, 0.0), 1.0)

    def is_opening(self, data: mujoco.MjData, threshold: float = OPENING_XI) -> bool:
        """True once the part has left its closed state (xi_norm above ``threshold``)."""
        return self.xi_norm(data) > threshold

    def opening_velocity(self, data: mujoco.MjData) -> float:
        """Rate of opening [rad/s] or [m/s] (> 0 while opening)."""
        return self._sign * float(data.qvel[self.dof_adr])

    def _move(self, points: np.ndarray, data: mujoco.MjData) -> np.ndarray:
        """Closed-state world points of the part, carried to the current joint position."""
        q = self.opening(data) * self._sign
        if self._ann.joint.type == "prismatic":
            return points + q * self._axis
        return self._pivot + (points - self._pivot) @ _rotation(self._axis, q).T

    def handle_corners_now(self, data: mujoco.MjData) -> np.ndarray:
        """(8, 3) handle cuboid corners at the current state, world frame [m]."""
        return self._move(self._ann.handle_corners_world, data)

    def panel_corners_now(self, data: mujoco.MjData) -> np.ndarray:
        """(8, 3) panel cuboid corners at the current state, world frame [m]."""
        return self._move(self._ann.panel_corners_world, data)

    def handle_center_now(self, data: mujoco.MjData) -> np.ndarray:
        """(3,) handle cuboid centre at the current state [m]."""
        return self._move(self._ann.handle_center_world[None, :], data)[0]

    def alpha_now(self, data: mujoco.MjData) -> np.ndarray:
        """(3,) ground-truth alpha at the current state: rotates with a door; (0, 0, −1) for a drawer."""
        if self._ann.joint.type == "prismatic":
            return self._ann.alpha_world.copy()
        return _rotation(self._axis, self.opening(data) * self._sign) @ self._ann.alpha_world

    def opening_direction_now(self, data: mujoco.MjData) -> np.ndarray:
        """(3,) unit direction the handle centre moves in when the part opens further."""
        if self._ann.joint.type == "prismatic":
            return self._sign * self._axis
        v = self._sign * np.cross(self._axis, -self.alpha_now(data))
        return v / np.linalg.norm(v)


def xi_norm(obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """Opening fraction in [0, 1] (see :meth:`ObjectTracker.xi_norm`)."""
    return ObjectTracker(obj, model).xi_norm(data)


def is_opening(
    obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData, threshold: float = OPENING_XI
) -> bool:
    """Whether the part has left its closed state (see :meth:`ObjectTracker.is_opening`)."""
    return ObjectTracker(obj, model).is_opening(data, threshold)


def handle_corners_now(obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(8, 3) handle cuboid corners now, world frame [m]."""
    return ObjectTracker(obj, model).handle_corners_now(data)


def panel_corners_now(obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(8, 3) panel cuboid corners now, world frame [m]."""
    return ObjectTracker(obj, model).panel_corners_now(data)


def handle_center_now(obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(3,) handle centre now, world frame [m]."""
    return ObjectTracker(obj, model).handle_center_now(data)


def alpha_now(obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """(3,) ground-truth alpha now, world frame."""
    return ObjectTracker(obj, model).alpha_now(data)


# -- a grasp for scripted planners ------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class GraspTarget:
    """Where the EE frame (the pinch point between the finger pads) should go to hook the handle.

    Attributes:
        pos_world: (3,) grasp position [m]: the grip's centre line (bar, handle) or the knob's head.
        quat_xyzw: (4,) EE orientation: x (approach) into the panel, z (dorsal-palmar) along
            the handle's longer side, fingers closing across it.
        approach_world: (3,) unit approach direction (the EE x axis).
        pre_grasp_pos_world: (3,) a point ``pre_grasp_m`` back along the approach, to come in from.
        pull_world: (3,) unit direction to pull in once grasped (the handle's opening motion).
    """

    pos_world: np.ndarray
    quat_xyzw: np.ndarray
    approach_world: np.ndarray
    pre_grasp_pos_world: np.ndarray
    pull_world: np.ndarray

    @property
    def rotation_world(self) -> np.ndarray:
        return Rotation.from_quat(self.quat_xyzw).as_matrix()


#: How far inside its front face a handle's grip centre lies when the file does not say [m].
_GRIP_INSET_M = 0.01


def grasp_target(
    obj: ArticulatedObject,
    model: mujoco.MjModel | None = None,
    data: mujoco.MjData | None = None,
    pre_grasp_m: float = 0.12,
) -> GraspTarget:
    """A world-frame grasp of the handle for a scripted planner.

    At the closed state unless ``model`` and ``data`` are given (then the handle where it is now).
    The grip point is the annotation's ``grasp_point_world`` when present, else the centre of the
    handle cuboid's front face moved 1 cm into the handle.
    """
    ann = obj.annotation
    handle = ann.handle_cuboid
    panel = ann.panel_cuboid
    thin = int(np.argmin(panel.half_extents))
    inward = panel.rotation[:, thin] * np.sign(panel.rotation[:, thin] @ -np.array(OPENING_MOTION_WORLD))
    if ann.grasp_point_world is not None:
        point = ann.grasp_point_world.copy()
    else:
        depth = float(np.abs(handle.rotation.T @ inward) @ handle.half_extents)
        front = handle.centre - depth * inward
        point = front + min(_GRIP_INSET_M, depth) * inward
    # The handle's longer side in the panel plane (its two box axes least aligned with the normal).
    in_plane = np.argsort(np.abs(handle.rotation.T @ inward))[:2]
    a, b = sorted(in_plane, key=lambda k: -handle.half_extents[k])
    if handle.half_extents[a] < 1.3 * handle.half_extents[b]:
        longer = np.array([0.0, 0.0, 1.0])  # no clear long side (a knob): fingers close horizontally
    else:
        longer = handle.rotation[:, a] - (handle.rotation[:, a] @ inward) * inward
    longer = longer / np.linalg.norm(longer)
    if longer[2] < -1e-9 or (abs(longer[2]) <= 1e-9 and longer[1] < 0):
        longer = -longer
    pull = -inward
    if model is not None and data is not None:
        track = ObjectTracker(obj, model)
        moved = track._move(np.stack([point, point + inward, point + longer]), data)
        point, inward, longer = moved[0], moved[1] - moved[0], moved[2] - moved[0]
        pull = track.opening_direction_now(data)
    x_axis = inward / np.linalg.norm(inward)
    z_axis = longer - (longer @ x_axis) * x_axis
    z_axis /= np.linalg.norm(z_axis)
    y_axis = np.cross(z_axis, x_axis)
    rot = np.column_stack([x_axis, y_axis, z_axis])
    quat = Rotation.from_matrix(rot).as_quat()
    if not math.isfinite(float(quat.sum())):
        raise ObjectFileError(f"{obj.name}: could not build a grasp frame from its cuboids")
    return GraspTarget(
        pos_world=point,
        quat_xyzw=quat,
        approach_world=x_axis,
        pre_grasp_pos_world=point - pre_grasp_m * x_axis,
        pull_world=pull,
    )
