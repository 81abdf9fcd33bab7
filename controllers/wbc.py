"""Whole-body QP low level on Placo's ``DynamicsSolver``.

Every control period the QP solves, over ``x = [qdd (26), f_1..f_m (3 each)]``,

    min  sum_i w_i || J_i qdd + Jdot_i qd - a_i* ||^2 + w_tau ||tau_j||^2 + w_f sum ||f_c||^2
    s.t. M qdd + h + D qd + F(qd) - sum_c J_c^T f_c - J_ee^T f_ext = S^T tau   (floating base unactuated)
         J_c qdd + Jdot_c qd = -kd_c J_c qd         for every stance foot c (hard)
         f_c,z >= 0,  |f_c,x|, |f_c,y| <= mu f_c,z  (pyramidal friction cone)
         |tau_j| <= tau_max,j                       (motor limits)
         joint-limit braking on qdd (Placo's ``qd_max = sqrt(2 (q_max - q) qdd_safe)``)

with task accelerations ``a* = ddx_ref + kp (x_ref - x) + kd (dx_ref - dx)``.
``D`` and ``F`` are the joints' viscous damping and a smoothed dry friction
from :mod:`robots.spec` (the arm's are large), passed as Placo's
``extra_force``; the armature and the implicit damping term ``D dt`` enter the
mass matrix as rotor inertia. The output is pure torque (no joint PD on top);
the gripper finger is driven by :mod:`controllers.gripper` instead of the QP.

Tasks (defaults of :class:`WbcConfig`; kp [1/s^2], kd [1/s], weight [cost] / [task unit / s^2]^2):

==================  =====================================  =====  ====  ======
task                target                                 kp     kd    weight
==================  =====================================  =====  ====  ======
stance feet         touch-down point (world)               100    20    hard
swing feet          swing trajectory (world)               900    60    10
trunk position      integrated command (x, y), height (z)  400    40    100
trunk orientation   roll = pitch = 0, integrated yaw       400    40    100
EE position         command, heading frame -> world        900    60    10
EE orientation      command, heading frame -> world        400    40    1
leg posture         nominal stance joints                  100    20    1e-3
arm posture         folded arm (see grasp_wrist_yaw)       25     10    0.05
joint torques       0                                      -      -     1e-5 / [N m]^2
contact forces      0 (tangential: extra 1e-4)             -      -     1e-6 / [N]^2
==================  =====================================  =====  ====  ======

(the figures live in :class:`WbcConfig`; ``docs/controller.md`` lists them).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin
import placo

from controllers.gait import GaitConfig, TrotScheduler, foothold, swing_reference
from controllers.gripper import GripperConfig, gripper_force
from openheart.contracts import N_ACTUATORS, Command, JointCommand, RobotState
from openheart.errors import ConfigError
from openheart.rotations import rot_z, yaw_of_quat
from openheart.world import PHYSICS_DT_S
from robots import spec
from robots.loaders import placo_robot, standing_configuration

log = logging.getLogger(__name__)

#: Base velocity commands are clipped to this (vx [m/s], vy [m/s], yaw rate [rad/s]).
_MAX_BASE_VEL = np.array([1.0, 0.6, 1.5])

_ACT_IN_JOINTS = np.array([spec.JOINT_NAMES.index(n) for n in spec.ACTUATOR_NAMES])
_LEFT_FINGER_ACT = spec.ACTUATOR_NAMES.index("left_finger")
_LEFT_FINGER_JOINT = spec.JOINT_NAMES.index("left_finger")
_FOREARM_ROLL_JOINT = spec.JOINT_NAMES.index("forearm_roll")
_WRIST_ROTATE_JOINT = spec.JOINT_NAMES.index("wrist_rotate")


@dataclass(frozen=True)
class TaskGains:
    """PD gains and weight of one soft task.

    Attributes:
        kp: stiffness [1/s^2] (task acceleration per unit error).
        kd: damping [1/s].
        weight: QP weight [cost] / [task acceleration unit]^2.
    """

    kp: float
    kd: float
    weight: float


def critically_damped(kp: float, weight: float) -> TaskGains:
    """Gains with ``kd = 2 sqrt(kp)`` (critical damping of a unit-mass error)."""
    return TaskGains(kp=kp, kd=2.0 * float(np.sqrt(kp)), weight=weight)


@dataclass(frozen=True)
class WbcConfig:
    """Gains, weights and limits of the whole-body QP (units beside each).

    Attributes:
        control_dt_s: period of one QP [s] (a whole multiple of the physics step).
        trunk_height_m: commanded base height [m]; ``None`` uses the nominal stance.
        friction_mu: friction coefficient of the QP's cones (below the floor's 0.8-0.9 for margin).
        trunk_position, trunk_orientation: trunk tasks [m/s^2], [rad/s^2].
        ee_position, ee_orientation: EE tasks [m/s^2], [rad/s^2].
        swing_foot: swing-foot task [m/s^2].
        stance_foot: the hard stance-foot task pulls the foot back to where it touched down (MuJoCo's soft
            contacts let a loaded foot creep) [m/s^2]; its weight is unused (hard task).
        leg_posture, arm_posture: joint posture tasks [rad/s^2].
        torque_weight: regularisation of the joint torques [cost] / [N m]^2.
        force_weight: regularisation of the contact forces [cost] / [N]^2.
        tangential_force_weight: extra cost on the tangential contact forces [cost] / [N]^2 (keeps the
            internal forces between the feet small, so the feet do not creep apart).
        friction_smoothing_rad_s: velocity scale of the tanh dry-friction model [rad/s].
        friction_compensation: fraction of the dry friction fed forward.
        max_ref_lead_m, max_ref_lead_rad: how far the integrated trunk reference may lead the
            measured trunk before it is held back [m], [rad].
        qdd_safe_rad_s2: deceleration Placo assumes to brake before a joint limit [rad/s^2].
        ee_max_speed_mps, ee_max_rate_radps: the EE reference moves toward the command no faster
            than this [m/s], [rad/s] (a 50 Hz planner may jump).
        ee_max_lead_m, ee_max_lead_rad: the EE reference stays this close to the measured EE [m], [rad],
            so an unreachable target cannot wind the task error up.
        ee_force_gain_n_per_m_s: integral gain of the EE force estimate while the gripper is closed
            [N / (m s)]: the estimate enters the QP as the external EE wrench.
        ee_force_max_n: bound on the estimated EE force [N].
        ee_force_decay_s: time constant with which the estimate decays while the gripper is open [s].
        ee_force_leak_s: leak time constant of the estimate while the gripper is closed [s]: an
            error that persists because the EE is blocked (pressing on a handle, not pulled by it)
            winds the estimate up only to ``gain x error x leak`` (6000 N/m: the 45 N bound at 7.5 mm
            of error; the push part is bounded by ``ee_force_push_max_n``).
        ee_force_push_max_n: bound on the estimate's part that pushes the EE back toward the trunk
            [N] (horizontally, along the trunk-to-EE direction), the force a closed part or a wall
            gives when the EE presses on it. A handle resisting a pull gives the opposite sign.
            Compensating a push only makes the arm press harder on what blocks it: with the gripper
            closed on a part shut against the EE target, the estimate would wind up to
            ``ee_force_max_n``, the arm press on the part with 55-67 N for seconds, and the trunk sink
            until the rear feet lift (``docs/planner.md``, "Stage 37"). ``inf``: unbounded (before
            stage 37).
        ee_force_vertical: whether the estimate has a vertical component. Off by default: handle
            forces while pulling are mostly horizontal, and a vertical estimate against a rigid
            handle feeds back through the contact (the arm pushes down harder the more it is blocked).
        grasp_wrist_yaw: while the gripper is commanded closed on a horizontal pinch (the EE's z,
            the pads' free axis, within ``grasp_wrist_cos`` of vertical when the close began), the
            arm posture asks for ``wrist_rotate`` at +-90 degrees (the side it was on) and
            ``forearm_roll`` at the rest of their sum. Near a straight wrist the two turn about one
            axis, so the EE stays where it is while ``wrist_angle``'s axis turns upright: the EE's
            yaw, which a side door turns a pinched knob by, is then driven by the wrist rather
            than by the waist alone, whose azimuth runs the other way as the part swings toward
            its hinge (``docs/planner.md``, "Stage 32").
        grasp_wrist_cos: see ``grasp_wrist_yaw``.
        gait, gripper: sub-configurations.
    """

    control_dt_s: float = 0.002
    trunk_height_m: float | None = None
    friction_mu: float = 0.6
    trunk_position: TaskGains = TaskGains(kp=400.0, kd=40.0, weight=100.0)
    trunk_orientation: TaskGains = TaskGains(kp=400.0, kd=40.0, weight=100.0)
    ee_position: TaskGains = TaskGains(kp=900.0, kd=60.0, weight=10.0)
    ee_orientation: TaskGains = TaskGains(kp=400.0, kd=40.0, weight=1.0)
    swing_foot: TaskGains = TaskGains(kp=900.0, kd=60.0, weight=10.0)
    stance_foot: TaskGains = TaskGains(kp=100.0, kd=20.0, weight=0.0)
    leg_posture: TaskGains = TaskGains(kp=100.0, kd=20.0, weight=1e-3)
    arm_posture: TaskGains = TaskGains(kp=25.0, kd=10.0, weight=0.05)
    torque_weight: float = 1e-5
    force_weight: float = 1e-6
    tangential_force_weight: float = 1e-4
    friction_smoothing_rad_s: float = 0.05
    friction_compensation: float = 0.9
    max_ref_lead_m: float = 0.15
    max_ref_lead_rad: float = 0.4
    qdd_safe_rad_s2: float = 100.0
    ee_max_speed_mps: float = 0.6
    ee_max_rate_radps: float = 2.0
    ee_max_lead_m: float = 0.08
    ee_max_lead_rad: float = 0.4
    ee_force_gain_n_per_m_s: float = 3000.0
    ee_force_max_n: float = 45.0
    ee_force_decay_s: float = 0.2
    ee_force_leak_s: float = 2.0
    ee_force_push_max_n: float = 0.0
    ee_force_vertical: bool = False
    grasp_wrist_yaw: bool = True
    grasp_wrist_cos: float = 0.85
    gait: GaitConfig = field(default_factory=GaitConfig)
    gripper: GripperConfig = field(default_factory=GripperConfig)

    def __post_init__(self) -> None:
        if not 0.0 <= self.grasp_wrist_cos <= 1.0:
            raise ConfigError(f"grasp_wrist_cos {self.grasp_wrist_cos}: in [0, 1]")
        if not self.ee_force_push_max_n >= 0.0:
            raise ConfigError(f"ee_force_push_max_n {self.ee_force_push_max_n}: a force >= 0 [N] (inf: unbounded)")


@dataclass(frozen=True)
class StepInfo:
    """Diagnostics of the last step (for benchmarks and tests).

    Attributes:
        qp_s: time inside the QP solve [s].
        step_s: time of the whole step, state in -> torques out [s].
        success: whether the QP solved (otherwise the previous torques are reused).
        stance: (4,) feet treated as stance contacts, spec.FOOT_FRAMES order.
        walking: whether the trot is running.
    """

    qp_s: float
    step_s: float
    success: bool
    stance: np.ndarray
    walking: bool


def _quat_xyzw_to_matrix(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


class WholeBodyQP:
    """The default low level: stand / trot, EE pose, gripper, with a whole-body QP.

    Implements :class:`openheart.contracts.LowLevelController`.

    Args:
        control_dt_s: control period [s] (one QP per period).
        config: gains and weights; ``control_dt_s`` overrides ``config.control_dt_s``.
    """

    name = "qp"

    def __init__(
        self, control_dt_s: float = 0.002, config: WbcConfig | None = None, physics_dt_s: float = PHYSICS_DT_S
    ) -> None:
        cfg = config if config is not None else WbcConfig()
        if cfg.control_dt_s != control_dt_s:
            cfg = replace(cfg, control_dt_s=float(control_dt_s))
        self.config = cfg
        self.control_dt_s = float(control_dt_s)
        self.physics_dt_s = float(physics_dt_s)
        self.rejected_commands = 0
        self._last_good_command = Command.default()
        q0 = standing_configuration()
        self._height_m = cfg.trunk_height_m if cfg.trunk_height_m is not None else float(q0[2])
        self._scheduler = TrotScheduler(cfg.gait)
        self._build_solver(q0)
        self._expected_ee_force_heading_n = np.zeros(3)
        self._tau_prev = np.zeros(N_ACTUATORS)
        self.last_info = StepInfo(0.0, 0.0, True, np.ones(4, dtype=bool), False)
        self._p_ref = q0[:3].copy()
        self._yaw_ref = 0.0
        self._stance = np.ones(4, dtype=bool)
        self._touched = np.zeros(4, dtype=bool)
        self._liftoff = np.zeros((4, 3))
        self._anchor = np.zeros((4, 3))
        self._ee_ref_p: np.ndarray | None = None
        self._ee_ref_R: np.ndarray | None = None
        self._ee_force_est = np.zeros(3)
        self._omega_body = np.zeros(3)
        self._wrist_side = 0.0

    # -- construction ----------------------------------------------------------------
    def _build_solver(self, q0: np.ndarray) -> None:
        cfg = self.config
        robot = placo_robot()
        self._robot = robot
        damping = np.zeros(robot.model.nv)
        friction = np.zeros(robot.model.nv)
        for j in spec.JOINTS:
            # MuJoCo treats joint damping implicitly: it adds D dt_physics to the effective inertia.
            robot.set_rotor_inertia(j.name, j.armature + j.damping * self.physics_dt_s)
            vi = 6 + spec.JOINT_NAMES.index(j.name)
            damping[vi] = j.damping
            friction[vi] = j.frictionloss
        self._damping = damping
        for name in spec.GRIPPER_JOINT_NAMES:
            # The fingers are driven by the gripper law, not the QP: no braking constraint for them.
            robot.set_joint_limits(name, -1.0, 1.0)
        self._friction = friction * cfg.friction_compensation
        robot.state.q = q0
        robot.state.qd = np.zeros(robot.model.nv)
        robot.update_kinematics()

        solver = placo.DynamicsSolver(robot)
        solver.dt = cfg.control_dt_s
        solver.mask_fbase(False)
        solver.enable_torque_limits(True)
        solver.enable_joint_limits(True)
        solver.torque_cost = cfg.torque_weight
        for name in spec.JOINT_NAMES:
            solver.set_qdd_safe(name, cfg.qdd_safe_rad_s2)
        self._solver = solver

        self._foot_tasks = []
        self._contacts = []
        for foot in spec.FOOT_FRAMES:
            task = solver.add_position_task(foot, robot.get_T_world_frame(foot)[:3, 3])
            task.configure(foot, "hard", 1.0)
            task.kp = cfg.stance_foot.kp
            task.kd = cfg.stance_foot.kd
            contact = solver.add_unilateral_point_contact(task)
            contact.mu = cfg.friction_mu
            contact.weight_forces = cfg.force_weight
            contact.weight_tangentials = cfg.tangential_force_weight
            self._foot_tasks.append(task)
            self._contacts.append(contact)

        T_base = robot.get_T_world_frame(spec.BASE_FRAME)
        self._trunk_pos = solver.add_position_task(spec.BASE_FRAME, T_base[:3, 3])
        self._configure(self._trunk_pos, "trunk_position", cfg.trunk_position)
        self._trunk_ori = solver.add_orientation_task(spec.BASE_FRAME, np.eye(3))
        self._configure(self._trunk_ori, "trunk_orientation", cfg.trunk_orientation)

        T_ee = robot.get_T_world_frame(spec.EE_FRAME)
        self._ee_pos = solver.add_position_task(spec.EE_FRAME, T_ee[:3, 3])
        self._configure(self._ee_pos, "ee_position", cfg.ee_position)
        self._ee_ori = solver.add_orientation_task(spec.EE_FRAME, T_ee[:3, :3])
        self._configure(self._ee_ori, "ee_orientation", cfg.ee_orientation)

        pose = spec.standing_pose().joints_rad
        self._arm_pose = {n: pose[n] for n in spec.ARM_JOINT_NAMES}
        self._leg_posture = solver.add_joints_task()
        self._leg_posture.set_joints({n: pose[n] for n in spec.LEG_JOINT_NAMES})
        self._configure(self._leg_posture, "leg_posture", cfg.leg_posture)
        self._arm_posture = solver.add_joints_task()
        self._arm_target = dict(self._arm_pose)
        self._arm_posture.set_joints(self._arm_target)
        self._configure(self._arm_posture, "arm_posture", cfg.arm_posture)

        self._ee_wrench = solver.add_external_wrench_contact(spec.EE_FRAME, "world")
        self._ee_wrench.w_ext = np.zeros(6)
        self._ee_wrench.active = False

        # Nominal feet in the heading frame, for the footholds.
        p_b = T_base[:3, 3]
        self._nominal_feet = np.array([robot.get_T_world_frame(f)[:3, 3] - p_b for f in spec.FOOT_FRAMES])

    @staticmethod
    def _configure(task: placo.DynamicsTask, name: str, gains: TaskGains) -> None:
        task.configure(name, "soft", gains.weight)
        task.kp = gains.kp
        task.kd = gains.kd

    # -- public API --------------------------------------------------------------------
    def set_expected_ee_force(self, force_heading_n: np.ndarray) -> None:
        """The force the handle is expected to exert on the EE, heading frame [N] (3,).

        It enters the dynamics as a known external wrench, so the legs and the arm
        pre-compensate it instead of waiting for the tracking error.
        """
        self._expected_ee_force_heading_n = np.asarray(force_heading_n, dtype=np.float64).reshape(3).copy()

    def reset(self, state: RobotState) -> None:
        """Start from ``state``: the trunk reference is the measured pose, the gait stands."""
        self._scheduler.reset()
        self._p_ref = state.q[:3].copy()
        self._yaw_ref = yaw_of_quat(state.q[3:7])
        self._stance[:] = True
        self._touched[:] = False
        self._robot.state.q = state.q
        self._robot.update_kinematics()
        for k, (foot, task) in enumerate(zip(spec.FOOT_FRAMES, self._foot_tasks)):
            self._anchor[k] = self._robot.get_T_world_frame(foot)[:3, 3]
            self._configure(task, foot, self.config.stance_foot)
            task.configure(foot, "hard", 1.0)
            task.target_world = self._anchor[k]
            task.dtarget_world = np.zeros(3)
            task.ddtarget_world = np.zeros(3)
            self._contacts[k].active = True
        self._tau_prev = np.zeros(N_ACTUATORS)
        self._expected_ee_force_heading_n = np.zeros(3)
        self._ee_ref_p = None
        self._ee_ref_R = None
        self._ee_force_est = np.zeros(3)
        self._omega_body = np.zeros(3)
        self._last_good_command = Command.default()
        self._wrist_side = 0.0
        self._set_arm_target(self._arm_pose)

    def _sanitize(self, command: Command) -> Command:
        """The command to track: a non-finite one (or a degenerate quaternion) is rejected,
        counted and logged, and the last good command is kept; the quaternion is normalised."""
        qn = float(np.linalg.norm(command.ee_quat_xyzw)) if command.is_finite() else 0.0
        if qn < 0.5 or qn > 2.0:
            self.rejected_commands += 1
            if self.rejected_commands <= 5 or self.rejected_commands % 1000 == 0:
                log.warning(
                    "rejected command seq=%d (non-finite or bad quaternion); %d so far",
                    command.seq,
                    self.rejected_commands,
                )
            return self._last_good_command
        good = Command(
            ee_pos_m=command.ee_pos_m,
            ee_quat_xyzw=command.ee_quat_xyzw / qn,
            base_vel=np.clip(command.base_vel, -_MAX_BASE_VEL, _MAX_BASE_VEL),
            gripper_close=command.gripper_close,
            seq=command.seq,
            stamp_s=command.stamp_s,
        )
        self._last_good_command = good
        return good

    def _track_ee(
        self, q: np.ndarray, v_world: np.ndarray, R_wb: np.ndarray, R_wh: np.ndarray, command: Command
    ) -> None:
        """EE tasks: a rate- and lead-limited reference toward the command, in the heading frame.

        The reference is carried along with the heading frame, so its world velocity is the
        frame's (trunk translation and yaw rate) plus the reference's own.
        """
        cfg = self.config
        dt = self.control_dt_s
        T_ee = self._robot.get_T_world_frame(spec.EE_FRAME)
        p_ee_h = R_wh.T @ (T_ee[:3, 3] - q[:3])
        R_ee_h = R_wh.T @ T_ee[:3, :3]
        if self._ee_ref_p is None or self._ee_ref_R is None:
            self._ee_ref_p, self._ee_ref_R = p_ee_h.copy(), R_ee_h.copy()
        p_old = self._ee_ref_p
        dp = _limit_norm(command.ee_pos_m - p_old, cfg.ee_max_speed_mps * dt)
        p_new = p_ee_h + _limit_norm(p_old + dp - p_ee_h, cfg.ee_max_lead_m)
        v_ref_h = (p_new - p_old) / dt
        R_old = self._ee_ref_R
        w = _limit_norm(pin.log3(R_old.T @ _quat_xyzw_to_matrix(command.ee_quat_xyzw)), cfg.ee_max_rate_radps * dt)
        R_new = R_old @ pin.exp3(w)
        lead = pin.log3(R_ee_h.T @ R_new)
        if _norm(lead) > cfg.ee_max_lead_rad:
            R_new = R_ee_h @ pin.exp3(_limit_norm(lead, cfg.ee_max_lead_rad))
        omega_ref_h = R_old @ w / dt
        self._ee_ref_p, self._ee_ref_R = p_new, R_new

        wz = float((R_wb @ self._omega_body)[2])
        omega_frame = np.array([0.0, 0.0, wz])
        p_rel_w = R_wh @ p_new
        self._ee_pos.target_world = q[:3] + p_rel_w
        self._ee_pos.dtarget_world = (
            np.array([v_world[0] - wz * p_rel_w[1], v_world[1] + wz * p_rel_w[0], 0.0]) + R_wh @ v_ref_h
        )
        self._ee_ori.R_world_frame = R_wh @ R_new
        self._ee_ori.omega_world = omega_frame + R_wh @ omega_ref_h

        # Handle force: the expected one plus an integral estimate while grasping.
        if command.gripper_close:
            err_w = q[:3] + p_rel_w - T_ee[:3, 3]
            if not cfg.ee_force_vertical:
                err_w[2] = 0.0
                self._ee_force_est[2] = 0.0
            leak = max(0.0, 1.0 - dt / cfg.ee_force_leak_s)
            self._ee_force_est = _limit_norm(
                leak * self._ee_force_est - cfg.ee_force_gain_n_per_m_s * err_w * dt, cfg.ee_force_max_n
            )
            self._ee_force_est = _limit_push(self._ee_force_est, T_ee[:3, 3] - q[:3], cfg.ee_force_push_max_n)
        else:
            self._ee_force_est *= max(0.0, 1.0 - dt / cfg.ee_force_decay_s)
        f_ext = R_wh @ self._expected_ee_force_heading_n + self._ee_force_est
        if np.any(np.abs(f_ext) > 1e-6):
            self._ee_wrench.active = True
            self._ee_wrench.w_ext = np.concatenate([f_ext, np.zeros(3)])
        else:
            self._ee_wrench.active = False

    def _grasp_wrist(self, q: np.ndarray, command: Command) -> None:
        """The arm posture's roll pair while a horizontal pinch is closed (``grasp_wrist_yaw``)."""
        cfg = self.config
        if not cfg.grasp_wrist_yaw:
            return
        if not command.gripper_close:
            if self._wrist_side != 0.0:
                self._set_arm_target(self._arm_pose)
            self._wrist_side = 0.0
            return
        roll, rotate = float(q[7 + _FOREARM_ROLL_JOINT]), float(q[7 + _WRIST_ROTATE_JOINT])
        if self._wrist_side == 0.0:
            free_z = float(self._robot.get_T_world_frame(spec.EE_FRAME)[2, 2])
            # NaN: the close began on a pinch that is not horizontal; keep the folded posture.
            self._wrist_side = (1.0 if rotate >= 0.0 else -1.0) if abs(free_z) >= cfg.grasp_wrist_cos else math.nan
        if math.isnan(self._wrist_side):
            return
        side = self._wrist_side * 0.5 * math.pi
        target = dict(self._arm_pose)
        target["wrist_rotate"] = side
        target["forearm_roll"] = roll + rotate - side
        self._set_arm_target(target)

    def _set_arm_target(self, target: dict[str, float]) -> None:
        self._arm_target = dict(target)
        self._arm_posture.set_joints(self._arm_target)

    @property
    def arm_posture_target(self) -> dict[str, float]:
        """The arm posture task's joint targets [rad] (the folded arm, or ``grasp_wrist_yaw``'s)."""
        return dict(self._arm_target)

    @property
    def ee_force_estimate_world_n(self) -> np.ndarray:
        """(3,) the external EE force the QP currently assumes, world frame [N]."""
        return self._ee_force_est.copy()

    def step(self, state: RobotState, command: Command) -> JointCommand:
        """One QP: robot state + latest command -> motor torques (``spec.ACTUATOR_NAMES`` order)."""
        t0 = time.perf_counter()
        cfg = self.config
        dt = self.control_dt_s
        command = self._sanitize(command)
        q, v = state.q, state.v
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(v))):
            log.error("non-finite robot state seq=%d: holding the previous torques", state.seq)
            return JointCommand(tau_ff=self._tau_prev.copy(), stamp_s=state.stamp_s, seq=state.seq)
        robot = self._robot
        robot.state.q = q
        robot.state.qd = v
        robot.update_kinematics()

        R_wb = _quat_xyzw_to_matrix(q[3:7])
        yaw = float(np.arctan2(R_wb[1, 0], R_wb[0, 0]))
        R_wh = rot_z(yaw)
        v_world = R_wb @ v[:3]
        self._omega_body = v[3:6]
        cmd_v = command.base_vel
        wz = float(cmd_v[2])

        self._scheduler.advance(dt, cfg.gait.trots(cmd_v))
        walking = self._scheduler.walking

        # Trunk reference: the command integrated, held within reach of the measured trunk.
        yaw_lead = _wrap(self._yaw_ref + wz * dt - yaw)
        self._yaw_ref = yaw + min(max(yaw_lead, -cfg.max_ref_lead_rad), cfg.max_ref_lead_rad)
        R_ref = rot_z(self._yaw_ref)
        v_ref_world = R_ref @ np.array([cmd_v[0], cmd_v[1], 0.0])
        self._p_ref[:2] += v_ref_world[:2] * dt
        lead = self._p_ref[:2] - q[:2]
        n = _norm(lead)
        if n > cfg.max_ref_lead_m:
            self._p_ref[:2] = q[:2] + lead * (cfg.max_ref_lead_m / n)
        self._p_ref[2] = self._height_m
        self._trunk_pos.target_world = self._p_ref
        self._trunk_pos.dtarget_world = v_ref_world
        self._trunk_ori.R_world_frame = R_ref
        self._trunk_ori.omega_world = np.array([0.0, 0.0, wz])

        # Feet.
        legs = self._scheduler.legs()
        stance = np.empty(4, dtype=bool)
        for k, leg in enumerate(legs):
            if leg.stance:
                self._touched[k] = False
                st = True
            else:
                if leg.progress > cfg.gait.early_contact_progress and bool(state.foot_contact[k]):
                    self._touched[k] = True
                st = bool(self._touched[k])
            task = self._foot_tasks[k]
            name = spec.FOOT_FRAMES[k]
            if st:
                if not self._stance[k]:
                    task.configure(name, "hard", 1.0)
                    task.kp = cfg.stance_foot.kp
                    task.kd = cfg.stance_foot.kd
                    self._contacts[k].active = True
                    self._anchor[k] = robot.get_T_world_frame(name)[:3, 3]
                    task.target_world = self._anchor[k]
                    task.dtarget_world = np.zeros(3)
                    task.ddtarget_world = np.zeros(3)
            else:
                if self._stance[k]:
                    self._liftoff[k] = robot.get_T_world_frame(name)[:3, 3]
                    self._configure(task, name, cfg.swing_foot)
                    self._contacts[k].active = False
                p_td = foothold(
                    self._nominal_feet[k],
                    q[:3],
                    v_world,
                    yaw,
                    cmd_v,
                    leg.time_to_touchdown_s,
                    cfg.gait,
                    self._height_m,
                )
                ref = swing_reference(self._liftoff[k], p_td, leg.progress, cfg.gait.swing_s, cfg.gait.swing_height_m)
                task.target_world = ref.pos
                task.dtarget_world = ref.vel
                task.ddtarget_world = ref.acc
            stance[k] = st
        self._stance = stance

        self._track_ee(q, v_world, R_wb, R_wh, command)
        self._grasp_wrist(q, command)

        qd = v
        self._solver.extra_force = self._damping * qd + self._friction * np.tanh(qd / cfg.friction_smoothing_rad_s)

        tq = time.perf_counter()
        result = self._solver.solve(False)
        if not result.success:
            # The joint-limit braking rows can make the QP infeasible (a fast joint with torque limits):
            # solve once more without them rather than hold stale torques.
            self._solver.enable_joint_limits(False)
            result = self._solver.solve(False)
            self._solver.enable_joint_limits(True)
        qp_s = time.perf_counter() - tq
        if result.success:
            tau = np.asarray(result.tau)[6:][_ACT_IN_JOINTS]
        else:
            tau = self._tau_prev
        tau = tau.copy()
        qd_finger = float(v[6 + _LEFT_FINGER_JOINT])
        f_finger = gripper_force(command.gripper_close, float(q[7 + _LEFT_FINGER_JOINT]), qd_finger, cfg.gripper)
        f_finger += self._damping[6 + _LEFT_FINGER_JOINT] * qd_finger
        tau[_LEFT_FINGER_ACT] = min(max(f_finger, -cfg.gripper.max_force_n), cfg.gripper.max_force_n)
        self._tau_prev = tau
        out = JointCommand(tau_ff=tau, stamp_s=state.stamp_s, seq=state.seq)
        self.last_info = StepInfo(
            qp_s=qp_s, step_s=time.perf_counter() - t0, success=bool(result.success), stance=stance, walking=walking
        )
        return out


def _limit_push(force: np.ndarray, trunk_to_ee: np.ndarray, max_push: float) -> np.ndarray:
    """``force`` with its part along the horizontal EE-to-trunk direction at most ``max_push``
    (a force whose horizontal direction cannot be told, EE over the trunk, is kept)."""
    u = np.array([trunk_to_ee[0], trunk_to_ee[1], 0.0])
    n = _norm(u)
    if n < 1e-6:
        return force
    u /= n
    push = -float(force @ u)
    if push <= max_push:
        return force
    return force + (push - max_push) * u


def _limit_norm(x: np.ndarray, max_norm: float) -> np.ndarray:
    n = _norm(x)
    return x * (max_norm / n) if n > max_norm else x


def _norm(x: np.ndarray) -> float:
    return math.sqrt(float(x @ x))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
