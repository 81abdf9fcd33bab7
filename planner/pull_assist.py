"""Follow the part while a grasp pulls it: a deployable filter on the learned planner's EE command.

``planner.trace`` on the test objects the committed student fails shows pulls that hold the
handle for seconds and stop short: the EE target the student commands leads the measured EE by
a few millimetres (the feedback teacher it imitates leads by ``pull_lead_m``, 6 cm), and points
up to 60-70 degrees off the way the part opens. A fitted actor averages the teacher's pull
directions over what its inputs cannot tell apart, and an average of unit vectors is shorter
than each: a short lead is a weak pull, which the part's spring and friction hold.

:class:`PullAssist` changes the sent command in the situations below. The first three act only
while the gripper holds something and the student pulls outward (the command has been "close"
for :attr:`PullAssistConfig.settle_steps` steps, the fingers have stopped, and the student's
lead points out of the closed panel); the others say when they act:

* the lead (EE target less the measured EE) is lengthened to at least
  :attr:`PullAssistConfig.lead_min_m` and shortened to at most
  :attr:`PullAssistConfig.lead_max_m`. Optionally (:attr:`PullAssistConfig.outward_floor`) it
  is also turned out of the closed panel where it points along it: every part's handle starts
  to move out of the panel, and a student stalled on a top-hinged flap was seen pushing it
  straight up. On the test screen that helped the flaps and cost the side doors, so it is off
  by default (docs/planner.md, "Stage 28");
* once the EE has moved :attr:`PullAssistConfig.motion_min_m` within the last
  :attr:`PullAssistConfig.window_steps` steps, the lead's direction is turned toward that
  motion by :attr:`PullAssistConfig.follow_weight`: a held handle moves the way the part lets
  it, so the pull follows the part round its hinge (equilibrium-point pulling, as in Jain and
  Kemp's door opening) without knowing the kind of joint;
* while that motion goes on, a command to let go is held back for up to
  :attr:`PullAssistConfig.hold_steps` steps (3 s) and the pull continues along the motion: the
  student lets go of parts that still swing open. It passes once the EE is nearer the base
  than :attr:`PullAssistConfig.hold_min_x_m`, where a hold whose handle has left the fingers
  carries the EE on along its own motion;
* on a knob, while the gripper is commanded closed, the EE target is moved along the axis the
  frictionless pads cannot hold (across their closing axis and the approach) onto the closed
  knob's centre, where the actor's alpha says the knob keeps its place along that axis
  (:attr:`PullAssistConfig.knob_centre_m`): the student closes on knobs up to 1.5 cm off their
  centre, and a round head pinched that far off is squeezed out of the 24 mm pads;
* while the gripper is commanded closed and the EE has come nearer the base than
  :attr:`PullAssistConfig.back_x_m` along the base's x, the base is commanded back: the student
  walks back slowly while it pulls (about 6 cm/s), and a part that opens toward the robot then
  pulls the EE in against the arm's own base, where the waist runs out of torque and reach.
  With :attr:`PullAssistConfig.back_follow` the base also walks back with a held handle that
  comes toward it, from the pull's first steps: a wide side door swings into the front of the
  trunk before the EE has come in;
* on a handle with a long side (a bar or a U-handle, not a knob), while the fingers close
  (:attr:`PullAssistConfig.close_pin_steps`), the EE target is kept from moving out of the
  closed panel past the deepest the EE has reached since the command turned to "close": the
  student starts its pull while the fingers close, and the handle, sliding along the
  frictionless pads, reaches the fingertips before they meet, so the tip hooks land on its front
  (docs/planner.md, "Stage 36");
* on a handle with a long side, while the EE is within
  :attr:`PullAssistConfig.roll_snap_m` of the handle or the gripper is closed, an EE
  orientation command whose dorsal-palmar axis (z) lies far from the handle's long axis
  is turned a quarter turn about its approach axis: the student was seen approaching a
  horizontal handle with the fingers spread along it, as for a side door's vertical bar, and
  stalling with both fingers against its front (docs/planner.md, "Stage 34");
* while the student's gripper is open and its EE has stood still for
  :attr:`PullAssistConfig.finish_still_steps` steps (1 s) within
  :attr:`PullAssistConfig.finish_near_m` in front of the closed handle and
  :attr:`PullAssistConfig.finish_across_m` of its normal line (of its long axis on a bar or a
  U-handle), the EE target is sent onto the grasp point (4 mm behind the handle centre, as the
  feedback teacher's; on a long handle, at the EE's place along it), and once the EE is
  within :attr:`PullAssistConfig.finish_close_m` of the centre along the normal the gripper is
  closed and kept closed for :attr:`PullAssistConfig.finish_latch_steps` steps: on the grasp
  point while the fingers close, then pulling out of the panel, where the held-pull filters
  above take it on. The student was seen waiting, aligned, 2-7 cm in front of a handle for the
  last 9-10 s of an episode, its EE target on its measured EE, just outside the 2 cm at which
  the teacher it imitates closes, or 10-12 cm out and 2-4 cm along a drawer's bar
  (docs/planner.md, "Stage 38").

It reads only what the planner observes (the robot's state, the closed object's cuboids and
the actor's alpha), so it is deployable. It is not part of the paper's method; the learned
planner runs it by default (:func:`openheart.planners.make_planner`, ``openheart eval``,
``openheart run``; off with ``--no-pull-assist``), because with it the committed checkpoint
opens more of the test objects on the legged robot (docs/planner.md, "Stage 28", "Stage 29",
"Stage 31" to "Stage 36"). The planner's observation still records the student's own action.
"""

from __future__ import annotations

import logging
from collections import deque
from dataclasses import dataclass, replace

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.rotations import axis_angle_matrix, quat_to_matrix, rot_z, yaw_of_quat
from planner.alpha_track import JOINTS, AlphaTracker
from planner.kinematics import arm_kinematics
from planner.observations import ARM_Q_IN_JOINTS
from planner.scripted import handle_frame
from robots import spec

log = logging.getLogger(__name__)

#: ``knob_centre_m``: the most the EE target is moved along the grasp's free axis [m] (about a
#: knob head's radius), and the largest cosine of the handle's motion with that axis at which
#: the knob's place along it is taken to stay.
KNOB_CENTRE_SHIFT_MAX_M = 0.03
KNOB_CENTRE_MOTION_MAX = 0.3
#: ``knob_centre_along_hinge``: the least cosine of the hinge axis (from alpha) with the free axis.
KNOB_CENTRE_HINGE_COS = 0.8
#: ``back_follow``: the least speed [m/s] at which the held handle comes toward the base.
BACK_FOLLOW_MIN_MPS = 0.01
#: ``finish_still_steps``: the finisher's grasp point lies this far behind the handle centre [m]
#: (the feedback teacher's ``depth_m``).
FINISH_DEPTH_M = 0.004
#: ... and on a long-sided handle at least this far from its ends [m] (a U-handle's posts).
FINISH_END_MARGIN_M = 0.02
#: ``wrist_follow``: a part open by less than this [rad] is taken as shut (no turn).
WRIST_FOLLOW_MIN_RAD = 1e-3


def _goal_world(cmd: Command, state: RobotState) -> np.ndarray:
    """The command's EE target in the world (it is sent in the base's heading frame)."""
    r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
    return np.asarray(state.base_pos_world, dtype=float) + r_wh @ np.asarray(cmd.ee_pos_m, dtype=float)


def _with_goal(cmd: Command, state: RobotState, goal: np.ndarray, close: bool | None = None) -> Command:
    """``cmd`` with its EE target set to the world point ``goal`` (and its gripper to ``close``)."""
    r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
    ee_pos = r_wh.T @ (goal - np.asarray(state.base_pos_world, dtype=float))
    return replace(cmd, ee_pos_m=ee_pos, gripper_close=cmd.gripper_close if close is None else close)


@dataclass(frozen=True)
class PullAssistConfig:
    """Attributes:
    lead_min_m: the shortest lead [m] of a held outward pull (the teacher's is 0.06).
    lead_max_m: the longest lead [m] of a held outward pull, at least ``lead_min_m``: a student
        held back by ``close_pin_steps`` while the fingers close commands its EE well out, and
        that lead, sent whole once the pull starts, throws the EE out along the frictionless pads
        and the handle past the tip hooks (docs/planner.md, "Stage 36"); 0: not capped.
    settle_steps: the gripper command must have been "close" more than this many steps before
        a pull counts as held.
    settle_mps: ... and the fingers must close no faster than this [m/s] (from open they take
        0.3-0.5 s to close on a handle, at 0.1-0.16 m/s near the end). A handle that swings
        open jiggles the closed fingers by up to about 1 mm a step (0.03-0.06 m/s); below 0.1
        that still counts as held (0.02 until "Stage 33" ended the hold at every jiggle, so a
        student letting go of a swinging bar was not held back).
    hold_finger_min_m: ... and stop farther apart than this [m]. The fingers' closed stop on
        the tracker is 17 mm apart (``controllers.ideal``), and on the legged robot a held
        U-handle reads 16 mm: as thin as the thinner grips (U-handles 12-24 mm), so the gap
        cannot tell a grasp from a miss; 0: not asked.
    pass_below: a lead whose cosine with the closed panel's outward normal is below this passes
        unchanged (pressing into the handle, as the close phase does, pushing the part shut, or
        pushing along the panel).
    outward_floor: the lead's outward part is raised to at least this, against its part in the
        panel's plane (a unit direction split in two): a stalled student that pushes along the
        panel is turned to pull out of it as well, the way every part's handle starts to move
        (1: at least 45 degrees out of the plane; 0: the student's own direction).
    window_steps: steps over which the EE's recent motion is taken.
    motion_min_m: the EE must have moved this far [m] over the window for its motion to steer.
    follow_weight: weight of the motion's direction against the student's (0: lengthen only).
    hold_steps: while a held pull moves the handle out (the EE moved ``motion_min_m`` out of the
        panel over the window), a student command to let go is held back for up to this many
        steps, the pull going on along the motion (0: never held back). A student on the
        legged robot was seen letting go of a side door a quarter open while it still swung
        (docs/planner.md, "Stage 29").
    speed_max_mps: while the EE moves faster than this over the window [m/s], the lead is
        shortened in proportion, so a part that swings open fast is not flung out of a loose
        grip (0: never).
    knob_centre_m: on a knob, while the gripper is commanded closed, the EE target's part along
        the grasp's free axis (the EE's z: across the fingers' closing axis and the approach)
        is set to the closed knob centre's, while the EE is within this distance [m] of that
        centre, or the handle's motion runs across that axis (a side door's or a drawer's knob
        keeps its height, a flap's its lateral place); 0: off. The fingers' pads are 24 mm
        tall and frictionless: a knob's round head pinched 15 mm off its centre is squeezed out
        of them as the pull starts (docs/planner.md, "Stage 31").
    knob_centre_along_hinge: ... and only where the planner's alpha (passed to the call) puts the
        hinge axis along that free axis (cosine at least ``KNOB_CENTRE_HINGE_COS``): a revolute
        part's handle keeps its place along the hinge axis, so a side door's knob pinched across
        the fingers' height stays at its height, and a flap's pinched the same way does not.
        Without an alpha it is not asked.
    back_x_m: while the gripper is commanded closed and the measured EE is nearer the base than
        this along its x [m], the base velocity command's forward part is set to at most
        ``-back_gain_per_s`` times the shortfall (at most ``back_max_mps`` back); 0: off
        (docs/planner.md, "Stage 32").
    back_gain_per_s: see ``back_x_m`` [1/s].
    back_max_mps: see ``back_x_m`` [m/s]; also the most ``back_follow`` sends the base back.
    back_follow: while a held pull moves the handle toward the robot (the EE's motion over the
        window, out of the closed panel, has a part against the base's heading of more than
        ``BACK_FOLLOW_MIN_MPS``) and not up (``back_follow_rise_max``), the base velocity
        command's forward part is set to at most this times that part of the handle's velocity
        (at most ``back_max_mps`` back): the base walks back with the handle from the pull's
        first steps, where ``back_x_m`` waits for the EE to come in. A wide side door swings
        20-25 degrees within half a second of the pull's start and stops against the front of
        the trunk, which stands in its path (docs/planner.md, "Stage 35"). Above 1 it makes up
        for the trot's lag behind the command; 0: off (as before "Stage 35").
    back_follow_rise_max: the largest upward part of the handle's unit motion that
        ``back_follow`` follows (0.2: about 12 degrees up; 1: any). A top-hinged flap's handle
        comes out and up, and a base that backs away from it leaves the rising handle out of
        the arm's reach: on the training screen such flaps opened 0.58 -> 0.48 on average when
        it was followed (docs/planner.md, "Stage 35").
    hold_min_x_m: a held-back release passes once the measured EE is nearer the base than this
        along its x [m]. The base walks back once the EE is nearer than ``back_x_m``, and the
        nearest a held handle came in traced pulls was about 0.30 m; an EE whose handle has left
        the fingers, carried on along its own motion by the hold, ends over the robot's back
        (docs/planner.md, "Stage 33"); 0: off.
    roll_snap_m: on a handle with a long side, while the measured EE is within this distance
        [m] of the closed handle's centre or the gripper is commanded closed (a flap's or a
        drawer's handle, and a side door's vertical one, keep their long axis's direction as the
        part opens), an EE orientation command whose z axis makes with the handle's long
        axis (in the plane across the approach) a cosine below ``roll_snap_cos`` is turned a
        quarter turn about its approach axis (x), the way that brings z nearest the long axis
        as :func:`planner.scripted.handle_frame` signs it (the teacher's grasp); 0: off.
    roll_snap_cos: see ``roll_snap_m``.
    close_pin_steps: on a handle with a long side (a bar or a U-handle, not a knob), for up to
        this many steps after the gripper command turns to "close", while the fingers are still
        closing (the held test above not yet met), the EE target is kept from moving out of the
        closed panel past the deepest the EE has been since then: the student starts its pull
        while the fingers close, so the handle slides along the frictionless pads to the
        fingertips before they meet, and the tip hooks close on its front instead of behind it.
        A knob's thin head held that deep slides to the hooks once the pull starts and leaves
        the pads along their free axis, so knobs are left alone
        (docs/planner.md, "Stage 36"); 0: off.
    finish_still_steps: while the student's gripper command is open and its measured EE lies at
        most ``finish_still_m`` from where it was this many steps before, within ``finish_near_m``
        in front of the closed handle's centre along the panel normal (from 4 mm behind it) and
        ``finish_across_m`` of its normal line, the EE target is set to the grasp point, 4 mm
        behind the centre (the feedback teacher's ``depth_m``), until the EE leaves that region
        or the student closes; 0: off. On a long-sided handle the region is ``finish_across_m``
        of its long axis, between its ends, and the grasp point lies at the EE's place along it
        (at least ``FINISH_END_MARGIN_M`` from the ends). The student was seen waiting there, aligned and open,
        for the rest of an episode (docs/planner.md, "Stage 38").
    finish_near_m, finish_across_m, finish_still_m: see ``finish_still_steps`` [m].
    finish_close_m: ... and once the EE is within this of the centre along the normal (the
        feedback teacher's ``close_m``) the gripper is closed, and kept closed against the
        student's "open" for ``finish_latch_steps`` steps: the EE target on the grasp point
        for the close's first ``settle_steps`` steps (the fingers closing), then ``lead_min_m`` out of the
        closed panel (the held-pull filters then lengthen and turn it as for the student's own
        pull, and ``hold_steps`` keeps a handle that still comes out held past the latch); a
        close of the student's own ends the latch; 0: the EE is sent on, never closed.
    finish_latch_steps: see ``finish_close_m``.
    wrist_follow: on a handle with a long side, while the gripper is commanded closed, the EE
        orientation command is turned about the hinge by this times the angle the part is
        open by, as :class:`planner.alpha_track.AlphaTracker` (its defaults; fed the actor's alpha
        and the EE) takes the joint and follows the held handle round it; a slide, nothing. The
        student does not turn its EE as a side door turns (within 5 deg while the door swings 45
        deg open in 0.2 s), and the handle slides out of the fingers (docs/planner.md, "Stage
        41"); 0: off.
    """

    lead_min_m: float = 0.05
    settle_steps: int = 10
    settle_mps: float = 0.1
    hold_finger_min_m: float = 0.0
    pass_below: float = 0.2
    outward_floor: float = 0.0
    window_steps: int = 10
    motion_min_m: float = 0.005
    follow_weight: float = 0.5
    hold_steps: int = 150
    speed_max_mps: float = 0.0
    knob_centre_m: float = 0.08
    knob_centre_along_hinge: bool = True
    back_x_m: float = 0.4
    back_gain_per_s: float = 2.0
    back_max_mps: float = 0.3
    back_follow: float = 1.5
    back_follow_rise_max: float = 0.2
    hold_min_x_m: float = 0.2
    roll_snap_m: float = 0.1
    roll_snap_cos: float = 0.5
    close_pin_steps: int = 30
    lead_max_m: float = 0.06
    finish_still_steps: int = 50
    finish_near_m: float = 0.15
    finish_across_m: float = 0.03
    finish_still_m: float = 0.01
    finish_close_m: float = 0.02
    finish_latch_steps: int = 75
    wrist_follow: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 < self.lead_min_m <= 0.15:
            raise ConfigError(f"pull assist lead_min_m {self.lead_min_m}: in (0, 0.15] m")
        if self.lead_max_m != 0.0 and not self.lead_min_m <= self.lead_max_m <= 1.0:
            raise ConfigError(
                f"pull assist lead_max_m {self.lead_max_m}: 0 (not capped) or in [lead_min_m, 1] m"
                f" (lead_min_m {self.lead_min_m})"
            )
        if not -1.0 <= self.pass_below <= 1.0:
            raise ConfigError(f"pull assist pass_below {self.pass_below}: a cosine in [-1, 1]")
        if self.outward_floor < 0.0:
            raise ConfigError(f"pull assist outward_floor {self.outward_floor}: >= 0")
        if not 0.0 <= self.follow_weight <= 1.0:
            raise ConfigError(f"pull assist follow_weight {self.follow_weight}: in [0, 1]")
        if self.settle_steps < 1:
            raise ConfigError(f"pull assist settle_steps {self.settle_steps}: >= 1")
        if self.window_steps < 1:
            raise ConfigError(f"pull assist window_steps {self.window_steps}: >= 1")
        if self.hold_steps < 0:
            raise ConfigError(f"pull assist hold_steps {self.hold_steps}: >= 0")
        if self.speed_max_mps < 0.0:
            raise ConfigError(f"pull assist speed_max_mps {self.speed_max_mps}: >= 0")
        if self.knob_centre_m < 0.0:
            raise ConfigError(f"pull assist knob_centre_m {self.knob_centre_m}: >= 0")
        if not 0.0 <= self.hold_min_x_m <= 1.0:
            raise ConfigError(f"pull assist hold_min_x_m {self.hold_min_x_m}: in [0, 1] m")
        if not 0.0 <= self.roll_snap_m <= 1.0:
            raise ConfigError(f"pull assist roll_snap_m {self.roll_snap_m}: in [0, 1] m")
        if not 0.0 <= self.roll_snap_cos <= 1.0:
            raise ConfigError(f"pull assist roll_snap_cos {self.roll_snap_cos}: a cosine in [0, 1]")
        if self.close_pin_steps < 0:
            raise ConfigError(f"pull assist close_pin_steps {self.close_pin_steps}: >= 0")
        if not 0.0 <= self.back_follow <= 5.0:
            raise ConfigError(f"pull assist back_follow {self.back_follow}: in [0, 5]")
        if not -1.0 <= self.back_follow_rise_max <= 1.0:
            raise ConfigError(f"pull assist back_follow_rise_max {self.back_follow_rise_max}: in [-1, 1]")
        if self.finish_still_steps < 0 or self.finish_latch_steps < 0:
            raise ConfigError(
                f"pull assist finish_still_steps {self.finish_still_steps} / finish_latch_steps"
                f" {self.finish_latch_steps}: >= 0"
            )
        for name in ("finish_near_m", "finish_across_m", "finish_still_m", "finish_close_m"):
            if not 0.0 <= getattr(self, name) <= 0.3:
                raise ConfigError(f"pull assist {name} {getattr(self, name)}: in [0, 0.3] m")
        if not 0.0 <= self.wrist_follow <= 1.5:
            raise ConfigError(f"pull assist wrist_follow {self.wrist_follow}: in [0, 1.5]")
        if not 0.0 <= self.back_x_m <= 1.0:
            raise ConfigError(f"pull assist back_x_m {self.back_x_m}: in [0, 1] m")
        if self.back_gain_per_s <= 0.0 or not 0.0 < self.back_max_mps <= 1.0:
            raise ConfigError(
                f"pull assist back_gain_per_s {self.back_gain_per_s} / back_max_mps {self.back_max_mps}:"
                " > 0 and in (0, 1] m/s"
            )


class PullAssist:
    """:mod:`planner.pull_assist`'s filter for one robot; :meth:`reset` at every episode start.

    Attributes:
        active_steps: steps of the episode on which it set a held pull's lead or held a release back.
        held_releases: steps of the episode whose "open" command it held back.
        centred_steps: steps of the episode whose EE target it moved onto a knob's centre.
        backed_steps: steps of the episode whose base command it turned back (``back_x_m``,
            ``back_follow``).
        rolled_steps: steps of the episode whose EE orientation it turned a quarter turn
            (``roll_snap_m``).
        pinned_steps: steps of the episode whose EE target it kept from pulling out while the
            fingers closed (``close_pin_steps``).
        finished_steps: steps of the episode whose EE target it sent onto the grasp point of a
            handle the student stood still in front of, or whose close it kept
            (``finish_still_steps``).
        finish_closes: closes it sent there (``finish_close_m``).
        wrist_followed_steps: steps of the episode whose EE orientation it turned with the part
            (``wrist_follow``).
    """

    control_dt_s = 0.02

    def __init__(self, config: PullAssistConfig | None = None) -> None:
        self.config = config or PullAssistConfig()
        self.kin = arm_kinematics()
        self._normal: np.ndarray | None = None
        self._knob_centre: np.ndarray | None = None
        self._bar: tuple[np.ndarray, np.ndarray] | None = None  # a long-sided handle's (centre, long axis)
        self._grasp_motion: np.ndarray | None = None  # the handle's last outward motion in this grasp
        self._recent: deque[np.ndarray] = deque(maxlen=self.config.window_steps + 1)
        self._closed_steps = 0
        self._prev_finger: float | None = None
        self._moving_out: np.ndarray | None = None
        self._handle_vel: np.ndarray | None = None  # a held handle's velocity over the window [m/s], world
        self._close_anchor: np.ndarray | None = None  # the deepest EE since the command turned to "close", world
        self._held = 0
        self._still: deque[np.ndarray] = deque(maxlen=max(1, self.config.finish_still_steps) + 1)
        self._finishing = False
        self._latch = 0  # steps left of a close the finisher sent (finish_close_m)
        self._hc: np.ndarray | None = None  # the closed handle's centre, world
        self._bar_half = 0.0  # a long-sided handle's half length along its long axis [m]
        self._grasp: np.ndarray | None = None  # the finisher's grasp point, world
        self._fk_state: RobotState | None = None  # the state whose arm pose _fk_pose holds
        self._fk_pose: tuple[np.ndarray, np.ndarray] | None = None
        self.active_steps = 0
        self.held_releases = 0
        self.centred_steps = 0
        self.backed_steps = 0
        self.rolled_steps = 0
        self.pinned_steps = 0
        self.finished_steps = 0
        self.finish_closes = 0
        self.wrist_followed_steps = 0
        self._tracker: AlphaTracker | None = None
        self._perception: ObjectPerception | None = None

    def reset(self, perception: ObjectPerception) -> None:
        has_object = bool(np.any(perception.handle_corners_world) or np.any(perception.panel_corners_world))
        frame = handle_frame(perception) if has_object else None
        self._normal = None if frame is None else frame.normal
        self._knob_centre = None if frame is None or not frame.knob else frame.centre
        self._bar = None if frame is None or frame.knob else (frame.centre, frame.long_axis)
        self._recent.clear()
        self._closed_steps, self._prev_finger = 0, None
        self._moving_out, self._held, self._grasp_motion = None, 0, None
        self._handle_vel, self._close_anchor = None, None
        self._hc = None if frame is None else frame.centre
        self._bar_half = 0.0
        if self._bar is not None:
            corners = np.asarray(perception.handle_corners_world, dtype=float)
            self._bar_half = float(np.max(np.abs((corners - self._bar[0]) @ self._bar[1])))
        self._grasp = None
        self._still.clear()
        self._finishing, self._latch = False, 0
        self.finished_steps = 0
        self.finish_closes = 0
        self.active_steps = 0
        self.held_releases = 0
        self.centred_steps = 0
        self.backed_steps = 0
        self.rolled_steps = 0
        self.pinned_steps = 0
        self.wrist_followed_steps = 0
        # wrist_follow's tracker needs the robot's side of the panel: reset on the first step.
        self._tracker = AlphaTracker() if self.config.wrist_follow > 0.0 and self._bar is not None else None
        self._perception = perception

    def _arm(self, state: RobotState) -> tuple[np.ndarray, np.ndarray]:
        """The EE's position and rotation in the base frame, read once per state (a step's
        filters all ask for it)."""
        if state is not self._fk_state or self._fk_pose is None:
            self._fk_state, self._fk_pose = state, self.kin.fk(state.joint_pos[ARM_Q_IN_JOINTS[:6]])
        return self._fk_pose

    def ee_world(self, state: RobotState) -> np.ndarray:
        p_b, _ = self._arm(state)
        return np.asarray(state.base_pos_world, dtype=float) + quat_to_matrix(state.base_quat_xyzw) @ p_b

    def __call__(self, cmd: Command, state: RobotState, alpha_b: np.ndarray | None = None) -> Command:
        """``cmd`` with its EE position changed where a held outward pull is under way, where
        it closes on a knob off the knob's centre, or where the student stands still in front of
        the handle (``finish_still_steps``); ``alpha_b``: the alpha the planner's
        actor sees (base frame), for ``knob_centre_along_hinge``."""
        if self._tracker is not None:
            self._track(state, alpha_b)
        if self.config.finish_still_steps > 0 and self._hc is not None and self._normal is not None:
            cmd = self._finished(cmd, state)
        out = self._assist(cmd, state)
        if self.config.roll_snap_m > 0.0 and self._bar is not None:
            out = self._rolled(out, state)
        if self._tracker is not None and out.gripper_close:
            out = self._wrist_followed(out, state)
        if not out.gripper_close:
            self._grasp_motion = None
            return out
        if self.config.knob_centre_m > 0.0 and self._knob_centre is not None:
            out = self._centred(out, state, alpha_b)
        if self.config.back_x_m > 0.0 or self.config.back_follow > 0.0:
            out = self._backed(out, state)
        return out

    def _track(self, state: RobotState, alpha_b: np.ndarray | None) -> None:
        """Feed ``wrist_follow``'s tracker this step's alpha, EE and finger gap."""
        assert self._tracker is not None and self._perception is not None
        if self._tracker.hyp is None:
            try:
                self._tracker.reset(
                    self._perception.handle_corners_world,
                    self._perception.panel_corners_world,
                    state.base_pos_world[:2],
                )
            except ValueError as e:  # a panel with no side near the vertical: no hinge to follow
                log.warning("pull assist wrist_follow off for this episode: %s", e)
                self._tracker = None
                return
        p_b, _ = self._arm(state)
        finger = spec.finger_gap_m(state.joint_pos)
        alpha = np.array([0.0, 0.0, -1.0]) if alpha_b is None else np.asarray(alpha_b, dtype=float)
        rot = quat_to_matrix(state.base_quat_xyzw)
        self._tracker(alpha, np.asarray(state.base_pos_world, dtype=float), rot, p_b, finger)

    def _wrist_followed(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` with its EE orientation turned about the tracked hinge by ``wrist_follow``
        times the angle the tracker keeps for it (``wrist_follow``)."""
        t = self._tracker
        assert t is not None and t.hyp is not None
        if t.joint == JOINTS.index("slide") or t.angles[t.joint] < WRIST_FOLLOW_MIN_RAD:
            return cmd
        r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
        turn = axis_angle_matrix(t.hyp.axes[t.joint], self.config.wrist_follow * float(t.angles[t.joint]))
        r_w = turn @ r_wh @ quat_to_matrix(cmd.ee_quat_xyzw)
        self.wrist_followed_steps += 1
        return replace(cmd, ee_quat_xyzw=Rotation.from_matrix(r_wh.T @ r_w).as_quat())

    def _finished(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` with its EE target sent onto the grasp point where the student, its gripper open,
        has stood still in front of the handle (``finish_still_steps``), and closed there
        (``finish_close_m``), the close then kept for ``finish_latch_steps``."""
        cfg = self.config
        assert self._hc is not None and self._normal is not None
        if cmd.gripper_close:
            self._still.clear()
            self._finishing, self._latch = False, 0
            return cmd
        ee = self.ee_world(state)
        if self._latch > 0 and self._grasp is not None:
            self._latch -= 1
            self.finished_steps += 1
            if self._closed_steps > cfg.settle_steps:  # the fingers have closed: pull out of the panel
                return _with_goal(cmd, state, ee + cfg.lead_min_m * self._normal, close=True)
            return _with_goal(cmd, state, self._grasp, close=True)
        e = ee - self._hc
        along = float(e @ self._normal)
        grasp = self._grasp_point(e, along)
        self._still.append(ee)
        if grasp is None or not -FINISH_DEPTH_M <= along <= cfg.finish_near_m:
            self._still.clear()
            self._finishing = False
            return cmd
        if not self._finishing:
            if len(self._still) <= cfg.finish_still_steps:
                return cmd
            if float(np.linalg.norm(ee - self._still[0])) > cfg.finish_still_m:
                return cmd
            self._finishing = True
        self.finished_steps += 1
        self._grasp = grasp
        close = cfg.finish_close_m > 0.0 and along <= cfg.finish_close_m
        if close:
            self._latch = cfg.finish_latch_steps
            self.finish_closes += 1
            self._finishing = False
            self._still.clear()
        return _with_goal(cmd, state, grasp, close=close or None)

    def _grasp_point(self, e: np.ndarray, along: float) -> np.ndarray | None:
        """The finisher's grasp point for an EE at ``e`` from the handle centre (``along`` the
        normal), 4 mm behind the handle: on a knob its centre, on a long-sided handle the point
        of its long axis nearest the EE (at least ``FINISH_END_MARGIN_M`` from its ends);
        ``None`` where the EE is farther than ``finish_across_m`` across that line or axis, or
        beyond a long handle's ends."""
        assert self._hc is not None and self._normal is not None
        off = e - along * self._normal
        at = self._hc - FINISH_DEPTH_M * self._normal
        if self._bar is None:
            return at if float(np.linalg.norm(off)) <= self.config.finish_across_m else None
        long_axis = self._bar[1]
        s = float(off @ long_axis)
        if abs(s) > self._bar_half or float(np.linalg.norm(off - s * long_axis)) > self.config.finish_across_m:
            return None
        reach = max(self._bar_half - FINISH_END_MARGIN_M, 0.0)
        return at + float(np.clip(s, -reach, reach)) * long_axis

    def _rolled(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` with its EE orientation turned a quarter turn about its approach axis where its
        z axis lies across a long-sided handle's long axis (``roll_snap_m``)."""
        cfg = self.config
        assert self._bar is not None
        centre, long_axis = self._bar
        if not cmd.gripper_close and float(np.linalg.norm(self.ee_world(state) - centre)) > cfg.roll_snap_m:
            return cmd
        r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
        r_w = r_wh @ quat_to_matrix(cmd.ee_quat_xyzw)
        x, y, z = r_w[:, 0], r_w[:, 1], r_w[:, 2]
        across = long_axis - float(long_axis @ x) * x
        size = float(np.linalg.norm(across))
        if size < 1e-6 or abs(float(z @ across)) >= cfg.roll_snap_cos * size:
            return cmd  # approached along the long axis, or z already along it
        # A quarter turn about x takes z to +y or -y; take the one along the long axis.
        turned = np.column_stack([x, -z, y]) if float(y @ across) >= 0.0 else np.column_stack([x, z, -y])
        self.rolled_steps += 1
        quat = Rotation.from_matrix(r_wh.T @ turned).as_quat()
        return replace(cmd, ee_quat_xyzw=quat)

    def _backed(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` with the base sent back while the EE is pulled in near the base (``back_x_m``)
        or the held handle comes toward it (``back_follow``)."""
        cfg = self.config
        vx = 0.0
        if cfg.back_x_m > 0.0:
            p_b, _ = self._arm(state)
            short = cfg.back_x_m - float(p_b[0])
            if short > 0.0:
                vx = -min(cfg.back_max_mps, cfg.back_gain_per_s * short)
        vel = self._handle_vel
        if (
            cfg.back_follow > 0.0
            and vel is not None
            and float(vel[2]) <= cfg.back_follow_rise_max * float(np.linalg.norm(vel))
        ):
            heading = rot_z(yaw_of_quat(state.base_quat_xyzw))[:, 0]
            toward = float(vel @ heading)
            if toward < -BACK_FOLLOW_MIN_MPS:
                vx = min(vx, -min(cfg.back_max_mps, -cfg.back_follow * toward))
        if vx >= 0.0 or float(cmd.base_vel[0]) <= vx:
            return cmd
        self.backed_steps += 1
        base_vel = np.array(cmd.base_vel, dtype=float)
        base_vel[0] = vx
        return replace(cmd, base_vel=base_vel)

    def _centred(self, cmd: Command, state: RobotState, alpha_b: np.ndarray | None) -> Command:
        """``cmd`` with its EE target moved along the grasp's free axis onto the knob centre."""
        cfg = self.config
        assert self._knob_centre is not None
        p_b, r_b = self._arm(state)
        r_base = quat_to_matrix(state.base_quat_xyzw)
        base = np.asarray(state.base_pos_world, dtype=float)
        ee = base + r_base @ p_b
        free = r_base @ r_b[:, 2]
        if self._moving_out is not None:
            self._grasp_motion = self._moving_out
        motion = self._grasp_motion
        near = float(np.linalg.norm(ee - self._knob_centre)) <= cfg.knob_centre_m
        if not near and (motion is None or abs(float(motion @ free)) > KNOB_CENTRE_MOTION_MAX):
            return cmd
        if cfg.knob_centre_along_hinge and alpha_b is not None and self._normal is not None:
            a = r_base @ np.asarray(alpha_b, dtype=float)
            a_in = a - float(a @ self._normal) * self._normal
            hinge = np.cross(self._normal, a_in)
            size = float(np.linalg.norm(hinge))
            if size < 1e-9 or abs(float(hinge @ free)) < KNOB_CENTRE_HINGE_COS * size:
                return cmd
        goal = _goal_world(cmd, state)
        shift = float(np.clip((self._knob_centre - goal) @ free, -KNOB_CENTRE_SHIFT_MAX_M, KNOB_CENTRE_SHIFT_MAX_M))
        if shift == 0.0:
            return cmd
        self.centred_steps += 1
        return _with_goal(cmd, state, goal + shift * free)

    def _assist(self, cmd: Command, state: RobotState) -> Command:
        cfg = self.config
        if not cmd.gripper_close and self._moving_out is not None and self._held < cfg.hold_steps:
            return self._hold(cmd, state)
        self._held = 0
        finger = spec.finger_gap_m(state.joint_pos)
        speed = 0.0 if self._prev_finger is None else abs(finger - self._prev_finger) / self.control_dt_s
        self._closed_steps = self._closed_steps + 1 if cmd.gripper_close else 0
        self._prev_finger = finger
        holding = self._closed_steps > cfg.settle_steps and finger >= cfg.hold_finger_min_m and speed < cfg.settle_mps
        self._moving_out = self._handle_vel = None
        if self._closed_steps == 0 or cfg.close_pin_steps == 0:
            self._close_anchor = None
        elif self._bar is not None and self._normal is not None:
            ee = self.ee_world(state)
            if self._close_anchor is None or float((ee - self._close_anchor) @ self._normal) < 0.0:
                self._close_anchor = ee  # the deepest the EE has been into the panel since the command turned
        if not holding or self._normal is None:
            self._recent.clear()
            if cmd.gripper_close and self._bar is not None and 0 < self._closed_steps <= cfg.close_pin_steps:
                return self._pinned(cmd, state)
            return cmd
        ee = self.ee_world(state)
        m, ee_speed = self._motion_out(ee)
        if m is not None:
            self._handle_vel = ee_speed * m
        lead = _goal_world(cmd, state) - ee
        length = float(np.linalg.norm(lead))
        if length < 1e-6 or float(lead @ self._normal) < cfg.pass_below * length:
            return cmd  # pressing into the panel: closing on the handle, or pushing the part shut
        u = lead / length
        out = float(u @ self._normal)
        if out < cfg.outward_floor:
            u = u + (cfg.outward_floor - out) * self._normal
            u = u / float(np.linalg.norm(u))
        if m is not None:
            self._moving_out = m
            if cfg.follow_weight > 0.0:
                u = (1.0 - cfg.follow_weight) * u + cfg.follow_weight * m
                u = u / max(float(np.linalg.norm(u)), 1e-9)
        reach = max(length, cfg.lead_min_m)
        if cfg.lead_max_m > 0.0:
            reach = min(reach, cfg.lead_max_m)
        if cfg.speed_max_mps > 0.0 and ee_speed > cfg.speed_max_mps:
            reach *= cfg.speed_max_mps / ee_speed
        self.active_steps += 1
        return _with_goal(cmd, state, ee + reach * u)

    def _pinned(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` with its EE target's part out of the closed panel kept at most at the deepest the
        EE has been since the command turned to "close" (``close_pin_steps``): the fingers close
        before the pull."""
        assert self._normal is not None and self._close_anchor is not None
        goal = _goal_world(cmd, state)
        out = float((goal - self._close_anchor) @ self._normal)
        if out <= 0.0:
            return cmd
        self.pinned_steps += 1
        return _with_goal(cmd, state, goal - out * self._normal)

    def _motion_out(self, ee: np.ndarray) -> tuple[np.ndarray | None, float]:
        """Record ``ee``; the unit direction of its motion over the window where that is at
        least ``motion_min_m`` and out of the closed panel (the handle comes out, as an opening
        part's does), else ``None``; and its mean speed over the window [m/s]."""
        assert self._normal is not None
        self._recent.append(ee)
        motion = ee - self._recent[0]
        moved = float(np.linalg.norm(motion))
        speed = moved / (self.control_dt_s * max(1, len(self._recent) - 1))
        if moved >= self.config.motion_min_m and float(motion @ self._normal) > 0.0:
            return motion / moved, speed
        return None, speed

    def _hold(self, cmd: Command, state: RobotState) -> Command:
        """``cmd`` kept closed, its EE target ``lead_min_m`` on along the handle's motion, while
        that motion goes on out of the panel; once it stops the student's "open" passes."""
        cfg = self.config
        ee = self.ee_world(state)
        m, speed = self._motion_out(ee)
        if cfg.hold_min_x_m > 0.0 and float(self._arm(state)[0][0]) < cfg.hold_min_x_m:
            m = None  # pulled in over the base: the handle is gone
        if m is None:
            self._moving_out, self._held, self._handle_vel = None, 0, None
            self._closed_steps = 0
            self._recent.clear()
            return cmd
        self._moving_out = m
        self._handle_vel = speed * m
        self._held += 1
        self.held_releases += 1
        self.active_steps += 1
        self._closed_steps += 1
        return _with_goal(cmd, state, ee + cfg.lead_min_m * self._moving_out, close=True)
