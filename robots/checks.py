"""Cross-backend agreement checks (used by tests and ``openheart robot info``)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from openheart.world import World
from robots import spec
from robots.loaders import pinocchio_model

FK_FRAMES: tuple[str, ...] = (spec.BASE_FRAME, *spec.FOOT_FRAMES, spec.EE_FRAME)


@dataclass(frozen=True)
class FkAgreement:
    max_pos_err_m: float
    max_rot_err_rad: float
    configurations: int


def random_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """A random q within joint limits, random base pose (shape (nq,))."""
    q = pin.neutral(model)
    q[:3] = rng.uniform(-1.0, 1.0, 3)
    quat = rng.normal(size=4)
    q[3:7] = quat / np.linalg.norm(quat)
    lo, hi = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
    q[7:] = rng.uniform(lo, hi)
    return q


def fk_agreement(n: int = 100, seed: int = 0) -> FkAgreement:
    """Largest Pinocchio-vs-MuJoCo disagreement over base, feet and EE frames."""
    model = pinocchio_model()
    data = model.createData()
    world = World()
    rng = np.random.default_rng(seed)
    pos_err, rot_err = 0.0, 0.0
    fids = [model.getFrameId(f) for f in FK_FRAMES]
    for _ in range(n):
        q = random_configuration(model, rng)
        pin.framesForwardKinematics(model, data, q)
        world.set_q_pinocchio(q)
        mujoco.mj_kinematics(world.model, world.data)
        for name, fid in zip(FK_FRAMES, fids, strict=True):
            if name == spec.BASE_FRAME:
                p_mj = world.data.xpos[world.idx.base_body]
                r_mj = world.data.xmat[world.idx.base_body].reshape(3, 3)
            else:
                sid = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_SITE, name)
                p_mj = world.data.site_xpos[sid]
                r_mj = world.data.site_xmat[sid].reshape(3, 3)
            oMf = data.oMf[fid]
            pos_err = max(pos_err, float(np.linalg.norm(oMf.translation - p_mj)))
            rot_err = max(rot_err, float(np.linalg.norm(pin.log3(oMf.rotation.T @ r_mj))))
    return FkAgreement(pos_err, rot_err, n)
