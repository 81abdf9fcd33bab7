"""One small loader per backend, all reading the same generated description."""

from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from openheart.errors import RobotDescriptionError
from robots import spec
from robots.description import build_tree, mjcf_path, urdf_path

if TYPE_CHECKING:
    import mujoco
    import pinocchio as pin
    import placo


@lru_cache(maxsize=1)
def pinocchio_model() -> pin.Model:
    """Pinocchio model with a free-flyer root (nq = 7 + 20, nv = 6 + 20)."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf_path()), pin.JointModelFreeFlyer())
    return model


def arm_model() -> pin.Model:
    """Pinocchio model of the arm alone: the full robot with its free flyer, legs and fingers
    locked at the standing pose and the base at the origin, so frames are in the base frame.
    Its joints are :data:`robots.spec.ARM_JOINT_NAMES`, in that order (a fresh model per call)."""
    import pinocchio as pin

    full = pinocchio_model()
    q_ref = pin.neutral(full)
    for n, val in spec.standing_pose().joints_rad.items():
        q_ref[full.joints[full.getJointId(n)].idx_q] = val
    lock = [full.getJointId("root_joint")] + [
        full.getJointId(n) for n in (*spec.LEG_JOINT_NAMES, *spec.GRIPPER_JOINT_NAMES)
    ]
    model = pin.buildReducedModel(full, sorted(set(lock)), q_ref)
    names = tuple(model.names[i] for i in range(1, model.njoints))
    if names != spec.ARM_JOINT_NAMES:
        raise RobotDescriptionError(f"arm model joints {names} differ from {spec.ARM_JOINT_NAMES}")
    return model


def placo_robot() -> placo.RobotWrapper:
    """A fresh Placo ``RobotWrapper`` (floating base) on the same URDF."""
    import placo

    return placo.RobotWrapper(str(urdf_path()), placo.Flags.ignore_collisions)


def mujoco_robot_spec() -> mujoco.MjSpec:
    """The robot as an ``MjSpec``, to be attached into a world."""
    import mujoco

    return mujoco.MjSpec.from_file(str(mjcf_path()))


def total_mass_kg() -> float:
    return build_tree().total_mass()


def standing_configuration() -> np.ndarray:
    """Pinocchio q (shape (nq,)) of the nominal stance, feet spheres on z = 0."""
    import pinocchio as pin

    model = pinocchio_model()
    data = model.createData()
    pose = spec.standing_pose()
    q = pin.neutral(model)
    for name, val in pose.joints_rad.items():
        jid = model.getJointId(name)
        q[model.joints[jid].idx_q] = val
    q[2] = 0.0
    pin.framesForwardKinematics(model, data, q)
    lowest = min(data.oMf[model.getFrameId(f)].translation[2] for f in spec.FOOT_FRAMES)
    q[2] = -lowest + spec.FOOT_RADIUS_M
    return q
