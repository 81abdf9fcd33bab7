"""The MuJoCo world: the robot (and optionally one articulated object) on a floor.

``World`` owns an ``MjModel``/``MjData`` pair and converts between MuJoCo's and
Pinocchio's conventions, indexing every joint by name through
:mod:`robots.spec`:

* free joint qpos: MuJoCo ``[x y z | qw qx qy qz]``, Pinocchio ``[x y z | qx qy qz qw]``;
* free joint qvel: MuJoCo ``[v_world | omega_body]``, Pinocchio ``[v_body | omega_body]``.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from openheart.contracts import JointCommand, RobotState
from openheart.errors import ConfigError, ObjectFileError
from robots import spec
from robots.description import mjcf_path

#: Physics step [s]; the controller runs at 1 / (PHYSICS_DT_S * decimation).
PHYSICS_DT_S = 0.002

_SCENE = """<mujoco model="openheart_world">
  <include file="{robot}"/>
  {object_include}
  <option timestep="{dt}" integrator="implicitfast" cone="pyramidal"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.35 0.35 0.35" specular="0 0 0"/>
    <quality shadowsize="4096"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.45 0.6 0.8" rgb2="0.05 0.05 0.1" width="512" height="512"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.8" rgb2="0.72 0.72 0.7" width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor" contype="2" conaffinity="3" friction="0.9 0.005 0.0001"/>
    <camera name="side" pos="0.9 -1.6 0.75" xyaxes="0.87 0.49 0 -0.18 0.33 0.93" mode="trackcom"/>
  </worldbody>
</mujoco>
"""


def object_include(object_xml: Path | None) -> str:
    """The ``<include>`` line for an object file ('' without one); a missing file is an error."""
    if object_xml is None:
        return ""
    if not Path(object_xml).is_file():
        raise ObjectFileError(f"object model not found: {object_xml}")
    return f'<include file="{Path(object_xml).resolve()}"/>'


def scene_xml(object_xml: Path | None = None, dt_s: float = PHYSICS_DT_S) -> str:
    """MJCF text of the world; ``object_xml`` is an articulated object's file."""
    return _SCENE.format(robot=mjcf_path(), object_include=object_include(object_xml), dt=dt_s)


def compile_scene(xml: str, what: str) -> mujoco.MjModel:
    """Compile scene text written beside the robot cache (so includes resolve from one place).

    Args:
        xml: the scene's MJCF text.
        what: how to name the scene in an error (e.g. "the world (cabinet.xml)").
    """
    with tempfile.NamedTemporaryFile("w", suffix=".xml", dir=mjcf_path().parent, delete=False) as f:
        f.write(xml)
        scene_path = Path(f.name)
    try:
        return mujoco.MjModel.from_xml_path(str(scene_path))
    except ValueError as e:
        raise ObjectFileError(f"MuJoCo could not compile {what}: {e}") from e
    finally:
        scene_path.unlink(missing_ok=True)


def build_model(object_xml: Path | None = None, dt_s: float = PHYSICS_DT_S) -> mujoco.MjModel:
    """Compile the world; a bad object file raises ``ObjectFileError`` naming it."""
    where = f" ({object_xml})" if object_xml is not None else ""
    return compile_scene(scene_xml(object_xml, dt_s), f"the world{where}")


@dataclass(frozen=True)
class RobotIndex:
    """Addresses of the robot's joints in a compiled ``MjModel``, by name."""

    free_qpos: int
    free_dof: int
    joint_qpos: np.ndarray  # (n_joints,) qpos address per spec.JOINT_NAMES
    joint_dof: np.ndarray  # (n_joints,) dof address per spec.JOINT_NAMES
    actuator: np.ndarray  # (n_actuated,) actuator id per spec.ACTUATOR_NAMES
    base_body: int
    ee_site: int
    imu_site: int
    foot_sites: np.ndarray  # (4,)
    foot_geoms: np.ndarray  # (4,)
    robot_bodies: np.ndarray  # ids of every robot body

    @classmethod
    def of(cls, model: mujoco.MjModel) -> RobotIndex:
        def jid(name: str) -> int:
            i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            if i < 0:
                raise ConfigError(f"joint {name!r} missing from the MuJoCo model")
            return i

        root = jid("root")
        joints = [jid(n) for n in spec.JOINT_NAMES]
        acts = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in spec.ACTUATOR_NAMES]
        base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, spec.BASE_FRAME)
        # The robot's bodies are the base's subtree.
        robot_bodies = [b for b in range(model.nbody) if is_descendant(model, b, base)]
        return cls(
            free_qpos=int(model.jnt_qposadr[root]),
            free_dof=int(model.jnt_dofadr[root]),
            joint_qpos=np.array([model.jnt_qposadr[j] for j in joints]),
            joint_dof=np.array([model.jnt_dofadr[j] for j in joints]),
            actuator=np.array(acts),
            base_body=base,
            ee_site=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, spec.EE_FRAME),
            imu_site=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, spec.IMU_FRAME),
            foot_sites=np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f) for f in spec.FOOT_FRAMES]),
            foot_geoms=np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f) for f in spec.FOOT_FRAMES]),
            robot_bodies=np.array(robot_bodies),
        )


def is_descendant(model: mujoco.MjModel, body: int, ancestor: int) -> bool:
    """Whether ``body`` is ``ancestor`` or one of its descendants (every body descends from the world, 0)."""
    while body > 0:
        if body == ancestor:
            return True
        body = int(model.body_parentid[body])
    return ancestor == 0


class FloorWrench:
    """The wrench a set of contacts exerts on the robot: force [N] and moment [N m] about the
    floor point below the trunk, both in the trunk's yaw frame.

    ``start`` at the trunk's pose, ``add`` each contact with the side the robot is on, then
    ``result``. Used by the training tracker's push limit and by the evaluation's push record,
    so both measure the same quantity."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self._model = model
        self._f6 = np.zeros(6)
        self._origin = np.zeros(3)
        self._yaw = 0.0
        self.force, self.moment = np.zeros(3), np.zeros(3)

    def start(self, base_pos: np.ndarray, yaw: float) -> None:
        self._origin = np.array([base_pos[0], base_pos[1], 0.0])
        self._yaw = float(yaw)
        self.force, self.moment = np.zeros(3), np.zeros(3)

    def add(self, data: mujoco.MjData, i: int, robot_is_geom1: bool) -> None:
        """Add contact ``i``; the robot's side is its geom1 (else its geom2)."""
        c = data.contact[i]
        mujoco.mj_contactForce(self._model, data, i, self._f6)
        # MuJoCo's contact force acts on geom2 (the normal points from geom1 to geom2).
        f = c.frame.reshape(3, 3).T @ self._f6[:3]
        if robot_is_geom1:
            f = -f
        self.force += f
        self.moment += np.cross(c.pos - self._origin, f)

    def result(self) -> tuple[np.ndarray, np.ndarray]:
        cy, sy = np.cos(self._yaw), np.sin(self._yaw)
        rot_t = np.array([[cy, sy, 0.0], [-sy, cy, 0.0], [0.0, 0.0, 1.0]])
        return rot_t @ self.force, rot_t @ self.moment


def quat_wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    return np.array([q[1], q[2], q[3], q[0]])


def quat_xyzw_to_wxyz(q: np.ndarray) -> np.ndarray:
    return np.array([q[3], q[0], q[1], q[2]])


class World:
    """A compiled world with name-indexed access to the robot.

    Args:
        object_xml: optional articulated object file to include.
        dt_s: physics step [s].
    """

    def __init__(self, object_xml: Path | None = None, dt_s: float = PHYSICS_DT_S) -> None:
        self.model = build_model(object_xml, dt_s)
        self.data = mujoco.MjData(self.model)
        self.idx = RobotIndex.of(self.model)
        self.effort_limit = np.array([j.effort_limit for j in spec.ACTUATED_JOINTS])
        self._s_quat = self._sensor_slice("imu_quat")
        self._s_gyro = self._sensor_slice("imu_gyro")
        self._s_acc = self._sensor_slice("imu_acc")

    @property
    def dt_s(self) -> float:
        return float(self.model.opt.timestep)

    @property
    def time_s(self) -> float:
        return float(self.data.time)

    # -- configuration in Pinocchio's convention ---------------------------------
    def set_q_pinocchio(self, q: np.ndarray, v: np.ndarray | None = None) -> None:
        """Set the robot's configuration (Pinocchio q, shape (27,)) and velocity."""
        a = self.idx.free_qpos
        self.data.qpos[a : a + 3] = q[:3]
        self.data.qpos[a + 3 : a + 7] = quat_xyzw_to_wxyz(q[3:7])
        self.data.qpos[self.idx.joint_qpos] = q[7:]
        d = self.idx.free_dof
        if v is None:
            self.data.qvel[d : d + 6] = 0.0
            self.data.qvel[self.idx.joint_dof] = 0.0
        else:
            rot = self.base_rotation(q)
            self.data.qvel[d : d + 3] = rot @ v[:3]
            self.data.qvel[d + 3 : d + 6] = v[3:6]
            self.data.qvel[self.idx.joint_dof] = v[6:]
        mujoco.mj_forward(self.model, self.data)

    @staticmethod
    def base_rotation(q_or_quat: np.ndarray) -> np.ndarray:
        """Base rotation matrix from a Pinocchio q (27,) or an xyzw quaternion (4,)."""
        quat = q_or_quat[3:7] if len(q_or_quat) > 4 else q_or_quat
        x, y, z, w = (float(c) for c in quat)
        return np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )

    def q_pinocchio(self) -> np.ndarray:
        """Robot configuration in Pinocchio's convention, shape (27,)."""
        a = self.idx.free_qpos
        q = np.empty(7 + len(spec.JOINT_NAMES))
        q[:3] = self.data.qpos[a : a + 3]
        q[3:7] = quat_wxyz_to_xyzw(self.data.qpos[a + 3 : a + 7])
        q[7:] = self.data.qpos[self.idx.joint_qpos]
        return q

    def v_pinocchio(self) -> np.ndarray:
        """Robot velocity in Pinocchio's convention (body-frame base twist), shape (26,)."""
        d = self.idx.free_dof
        v = np.empty(6 + len(spec.JOINT_NAMES))
        a = self.idx.free_qpos
        rot = self.base_rotation(quat_wxyz_to_xyzw(self.data.qpos[a + 3 : a + 7]))
        v[:3] = rot.T @ self.data.qvel[d : d + 3]
        v[3:6] = self.data.qvel[d + 3 : d + 6]
        v[6:] = self.data.qvel[self.idx.joint_dof]
        return v

    def apply_torques(self, tau: np.ndarray) -> int:
        """Write motor torques (spec.ACTUATOR_NAMES order) after clipping to the limits.

        Returns:
            how many entries exceeded their limit before clipping.
        """
        over = int(np.count_nonzero(np.abs(tau) > self.effort_limit + 1e-9))
        self.data.ctrl[self.idx.actuator] = np.clip(tau, -self.effort_limit, self.effort_limit)
        return over

    def step(self, n: int = 1) -> None:
        mujoco.mj_step(self.model, self.data, nstep=n)

    def base_height_m(self) -> float:
        return float(self.data.xpos[self.idx.base_body][2])

    def foot_contacts(self) -> np.ndarray:
        """Boolean (4,) in spec.FOOT_FRAMES order: foot sphere touching anything."""
        con = self.data.contact.geom  # (ncon, 2)
        if len(con) == 0:
            return np.zeros(4, dtype=bool)
        return (self.idx.foot_geoms[:, None, None] == con[None, :, :]).any(axis=(1, 2))

    # -- contracts ------------------------------------------------------------------
    def robot_state(self, seq: int = 0) -> RobotState:
        """The robot's state as a low level receives it (ground-truth base pose)."""
        sd = self.data.sensordata
        return RobotState(
            stamp_s=self.time_s,
            q=self.q_pinocchio(),
            v=self.v_pinocchio(),
            tau=self.data.actuator_force[self.idx.actuator].copy(),
            imu_quat_xyzw=quat_wxyz_to_xyzw(sd[self._s_quat]),
            gyro=sd[self._s_gyro].copy(),
            acc=sd[self._s_acc].copy(),
            foot_contact=self.foot_contacts(),
            seq=seq,
        )

    def apply_joint_command(self, cmd: JointCommand) -> int:
        """Turn a JointCommand into motor torques (clipped); returns the limit-violation count."""
        q = self.data.qpos[self.idx.joint_qpos][ACTUATED_IN_JOINTS]
        qd = self.data.qvel[self.idx.joint_dof][ACTUATED_IN_JOINTS]
        return self.apply_torques(cmd.torques(q, qd))

    def _sensor_slice(self, name: str) -> slice:
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SENSOR, name)
        if sid < 0:
            raise ConfigError(f"sensor {name!r} missing from the MuJoCo model")
        adr, dim = int(self.model.sensor_adr[sid]), int(self.model.sensor_dim[sid])
        return slice(adr, adr + dim)


#: Position of each actuated joint within spec.JOINT_NAMES.
ACTUATED_IN_JOINTS = np.array([spec.JOINT_NAMES.index(n) for n in spec.ACTUATOR_NAMES])
