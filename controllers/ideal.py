"""An idealised low level for training the planner: real arm, ideal base.

The robot's trunk is a velocity-driven body sliding on the floor plane (x, y,
yaw joints at a fixed height, no legs): it tracks the commanded base velocity
through stiff velocity actuators, with the command range, acceleration and push
force capped at what the legged robot under the whole-body QP can do. The real ViperX 300 arm,
gripper and hook ride on it; its joints are servoed (position actuators at the
real torque limits, gravity compensated) to the inverse kinematics (Pinocchio,
damped least squares) of the commanded EE pose. Contacts between the gripper
and the object, and the object's joint dynamics, are simulated by MuJoCo.

Realism knobs, randomised per episode (:class:`IdealConfig`): a first-order lag
on the command, noise on the EE target, a constant EE tracking offset, the
trunk height, and (off by default) a trot's sway on the reported base velocity and the EE
target while the base walks. Frames follow :mod:`openheart.contracts`: the command is in the
heading frame, which here coincides with the (flat) base frame.

Costs: a 50 Hz step is a few 5 ms physics substeps plus two IK iterations, about
0.2-0.4 ms on one core.
"""

from __future__ import annotations

import dataclasses
import hashlib
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from controllers.gait import GaitConfig
from openheart.contracts import Command, RobotState
from openheart.errors import ConfigError
from openheart.rotations import quat_to_matrix
from openheart.world import compile_scene, object_include
from robots import spec
from robots.description import mjcf_path

_LEG_BODIES = tuple(f"{leg}_{part}" for leg in spec.LEG_NAMES for part in ("hip", "hip_rotor"))

#: Position-servo gains per arm joint: kp [N m/rad], kv [N m s/rad].
_ARM_KP = {
    "waist": 60.0,
    "shoulder": 120.0,
    "elbow": 100.0,
    "forearm_roll": 30.0,
    "wrist_angle": 30.0,
    "wrist_rotate": 15.0,
}
_ARM_KV = {"waist": 2.0, "shoulder": 3.0, "elbow": 3.0, "forearm_roll": 0.6, "wrist_angle": 0.6, "wrist_rotate": 0.3}
_FINGER_KP = 800.0  # [N/m]
_FINGER_OPEN_M, _FINGER_CLOSED_M = 0.057, 0.021
#: Trunk velocity-actuator gains; the force limits set in the XML are overridden per tracker
#: from :class:`IdealConfig` (``base_force_n``, ``base_torque_nm``).
_BASE_KV_LIN, _BASE_FORCE_N = 3000.0, 250.0  # [N s/m], [N]
_BASE_KV_YAW, _BASE_TORQUE_NM = 400.0, 80.0  # [N m s/rad], [N m]
#: The legged robot's gait: the sway runs while its base command would make it trot.
_GAIT = GaitConfig()
#: Trunk mass standing in for the removed legs [kg] (Go2 total 15 kg).
_TRUNK_MASS_KG = 15.0


#: Trunk limits of the first planner checkpoints (a far stronger, faster trunk than the legged
#: robot's), the loose end of the trunk-limit curriculum (:func:`blend_trunk_limits`).
LOOSE_TRUNK_LIMITS = {
    "base_vel_limit": (0.8, 0.5, 1.0),
    "base_vel_min": (-0.8, -0.5, -1.0),
    "base_acc_limit": (100.0, 100.0, 200.0),
    "base_force_n": _BASE_FORCE_N,
    "base_torque_nm": _BASE_TORQUE_NM,
}


@dataclass(frozen=True)
class IdealConfig:
    """Idealised tracker settings; ranges are sampled uniformly per episode.

    Attributes:
        physics_dt_s: physics step [s].
        control_dt_s: command period [s] (a whole multiple of physics_dt_s).
        lag_s: range of the first-order command lag time constant [s].
        ee_noise_m: std of the per-step EE target noise [m].
        ee_offset_m: max constant EE tracking offset per axis [m].
        base_height_m: range of the trunk height [m].
        base_vel_limit: (vx [m/s], vy [m/s], yaw rate [rad/s]) upper command limits (the
            whole-body QP's benchmarked range).
        base_vel_min: lower command limits, same units (the QP's range).
        base_acc_limit: (x [m/s^2], y [m/s^2], yaw [rad/s^2]) rate limit on the velocity
            command, set from ``openheart bench step-response`` (the trotting legged robot
            under the whole-body QP, 0.1 s-averaged velocity to 90 % of the step): vx 2.5-4.1
            m/s^2, vy 1.3-2.4 m/s^2 (lower than the 3 used here), yaw rate 7.5-15 rad/s^2.
        base_force_n: force limit of the trunk's x/y velocity actuators [N] (how hard the
            legged robot can push, far below a rigid velocity-driven body).
        base_torque_nm: torque limit of the trunk's yaw velocity actuator [N m].
        ik_iters: damped-least-squares iterations per control step.
        trot_sway_vel_mps: range of the amplitude [m/s] of a trot's sway added to the reported
            base velocity (x, y) while the base command walks: the legged robot's measured
            velocity swings at the gait frequency, which this trunk's does not
            (``python -m planner.motion_gap``). (0, 0): none.
        trot_sway_ee_m: range of the amplitude [m] of the same sway on the EE target (the arm
            then moves the EE), per axis. (0, 0): none.
        trot_period_s: the sway's period [s] (default: the legged robot's gait cycle,
            ``controllers.gait.GaitConfig.period_s``). The trunk counts as trotting while its
            base command is over the gait's ``start_speed``.
    """

    physics_dt_s: float = 0.005
    control_dt_s: float = 0.02
    lag_s: tuple[float, float] = (0.02, 0.08)
    ee_noise_m: float = 0.003
    ee_offset_m: float = 0.01
    base_height_m: tuple[float, float] = (0.30, 0.34)
    base_vel_limit: tuple[float, float, float] = (0.6, 0.3, 0.8)
    base_vel_min: tuple[float, float, float] = (-0.3, -0.3, -0.8)
    base_acc_limit: tuple[float, float, float] = (3.0, 3.0, 6.0)
    base_force_n: float = 60.0
    base_torque_nm: float = 20.0
    ik_iters: int = 2
    trot_sway_vel_mps: tuple[float, float] = (0.0, 0.0)
    trot_sway_ee_m: tuple[float, float] = (0.0, 0.0)
    trot_period_s: float = GaitConfig.period_s

    def __post_init__(self) -> None:
        for name in ("trot_sway_vel_mps", "trot_sway_ee_m"):
            lo, hi = getattr(self, name)
            if not 0.0 <= lo <= hi:
                raise ConfigError(f"{name} must be a range 0 <= low <= high, got {(lo, hi)}")
        if self.trot_period_s <= 0:
            raise ConfigError(f"trot_period_s must be > 0, got {self.trot_period_s}")
        n = self.control_dt_s / self.physics_dt_s
        if abs(n - round(n)) > 1e-9 or round(n) < 1:
            raise ConfigError(
                f"control_dt_s {self.control_dt_s} must be a whole multiple of physics_dt_s {self.physics_dt_s}"
            )

    @property
    def substeps(self) -> int:
        return round(self.control_dt_s / self.physics_dt_s)


def blend_trunk_limits(config: IdealConfig, blend: float) -> IdealConfig:
    """``config`` with its trunk limits moved from :data:`LOOSE_TRUNK_LIMITS` (``blend`` 0) to
    its own (``blend`` 1), linearly; the other settings unchanged."""
    b = float(np.clip(blend, 0.0, 1.0))
    out: dict[str, Any] = {}
    for name, loose in LOOSE_TRUNK_LIMITS.items():
        tight = getattr(config, name)
        mixed = (1.0 - b) * np.asarray(loose, dtype=float) + b * np.asarray(tight, dtype=float)
        out[name] = tuple(float(x) for x in mixed) if isinstance(tight, tuple) else float(mixed)
    return dataclasses.replace(config, **out)


def ideal_robot_xml() -> str:
    """MJCF text of the idealised robot (trunk on x/y/yaw joints + real arm), no floor."""
    s = mujoco.MjSpec.from_file(str(mjcf_path()))
    for b in _LEG_BODIES:
        body = s.body(b)
        if body is not None:
            s.delete(body)
    for sensor in list(s.sensors):
        if sensor.name.endswith("_touch"):
            s.delete(sensor)
    for act in list(s.actuators):
        if act.name in spec.LEG_JOINT_NAMES:
            s.delete(act)
    s.delete(s.joint("root"))
    base = s.body(spec.BASE_FRAME)
    base.mass = _TRUNK_MASS_KG
    base.explicitinertial = True
    base.fullinertia = [0.1, 0.3, 0.3, 0.0, 0.0, 0.0]
    base.pos = [0.0, 0.0, 0.32]
    for name, kind, axis in (
        ("base_x", mujoco.mjtJoint.mjJNT_SLIDE, [1.0, 0.0, 0.0]),
        ("base_y", mujoco.mjtJoint.mjJNT_SLIDE, [0.0, 1.0, 0.0]),
        ("base_yaw", mujoco.mjtJoint.mjJNT_HINGE, [0.0, 0.0, 1.0]),
    ):
        j = base.add_joint()
        j.name, j.type, j.axis = name, kind, axis
    for name, kv, lim in (
        ("base_x", _BASE_KV_LIN, _BASE_FORCE_N),
        ("base_y", _BASE_KV_LIN, _BASE_FORCE_N),
        ("base_yaw", _BASE_KV_YAW, _BASE_TORQUE_NM),
    ):
        a = s.add_actuator()
        a.name, a.target, a.trntype = name, name, mujoco.mjtTrn.mjTRN_JOINT
        a.set_to_velocity(kv=kv)
        a.forcelimited, a.forcerange = True, [-lim, lim]
    for act in s.actuators:
        if act.name in _ARM_KP:
            lim = next(j.effort_limit for j in spec.JOINTS if j.name == act.name)
            act.set_to_position(kp=_ARM_KP[act.name], kv=_ARM_KV[act.name])
            act.ctrllimited = False
            act.forcelimited, act.forcerange = True, [-lim, lim]
        elif act.name == "left_finger":
            act.set_to_position(kp=_FINGER_KP, kv=20.0)
            act.ctrllimited = False
            act.forcelimited, act.forcerange = True, [-25.0, 25.0]
    for b in s.bodies:
        if b.name not in ("world", spec.BASE_FRAME):
            b.gravcomp = 1.0
    return s.to_xml()


_SCENE = """<mujoco model="openheart_ideal">
  <include file="{robot}"/>
  {object_include}
  <option timestep="{dt}" integrator="implicitfast" cone="pyramidal"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="2" conaffinity="3"/>
  </worldbody>
</mujoco>
"""


@lru_cache(maxsize=1)
def _robot_file() -> Path:
    xml = ideal_robot_xml()
    path = mjcf_path().parent / f"ideal_robot-{hashlib.sha1(xml.encode()).hexdigest()[:12]}.xml"
    if not path.is_file():
        tmp = path.with_suffix(".tmp")
        tmp.write_text(xml)
        tmp.replace(path)
    return path


def build_ideal_model(object_xml: Path | None, dt_s: float) -> mujoco.MjModel:
    """Compile the idealised robot with an optional object; a bad file raises ``ObjectFileError``."""
    xml = _SCENE.format(robot=_robot_file(), object_include=object_include(object_xml), dt=dt_s)
    return compile_scene(xml, f"the ideal world ({object_xml})")


class ArmIK:
    """Damped-least-squares IK of the EE pose on the arm alone (Pinocchio).

    The model is the full robot with the free flyer, legs and fingers locked at
    the standing pose and the base at the origin, so poses are in the base frame.
    Solves ``dq = J^T (J J^T + mu I)^-1 e`` with ``e`` the 6D pose error in the
    EE frame (position [m], rotation [rad], rotation weighted by ``w_rot``).
    """

    def __init__(self, damping: float = 1e-3, w_rot: float = 0.3, max_step_rad: float = 0.3) -> None:
        import pinocchio as pin

        from robots.loaders import arm_model

        self._pin = pin
        self.model = arm_model()
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(spec.EE_FRAME)
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()
        self.damping, self.w_rot, self.max_step = damping, w_rot, max_step_rad

    def fk(self, q_arm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p (3,), R (3, 3)) of the EE in the base frame for arm angles (6,)."""
        pin = self._pin
        pin.framesForwardKinematics(self.model, self.data, q_arm)
        m = self.data.oMf[self.frame]
        return m.translation.copy(), m.rotation.copy()

    def solve(self, q_arm: np.ndarray, p_target: np.ndarray, r_target: np.ndarray, iters: int = 2) -> np.ndarray:
        """Arm angles (6,) reaching toward the target pose, warm-started at ``q_arm``."""
        pin = self._pin
        q = np.array(q_arm, dtype=float)
        w = np.array([1.0, 1.0, 1.0, self.w_rot, self.w_rot, self.w_rot])
        for _ in range(iters):
            pin.framesForwardKinematics(self.model, self.data, q)
            cur = self.data.oMf[self.frame]
            err = pin.log6(cur.actInv(pin.SE3(r_target, p_target))).vector
            jac = pin.computeFrameJacobian(self.model, self.data, q, self.frame, pin.ReferenceFrame.LOCAL)
            jw = jac * w[:, None]
            dq = jw.T @ np.linalg.solve(jw @ jw.T + self.damping * np.eye(6), err * w)
            step = np.max(np.abs(dq))
            if step > self.max_step:
                dq *= self.max_step / step
            q = np.clip(q + dq, self.lower, self.upper)
        return q


@dataclass
class _EpisodeParams:
    lag_s: float = 0.04
    ee_offset_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    base_height_m: float = 0.32
    sway_vel_mps: float = 0.0
    sway_ee_m: float = 0.0
    #: Phases [rad] of the sway: velocity x, y, then EE x, y, z.
    sway_phase: np.ndarray = field(default_factory=lambda: np.zeros(5))


class IdealTracker:
    """The idealised robot + one object in MuJoCo, driven by planner commands.

    Args:
        object_xml: the object's MJCF (``None``: the robot alone).
        config: tracker settings.
        ik: an arm IK to share between trackers (one is made if ``None``).
    """

    name = "ideal"

    def __init__(self, object_xml: Path | None, config: IdealConfig | None = None, ik: ArmIK | None = None) -> None:
        self.config = config or IdealConfig()
        self.model = build_ideal_model(object_xml, self.config.physics_dt_s)
        self.data = mujoco.MjData(self.model)
        self.ik = ik or ArmIK()
        m = self.model

        def jid(n: str) -> int:
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)

        def aid(n: str) -> int:
            return mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n)

        self._base_qpos = np.array([m.jnt_qposadr[jid(n)] for n in ("base_x", "base_y", "base_yaw")])
        self._base_dof = np.array([m.jnt_dofadr[jid(n)] for n in ("base_x", "base_y", "base_yaw")])
        self._arm_qpos = np.array([m.jnt_qposadr[jid(n)] for n in spec.ARM_JOINT_NAMES])
        self._arm_dof = np.array([m.jnt_dofadr[jid(n)] for n in spec.ARM_JOINT_NAMES])
        self._finger_qpos = np.array([m.jnt_qposadr[jid(n)] for n in spec.GRIPPER_JOINT_NAMES])
        self._finger_dof = np.array([m.jnt_dofadr[jid(n)] for n in spec.GRIPPER_JOINT_NAMES])
        self._base_act = np.array([aid(n) for n in ("base_x", "base_y", "base_yaw")])
        self._arm_act = np.array([aid(n) for n in spec.ARM_JOINT_NAMES])
        self._finger_act = aid("left_finger")
        self.base_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, spec.BASE_FRAME)
        self.ee_site = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, spec.EE_FRAME)
        self._legs_q = np.array([spec.standing_pose().joints_rad[n] for n in spec.LEG_JOINT_NAMES])
        q0 = spec.standing_pose().joints_rad
        self._arm_home = np.array([q0[n] for n in spec.ARM_JOINT_NAMES])
        self._params = _EpisodeParams()
        self._filtered = Command.default().as_vector()
        self._base_cmd = np.zeros(3)
        self._trot_phi = 0.0
        self._vel_sway = np.zeros(2)
        self.set_config(self.config)
        self._arm_target = self._arm_home.copy()
        self._rng = np.random.default_rng(0)

    @property
    def control_dt_s(self) -> float:
        return self.config.control_dt_s

    def set_config(self, config: IdealConfig) -> None:
        """Use ``config`` from the next step on (the trunk limits of a curriculum); the
        timing must not change."""
        if (config.physics_dt_s, config.control_dt_s) != (self.config.physics_dt_s, self.config.control_dt_s):
            raise ConfigError("set_config cannot change physics_dt_s or control_dt_s")
        self.config = config
        m = self.model
        m.actuator_forcerange[self._base_act[:2]] = [-config.base_force_n, config.base_force_n]
        m.actuator_forcerange[self._base_act[2]] = [-config.base_torque_nm, config.base_torque_nm]

    @property
    def arm_target(self) -> np.ndarray:
        """(6,) arm joint position targets [rad] of the last step."""
        return self._arm_target.copy()

    def reset(self, base_xy: np.ndarray, yaw_rad: float, rng: np.random.Generator) -> None:
        """Place the robot (arm at its home pose, gripper open) and sample the episode's knobs."""
        c = self.config
        self._rng = rng
        self._params = _EpisodeParams(
            lag_s=float(rng.uniform(*c.lag_s)),
            ee_offset_m=rng.uniform(-c.ee_offset_m, c.ee_offset_m, 3),
            base_height_m=float(rng.uniform(*c.base_height_m)),
            **self._sway_params(rng),
        )
        mujoco.mj_resetData(self.model, self.data)
        self.model.body_pos[self.base_body][2] = self._params.base_height_m
        self.data.qpos[self._base_qpos] = [base_xy[0], base_xy[1], yaw_rad]
        self.data.qpos[self._arm_qpos] = self._arm_home
        self.data.qpos[self._finger_qpos] = [_FINGER_OPEN_M, -_FINGER_OPEN_M]
        self.data.ctrl[self._arm_act] = self._arm_home
        self.data.ctrl[self._finger_act] = _FINGER_OPEN_M
        self._arm_target = self._arm_home.copy()
        self._base_cmd = np.zeros(3)
        self._trot_phi, self._vel_sway = 0.0, np.zeros(2)
        p, r = self.ik.fk(self._arm_home)
        self._filtered = np.concatenate([p, Rotation.from_matrix(r).as_quat(), np.zeros(3), [0.0]])
        mujoco.mj_forward(self.model, self.data)

    def _sway_params(self, rng: np.random.Generator) -> dict[str, Any]:
        """The episode's trot sway draws; none (and no draw, so the other knobs' draws stay as
        they were) when the sway is off."""
        c = self.config
        if max(c.trot_sway_vel_mps + c.trot_sway_ee_m) <= 0.0:
            return {}
        return {
            "sway_vel_mps": float(rng.uniform(*c.trot_sway_vel_mps)),
            "sway_ee_m": float(rng.uniform(*c.trot_sway_ee_m)),
            "sway_phase": rng.uniform(0.0, 2 * np.pi, 5),
        }

    def _sway(self, base_cmd: np.ndarray) -> np.ndarray:
        """Advance the trot clock while ``base_cmd`` (vx, vy, yaw rate) walks; the sway's unit
        signal (5,) now (zeros while standing)."""
        c = self.config
        if not _GAIT.trots(base_cmd):
            return np.zeros(5)
        self._trot_phi = (self._trot_phi + c.control_dt_s / c.trot_period_s) % 1.0
        return np.sin(2 * np.pi * self._trot_phi + self._params.sway_phase)

    def step(self, command: Command) -> None:
        """Track ``command`` for one control period."""
        c, prm = self.config, self._params
        target = command.as_vector()
        a = min(1.0, c.control_dt_s / max(prm.lag_s, 1e-6))
        f = self._filtered
        f[:3] += a * (target[:3] - f[:3])
        f[7:10] += a * (target[7:10] - f[7:10])
        f[10] = target[10]
        # Orientation: slerp-like blend on the quaternion, then normalise.
        qt = target[3:7] if np.dot(target[3:7], f[3:7]) >= 0 else -target[3:7]
        f[3:7] += a * (qt - f[3:7])
        f[3:7] /= np.linalg.norm(f[3:7])
        p_t = f[:3] + prm.ee_offset_m + self._rng.normal(0.0, c.ee_noise_m, 3)
        if prm.sway_vel_mps > 0.0 or prm.sway_ee_m > 0.0:  # off by default: nothing on the step
            sway = self._sway(self._base_cmd)
            self._vel_sway = prm.sway_vel_mps * sway[:2]
            p_t = p_t + prm.sway_ee_m * sway[2:]
        r_t = quat_to_matrix(f[3:7])
        q_arm = self.data.qpos[self._arm_qpos]
        self._arm_target = self.ik.solve(self._arm_target * 0.5 + q_arm * 0.5, p_t, r_t, c.ik_iters)
        self.data.ctrl[self._arm_act] = self._arm_target
        self.data.ctrl[self._finger_act] = _FINGER_CLOSED_M if f[10] > 0.5 else _FINGER_OPEN_M
        v = np.clip(f[7:10], np.array(c.base_vel_min), np.array(c.base_vel_limit))
        dv = np.array(c.base_acc_limit) * c.control_dt_s
        v = self._base_cmd + np.clip(v - self._base_cmd, -dv, dv)
        self._base_cmd = v
        yaw = float(self.data.qpos[self._base_qpos[2]])
        cy, sy = np.cos(yaw), np.sin(yaw)
        self.data.ctrl[self._base_act] = [cy * v[0] - sy * v[1], sy * v[0] + cy * v[1], v[2]]
        mujoco.mj_step(self.model, self.data, nstep=c.substeps)

    # -- what the planner receives --------------------------------------------------
    def base_pose(self) -> tuple[np.ndarray, float]:
        """(position (3,) [m], yaw [rad]) of the trunk in the world."""
        return self.data.xpos[self.base_body].copy(), float(self.data.qpos[self._base_qpos[2]])

    def robot_state(self, seq: int = 0) -> RobotState:
        """The state in the contract's convention (legs reported at the standing pose)."""
        pos, yaw = self.base_pose()
        quat = np.array([0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
        q = np.concatenate([pos, quat, self._legs_q, self.data.qpos[self._arm_qpos], self.data.qpos[self._finger_qpos]])
        vb = self.data.qvel[self._base_dof]
        cy, sy = np.cos(yaw), np.sin(yaw)
        v_body = np.array([cy * vb[0] + sy * vb[1], -sy * vb[0] + cy * vb[1], 0.0])
        v_body[:2] += self._vel_sway
        v = np.concatenate(
            [v_body, [0.0, 0.0, vb[2]], np.zeros(12), self.data.qvel[self._arm_dof], self.data.qvel[self._finger_dof]]
        )
        return RobotState(
            stamp_s=float(self.data.time),
            q=q,
            v=v,
            imu_quat_xyzw=quat,
            gyro=np.array([0.0, 0.0, vb[2]]),
            acc=np.array([0.0, 0.0, 9.81]),
            seq=seq,
        )
