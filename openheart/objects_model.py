"""Objects in MuJoCo: a scene of just the object, the model-vs-annotation check, a scripted pull.

* :func:`object_scene_model` compiles the object on a floor, with the world's
  physics step, and nothing else (fast, for tests and the contact sheet).
* :func:`check_object` validates a file the way ``openheart objects check`` does:
  the annotation on its own (:mod:`openheart.objects_format`), then against the
  compiled model (joint, axis, limits, closed start, handle and panel geoms inside
  their cuboids, nothing interpenetrating, the handle graspable by the robot),
  then in the full world with the robot (no name clashes).
* :func:`scripted_pull` pulls at the handle centre along its opening motion with
  a constant force, as the robot's hook would, and reports how far it opened.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from openheart.errors import ObjectFileError
from openheart.objects import ArticulatedObject, ObjectTracker, load_object
from openheart.objects_format import CUBOID_TOL_M, HANDLE_GEOM_PREFIX, Cuboid
from openheart.world import PHYSICS_DT_S
from robots.description import ROBOT_CONAFFINITY, ROBOT_CONTYPE

#: Constant pull of the scripted test [N] (the robot can pull about 15 N at the handle).
PULL_FORCE_N = 12.0
#: Largest interpenetration tolerated between the part and anything else [m].
MAX_PENETRATION_M = 1e-3
_AXIS_TOL_RAD = np.deg2rad(1.0)
_ANCHOR_TOL_M = 5e-3

_SCENE = """<mujoco model="object_scene">
  <include file="{object}"/>
  <option timestep="{dt}" integrator="implicitfast" cone="pyramidal"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <headlight diffuse="0.55 0.55 0.55" ambient="0.4 0.4 0.4" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="scene_sky" type="skybox" builtin="gradient" rgb1="0.75 0.82 0.9" rgb2="0.35 0.4 0.5" width="256" height="256"/>
    <texture name="scene_grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.8" rgb2="0.72 0.72 0.7" width="256" height="256"/>
    <material name="scene_floor" texture="scene_grid" texrepeat="6 6"/>
  </asset>
  <worldbody>
    <light pos="-1.5 -1 3" dir="0.45 0.3 -0.85" directional="true" diffuse="0.45 0.45 0.45"/>
    <geom name="scene_floor" type="plane" size="3 3 0.05" material="scene_floor" contype="2" conaffinity="3"/>
  </worldbody>
</mujoco>
"""


def object_scene_xml(obj: ArticulatedObject, dt_s: float = PHYSICS_DT_S) -> str:
    return _SCENE.format(object=obj.xml_path.resolve(), dt=dt_s)


def object_scene_model(obj: ArticulatedObject, dt_s: float = PHYSICS_DT_S) -> mujoco.MjModel:
    """The object alone on a floor; a model MuJoCo rejects raises ``ObjectFileError``."""
    try:
        return mujoco.MjModel.from_xml_string(object_scene_xml(obj, dt_s))
    except ValueError as e:
        raise ObjectFileError(f"{obj.xml_path}: MuJoCo could not compile the model: {e}") from e


# -- the check ----------------------------------------------------------------------------


@dataclass(frozen=True)
class CheckReport:
    """What a passing check found."""

    name: str
    joint_type: str
    opening_direction: str
    handle_type: str
    range_of_motion: float
    handle_geoms: tuple[str, ...]
    max_penetration_m: float

    def line(self) -> str:
        unit = "rad" if self.joint_type == "revolute" else "m"
        return (
            f"ok: {self.name} ({self.joint_type} {self.opening_direction}, {self.handle_type}; "
            f"range {self.range_of_motion:.3f} {unit}; handle geoms {', '.join(self.handle_geoms)})"
        )


def check_object(path_or_name: str | Path, with_world: bool = True) -> CheckReport:
    """Validate an object file (annotation + model); raises ``ObjectFileError`` on the first problem."""
    obj = load_object(path_or_name)
    report = check_model(obj)
    if with_world:
        from openheart.world import World

        World(object_xml=obj.xml_path)
    return report


def _fail(obj: ArticulatedObject, where: str, problem: str) -> ObjectFileError:
    return ObjectFileError(f"{obj.annotation_path}: {where}: {problem}")


def handle_geom_ids(obj: ArticulatedObject, model: mujoco.MjModel) -> list[int]:
    """Ids of the handle's geoms: the annotation's list, else the part's geoms named ``handle*``."""
    ann = obj.annotation
    track = ObjectTracker(obj, model)
    part = _subtree(model, track.body_id)
    if ann.handle_geoms:
        ids = []
        for name in ann.handle_geoms:
            g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
            if g < 0:
                raise _fail(obj, "handle.geoms", f"geom {name!r} is not in the model")
            ids.append(g)
    else:
        ids = [g for g in range(model.ngeom) if (model.geom(g).name or "").startswith(HANDLE_GEOM_PREFIX)]
        if not ids:
            raise _fail(obj, "handle.geoms", f"not given and no geom name starts with {HANDLE_GEOM_PREFIX!r}")
    for g in ids:
        if int(model.geom_bodyid[g]) not in part:
            raise _fail(
                obj, "handle.geoms", f"geom {model.geom(g).name!r} is not on the moving part {ann.joint.body!r}"
            )
    return ids


def _subtree(model: mujoco.MjModel, root: int) -> set[int]:
    out = {root}
    for b in range(model.nbody):
        a = b
        while a > 0:
            if a == root:
                out.add(b)
                break
            a = int(model.body_parentid[a])
    return out


def _geom_box_points(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray:
    """(8, 3) world corners of a geom's own bounding box."""
    aabb = model.geom_aabb[g]
    centre, half = aabb[:3], aabb[3:]
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=float)
    local = centre + signs * half
    rot = data.geom_xmat[g].reshape(3, 3)
    return data.geom_xpos[g] + local @ rot.T


def check_model(obj: ArticulatedObject) -> CheckReport:
    """The annotation against the compiled model (see the module docstring)."""
    ann = obj.annotation
    model = object_scene_model(obj)
    data = mujoco.MjData(model)
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, ann.joint.name)
    if jid < 0:
        raise _fail(obj, "joint.name", f"joint {ann.joint.name!r} is not in the model (missing joint)")
    if model.njnt != 1:
        names = [model.joint(j).name or f"#{j}" for j in range(model.njnt)]
        raise _fail(obj, "joint", f"the model must have exactly one joint (the part's); it has {names}")
    kind = {int(mujoco.mjtJoint.mjJNT_HINGE): "revolute", int(mujoco.mjtJoint.mjJNT_SLIDE): "prismatic"}
    model_type = kind.get(int(model.jnt_type[jid]), "other")
    if model_type != ann.joint.type:
        raise _fail(obj, "joint.type", f"is {ann.joint.type!r} but the model's joint is {model_type}")
    body = int(model.jnt_bodyid[jid])
    if model.body(body).name != ann.joint.body:
        raise _fail(obj, "joint.body", f"is {ann.joint.body!r} but the joint sits in body {model.body(body).name!r}")
    if not model.jnt_limited[jid]:
        raise _fail(obj, "joint.limits", 'the model\'s joint has no range; give it range="lower upper"')
    rng = model.jnt_range[jid]
    if np.max(np.abs(rng - np.array(ann.joint.limits))) > 1e-4:
        raise _fail(obj, "joint.limits", f"are {list(ann.joint.limits)} but the model's range is {rng.tolist()}")
    q0 = float(model.qpos0[model.jnt_qposadr[jid]])
    if abs(q0 - ann.joint.closed) > 1e-6:
        raise _fail(obj, "joint.closed", f"is {ann.joint.closed} but the model starts at {q0} (it must start closed)")
    mujoco.mj_forward(model, data)
    axis_now = data.xaxis[jid]
    angle = float(np.arccos(np.clip(axis_now @ ann.joint.axis_world, -1.0, 1.0)))
    if angle > _AXIS_TOL_RAD:
        raise _fail(
            obj,
            "joint.axis",
            f"is {ann.joint.axis_world.round(4).tolist()} but the model's is {axis_now.round(4).tolist()}",
        )
    if ann.joint.type == "revolute":
        rel = data.xanchor[jid] - ann.axis_point_world
        off = float(np.linalg.norm(rel - (rel @ axis_now) * axis_now))
        if off > _ANCHOR_TOL_M:
            raise _fail(
                obj,
                "alpha_world",
                f"handle centre + alpha is {off * 1e3:.1f} mm from the model's hinge axis (it must end on the axis)",
            )
    handle_ids = handle_geom_ids(obj, model)
    _inside(obj, model, data, handle_ids, ann.handle_cuboid, "handle.corners_world")
    for g in handle_ids:
        if not (model.geom_contype[g] & ROBOT_CONAFFINITY or model.geom_conaffinity[g] & ROBOT_CONTYPE):
            raise _fail(
                obj,
                "handle.geoms",
                f"geom {model.geom(g).name!r} does not collide with the robot; use contype=2 conaffinity=3",
            )
    if ann.panel_geom is not None:
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, ann.panel_geom)
        if g < 0:
            raise _fail(obj, "panel.geom", f"geom {ann.panel_geom!r} is not in the model")
        if int(model.geom_bodyid[g]) not in _subtree(model, body):
            raise _fail(obj, "panel.geom", f"geom {ann.panel_geom!r} is not on the moving part")
        _inside(obj, model, data, [g], ann.panel_cuboid, "panel.corners_world")
    pen = sweep_penetration_m(obj, model)
    if pen > MAX_PENETRATION_M:
        raise _fail(obj, "model", f"the part interpenetrates the object or floor by {pen * 1e3:.1f} mm over its range")
    return CheckReport(
        name=ann.name,
        joint_type=ann.joint.type,
        opening_direction=ann.opening_direction,
        handle_type=ann.handle_type,
        range_of_motion=ann.joint.range_of_motion,
        handle_geoms=tuple(model.geom(g).name for g in handle_ids),
        max_penetration_m=pen,
    )


def _inside(
    obj: ArticulatedObject, model: mujoco.MjModel, data: mujoco.MjData, geoms: list[int], box: Cuboid, where: str
) -> None:
    for g in geoms:
        pts = _geom_box_points(model, data, g)
        out = ~box.contains(pts, CUBOID_TOL_M)
        if out.any():
            local = np.abs((pts[out] - box.centre) @ box.rotation) - box.half_extents
            raise _fail(obj, where, f"geom {model.geom(g).name!r} sticks {local.max() * 1e3:.1f} mm out of the cuboid")


def max_penetration_m(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """Deepest current contact penetration [m] (0 when nothing overlaps)."""
    if data.ncon == 0:
        return 0.0
    return max(0.0, -float(np.min(data.contact.dist[: data.ncon])))


def sweep_penetration_m(obj: ArticulatedObject, model: mujoco.MjModel | None = None, samples: int = 21) -> float:
    """Deepest penetration seen with the joint placed at ``samples`` positions across its range [m]."""
    model = model or object_scene_model(obj)
    data = mujoco.MjData(model)
    track = ObjectTracker(obj, model)
    lo, hi = obj.annotation.joint.limits
    worst = 0.0
    for q in np.linspace(lo, hi, samples):
        data.qpos[track.qpos_adr] = q
        mujoco.mj_forward(model, data)
        worst = max(worst, max_penetration_m(model, data))
    return worst


# -- the scripted pull ---------------------------------------------------------------------


@dataclass(frozen=True)
class PullResult:
    """Outcome of :func:`scripted_pull`.

    Attributes:
        xi_settled: opening fraction after standing untouched for the settle time.
        xi_max: largest opening fraction while pulling.
        time_to_third_s: pulling time until xi_norm reached 1/3 [s] (inf if never).
        max_penetration_m: deepest contact penetration seen [m].
    """

    xi_settled: float
    xi_max: float
    time_to_third_s: float
    max_penetration_m: float


def scripted_pull(
    obj: ArticulatedObject,
    force_n: float = PULL_FORCE_N,
    duration_s: float = 3.0,
    settle_s: float = 0.5,
    stop_xi: float = 0.9,
) -> PullResult:
    """Let the object settle, then pull at the handle centre along its opening motion.

    The force (``force_n`` [N]) is applied at the current handle centre, along the
    direction the handle moves when the part opens (tangent to its arc for a door),
    through ``xfrc_applied`` on the part's body.
    """
    model = object_scene_model(obj)
    data = mujoco.MjData(model)
    track = ObjectTracker(obj, model)
    body = track.body_id
    mujoco.mj_forward(model, data)
    pen = 0.0
    for k in range(round(settle_s / model.opt.timestep)):
        mujoco.mj_step(model, data)
        if k % 25 == 0:
            pen = max(pen, max_penetration_m(model, data))
    xi_settled = track.xi_norm(data)
    xi_max, t_third = xi_settled, float("inf")
    steps = round(duration_s / model.opt.timestep)
    for k in range(steps):
        f = force_n * track.opening_direction_now(data)
        lever = track.handle_center_now(data) - data.xipos[body]
        data.xfrc_applied[body, :3] = f
        data.xfrc_applied[body, 3:] = np.cross(lever, f)
        mujoco.mj_step(model, data)
        xi = track.xi_norm(data)
        xi_max = max(xi_max, xi)
        if xi >= 1.0 / 3.0 and not np.isfinite(t_third):
            t_third = (k + 1) * model.opt.timestep
        if k % 25 == 0:
            pen = max(pen, max_penetration_m(model, data))
        if xi >= stop_xi:
            break
    return PullResult(xi_settled=xi_settled, xi_max=xi_max, time_to_third_s=t_third, max_penetration_m=pen)
