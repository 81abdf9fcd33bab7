"""A state-feedback teacher: a command that is a function of the state, for imitation (DAgger).

The scripted planner (:mod:`planner.scripted`) follows a phase clock: its EE target moves
along a trajectory timed by the planner itself, which an actor fitted to it cannot observe
(docs/planner.md, "Imitating the scripted planner"). This teacher keeps no clock. Each step it
reads the situation from the state, and from privileged simulator facts that the actor sees
only through its estimates:

* **holding** (gripper closed, EE at the handle, both fingers on the handle's geoms or the
  fingers come to rest): pull, with an EE target ``pull_lead_m`` ahead of the handle along the handle's current opening direction (ground truth; the actor has ArtIEst's
  alpha_mix, the vector to the joint axis, for it), and back the base up once the arm has drawn in;
* **closed but not holding** (a slip, or closed on nothing): open the gripper and back off;
* **a stalled pull** (only with ``regrasp_on_stall`` and privileged facts: the handle has
  barely moved for ``stall_s`` and not both fingers are on it, say one finger hooked beside
  it): let go, back off to the pre-grasp point until the fingers are open, and grasp again;
* **far from the stand-off** (and the EE away from the handle): walk there, EE at its default;
* otherwise **reach**: an EE target on the way to a point ``pre_grasp_m`` in front of the
  handle, closing in on the handle as the EE comes onto the handle's normal line (a funnel);
  close the gripper once it is there. Within ``lead_m`` of the goal the target is the goal itself (plus a small
  correction for the low level's steady error), farther away a point ``lead_m`` toward it.

Every label is thus a goal the actor sees (SAFE handle points, the EE-to-handle vector,
alpha_mix) or a point on the way to it, so fitting it does not reduce to copying the previous
command, and a fitting error does not carry the next label with it. Without privileged facts (:meth:`FeedbackTeacher.see_privileged` never called) the
teacher uses the handle where the perception puts it, pulls along the panel normal and reads
a grasp from the fingers alone.

``openheart eval --planner teacher --low-level ideal`` measures the teacher itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import DEFAULT_EE_POS_M, Command, ObjectPerception, RobotState
from openheart.overrides import apply_overrides
from openheart.rotations import quat_to_matrix, rot_z, yaw_of_quat
from planner.kinematics import arm_kinematics
from planner.observations import ARM_Q_IN_JOINTS
from planner.scripted import HandleFrame, handle_frame, knob_axis_toward_hinge
from robots import spec

if TYPE_CHECKING:
    import mujoco

    from planner.articulated import Articulated, GraspContacts, JointIndex


@dataclass(frozen=True)
class TeacherConfig:
    """Attributes:
    standoff_m: base distance in front of the handle while manipulating [m].
    walk_gain_per_s: base velocity per unit error [1/s] (and yaw rate per rad).
    max_speed_mps: base speed limit [m/s]; max_yaw_rate_rps: [rad/s].
    walk_tol_m, walk_tol_rad: the base walks when farther than this from the stand-off.
    settle_tol_m, settle_tol_rad: ... and once walking, stops only within these.
    reach_m: the base does not walk while the EE is within this of the handle [m].
    creep_mps, creep_yaw_rps: base speed limits while reaching (the base keeps closing on the
        stand-off) [m/s], [rad/s].
    lead_m: while reaching, the EE target is the goal once the measured EE is within this of
        it, and a point this far toward it otherwise [m].
    correction_m: near the goal, the target lies beyond it by the EE's remaining error, up to
        this, so a low level's steady tracking error shrinks [m].
    pull_lead_m: EE target lead along the opening direction while pulling, ahead of the
        handle (of the measured EE without privileged facts) [m].
    pre_grasp_m: pre-grasp point this far out from the handle [m].
    funnel_slope: while reaching, the goal lies this many times the EE's distance from the
        handle's normal line out along it (up to ``pre_grasp_m``).
    close_m, close_across_m: the gripper closes once the EE is this close to the handle, along
        the normal and across it [m].
    depth_m: the grasp point lies this far behind the handle centre [m].
    hold_m: with the gripper closed, an EE farther than this from the handle has slipped [m].
    settle_mps: finger speed below which closing fingers count as resting [m/s].
    back_up_x_m: while pulling, the base backs up once the EE is nearer than this in front of
        the base (heading frame) [m]; back_up_mps: at this speed.
    regrasp_on_stall: let go of a stalled pull and grasp again (below); off by default, as the
        committed checkpoint's DAgger ran without it (docs/planner.md, "Stage 15").
    stall_s, stall_mps: with privileged facts and ``regrasp_on_stall``, a pull that has gone
        on for ``stall_s`` while the handle, its speed along the opening direction smoothed
        over ``stall_s``, moves slower than ``stall_mps``, and not both fingers are on the
        handle, lets go and grasps again [s], [m/s].
    release_open_m: after letting go, the gripper stays open and the EE backs off until the
        fingers are this far apart [m] ...
    release_out_m: ... and the EE is this far out from the handle along its normal [m].
    knob_pinch_toward_hinge: a knob on a revolute part is grasped with the fingers closing along
        the way to the hinge (vertically on a flap) instead of horizontally
        (:func:`planner.scripted.knob_axis_toward_hinge`).
    """

    standoff_m: float = 0.50
    walk_gain_per_s: float = 1.5
    max_speed_mps: tuple[float, float] = (0.5, 0.3)
    max_yaw_rate_rps: float = 0.8
    walk_tol_m: float = 0.12
    walk_tol_rad: float = 0.25
    settle_tol_m: float = 0.05
    settle_tol_rad: float = 0.1
    reach_m: float = 0.20
    creep_mps: float = 0.08
    creep_yaw_rps: float = 0.2
    lead_m: float = 0.15
    pull_lead_m: float = 0.06
    pre_grasp_m: float = 0.10
    correction_m: float = 0.05
    funnel_slope: float = 2.0
    close_m: float = 0.02
    close_across_m: float = 0.03
    depth_m: float = 0.004
    hold_m: float = 0.06
    settle_mps: float = 0.01
    back_up_x_m: float = 0.35
    back_up_mps: float = 0.15
    regrasp_on_stall: bool = False
    stall_s: float = 1.0
    stall_mps: float = 0.01
    release_open_m: float = 0.06
    release_out_m: float = 0.06
    knob_pinch_toward_hinge: bool = False


def with_overrides(cfg: TeacherConfig, items: list[str] | tuple[str, ...]) -> TeacherConfig:
    """``cfg`` with ``FIELD=VALUE`` items applied (``--teacher-set back_up_x_m=0.45``); a field
    that does not exist or a value of the wrong type is a :class:`ConfigError`
    (:func:`openheart.overrides.apply_overrides`)."""
    return apply_overrides(cfg, items, "teacher")


@dataclass(frozen=True)
class Privileged:
    """Simulator facts the teacher may use (world frame).

    Attributes:
        handle_centre: (3,) the handle cuboid's centre now.
        rotation: (3, 3) the moving part's rotation since its closed pose.
        opening_dir: (3,) unit direction the handle centre moves in as the part opens (ground
            truth; the actor infers it from ArtIEst's alpha_mix, the vector to the joint axis).
        on_handle: both fingers touch the handle's geoms.
        alpha: (3,) ground-truth articulation information at the current opening (what ArtIEst
            estimates; read only by the diagnostic :class:`planner.policy.OracleAlphaPlanner`).
    """

    handle_centre: np.ndarray
    rotation: np.ndarray
    opening_dir: np.ndarray
    on_handle: bool
    alpha: np.ndarray


def privileged_view(obj: Articulated, data: mujoco.MjData, idx: JointIndex, contacts: GraspContacts) -> Privileged:
    """:class:`Privileged` from an object in MuJoCo."""
    from planner.articulated import REVOLUTE, alpha_now, handle_center_now, motion_of

    rot, _ = motion_of(obj, data, idx)
    left, right, _ = contacts(data)
    centre = handle_center_now(obj, data, idx)
    axis = np.array(data.xaxis[idx.joint])
    v = np.cross(axis, centre - np.array(data.xanchor[idx.joint])) if obj.joint_type == REVOLUTE else axis
    v = obj.open_sign * v / max(float(np.linalg.norm(v)), 1e-9)
    return Privileged(centre, rot, v, bool(left and right), alpha_now(obj, data, idx))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _toward(src: np.ndarray, goal: np.ndarray, max_m: float, correction_m: float = 0.0) -> np.ndarray:
    """A point ``max_m`` from ``src`` toward ``goal``; once within that, ``goal`` itself, moved on
    by the remaining error up to ``correction_m`` (so a steady tracking error shrinks)."""
    d = goal - src
    n = float(np.linalg.norm(d))
    if n > max_m:
        return src + d * (max_m / n)
    return goal + (d if n <= correction_m else d * (correction_m / n))


class FeedbackTeacher:
    """Implements :class:`openheart.contracts.Planner` (privileged facts through :meth:`see_privileged`).

    Attributes:
        mode: the last step's situation (``walk``, ``reach``, ``close``, ``pull``, ``release``).
    """

    control_dt_s = 0.02

    def __init__(self, config: TeacherConfig | None = None) -> None:
        self.config = config or TeacherConfig()
        self.kin = arm_kinematics()
        self.handle: HandleFrame | None = None
        self.mode = "stand"
        self._priv: Privileged | None = None
        self._prev_close = False
        self._prev_finger_m: float | None = None
        self._walking = True
        self._seq = 0
        self._prev_hc: np.ndarray | None = None
        self._speed = 0.0
        self._pull_steps = 0
        self._releasing = False

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        del seed  # deterministic
        has_object = bool(np.any(perception.handle_corners_world) or np.any(perception.panel_corners_world))
        self.handle = handle_frame(perception) if has_object else None
        self._priv, self._prev_close, self._prev_finger_m = None, False, None
        self._walking, self._seq, self.mode = True, 0, "stand"
        self._prev_hc, self._speed, self._pull_steps, self._releasing = None, 0.0, 0, False

    def see_privileged(self, priv: Privileged) -> None:
        """This step's privileged facts (call before :meth:`act`)."""
        self._priv = priv

    def ee_world(self, state: RobotState) -> np.ndarray:
        p_b, _ = self.kin.fk(state.joint_pos[ARM_Q_IN_JOINTS[:6]])
        return np.asarray(state.base_pos_world) + quat_to_matrix(state.base_quat_xyzw) @ p_b

    def act(self, state: RobotState, perception: ObjectPerception, prev_close: bool | None = None) -> Command:
        """This step's command; ``prev_close``: the gripper command last sent, when another
        planner sent it (DAgger); otherwise the teacher's own."""
        self._seq += 1
        if prev_close is not None:
            self._prev_close = prev_close
        if self.handle is None:
            self.mode = "stand"
            return self._out(Command.default(), state)
        cfg, h, priv = self.config, self.handle, self._priv
        hc = h.centre if priv is None else priv.handle_centre
        rot = np.eye(3) if priv is None else priv.rotation
        normal = rot @ h.normal
        pull_dir = normal if priv is None else priv.opening_dir
        long_axis = h.long_axis
        if cfg.knob_pinch_toward_hinge and h.knob and priv is not None:
            across = knob_axis_toward_hinge(h.normal, rot.T @ priv.alpha)
            long_axis = h.long_axis if across is None else across
        grasp_rot = HandleFrame(hc, normal, rot @ long_axis).grasp_rotation()

        # The state's odometry, fresher than the perception's 10 Hz copy of it.
        yaw = yaw_of_quat(state.base_quat_xyzw)
        r_wh = rot_z(yaw)
        base = np.asarray(state.base_pos_world, dtype=float)
        ee = self.ee_world(state)
        finger = spec.finger_gap_m(state.joint_pos)
        finger_speed = 0.0 if self._prev_finger_m is None else abs(finger - self._prev_finger_m) / self.control_dt_s
        self._prev_finger_m = finger
        to_handle = float(np.linalg.norm(ee - hc))

        base_vel = np.zeros(3)
        close = False
        ee_goal = ee
        quat_w = grasp_rot
        if cfg.regrasp_on_stall and priv is not None and self._stalled(priv, hc, pull_dir):
            self._releasing = True
        if self._releasing:  # until the fingers are open and the EE is out from the handle
            self._releasing = finger < cfg.release_open_m or float((ee - hc) @ normal) < cfg.release_out_m
        if self._releasing or (self._prev_close and to_handle >= cfg.hold_m):
            self.mode = "release"
            ee_goal = _toward(ee, hc + cfg.pre_grasp_m * normal, cfg.lead_m)
        elif self._prev_close:
            on = priv.on_handle if priv is not None else False
            holding = self.mode == "pull" or on or finger_speed < cfg.settle_mps
            close = True
            if holding:
                self.mode = "pull"
                ee_goal = (ee if priv is None else hc) + cfg.pull_lead_m * pull_dir
                if (r_wh.T @ (ee - base))[0] < cfg.back_up_x_m:
                    base_vel[0] = -cfg.back_up_mps
            else:
                self.mode = "close"
                ee_goal = _toward(ee, hc - cfg.depth_m * normal, cfg.lead_m, cfg.correction_m)
        else:
            goal_xy = (hc + cfg.standoff_m * normal)[:2]
            err_h = r_wh.T @ np.array([goal_xy[0] - base[0], goal_xy[1] - base[1], 0.0])
            err_yaw = _wrap(math.atan2(-normal[1], -normal[0]) - yaw)
            dist = float(np.linalg.norm(err_h[:2]))
            if self._walking:
                self._walking = dist > cfg.settle_tol_m or abs(err_yaw) > cfg.settle_tol_rad
            else:
                self._walking = to_handle > cfg.reach_m and (dist > cfg.walk_tol_m or abs(err_yaw) > cfg.walk_tol_rad)
            if self._walking:
                self.mode = "walk"
                lim = np.asarray(cfg.max_speed_mps)
                speed = np.clip(cfg.walk_gain_per_s * err_h[:2], -lim, lim)
                yaw_rate = float(np.clip(cfg.walk_gain_per_s * err_yaw, -cfg.max_yaw_rate_rps, cfg.max_yaw_rate_rps))
                base_vel = np.array([speed[0], speed[1], yaw_rate])
                ee_goal = base + r_wh @ np.asarray(DEFAULT_EE_POS_M)
                quat_w = r_wh
            else:
                self.mode = "reach"
                # Keep closing on the stand-off, slowly, so the arm is not left at its reach.
                speed = np.clip(cfg.walk_gain_per_s * err_h[:2], -cfg.creep_mps, cfg.creep_mps)
                yaw_rate = float(np.clip(cfg.walk_gain_per_s * err_yaw, -cfg.creep_yaw_rps, cfg.creep_yaw_rps))
                base_vel = np.array([speed[0], speed[1], yaw_rate])
                e = ee - hc
                lateral = float(np.linalg.norm(e - (e @ normal) * normal))
                # A funnel onto the handle: the goal lies on the handle's normal line, out from the
                # handle by funnel_slope x the EE's distance from that line (at most pre_grasp_m).
                # Continuous in the state, so a fitted actor need not resolve a switch.
                out = min(cfg.pre_grasp_m, cfg.funnel_slope * lateral) - cfg.depth_m
                goal = hc + out * normal
                ee_goal = _toward(ee, goal, cfg.lead_m, cfg.correction_m)
                if abs(e @ normal) < cfg.close_m and lateral < cfg.close_across_m:
                    self.mode, close = "close", True
        self._prev_close = close
        ee_h = r_wh.T @ (ee_goal - base)
        quat_h = Rotation.from_matrix(r_wh.T @ quat_w).as_quat()
        return self._out(Command(ee_h, quat_h, base_vel, close), state)

    def _stalled(self, priv: Privileged, hc: np.ndarray, pull_dir: np.ndarray) -> bool:
        """Whether a pull has gone on for ``stall_s`` with the handle, its speed along the
        opening direction smoothed over ``stall_s``, slower than ``stall_mps`` and not both
        fingers on it (on nothing, or one finger hooked beside the grip): no grasp."""
        cfg = self.config
        v = 0.0 if self._prev_hc is None else float((hc - self._prev_hc) @ pull_dir) / self.control_dt_s
        self._prev_hc = hc.copy()
        a = min(1.0, self.control_dt_s / cfg.stall_s)
        self._speed = (1.0 - a) * self._speed + a * v
        self._pull_steps = self._pull_steps + 1 if self.mode == "pull" else 0
        return self._pull_steps * self.control_dt_s > cfg.stall_s and self._speed < cfg.stall_mps and not priv.on_handle

    def _out(self, c: Command, state: RobotState) -> Command:
        return Command(c.ee_pos_m, c.ee_quat_xyzw, c.base_vel, c.gripper_close, seq=self._seq, stamp_s=state.stamp_s)
