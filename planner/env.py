"""Training environment: one articulated object + the idealised tracker, rewards and resets.

Episode start (the paper): the robot uniformly in a 2 m box centred 2 m in front
of the object, heading in [-pi/4, pi/4], facing the object; 15 s episodes. A
curriculum factor ``start_scale`` in (0, 1] shrinks the start box toward a
near pose (0.75 m in front) early in training; at 1 the paper's distribution is
used (evaluation always uses 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import mujoco
import numpy as np

from controllers.ideal import ArmIK, IdealConfig, IdealTracker, blend_trunk_limits
from openheart.contracts import ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.world import FloorWrench
from planner.articulated import (
    REVOLUTE,
    Articulated,
    GraspContacts,
    JointIndex,
    cuboid_axes,
    motion_of,
    subtree_geoms,
    xi_norm,
)
from planner.features import FeatureBuilder
from planner.observations import action_to_command, command_to_action, command_vector
from planner.rewards import RewardInputs, compute_rewards, reward_table
from planner.safe import SafeConfig
from planner.teacher import FeedbackTeacher, privileged_view
from robots import spec

#: Opening above which the object counts as "opening" (ArtIEst proprioceptive loss on).
OPENING_MASK_XI = 0.03
SUCCESS_XI = 0.33
#: Bodies of the trunk in the idealised tracker (the base and the arm's mount on it).
_TRUNK_BODIES = ("base", "arm_base_link")
COLLISION_TERMINATION = ("none", "trunk", "any")


@dataclass(frozen=True)
class EnvConfig:
    """Attributes:
    episode_s: episode length [s].
    start_center_m: distance of the start box centre in front of the object [m].
    start_box_m: side of the square start box [m].
    heading_range_rad: start heading half-range [rad].
    near_start_m: start distance at curriculum scale 0 [m].
    collision_termination: which robot parts end the episode (a termination: no time-out
        bootstrap) when they touch the object: ``"trunk"`` (the base and the arm's base link:
        the legged robot falls when its trunk is driven into furniture), ``"any"`` (any part
        other than the gripper) or ``"none"`` (only Table III's -1 collision term).
    collision_grace_s: how long such a contact must last without a break before the
        episode ends [s] (a brush does not end it).
    push_limit: end the episode (a termination) when the object and the floor push the robot
        harder than the legged robot can take (:func:`push_excess`): the idealised trunk cannot
        tip, so without this limit shoves that topple the legged robot cost nothing in training.
    push_force_n: horizontal force limit [N]: the pull the standing legged robot holds at the EE
        under the whole-body QP (``openheart bench controller``: 40 N held); the objects need
        at most 12 N to open (``docs/objects.md``).
    push_cop_m: (x, y) limits [m] of the centre-of-pressure shift the environment's wrench
        forces under the trunk, 0.6 of the Go2's foot half-spans (0.19 m, 0.14 m) as a trot's
        margin (the 40 N pull at the EE's ~0.6 m height shifts it 0.12 m).
    push_filter_s: time constant of the first-order filter on the wrench [s] (an impact's
        impulse does not count, a shove does).
    push_grace_s: how long the filtered wrench must stay over the limit [s].
    safe: SAFE settings.
    ideal: idealised tracker settings.
    teacher_labels: with every observation, also give the state-feedback teacher's action for
        it (:class:`planner.teacher.FeedbackTeacher` with privileged facts, as DAgger's labels),
        for a PPO that keeps the teacher in its loss (kickstarting, ``PPOConfig.kickstart_coef``).
    teacher_grasp_weight: weight of the teacher's reach and close labels in that loss (the
        steps that need precision; DAgger's ``--grasp-weight``); the others weigh 1.
    """

    episode_s: float = 15.0
    start_center_m: float = 2.0
    start_box_m: float = 2.0
    heading_range_rad: float = np.pi / 4
    near_start_m: float = 0.75
    collision_termination: str = "trunk"
    collision_grace_s: float = 0.2
    push_limit: bool = False
    push_force_n: float = 40.0
    push_cop_m: tuple[float, float] = (0.12, 0.08)
    push_filter_s: float = 0.1
    push_grace_s: float = 0.1
    safe: SafeConfig = field(default_factory=SafeConfig)
    ideal: IdealConfig = field(default_factory=IdealConfig)
    teacher_labels: bool = False
    teacher_grasp_weight: float = 5.0

    def __post_init__(self) -> None:
        if self.collision_termination not in COLLISION_TERMINATION:
            raise ConfigError(
                f"collision_termination must be one of {COLLISION_TERMINATION}, got {self.collision_termination!r}"
            )
        if self.collision_grace_s < 0:
            raise ConfigError(f"collision_grace_s must be >= 0, got {self.collision_grace_s}")
        if self.push_force_n <= 0 or min(self.push_cop_m) <= 0:
            raise ConfigError(f"push limits must be > 0, got {self.push_force_n} N, {self.push_cop_m} m")
        if self.push_filter_s < 0 or self.push_grace_s < 0:
            raise ConfigError("push_filter_s and push_grace_s must be >= 0")
        if self.teacher_grasp_weight <= 0:
            raise ConfigError(f"teacher_grasp_weight must be > 0, got {self.teacher_grasp_weight}")

    @property
    def max_steps(self) -> int:
        return round(self.episode_s / self.ideal.control_dt_s)


@lru_cache(maxsize=1)
def robot_weight_n() -> float:
    """Weight of the legged robot with its arm [N]."""
    from robots.loaders import total_mass_kg

    return total_mass_kg() * 9.81


def push_excess(force: np.ndarray, moment: np.ndarray, cfg: EnvConfig, weight_n: float, scale: float = 1.0) -> float:
    """How far the environment's wrench on the robot is past the legged robot's limits (> 1: past).

    ``force`` [N] and ``moment`` [N m] act on the robot, in the trunk's yaw frame, the moment
    about the floor point below the trunk. The floor under the feet must carry ``N = W - F_z``
    and cancel the moment, so its centre of pressure shifts by ``(M_y / N, -M_x / N)`` from
    below the trunk. The result is the largest of the horizontal force and the two shifts, each
    over its limit times ``scale`` (a curriculum's loosening, >= 1); a wrench that lifts the
    robot (``N`` below a fifth of its weight) is past the limits.
    """
    normal = weight_n - float(force[2])
    if normal < 0.2 * weight_n:
        return float("inf")
    fx, fy = cfg.push_cop_m
    ratios = (
        float(np.hypot(force[0], force[1])) / cfg.push_force_n,
        abs(float(moment[1]) / normal) / fx,
        abs(float(moment[0]) / normal) / fy,
    )
    return max(ratios) / max(scale, 1e-9)


def sample_start(cfg: EnvConfig, rng: np.random.Generator, scale: float = 1.0) -> tuple[np.ndarray, float]:
    """(base xy (2,), yaw) of an episode start; the object's front is at x = 0 facing -x."""
    half = cfg.start_box_m / 2
    far = np.array([-cfg.start_center_m + rng.uniform(-half, half), rng.uniform(-half, half)])
    near = np.array([-cfg.near_start_m, 0.0])
    xy = near + scale * (far - near)
    yaw = float(rng.uniform(-cfg.heading_range_rad, cfg.heading_range_rad))
    return xy, yaw


@dataclass(frozen=True)
class Curriculum:
    """What the training curriculum sets on the environments each iteration.

    Attributes:
        shaping: lambda_t, the reward-shaping coefficient (the average success rate).
        start_scale: start-box scale (from each env's next episode).
        trunk_blend: loose-to-legged trunk-limit blend (from each env's next episode).
        push_scale: push-limit loosening (at once).
        direction_success: recent success per opening direction (None: no record).
        direction_focus: share of episodes drawn by :func:`direction_probabilities` (next resets).
    """

    shaping: float
    start_scale: float
    trunk_blend: float = 1.0
    push_scale: float = 1.0
    direction_success: dict[str, float] | None = None
    direction_focus: float = 0.0


def direction_probabilities(directions: list[str], success: dict[str, float], focus: float) -> dict[str, float]:
    """Probability of drawing each opening direction: ``focus`` of the mass in proportion to the
    directions' failure rates ``1 - success[d]`` (a direction without a record counts as never
    opened), the rest in proportion to how many objects open that way (uniform object sampling).

    ``focus = 0`` is uniform object sampling. If every direction succeeds always, the
    failure-driven share falls back to uniform as well."""
    if not directions:
        raise ConfigError("no objects to sample")
    if not 0.0 <= focus <= 1.0:
        raise ConfigError(f"direction focus must be in [0, 1], got {focus}")
    kinds = sorted(set(directions))
    share = {d: directions.count(d) / len(directions) for d in kinds}
    fail = {d: 1.0 - float(np.clip(success.get(d, 0.0), 0.0, 1.0)) for d in kinds}
    total = sum(fail.values())
    driven = {d: fail[d] / total for d in kinds} if total > 0 else share
    return {d: (1.0 - focus) * share[d] + focus * driven[d] for d in kinds}


class ObjectSim:
    """An idealised tracker loaded with one object, plus its name-indexed geom sets."""

    def __init__(self, obj: Articulated, cfg: EnvConfig, ik: ArmIK) -> None:
        self.obj = obj
        self.tracker = IdealTracker(obj.xml_path, cfg.ideal, ik=ik)
        m = self.tracker.model
        self.joint = JointIndex.of(m, obj)
        self.grasp = GraspContacts(m, obj, self.joint)
        robot = subtree_geoms(m, self.tracker.base_body)
        self.robot_geom = robot
        self._wrench = FloorWrench(m)
        self.nongripper_geom = robot & ~self.grasp.gripper
        trunk_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n) for n in _TRUNK_BODIES]
        self.trunk_geom = np.isin(m.geom_bodyid, trunk_ids)
        floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        self.object_geom = ~robot & (np.arange(m.ngeom) != floor)
        self.object_collision = False
        self.trunk_collision = False
        self.handle_long_axis0 = cuboid_axes(obj.handle_corners_world)[0][:, 0]

    def contacts(self) -> tuple[bool, bool, bool, bool]:
        """(left finger on the handle, right finger on the handle, gripper on the moving part,
        non-gripper collision); see :class:`planner.articulated.GraspContacts`.

        Also sets :attr:`object_collision` (a non-gripper robot part touches the object) and
        :attr:`trunk_collision` (the trunk touches the object).
        """
        d = self.tracker.data
        pairs = [(int(d.contact[i].geom1), int(d.contact[i].geom2)) for i in range(d.ncon)]
        left, right, grip = self.grasp.classify(pairs)
        coll = obj_coll = trunk_coll = False
        for g1, g2 in pairs:
            for a, b in ((g1, g2), (g2, g1)):
                if self.nongripper_geom[a] and not self.robot_geom[b]:
                    coll = True
                    obj_coll |= bool(self.object_geom[b])
                    trunk_coll |= bool(self.trunk_geom[a] and self.object_geom[b])
        self.object_collision = obj_coll
        self.trunk_collision = trunk_coll
        return left, right, grip, coll

    def environment_wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """(force (3,) [N], moment (3,) [N m]) that the object and the floor exert on the robot,
        in the trunk's yaw frame, the moment about the floor point below the trunk."""
        d = self.tracker.data
        pos, yaw = self.tracker.base_pose()
        self._wrench.start(pos, yaw)
        for i in range(d.ncon):
            c = d.contact[i]
            r1, r2 = bool(self.robot_geom[c.geom1]), bool(self.robot_geom[c.geom2])
            if r1 != r2:
                self._wrench.add(d, i, robot_is_geom1=r1)
        return self._wrench.result()


@dataclass
class EpisodeStats:
    reward_terms: dict[str, float] = field(default_factory=dict)
    max_xi: float = 0.0
    steps: int = 0


class OpeningEnv:
    """One environment: cycles over ``objects``, steps the tracker, returns (obs, reward, done, info)."""

    def __init__(self, objects: list[Articulated], cfg: EnvConfig, seed: int, ik: ArmIK | None = None) -> None:
        self.cfg = cfg
        self.objects = objects
        self.rng = np.random.default_rng(seed)
        self.ik = ik or ArmIK()
        self._sims: dict[str, ObjectSim] = {}
        self.features = FeatureBuilder(cfg.safe)
        self.table = reward_table()
        self.shaping = 0.0
        self.start_scale = 1.0
        self.trunk_blend = 1.0
        self.push_scale = 1.0
        self.sim: ObjectSim
        self.step_count = 0
        self.contact_steps = 0
        self.push_steps = 0
        self._wrench = np.zeros(6)
        self.stats = EpisodeStats()
        self._cmds = [np.zeros(10), np.zeros(10)]
        self._state: RobotState
        #: Opening-direction probabilities for the next resets (None: uniform over the objects).
        self.direction_p: dict[str, float] | None = None
        #: With ``cfg.teacher_labels``: the teacher, its action (10,) for the latest observation
        #: and that action's weight (:attr:`EnvConfig.teacher_grasp_weight` while reaching or
        #: closing, else 1).
        self.teacher = FeedbackTeacher() if cfg.teacher_labels else None
        self._perception: ObjectPerception | None = None  # what the teacher was reset with
        self.label = np.zeros(10, np.float32)
        self.label_weight = 1.0
        self._sent_close = False
        #: The report (``info['episode']``) of the last episode that ended.
        self.last_episode: dict[str, object] | None = None

    def _sim_for(self, obj: Articulated) -> ObjectSim:
        if obj.name not in self._sims:
            self._sims[obj.name] = ObjectSim(obj, self.cfg, self.ik)
        return self._sims[obj.name]

    def set_direction_focus(self, success: dict[str, float] | None, focus: float) -> None:
        """Draw the next episodes' objects by :func:`direction_probabilities` (``focus = 0`` or no
        record: uniformly)."""
        if success is None or focus <= 0.0:
            self.direction_p = None
            return
        self.direction_p = direction_probabilities([o.opening_direction for o in self.objects], success, focus)

    def _draw_object(self) -> int:
        if self.direction_p is None:
            return int(self.rng.integers(len(self.objects)))
        kinds = list(self.direction_p)
        d = kinds[int(self.rng.choice(len(kinds), p=np.array([self.direction_p[k] for k in kinds])))]
        idx = [i for i, o in enumerate(self.objects) if o.opening_direction == d]
        return idx[int(self.rng.integers(len(idx)))]

    def reset(self, obj_index: int | None = None) -> np.ndarray:
        k = self._draw_object() if obj_index is None else obj_index
        self.sim = self._sim_for(self.objects[k])
        self.sim.tracker.set_config(blend_trunk_limits(self.cfg.ideal, self.trunk_blend))
        xy, yaw = sample_start(self.cfg, self.rng, self.start_scale)
        self.sim.tracker.reset(xy, yaw, self.rng)
        state = self.sim.tracker.robot_state()
        self.features.reset(state, self.sim.obj.handle_corners_world, self.sim.obj.panel_corners_world, self.rng)
        self.step_count = 0
        self.contact_steps = 0
        self.push_steps = 0
        self._wrench = np.zeros(6)
        self.stats = EpisodeStats(reward_terms={k: 0.0 for k in self.table})
        c0 = command_vector(np.zeros(10))
        self._cmds = [c0, c0]
        self._sent_close = False
        if self.teacher is not None:
            obj = self.sim.obj
            pos, _ = self.sim.tracker.base_pose()
            seen = ObjectPerception(obj.handle_corners_world, obj.panel_corners_world, pos, state.base_quat_xyzw)
            self.teacher.reset(state, seen, 0)
            self._perception = seen
        return self._observe_now(self.sim.contacts())

    def _observe_now(self, contacts: tuple[bool, bool, bool, bool]) -> np.ndarray:
        """Observation of the current state (with the privileged groups)."""
        s, obj, tr = self.sim, self.sim.obj, self.sim.tracker
        d = tr.data
        state = tr.robot_state()
        self._state = state
        pos, yaw = tr.base_pose()
        rot_m, t_m = motion_of(obj, d, s.joint)
        c, sn = np.cos(yaw), np.sin(yaw)
        rot = np.array([[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]])
        xi = xi_norm(obj, float(d.qpos[s.joint.qpos]))
        alpha_w = rot_m @ obj.alpha_world if obj.joint_type == REVOLUTE else obj.alpha_world
        alpha_b = rot.T @ alpha_w
        handle_b = rot.T @ (rot_m @ obj.handle_center_world + t_m - pos)
        ee_b = rot.T @ (d.site_xpos[tr.ee_site] - pos)
        left, right, grip, _ = contacts
        priv = {
            "alpha_gt": alpha_b,
            "opening_mask": np.array([1.0 if xi > OPENING_MASK_XI else 0.0]),
            "contact": np.array([1.0 if grip else 0.0]),
            "privileged": np.concatenate([alpha_b, handle_b - ee_b, [xi], [float(left and right)], [float(grip)]]),
        }
        obs = self.features.observe(state, pos, state.base_quat_xyzw, priv)[0]
        if self.teacher is not None:
            self._label_now(state)
        return obs

    def _label_now(self, state: RobotState) -> None:
        """The teacher's action for the current state (it reads the gripper command last sent)."""
        assert self.teacher is not None and self._perception is not None
        s = self.sim
        self.teacher.see_privileged(privileged_view(s.obj, s.tracker.data, s.joint, s.grasp))
        cmd = self.teacher.act(state, self._perception, prev_close=self._sent_close)
        self.label = command_to_action(cmd)[0].astype(np.float32)
        self.label_weight = self.cfg.teacher_grasp_weight if self.teacher.mode in ("reach", "close") else 1.0

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, object]]:
        """(obs, reward, done, time_out, info); ``info['episode']`` is set when an episode ends."""
        s, obj = self.sim, self.sim.obj
        tr = s.tracker
        state0 = self._state
        cmd = action_to_command(action, seq=self.step_count, stamp_s=float(tr.data.time))
        tr.step(cmd)
        self._sent_close = cmd.gripper_close
        self.features.record_action(action, state0)
        self.step_count += 1
        d = tr.data
        xi = xi_norm(obj, float(d.qpos[s.joint.qpos]))
        contacts = s.contacts()
        left, right, _, coll = contacts
        rot_m, t_m = motion_of(obj, d, s.joint)
        c_now = command_vector(action)
        inputs = RewardInputs(
            xi_norm=xi,
            p_ee=d.site_xpos[tr.ee_site].copy(),
            p_handle=rot_m @ obj.handle_center_world + t_m,
            ee_dorsal_axis=d.site_xmat[tr.ee_site].reshape(3, 3)[:, 2].copy(),
            handle_long_axis=rot_m @ s.handle_long_axis0,
            grasp=bool(left and right and cmd.gripper_close),
            command=c_now,
            prev_command=self._cmds[0],
            prev2_command=self._cmds[1],
            non_gripper_collision=coll,
            shaping=self.shaping,
        )
        reward, terms = compute_rewards(inputs, self.table, self.cfg.ideal.control_dt_s)
        self._cmds = [c_now, self._cmds[0]]
        st = self.stats
        for k, v in terms.items():
            st.reward_terms[k] += v
        st.max_xi = max(st.max_xi, xi)
        st.steps = self.step_count
        time_out = self.step_count >= self.cfg.max_steps
        collided, pushed = self._collision_ended(), self._push_ended()
        terminated = (collided or pushed) and not time_out
        info: dict[str, object] = {}
        if time_out or terminated:
            info["episode"] = {
                "success": float(st.max_xi >= SUCCESS_XI),
                "open_fraction": st.max_xi,
                "final_open_fraction": xi,
                "object": obj.name,
                "direction": obj.opening_direction,
                "terminated": float(terminated),
                "push_terminated": float(pushed and terminated),
                **{f"rew_{k}": v for k, v in st.reward_terms.items()},
            }
            self.last_episode = info["episode"]  # type: ignore[assignment]
            obs = self.reset()
        else:
            obs = self._observe_now(contacts)
        return obs, reward, time_out or terminated, time_out, info

    def _collision_ended(self) -> bool:
        """Count consecutive terminating contacts; True once they last ``collision_grace_s``."""
        mode = self.cfg.collision_termination
        hit = self.sim.trunk_collision if mode == "trunk" else self.sim.object_collision and mode == "any"
        self.contact_steps = self.contact_steps + 1 if hit else 0
        grace = max(1, round(self.cfg.collision_grace_s / self.cfg.ideal.control_dt_s))
        return self.contact_steps >= grace

    def _push_ended(self) -> bool:
        """Filter the environment's wrench on the robot; True once it has been past the legged
        robot's limits for ``push_grace_s`` (only with ``push_limit``)."""
        cfg = self.cfg
        if not cfg.push_limit:
            return False
        force, moment = self.sim.environment_wrench()
        dt = cfg.ideal.control_dt_s
        a = min(1.0, dt / cfg.push_filter_s) if cfg.push_filter_s > 0 else 1.0
        self._wrench += a * (np.concatenate([force, moment]) - self._wrench)
        over = push_excess(self._wrench[:3], self._wrench[3:], cfg, robot_weight_n(), self.push_scale) > 1.0
        self.push_steps = self.push_steps + 1 if over else 0
        return self.push_steps >= max(1, round(cfg.push_grace_s / dt))


class BatchEnv:
    """Several :class:`OpeningEnv` stepped in sequence (one worker process)."""

    def __init__(self, objects: list[Articulated], cfg: EnvConfig, num_envs: int, seed: int) -> None:
        ik = ArmIK()
        self.envs = [OpeningEnv(objects, cfg, seed * 1000 + i, ik) for i in range(num_envs)]
        self.layout = self.envs[0].features.layout

    def labels(self) -> tuple[np.ndarray, np.ndarray] | None:
        """The teacher's actions (num_envs, 10) for the latest observations and their weights
        (num_envs,), with ``EnvConfig.teacher_labels``; else None."""
        if self.envs[0].teacher is None:
            return None
        return np.stack([e.label for e in self.envs]), np.array([e.label_weight for e in self.envs], np.float32)

    def reset(self) -> np.ndarray:
        # Spread the episodes' phases so resets do not all happen on the same step.
        out = []
        for e in self.envs:
            out.append(e.reset())
        return np.stack(out)

    def set_curriculum(self, c: Curriculum) -> None:
        for e in self.envs:
            e.shaping, e.start_scale, e.trunk_blend, e.push_scale = (
                c.shaping,
                c.start_scale,
                c.trunk_blend,
                c.push_scale,
            )
            e.set_direction_focus(c.direction_success, c.direction_focus)

    def desync(self) -> None:
        """Start each env at a random point of its first episode (spread the resets)."""
        for e in self.envs:
            e.step_count = int(e.rng.integers(0, e.cfg.max_steps))

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[dict]]:
        obs, rew, done, tout = [], [], [], []
        eps: list[dict] = []
        for e, a in zip(self.envs, actions):
            o, r, d, t, info = e.step(a)
            obs.append(o)
            rew.append(r)
            done.append(d)
            tout.append(t)
            episode = info.get("episode")
            if isinstance(episode, dict):
                eps.append(episode)
        return np.stack(obs), np.array(rew, np.float32), np.array(done), np.array(tout), eps


__all__ = ["BatchEnv", "Curriculum", "EnvConfig", "OpeningEnv", "direction_probabilities", "sample_start", "spec"]
