"""The simulator's logic, transport-free: world, start pose, state, perception, physics, metrics.

The simulator service (:mod:`openheart.services.sim`) and the in-process runner
(:mod:`openheart.services.inprocess`) both drive a :class:`SimNode`.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import JointCommand, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.services.summary import SUCCESS_FRACTION, EpisodeSummary
from openheart.world import PHYSICS_DT_S, World, quat_wxyz_to_xyzw
from robots.loaders import standing_configuration

#: Trunk below this height counts as a fall [m] (the episode stops).
FALL_HEIGHT_M = 0.17
#: Default start: this far in front of the object's front plane (x = 0, facing -x) [m].
NEAR_START_M = 0.75
#: The paper's start distribution: a square box of this side centred this far in front [m],
#: heading uniform in +-PAPER_HEADING_RAD.
PAPER_BOX_M = 2.0
PAPER_CENTRE_M = 2.0
PAPER_HEADING_RAD = math.pi / 4
START_MODES = ("near", "paper")


@dataclass(frozen=True)
class StartPose:
    """Where the robot stands at episode start: base (x, y) [m] and yaw [rad] in the world."""

    x_m: float = 0.0
    y_m: float = 0.0
    yaw_rad: float = 0.0


def start_pose(mode: str, has_object: bool, seed: int) -> StartPose:
    """The episode's start pose.

    ``near``: facing the object, :data:`NEAR_START_M` in front of it (the origin in a robot-only
    world). ``paper``: the paper's distribution, drawn from ``seed``.
    """
    if mode not in START_MODES:
        raise ConfigError(f"unknown start mode {mode!r}; choose one of {', '.join(START_MODES)}")
    if not has_object:
        return StartPose()
    if mode == "near":
        return StartPose(-NEAR_START_M, 0.0, 0.0)
    rng = np.random.default_rng(seed)
    half = PAPER_BOX_M / 2
    return StartPose(
        -PAPER_CENTRE_M + float(rng.uniform(-half, half)),
        float(rng.uniform(-half, half)),
        float(rng.uniform(-PAPER_HEADING_RAD, PAPER_HEADING_RAD)),
    )


def _load_object(name: str) -> Any:
    try:
        from openheart.objects import load_object
    except ImportError as e:  # the object library is optional for a robot-only world
        raise ConfigError(f"articulated objects are unavailable ({e}); run without an object") from e
    return load_object(name)


class SimNode:
    """One MuJoCo world (robot + optional articulated object) stepped in physics steps.

    Args:
        obj: an object name or path (``openheart.objects.load_object``), an already loaded
            object, or None for a robot-only world.
        dt_s: physics step [s].
    """

    def __init__(self, obj: Any = None, dt_s: float = PHYSICS_DT_S, world: World | None = None) -> None:
        self.dt_s = world.dt_s if world is not None else dt_s
        self.obj: Any = None
        self.tracker: Any = None
        self._obj_key: str | None = None
        self.k = 0
        self._handle0 = np.zeros((8, 3))
        self._panel0 = np.zeros((8, 3))
        self.height_min_m = math.inf
        self.open_max = 0.0
        self.torque_clips = 0
        if world is None:
            self._build(obj)
        else:
            self.world = world
            self._adopt(obj)

    @classmethod
    def from_world(cls, world: World, obj: Any = None) -> SimNode:
        """Wrap an existing world (``obj``: the object it includes, if any)."""
        return cls(obj, world=world)

    # -- world ------------------------------------------------------------------------------------
    @property
    def object_name(self) -> str | None:
        return None if self.obj is None else str(self.obj.name)

    def load(self, obj: Any) -> None:
        """Put ``obj`` (name, path, loaded object, or None) in the world; rebuilds it if it changed."""
        if self._key(obj) != self._obj_key:
            self._build(obj)

    @staticmethod
    def _key(obj: Any) -> str | None:
        if obj is None:
            return None
        return obj if isinstance(obj, str) else str(getattr(obj, "name", obj))

    def _build(self, obj: Any) -> None:
        loaded = _load_object(obj) if isinstance(obj, str) else obj
        self.world = World(object_xml=None if loaded is None else loaded.xml_path, dt_s=self.dt_s)
        self._adopt(loaded, self._key(obj))

    def _adopt(self, obj: Any, key: str | None = None) -> None:
        loaded = _load_object(obj) if isinstance(obj, str) else obj
        self.obj = loaded
        self._obj_key = key if key is not None else self._key(obj)
        self.tracker = None
        if loaded is not None:
            from openheart.objects import ObjectTracker

            self.tracker = ObjectTracker(loaded, self.world.model)
        self._index_world()

    def _index_world(self) -> None:
        m, idx = self.world.model, self.world.idx
        sensor = {
            n: int(m.sensor_adr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, n)])
            for n in ("imu_quat", "imu_gyro", "imu_acc")
        }
        self._s_quat = slice(sensor["imu_quat"], sensor["imu_quat"] + 4)
        self._s_gyro = slice(sensor["imu_gyro"], sensor["imu_gyro"] + 3)
        self._s_acc = slice(sensor["imu_acc"], sensor["imu_acc"] + 3)
        self._foot_geoms = idx.foot_geoms.reshape(4, 1)

    def reset(self, start: StartPose | None = None) -> None:
        """Robot in its nominal stance at ``start``, object closed, step 0."""
        w = self.world
        mujoco.mj_resetData(w.model, w.data)
        start = start or StartPose()
        q = standing_configuration()
        q[0], q[1] = start.x_m, start.y_m
        q[3:7] = Rotation.from_euler("z", start.yaw_rad).as_quat()
        w.set_q_pinocchio(q)
        self.k = 0
        self.height_min_m = w.base_height_m()
        self.open_max = 0.0
        self.torque_clips = 0
        if self.tracker is not None:
            # The cuboids are captured once at episode start and reused (the paper's perception).
            self._handle0 = self.tracker.handle_corners_now(w.data)
            self._panel0 = self.tracker.panel_corners_now(w.data)
        else:
            self._handle0 = np.zeros((8, 3))
            self._panel0 = np.zeros((8, 3))

    # -- what the robot reports -------------------------------------------------------------------
    def state(self) -> RobotState:
        """The robot state now (seq = physics step); equal to ``World.robot_state`` but cheaper."""
        w = self.world
        d = w.data
        sd = d.sensordata
        contacts = (self._foot_geoms == d.contact.geom.reshape(1, -1)).any(axis=1)
        return RobotState(
            stamp_s=float(d.time),
            q=w.q_pinocchio(),
            v=w.v_pinocchio(),
            tau=d.actuator_force[w.idx.actuator],
            imu_quat_xyzw=quat_wxyz_to_xyzw(sd[self._s_quat]),
            gyro=sd[self._s_gyro].copy(),
            acc=sd[self._s_acc].copy(),
            foot_contact=contacts,
            seq=self.k,
        )

    def perception(self) -> ObjectPerception:
        """Cuboids captured at episode start (zeros without an object) plus odometry now."""
        d, a = self.world.data, self.world.idx.free_qpos
        return ObjectPerception(
            handle_corners_world=self._handle0.copy(),
            panel_corners_world=self._panel0.copy(),
            base_pos_world=d.qpos[a : a + 3].copy(),
            base_quat_xyzw=quat_wxyz_to_xyzw(d.qpos[a + 3 : a + 7]),
            stamp_s=float(d.time),
            seq=self.k,
        )

    # -- physics ----------------------------------------------------------------------------------
    def advance(self, cmd: JointCommand, n_steps: int) -> None:
        """Hold ``cmd`` for ``n_steps`` physics steps (its PD terms re-evaluated every step)."""
        w = self.world
        for _ in range(n_steps):
            self.torque_clips += w.apply_joint_command(cmd)
            w.step()
        self.k += n_steps
        self.height_min_m = min(self.height_min_m, w.base_height_m())
        if self.tracker is not None:
            self.open_max = max(self.open_max, self.open_fraction() or 0.0)

    @property
    def time_s(self) -> float:
        return self.world.time_s

    def fell(self) -> bool:
        return self.world.base_height_m() < FALL_HEIGHT_M

    def open_fraction(self) -> float | None:
        """The object's opening over its range now, in [0, 1] (None without an object)."""
        return None if self.tracker is None else float(self.tracker.xi_norm(self.world.data))

    def digest(self) -> str:
        """SHA-256 of the physics state: equal digests mean bit-identical trajectories."""
        d = self.world.data
        h = hashlib.sha256()
        for a in (d.qpos, d.qvel, d.act, np.array([d.time])):
            h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
        return h.hexdigest()


def episode_summary(
    sim: SimNode,
    *,
    seed: int,
    clock: str,
    wall_s: float,
    planner_steps: int,
    fell: bool,
    extra: dict[str, Any] | None = None,
    **counters: Any,
) -> EpisodeSummary:
    """The summary of the episode ``sim`` has just run (``counters``: the summary's counter fields)."""
    sim_s = sim.time_s
    frac = sim.open_fraction()
    return EpisodeSummary(
        object=sim.object_name,
        seed=seed,
        clock=clock,
        sim_s=sim_s,
        wall_s=wall_s,
        rtf=sim_s / wall_s if wall_s > 0 else 0.0,
        physics_steps=sim.k,
        planner_steps=planner_steps,
        fell=fell,
        base_height_min_m=float(sim.height_min_m),
        base_height_final_m=sim.world.base_height_m(),
        open_fraction_max=None if frac is None else float(sim.open_max),
        open_fraction_final=frac,
        success=None if frac is None else bool(sim.open_max >= SUCCESS_FRACTION),
        final_digest=sim.digest(),
        extra={"torque_clips": sim.torque_clips, **(extra or {})},
        **counters,
    )
