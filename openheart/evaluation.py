"""Episode evaluation of a planner on the full stack or on the idealised tracker.

Full stack (``low_level="qp"``): the legged robot in MuJoCo (:class:`openheart.world.World`
with the object), the low level from :func:`openheart.lowlevel.make_low_level` at its own
rate, the planner at 50 Hz through :class:`openheart.contracts.Planner`, perception = the
annotation's cuboids at episode start plus odometry refreshed at 10 Hz. ``low_level="ideal"``
swaps the legged robot and QP for ``controllers.ideal.IdealTracker``.

Success: the object opened to at least 33 % of its range within 15 s.
ArtIEst direction error [rad]: angle between the planner's ``alpha_mix`` and the GT alpha,
averaged over the steps before the gripper first touches the moving part ("before contact"),
the steps where it touches it ("during contact"), and every step ("entire episode").

Grasp: both fingers touch the moving part while the gripper is commanded closed (the training
environment's definition). Re-grasp: a grasp after the previous one was lost for at least
``REGRASP_GAP_S`` (the paper observes that the policy re-grasps after a slip). Each episode's
seed depends only on (split seed, object, episode), so ``workers > 1`` gives the same results as
one process, in less time.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import ObjectPerception, Planner, RobotState
from openheart.errors import ConfigError, ObjectFileError
from openheart.provenance import machine, versions
from openheart.world import FloorWrench
from robots import spec

if TYPE_CHECKING:
    from controllers.wbc import WbcConfig

SUCCESS_FRACTION = 0.33
#: A part open less than this fraction of its range counts as shut again (:class:`OpeningCounter`).
CLOSED_FRACTION = 0.05
EPISODE_S = 15.0
ODOM_PERIOD_S = 0.1
FALL_HEIGHT_M = 0.17
REGRASP_GAP_S = 0.2
FALL_CONTACT_WINDOW_S = 1.0
#: Trunk tilt [rad] taken as the onset of a fall (the push measured before it, see
#: :class:`_RobotContacts`).
FALL_ONSET_TILT_RAD = 0.3
_ARM_BODIES = (
    "arm_base_link",
    "shoulder_link",
    "upper_arm_link",
    "upper_forearm_link",
    "lower_forearm_link",
    "wrist_link",
)


@dataclass(frozen=True)
class EvalConfig:
    split: str = "test"
    episodes: int = 10
    objects: int | None = None
    #: only the objects whose name contains one of these (``--only knob``); every one must match some
    only: tuple[str, ...] = ()
    low_level: str = "qp"
    seed: int = 0
    episode_s: float = EPISODE_S
    #: ``low_level="ideal"`` only: 1 = the legged robot's trunk limits (``IdealConfig``), 0 = the
    #: loose ones of the first planner checkpoints (``controllers.ideal.LOOSE_TRUNK_LIMITS``).
    trunk_blend: float = 1.0
    #: ``low_level="ideal"`` only: ``FIELD=VALUE`` overrides of the tracker's ``IdealConfig``
    #: (``--tracker-set``, :func:`openheart.overrides.apply_overrides`).
    tracker_set: tuple[str, ...] = ()
    #: ``low_level="qp"`` only: ``FIELD=VALUE`` overrides of the whole-body QP's ``WbcConfig``
    #: (``--controller-set``).
    controller_set: tuple[str, ...] = ()


@dataclass
class EpisodeResult:
    object: str
    success: bool
    open_fraction: float
    err_before: list[float] = field(default_factory=list)
    err_during: list[float] = field(default_factory=list)
    err_entire: list[float] = field(default_factory=list)
    #: steps after the first contact on which the gripper touches nothing of the part
    err_after: list[float] = field(default_factory=list)
    #: ArtIEst's own errors where the planner's actor sees another alpha (an alpha tracker,
    #: :mod:`planner.alpha_track`), keyed before / during / after / entire as above; empty otherwise
    err_own: dict[str, list[float]] = field(default_factory=dict)
    fell: bool = False
    regrasps: int = 0
    #: the part's open fraction at the episode's end (success takes the largest over it: a part
    #: let go of may spring back shut)
    final_open_fraction: float = 0.0
    #: times the part opened to SUCCESS_FRACTION from shut (below CLOSED_FRACTION): 2 or more is
    #: a part opened, let go of, shut, and opened again
    openings: int = 0
    #: on a fall: "robot body>other geom" pairs in contact during the last FALL_CONTACT_WINDOW_S
    fall_contacts: list[str] = field(default_factory=list)
    #: the largest filtered :func:`planner.env.push_excess` of the object's and the floor's
    #: wrench on the robot (feet left out) over the episode, and over the second before the
    #: trunk first tilted past FALL_ONSET_TILT_RAD (falls only); QP / legged low levels only
    push_excess_max: float | None = None
    push_excess_before_fall: float | None = None
    episode: int = 0
    seed: int = 0
    wall_s: float = 0.0
    #: the object's opening direction: left / right / up / down (doors), out (catalogue drawers) or pull
    #: (procedural drawers)
    direction: str = ""
    #: steps whose command the planner's pull assist changed (:mod:`planner.pull_assist`);
    #: ``None``: the planner has none
    pull_assist_steps: int | None = None
    #: ... of them, steps whose "open" it held back (``PullAssistConfig.hold_steps``).
    pull_assist_held: int | None = None
    #: ... steps whose EE target it moved onto a knob's centre (``PullAssistConfig.knob_centre_m``).
    pull_assist_centred: int | None = None
    #: ... steps whose base command it turned back (``PullAssistConfig.back_x_m``).
    pull_assist_backed: int | None = None
    #: ... steps whose EE orientation it turned a quarter turn (``PullAssistConfig.roll_snap_m``).
    pull_assist_rolled: int | None = None
    #: ... steps whose EE orientation it turned with the part (``PullAssistConfig.wrist_follow``).
    pull_assist_wrist_followed: int | None = None
    #: ... steps whose EE target it kept from pulling out while the fingers closed
    #: (``PullAssistConfig.close_pin_steps``).
    pull_assist_pinned: int | None = None
    #: ... steps whose EE target it sent onto the grasp point of a handle the student stood still
    #: in front of, or whose close it kept (``PullAssistConfig.finish_still_steps``) ...
    pull_assist_finished: int | None = None
    #: ... and the closes it sent there (``PullAssistConfig.finish_close_m``).
    pull_assist_finish_closes: int | None = None

    def record(self) -> dict[str, Any]:
        """The per-episode line of the JSON report."""
        extra = (
            {}
            if self.pull_assist_steps is None
            else {
                "pull_assist_steps": self.pull_assist_steps,
                "pull_assist_held": self.pull_assist_held,
                "pull_assist_centred": self.pull_assist_centred,
                "pull_assist_backed": self.pull_assist_backed,
                "pull_assist_rolled": self.pull_assist_rolled,
                "pull_assist_wrist_followed": self.pull_assist_wrist_followed,
                "pull_assist_pinned": self.pull_assist_pinned,
                "pull_assist_finished": self.pull_assist_finished,
                "pull_assist_finish_closes": self.pull_assist_finish_closes,
            }
        )
        return {
            "object": self.object,
            "direction": self.direction,
            "episode": self.episode,
            "seed": self.seed,
            "success": self.success,
            "open_fraction": self.open_fraction,
            "final_open_fraction": self.final_open_fraction,
            "openings": self.openings,
            "fell": self.fell,
            "regrasps": self.regrasps,
            "fall_contacts": self.fall_contacts,
            "push_excess_max": self.push_excess_max,
            "push_excess_before_fall": self.push_excess_before_fall,
            "artiest_err_entire_rad": float(np.mean(self.err_entire)) if self.err_entire else None,
            **(
                {"artiest_own_err_entire_rad": float(np.mean(self.err_own["entire"]))}
                if self.err_own.get("entire")
                else {}
            ),
            "wall_s": self.wall_s,
            **extra,
        }


def angle_between(a: np.ndarray, b: np.ndarray) -> float:
    """Angle [rad] between two vectors (ArtIEst's direction error)."""
    c = float(a @ b) / max(float(np.linalg.norm(a) * np.linalg.norm(b)), 1e-9)
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


class RegraspCounter:
    """Counts grasp onsets that follow a loss of the grasp of at least ``gap_steps`` steps
    (the first grasp is not a re-grasp)."""

    def __init__(self, gap_steps: int) -> None:
        self.gap_steps = gap_steps
        self.count = 0
        self._grasped_once = self._grasped = False
        self._lost = 0

    def update(self, grasped: bool) -> int:
        if grasped and not self._grasped and self._grasped_once and self._lost >= self.gap_steps:
            self.count += 1
        self._lost = 0 if grasped else self._lost + 1
        self._grasped_once = self._grasped_once or grasped
        self._grasped = grasped
        return self.count


class _RobotContacts:
    """When each robot body last touched something other than the robot (what was the robot
    touching before it fell?). Feet are left out, and so are the trunk and legs on the floor:
    a falling robot lands on them, so they tell nothing of the cause."""

    def __init__(self, model: mujoco.MjModel, feet: np.ndarray, moving: np.ndarray) -> None:
        base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "base")
        root = int(model.body_rootid[base])
        self.robot = np.array([int(model.body_rootid[model.geom_bodyid[g]]) == root for g in range(model.ngeom)])
        self.feet = np.isin(np.arange(model.ngeom), feet)
        limb = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n) for n in (*spec.GRIPPER_BODIES, *_ARM_BODIES)]
        self.limb = np.isin(model.geom_bodyid, limb)
        self.floor = np.array(
            [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) == "floor" for g in range(model.ngeom)]
        )
        # Names looked up once: update() runs at every planner step.
        self.body_of = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(b)) for b in model.geom_bodyid]
        self.label_of = [
            "floor"
            if self.floor[g]
            else f"{'moving' if moving[g] else 'static'}:{mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f'geom{g}'}"
            for g in range(model.ngeom)
        ]
        self.last_s: dict[str, float] = {}
        self._base = base
        self._wrench = FloorWrench(model)

    def update(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Note the contacts; return the wrench (force [N], moment [N m] about the floor point
        below the trunk, in the trunk's yaw frame) that the object and the floor exert through
        them on the robot, as :meth:`planner.env.ObjectSim.environment_wrench` does on the
        idealised tracker (feet, and the trunk and legs on the floor, left out)."""
        xmat = data.xmat[self._base].reshape(3, 3)
        self._wrench.start(data.xpos[self._base], float(np.arctan2(xmat[1, 0], xmat[0, 0])))
        for i in range(data.ncon):
            c = data.contact[i]
            for on_1, (a, b) in ((True, (int(c.geom1), int(c.geom2))), (False, (int(c.geom2), int(c.geom1)))):
                if self.robot[a] and not self.robot[b] and not self.feet[a] and (self.limb[a] or not self.floor[b]):
                    self.last_s[f"{self.body_of[a]}>{self.label_of[b]}"] = float(data.time)
                    self._wrench.add(data, i, robot_is_geom1=on_1)
        return self._wrench.result()

    def tilt_rad(self, data: mujoco.MjData) -> float:
        """Angle between the trunk's z axis and the vertical [rad]."""
        return float(np.arccos(np.clip(data.xmat[self._base][8], -1.0, 1.0)))

    def since(self, t_s: float) -> list[str]:
        return sorted(k for k, v in self.last_s.items() if v >= t_s)


def _perception(obj: Any, state: RobotState, stamp_s: float) -> ObjectPerception:
    return ObjectPerception(
        handle_corners_world=obj.handle_corners_world,
        panel_corners_world=obj.panel_corners_world,
        base_pos_world=state.base_pos_world.copy(),
        base_quat_xyzw=state.base_quat_xyzw.copy(),
        stamp_s=stamp_s,
    )


def _estimate(planner: Planner) -> np.ndarray | None:
    est = getattr(planner, "last_alpha_mix", None)
    return None if est is None else np.asarray(est)


@dataclass(frozen=True)
class StepView:
    """What :func:`run_episode` measures of one planner step, for ``on_step`` (diagnostics).

    Attributes:
        step: the planner step's index.
        phase: ``"before"`` the first contact, ``"during"`` a contact, ``"after"`` (touched, no
            contact now), as the ``artiest_err_*`` figures split the steps.
        estimate_b: (3,) the planner's ``last_alpha_mix`` (base frame).
        truth_b: (3,) the object's alpha now (base frame).
        base_rot: (3, 3) the base's rotation, base to world.
        open_fraction: how far the part is open now (0 closed, 1 the whole range).
    """

    step: int
    phase: str
    estimate_b: np.ndarray
    truth_b: np.ndarray
    base_rot: np.ndarray
    open_fraction: float


def run_episode(
    obj: Any,
    planner: Planner,
    low_level: str,
    seed: int,
    episode_s: float = EPISODE_S,
    trunk_blend: float = 1.0,
    tracker_set: tuple[str, ...] = (),
    controller_set: tuple[str, ...] = (),
    on_step: Callable[[StepView], None] | None = None,
) -> EpisodeResult:
    """One episode of ``planner`` on ``obj`` (a :class:`planner.articulated.Articulated`);
    ``trunk_blend``, ``tracker_set``: the idealised tracker's trunk limits and overrides
    (``low_level="ideal"`` only), ``controller_set``: the whole-body QP's overrides
    (``low_level="qp"`` only; see :class:`EvalConfig`); ``on_step``: called at every planner step
    that has an estimate, after the planner acts and before the physics steps."""
    from planner.articulated import GraspContacts, JointIndex, alpha_now, xi_norm
    from planner.env import EnvConfig, push_excess, robot_weight_n, sample_start

    rng = np.random.default_rng(seed)
    xy, yaw = sample_start(EnvConfig(), rng, 1.0)
    t_wall = time.time()
    res = EpisodeResult(object=obj.name, success=False, open_fraction=0.0, direction=obj.opening_direction)
    n_steps = round(episode_s / planner.control_dt_s)
    if low_level == "ideal":
        from controllers.ideal import IdealConfig, IdealTracker, blend_trunk_limits
        from openheart.overrides import apply_overrides

        ideal = apply_overrides(IdealConfig(), tracker_set, "tracker")
        tr = IdealTracker(obj.xml_path, blend_trunk_limits(ideal, trunk_blend))
        tr.reset(xy, yaw, rng)
        model, data = tr.model, tr.data
        get_state = tr.robot_state
    elif low_level in ("qp", "pd", "learned"):
        from openheart.lowlevel import make_low_level
        from openheart.world import World
        from robots.loaders import standing_configuration

        world = World(object_xml=obj.xml_path)
        q = standing_configuration()
        q[0:2] = xy
        q[3:7] = Rotation.from_euler("z", yaw).as_quat()
        world.set_q_pinocchio(q)
        if low_level == "qp":
            ctrl = make_low_level(low_level, config=controller_config(controller_set))
        else:
            ctrl = make_low_level(low_level)
        ctrl.reset(world.robot_state())
        model, data = world.model, world.data
        get_state = world.robot_state
        decimation = max(1, round(ctrl.control_dt_s / world.dt_s))
        substeps = round(planner.control_dt_s / world.dt_s)
    else:
        raise ConfigError(f"unknown low level {low_level!r}; use qp or ideal")
    jidx = JointIndex.of(model, obj)
    contact = GraspContacts(model, obj, jidx)
    if low_level != "ideal":
        robot_contacts = _RobotContacts(model, world.idx.foot_geoms, contact.moving)
        env_cfg, weight = EnvConfig(), robot_weight_n()
        wrench = np.zeros(6)
        push_a = min(1.0, planner.control_dt_s / env_cfg.push_filter_s)
        push_hist: list[tuple[float, float]] = []
        onset_s: float | None = None
    state = get_state()
    perception = _perception(obj, state, state.stamp_s)
    planner.reset(state, perception, seed)
    # A teacher for imitation (planner.teacher) may read simulator facts; no deployable planner does.
    see_privileged = getattr(planner, "see_privileged", None)
    if see_privileged is not None:
        from planner.teacher import privileged_view
    touched = in_contact = False
    tracked = getattr(planner, "alpha_track", None) is not None
    regrasp = RegraspCounter(max(1, round(REGRASP_GAP_S / planner.control_dt_s)))
    openings = OpeningCounter()
    last_odom = state.stamp_s
    for k in range(n_steps):
        state = get_state(k)
        if state.stamp_s - last_odom >= ODOM_PERIOD_S - 1e-9:
            perception = _perception(obj, state, state.stamp_s)
            last_odom = state.stamp_s
        if see_privileged is not None:
            see_privileged(privileged_view(obj, data, jidx, contact))
        cmd = planner.act(state, perception)
        est = _estimate(planner)
        if est is not None:
            rot = Rotation.from_quat(state.base_quat_xyzw).as_matrix()
            truth = rot.T @ alpha_now(obj, data, jidx)
            err = angle_between(est, truth)
            phase = "during" if in_contact else "after" if touched else "before"
            res.err_entire.append(err)
            {"before": res.err_before, "during": res.err_during, "after": res.err_after}[phase].append(err)
            if tracked:
                own = angle_between(np.asarray(planner.last_alpha_artiest), truth)  # type: ignore[attr-defined]
                res.err_own.setdefault("entire", []).append(own)
                res.err_own.setdefault(phase, []).append(own)
            if on_step is not None:
                xi = xi_norm(obj, float(data.qpos[jidx.qpos]))
                on_step(StepView(k, phase, np.array(est, dtype=float), truth, rot, xi))
        if low_level == "ideal":
            tr.step(cmd)
        else:
            for s in range(substeps):
                if s % decimation == 0:
                    jc = ctrl.step(world.robot_state(k), cmd)
                world.apply_joint_command(jc)
                world.step()
            f_env, m_env = robot_contacts.update(data)
            wrench += push_a * (np.concatenate([f_env, m_env]) - wrench)
            push_hist.append((float(data.time), push_excess(wrench[:3], wrench[3:], env_cfg, weight)))
            res.push_excess_max = max(res.push_excess_max or 0.0, push_hist[-1][1])
            if onset_s is None and robot_contacts.tilt_rad(data) > FALL_ONSET_TILT_RAD:
                onset_s = float(data.time)
            if world.base_height_m() < FALL_HEIGHT_M:
                res.fell = True
                res.fall_contacts = robot_contacts.since(float(data.time) - FALL_CONTACT_WINDOW_S)
                t_on = float(data.time) if onset_s is None else onset_s
                res.push_excess_before_fall = max(
                    (x for t, x in push_hist if t_on - FALL_CONTACT_WINDOW_S <= t <= t_on), default=0.0
                )
                break
        left, right, in_contact = contact(data)
        res.regrasps = regrasp.update(left and right and cmd.gripper_close)
        touched = touched or in_contact
        xi_now = xi_norm(obj, float(data.qpos[jidx.qpos]))
        res.open_fraction = max(res.open_fraction, xi_now)
        res.final_open_fraction = xi_now
        res.openings += openings.update(xi_now)
    res.success = res.open_fraction >= SUCCESS_FRACTION
    res.wall_s = time.time() - t_wall
    assist = getattr(planner, "pull_assist", None)
    if assist is not None:
        res.pull_assist_steps = int(assist.active_steps)
        res.pull_assist_held = int(assist.held_releases)
        res.pull_assist_centred = int(assist.centred_steps)
        res.pull_assist_backed = int(assist.backed_steps)
        res.pull_assist_rolled = int(assist.rolled_steps)
        res.pull_assist_wrist_followed = int(assist.wrist_followed_steps)
        res.pull_assist_pinned = int(assist.pinned_steps)
        res.pull_assist_finished = int(assist.finished_steps)
        res.pull_assist_finish_closes = int(assist.finish_closes)
    return res


def strict_json(value: Any) -> Any:
    """``value`` (a report: dicts, lists, numbers, strings) with every non-finite float written
    as the string ``"inf"``, ``"-inf"`` or ``"nan"``, so that ``json.dumps(..., allow_nan=False)``
    gives standard JSON (Python's default ``Infinity`` is not, and ``jq`` and most JSON readers
    refuse it). A controller override such as ``ee_force_push_max_n=inf`` lands in a report."""
    if isinstance(value, float):
        if np.isfinite(value):
            return value
        return "nan" if np.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_json(v) for v in value]
    return value


def fall_causes(results: list[EpisodeResult]) -> dict[str, int]:
    """Falls by what the robot touched in the second before: ``<part>><where>`` with part one of
    gripper / arm / body (trunk and legs) and where one of floor / moving (the door or drawer) /
    static (the carcass); each fall counted once per pair; ``none``: it touched nothing but its
    feet."""
    out: dict[str, int] = {}
    for r in results:
        if not r.fell:
            continue
        pairs = set()
        for key in r.fall_contacts:
            body, other = key.split(">", 1)
            part = "gripper" if body in spec.GRIPPER_BODIES else "arm" if body in _ARM_BODIES else "body"
            pairs.add(f"{part}>{other.split(':', 1)[0]}")
        for k in pairs or {"none"}:
            out[k] = out.get(k, 0) + 1
    return dict(sorted(out.items()))


def push_summary(results: list[EpisodeResult]) -> dict[str, Any]:
    """Do falls follow pushes past the training push limit (``planner.env.push_excess`` > 1)?

    ``falls_after_push``: falls whose second before the onset saw the limit exceeded;
    ``pushed_episodes`` / ``pushed_without_fall``: episodes that exceeded it at all / without
    falling. Empty on the idealised tracker (not measured there)."""
    measured = [r for r in results if r.push_excess_max is not None]
    if not measured:
        return {}
    return {
        "falls_after_push": int(sum(r.fell and (r.push_excess_before_fall or 0.0) > 1.0 for r in measured)),
        "pushed_episodes": int(sum((r.push_excess_max or 0.0) > 1.0 for r in measured)),
        "pushed_without_fall": int(sum((r.push_excess_max or 0.0) > 1.0 and not r.fell for r in measured)),
    }


def wilson_interval(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate (sane at 0 and n, unlike the normal one)."""
    if n <= 0:
        return 0.0, 1.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def extrapolation_groups() -> dict[str, tuple[str, ...]]:
    """Stored object name -> the parameter groups it draws beyond the training ranges (empty
    for the training objects and for the test objects drawn inside them; ``assets.sampling``).
    Empty when no stored catalogue can be read (the procedural fallback set)."""
    try:
        from openheart.objects import list_objects

        return {o.name: tuple(o.ood) for o in list_objects()}
    except ObjectFileError:
        return {}


_EXTRAPOLATION_ORDER = ("in_range", "extrapolating", "size", "handle", "placement")


def _extrapolation_keys(groups: tuple[str, ...]) -> list[str]:
    return ["in_range"] if not groups else ["extrapolating", *groups]


def _ordered(d: dict[str, Any]) -> dict[str, Any]:
    rank = {k: i for i, k in enumerate(_EXTRAPOLATION_ORDER)}
    return dict(sorted(d.items(), key=lambda kv: (rank.get(kv[0], len(rank)), kv[0])))


def by_extrapolation(results: list[EpisodeResult], ood: dict[str, tuple[str, ...]]) -> dict[str, dict[str, Any]]:
    """As :func:`by_direction`, for the objects drawn inside the training ranges (``in_range``)
    against those extrapolating some group (``extrapolating``) and each group (``size``,
    ``handle``, ``placement``; an object can count under several). A test split's gap to the
    training split splits into these: in-range geometry the policy has not met, and
    extrapolation."""
    keyed: dict[str, list[EpisodeResult]] = {}
    for r in results:
        for k in _extrapolation_keys(ood.get(r.object, ())):
            keyed.setdefault(k, []).append(r)
    return _ordered({k: _group_summary(rs) for k, rs in keyed.items()})


def paired_comparison(
    a: dict[str, Any], b: dict[str, Any], ood: dict[str, tuple[str, ...]] | None = None
) -> dict[str, Any]:
    """Episode-by-episode comparison of two ``openheart eval`` reports (A, then B) on the same
    episodes: pairs are matched on (object, episode, seed), so two checkpoints evaluated with the
    same ``--seed`` compare on identical starts. Returns both success rates on the pairs, the
    episodes B gained and lost, and McNemar's exact two-sided p-value on those discordant pairs
    (the chance of a split at least this uneven if A and B were equally good), overall, per
    opening direction and, where ``ood`` (object -> extrapolated groups, as
    :func:`extrapolation_groups`) or the records say, for in-range against extrapolating objects."""
    from scipy.stats import binomtest

    def episodes(report: dict[str, Any], name: str) -> dict[tuple[str, int, int], dict[str, Any]]:
        rows = report.get("per_episode")
        if not rows:
            raise ConfigError(f"report {name} has no per_episode records (written by an older openheart eval)")
        try:
            return {
                (str(r["object"]), int(r["episode"]), int(r["seed"])): r | {"success": bool(r["success"])} for r in rows
            }
        except (KeyError, TypeError, ValueError) as e:
            raise ConfigError(
                f"report {name}: a per_episode record lacks object, episode, seed or success ({e!r})"
            ) from e

    ea, eb = episodes(a, "A"), episodes(b, "B")
    keys = sorted(ea.keys() & eb.keys())
    if not keys:
        raise ConfigError(
            "the two reports share no episode (object, episode, seed): evaluate both with the same --seed"
        )

    def stats(ks: list[tuple[str, int, int]]) -> dict[str, Any]:
        sa = [ea[k]["success"] for k in ks]
        sb = [eb[k]["success"] for k in ks]
        gained = sum(y and not x for x, y in zip(sa, sb))
        lost = sum(x and not y for x, y in zip(sa, sb))
        p = binomtest(gained, gained + lost, 0.5).pvalue if gained + lost else 1.0
        return {
            "pairs": len(ks),
            "success_a": float(np.mean(sa)),
            "success_b": float(np.mean(sb)),
            "gained": int(gained),
            "lost": int(lost),
            "mcnemar_p": float(p),
        }

    directions = sorted({ea[k].get("direction", "?") for k in keys})
    out = {
        **stats(keys),
        "only_in_a": len(ea) - len(keys),
        "only_in_b": len(eb) - len(keys),
        "by_direction": {d: stats([k for k in keys if ea[k].get("direction", "?") == d]) for d in directions},
    }
    ood = ood or {}
    known = [k for k in keys if "extrapolates" in ea[k] or k[0] in ood]
    if known:
        groups: dict[str, list[tuple[str, int, int]]] = {}
        for k in known:
            for g in _extrapolation_keys(tuple(ea[k].get("extrapolates", ood.get(k[0], ())))):
                groups.setdefault(g, []).append(k)
        out["by_extrapolation"] = _ordered({g: stats(ks) for g, ks in groups.items()})
    return out


def _mean_of(results: list[EpisodeResult], errs: Any) -> float | None:
    """Mean over every step of ``errs(result)`` of all ``results`` (``None``: no step)."""
    xs = [e for r in results for e in errs(r)]
    return float(np.mean(xs)) if xs else None


def _own_errors(results: list[EpisodeResult]) -> dict[str, Any]:
    """``artiest_own_err_{before,during,after,entire}_rad``: ArtIEst's own error where the
    actor saw another alpha (nothing where it saw ArtIEst's)."""
    if not any(r.err_own for r in results):
        return {}
    return {
        f"artiest_own_err_{k}_rad": _mean_of(results, lambda r, k=k: r.err_own.get(k, []))
        for k in ("before", "during", "after", "entire")
    }


def summarize(results: list[EpisodeResult], low_level: str, split: str) -> dict[str, Any]:
    before = [e for r in results for e in r.err_before]
    during = [e for r in results for e in r.err_during]
    entire = [e for r in results for e in r.err_entire]
    return {
        "split": split,
        "low_level": low_level,
        "episodes": len(results),
        "objects": len({r.object for r in results}),
        "success_rate": float(np.mean([r.success for r in results])) if results else 0.0,
        "mean_open_fraction": float(np.mean([r.open_fraction for r in results])) if results else 0.0,
        **open_at_end(results),
        "artiest_err_before_rad": float(np.mean(before)) if before else None,
        "artiest_err_during_rad": float(np.mean(during)) if during else None,
        "artiest_err_entire_rad": float(np.mean(entire)) if entire else None,
        "artiest_err_after_rad": _mean_of(results, lambda r: r.err_after),
        **_own_errors(results),
        "success_ci95": list(wilson_interval(sum(r.success for r in results), len(results))),
        "falls": int(sum(r.fell for r in results)),
        "fall_causes": fall_causes(results),
        "regrasp_episodes": int(sum(r.regrasps > 0 for r in results)),
        "regrasp_successes": int(sum(r.regrasps > 0 and r.success for r in results)),
        **push_summary(results),
        "by_direction": by_direction(results),
        "wall_s": float(sum(r.wall_s for r in results)),
    }


def by_direction(results: list[EpisodeResult]) -> dict[str, dict[str, Any]]:
    """Episodes, success rate, mean open fraction and falls per opening direction (a policy can
    open one kind of object and none of another: the overall rate hides it)."""
    return {d: _group_summary([r for r in results if r.direction == d]) for d in sorted({r.direction for r in results})}


def _group_summary(rs: list[EpisodeResult]) -> dict[str, Any]:
    """Episodes, success rate, mean open fraction and falls of one group of episodes."""
    return {
        "episodes": len(rs),
        "success_rate": float(np.mean([r.success for r in rs])),
        "mean_open_fraction": float(np.mean([r.open_fraction for r in rs])),
        "open_at_end_rate": _open_at_end_rate(rs),
        "falls": int(sum(r.fell for r in rs)),
    }


def open_at_end(results: list[EpisodeResult]) -> dict[str, Any]:
    """Is the part still open when the episode ends? ``open_at_end_rate``: the share of the
    episodes that end with it open at least SUCCESS_FRACTION; ``mean_final_open_fraction``;
    ``reopened_episodes``: successes whose part shut after it opened and was opened again
    (:attr:`EpisodeResult.openings` of 2 or more); ``mean_openings`` over the successes."""
    wins = [r for r in results if r.success]
    return {
        "open_at_end_rate": _open_at_end_rate(results),
        "mean_final_open_fraction": float(np.mean([r.final_open_fraction for r in results])) if results else 0.0,
        "reopened_episodes": int(sum(r.openings >= 2 for r in wins)),
        "mean_openings": float(np.mean([r.openings for r in wins])) if wins else None,
    }


def _open_at_end_rate(results: list[EpisodeResult]) -> float:
    """Share of the episodes that end with the part open at least SUCCESS_FRACTION (0 for none)."""
    return float(np.mean([r.final_open_fraction >= SUCCESS_FRACTION for r in results])) if results else 0.0


class OpeningCounter:
    """Counts the times a part opens to SUCCESS_FRACTION from shut: the first rise past it, and
    each one after the part has fallen back below CLOSED_FRACTION."""

    def __init__(self) -> None:
        self.armed = True

    def update(self, open_fraction: float) -> int:
        """1 on the step whose open fraction completes an opening, else 0."""
        if self.armed and open_fraction >= SUCCESS_FRACTION:
            self.armed = False
            return 1
        if open_fraction < CLOSED_FRACTION:
            self.armed = True
        return 0


def _objects(cfg: EvalConfig) -> list[tuple[int, Any]]:
    """(index in the whole split, object) of the objects to evaluate."""
    from planner.articulated import list_objects

    objs = list(enumerate(list_objects(cfg.split)))
    if cfg.only:
        unmatched = [p for p in cfg.only if not any(p in o.name for _, o in objs)]
        if unmatched:
            raise ConfigError(f"--only {' '.join(unmatched)}: no {cfg.split} object's name contains it")
        objs = [(i, o) for i, o in objs if any(p in o.name for p in cfg.only)]
    if cfg.objects is not None and cfg.objects < len(objs):
        idx = np.random.default_rng(cfg.seed).choice(len(objs), cfg.objects, replace=False)
        objs = [objs[i] for i in sorted(idx)]
    return objs


def episode_seed(split_seed: int, obj_index: int, episode: int) -> int:
    """The seed of one episode: a function of (split seed, the object's index in the whole split,
    episode) only, so the result does not depend on the number of workers or on ``--objects``
    (a subsample repeats the full run's episodes of its objects), and two checkpoints evaluated
    with the same seed see the same episodes (paired comparisons)."""
    return split_seed * 100003 + obj_index * 101 + episode


_worker: dict[str, Any] = {}


def _worker_init(cfg: EvalConfig, make_planner: Any) -> None:
    import torch

    torch.set_num_threads(1)
    _worker.update(cfg=cfg, objs=_objects(cfg), planner=make_planner())


def _worker_run(job: tuple[int, int]) -> EpisodeResult:
    i, e = job
    cfg: EvalConfig = _worker["cfg"]
    k, obj = _worker["objs"][i]
    return _run(cfg, obj, _worker["planner"], k, e)


def _run(cfg: EvalConfig, obj: Any, planner: Planner, i: int, e: int) -> EpisodeResult:
    seed = episode_seed(cfg.seed, i, e)
    res = run_episode(
        obj, planner, cfg.low_level, seed, cfg.episode_s, cfg.trunk_blend, cfg.tracker_set, cfg.controller_set
    )
    res.episode, res.seed = e, seed
    return res


def controller_config(controller_set: tuple[str, ...] = ()) -> WbcConfig:
    """The whole-body QP's :class:`controllers.wbc.WbcConfig` with the ``FIELD=VALUE`` overrides
    ``controller_set`` applied (a bad one refused with :class:`ConfigError`)."""
    from controllers.wbc import WbcConfig
    from openheart.overrides import apply_overrides

    return apply_overrides(WbcConfig(), controller_set, "controller")


def controller_record(cfg: EvalConfig) -> dict[str, Any] | None:
    """The whole-body QP's settings an eval of ``cfg`` runs with, in full
    (:func:`controller_config`), as the report records them; ``None`` off the QP. A report that
    lists only the overrides does not say what a later default change left it running with."""
    if cfg.low_level != "qp":
        return None
    return asdict(controller_config(cfg.controller_set))


def evaluate(cfg: EvalConfig, make_planner: Any, progress: bool = False, workers: int = 1) -> dict[str, Any]:
    """Run ``cfg.episodes`` episodes per object of ``cfg.split``; returns the summary dict.

    ``workers > 1`` runs episodes in that many processes; ``make_planner`` must then pickle
    (a top-level function, a class or a ``functools.partial`` of one).
    """
    from tqdm import tqdm

    if workers < 1:
        raise ConfigError(f"workers must be >= 1, got {workers}")
    objs = _objects(cfg)
    jobs = [(i, e) for i in range(len(objs)) for e in range(cfg.episodes)]
    bar = tqdm(total=len(jobs), disable=not progress, desc=f"eval {cfg.split}")
    results: list[EpisodeResult] = []
    if workers == 1:
        planner = make_planner()
        for i, e in jobs:
            k, obj = objs[i]
            results.append(_run(cfg, obj, planner, k, e))
            bar.update(1)
    else:
        import multiprocessing as mp

        with mp.get_context("spawn").Pool(min(workers, len(jobs)), _worker_init, (cfg, make_planner)) as pool:
            for res in pool.imap_unordered(_worker_run, jobs):
                results.append(res)
                bar.update(1)
                bar.set_postfix(success=f"{np.mean([r.success for r in results]):.2f}")
        order = {o.name: k for k, o in objs}
        results.sort(key=lambda r: (order[r.object], r.episode))
    bar.close()
    out = summarize(results, cfg.low_level, cfg.split)
    out["config"] = asdict(cfg)
    controller = controller_record(cfg)
    if controller is not None:
        out["controller"] = controller
    out["per_object"] = {
        o.name: float(np.mean([r.open_fraction for r in results if r.object == o.name])) for _, o in objs
    }
    ood = extrapolation_groups()
    if any(r.object in ood for r in results):
        out["by_extrapolation"] = by_extrapolation(results, ood)
    # Only where the catalogue knows the object: a user's object is neither in range nor not.
    out["per_episode"] = [
        r.record() | ({"extrapolates": list(ood[r.object])} if r.object in ood else {}) for r in results
    ]
    out["versions"] = versions()
    out["machine"] = machine()
    return out
