"""A learned low level: an MLP that maps (proprioception, command) to motor torques.

It implements :class:`openheart.contracts.LowLevelController`, so it swaps with
the whole-body QP by name (``--low-level learned``). It is trained by
``controllers.distill`` (DAgger: the student drives, an expert low level labels
every visited state), the way a model-based controller is distilled into a
network that a robot can run without a QP solver.

Observation (``LOWLEVEL_OBS_DIM`` = 64), all from :class:`RobotState` and :class:`Command`:

==========================  ====  =======================================
projected gravity (base)     3    unit vector
base angular velocity        3    [rad/s], base frame
base linear velocity         3    [m/s], base frame
joint position - nominal    20    [rad] / [m]
joint velocity              20    [rad/s] / [m/s]
EE position (heading)        3    [m]  (current, from Pinocchio FK)
EE position error            3    [m]  (target - current)
EE target quaternion         4    xyzw, heading frame
base velocity command        3    vx, vy [m/s], yaw rate [rad/s]
gripper close                1    0 / 1
base height                  1    [m] (odometry)
==========================  ====  =======================================

With ``gait_clock`` (:class:`LearnedLowLevelConfig`; off in the committed checkpoint;
``GAIT_OBS_DIM`` = 27 more, 91 in all) the low level runs the whole-body QP's own trot clock
(:class:`controllers.gait.TrotScheduler`, advanced by each step's base-velocity command, as the
QP advances it) and also observes:

==========================  ====  =======================================
walking                      1    0 / 1 (the clock runs)
gait phase                   2    sin, cos of 2 pi phi
scheduled stance             4    0 / 1 per leg (``spec.FOOT_FRAMES`` order)
swing progress               4    [0, 1] per leg (0 in stance)
foot contact                 4    0 / 1 per leg (the touch sensors)
foot positions              12    [m] from the base, heading frame (FK)
==========================  ====  =======================================

With ``swing_targets`` as well (``SWING_OBS_DIM`` = 12 more) it also observes, per leg, where
the QP's swing reference puts the foot now, less where the foot is (heading frame [m]; zero in
stance): the same lift-off point, Raibert + capture-point foothold and swing curve as the QP
(:func:`controllers.gait.foothold`, :func:`controllers.gait.swing_reference`).

A trot is a clock-driven pattern: without the clock the network cannot tell which pair of
legs the expert was about to lift, and a walking student distilled without it fell in every
episode. With it students walk, but none so far also stands as well as the committed
clock-free one (``openheart bench low-level``; docs/controller.md, "The learned low level").

Action: (19,) a torque *residual* on top of a fixed joint PD to the nominal stance,
normalised by each motor's limit: ``tau = limit * a + kp (q_nom - q) - kd qd``. The
PD gives the student the structural stiffness a standing robot needs, so its
imitation errors are corrected by feedback instead of integrating into a fall.
``a = RESIDUAL_RANGE * tanh(net(obs))``.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin
import torch
from scipy.spatial.transform import Rotation
from torch import nn

from controllers.gait import GaitConfig, LegPhase, TrotScheduler, foothold, swing_reference
from openheart.contracts import Command, JointCommand, RobotState
from openheart.errors import CheckpointError
from openheart.standing import JointPD, standing_targets
from robots import spec
from robots.loaders import pinocchio_model, standing_configuration

LOWLEVEL_OBS_DIM = 64
#: Where the EE position error (target - current, heading frame) lies in the observation.
EE_ERROR_IN_OBS = slice(52, 55)
#: Observations the gait clock adds (see the module docstring).
GAIT_OBS_DIM = 27
#: Observations the swing-foot targets add on top of the clock's.
SWING_OBS_DIM = 12
#: The residual may reach this many times a motor's limit (the sum is clipped by the motor).
RESIDUAL_RANGE = 1.0
DEFAULT_CHECKPOINT = Path(__file__).resolve().parent / "checkpoints" / "learned_lowlevel.pt"


@dataclass(frozen=True)
class LearnedLowLevelConfig:
    """Network shape; saved beside every checkpoint."""

    hidden: tuple[int, ...] = (256, 256, 128)
    obs_dim: int = LOWLEVEL_OBS_DIM
    act_dim: int = len(spec.ACTUATOR_NAMES)
    gait_clock: bool = False
    swing_targets: bool = False

    def __post_init__(self) -> None:
        if self.swing_targets and not self.gait_clock:
            raise ValueError("swing_targets needs gait_clock")
        want = obs_dim_of(self.gait_clock, self.swing_targets)
        if self.obs_dim != want:
            raise ValueError(
                f"obs_dim {self.obs_dim} does not match gait_clock={self.gait_clock}, "
                f"swing_targets={self.swing_targets} ({want})"
            )

    @classmethod
    def with_inputs(cls, gait_clock: bool = False, swing_targets: bool = False) -> LearnedLowLevelConfig:
        """The default network on these inputs (``obs_dim`` to match)."""
        return cls(obs_dim=obs_dim_of(gait_clock, swing_targets), gait_clock=gait_clock, swing_targets=swing_targets)


def obs_dim_of(gait_clock: bool, swing_targets: bool) -> int:
    """The observation size with (or without) the gait clock and the swing-foot targets."""
    return LOWLEVEL_OBS_DIM + (GAIT_OBS_DIM if gait_clock else 0) + (SWING_OBS_DIM if swing_targets else 0)


class TorquePolicy(nn.Module):
    """MLP with ELU activations and input normalisation (mean/std buffers)."""

    obs_mean: torch.Tensor
    obs_std: torch.Tensor

    def __init__(self, cfg: LearnedLowLevelConfig) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        last = cfg.obs_dim
        for h in cfg.hidden:
            layers += [nn.Linear(last, h), nn.ELU()]
            last = h
        layers.append(nn.Linear(last, cfg.act_dim))
        self.net = nn.Sequential(*layers)
        self.register_buffer("obs_mean", torch.zeros(cfg.obs_dim))
        self.register_buffer("obs_std", torch.ones(cfg.obs_dim))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """(B, obs_dim) -> (B, act_dim) normalised torques in (-1, 1)."""
        x = (obs - self.obs_mean) / self.obs_std
        return RESIDUAL_RANGE * torch.tanh(self.net(x))


class ObservationBuilder:
    """Builds the low-level observation from a state and a command (shape (64,), or (91,) with
    the gait clock). With the clock, every call is one control step: it advances the clock by
    ``control_dt_s`` with the command (call :meth:`reset` at an episode's start)."""

    def __init__(self, gait_clock: bool = False, control_dt_s: float = 0.002, swing_targets: bool = False) -> None:
        if swing_targets and not gait_clock:
            raise ValueError("swing_targets needs gait_clock")
        self.model = pinocchio_model()
        self.data = self.model.createData()
        self.ee_frame = self.model.getFrameId(spec.EE_FRAME)
        self.foot_frames = [self.model.getFrameId(f) for f in spec.FOOT_FRAMES]
        self.q_nominal = spec.standing_pose().vector()
        self.control_dt_s = control_dt_s
        # The whole-body QP's trot, so a student sees the clock its expert walks by.
        self.gait = GaitConfig()
        self.clock = TrotScheduler(self.gait) if gait_clock else None
        self.swing_targets = swing_targets
        # As the QP: nominal feet from the base at the standing pose, the stance's trunk height.
        q0 = standing_configuration()
        pin.framesForwardKinematics(self.model, self.data, q0)
        self.nominal_feet = np.array([self.data.oMf[f].translation - q0[:3] for f in self.foot_frames])
        self.height_m = float(q0[2])
        self._liftoff = np.zeros((4, 3))
        self._was_stance = np.ones(4, dtype=bool)

    @property
    def dim(self) -> int:
        return obs_dim_of(self.clock is not None, self.swing_targets)

    def reset(self) -> None:
        if self.clock is not None:
            self.clock.reset()
        self._was_stance[:] = True

    def __call__(self, state: RobotState, command: Command) -> np.ndarray:
        rot_wb = Rotation.from_quat(state.q[3:7]).as_matrix()
        gravity_b = rot_wb.T @ np.array([0.0, 0.0, -1.0])
        pin.framesForwardKinematics(self.model, self.data, state.q)
        rot_wh, p_wh = state.T_world_heading()
        ee_h = rot_wh.T @ (self.data.oMf[self.ee_frame].translation - p_wh)
        base = self._base(state, command, gravity_b, ee_h)
        if self.clock is None:
            return base
        self.clock.advance(self.control_dt_s, self.gait.trots(command.base_vel))
        legs = self.clock.legs()
        phi = 2.0 * np.pi * self.clock.phi
        feet = [rot_wh.T @ (self.data.oMf[f].translation - state.q[:3]) for f in self.foot_frames]
        parts = [
            base,
            [float(self.clock.walking), np.sin(phi), np.cos(phi)],
            [float(leg.stance) for leg in legs],
            [leg.progress for leg in legs],
            np.asarray(state.foot_contact, dtype=float),
            np.concatenate(feet),
        ]
        if self.swing_targets:
            parts.append(self._swing_errors(state, command, rot_wb, rot_wh, legs))
        return np.concatenate(parts)

    def _swing_errors(
        self, state: RobotState, command: Command, rot_wb: np.ndarray, rot_wh: np.ndarray, legs: list[LegPhase]
    ) -> np.ndarray:
        """Per leg, the QP's swing reference now less the foot (heading frame; 0 in stance)."""
        yaw = float(np.arctan2(rot_wb[1, 0], rot_wb[0, 0]))
        v_world = rot_wb @ state.v[:3]
        out = np.zeros((4, 3))
        for k, leg in enumerate(legs):
            foot = self.data.oMf[self.foot_frames[k]].translation
            if leg.stance:
                self._was_stance[k] = True
                continue
            if self._was_stance[k]:
                self._liftoff[k] = foot.copy()
                self._was_stance[k] = False
            p_td = foothold(
                self.nominal_feet[k],
                state.q[:3],
                v_world,
                yaw,
                command.base_vel,
                leg.time_to_touchdown_s,
                self.gait,
                self.height_m,
            )
            ref = swing_reference(self._liftoff[k], p_td, leg.progress, self.gait.swing_s, self.gait.swing_height_m)
            out[k] = rot_wh.T @ (ref.pos - foot)
        return out.reshape(-1)

    def _base(self, state: RobotState, command: Command, gravity_b: np.ndarray, ee_h: np.ndarray) -> np.ndarray:
        return np.concatenate(
            [
                gravity_b,
                state.v[3:6],
                state.v[0:3],
                state.q[7:] - self.q_nominal,
                state.v[6:],
                ee_h,
                command.ee_pos_m - ee_h,
                command.ee_quat_xyzw,
                command.base_vel,
                [float(command.gripper_close)],
                [state.q[2]],
            ]
        )


class LearnedLowLevel:
    """The learned low level behind the ``LowLevelController`` interface.

    Args:
        checkpoint: a file written by ``controllers.distill`` (default: the committed one).
        control_dt_s: control period [s].
    """

    name = "learned"

    def __init__(self, checkpoint: Path | str | None = None, control_dt_s: float = 0.002) -> None:
        self.control_dt_s = control_dt_s
        path = Path(checkpoint) if checkpoint is not None else DEFAULT_CHECKPOINT
        self.policy, self.config = load_policy(path)
        self.obs = ObservationBuilder(self.config.gait_clock, control_dt_s, self.config.swing_targets)
        self.limits = np.array([j.effort_limit for j in spec.ACTUATED_JOINTS])
        self.pd = JointPD.default()
        self.pd_target = standing_targets()

    def reset(self, state: RobotState) -> None:
        del state
        self.obs.reset()

    def act_normalised(self, state: RobotState, command: Command) -> np.ndarray:
        with torch.no_grad():
            x = torch.as_tensor(self.obs(state, command), dtype=torch.float32)[None]
            return self.policy(x)[0].numpy().astype(np.float64)

    def step(self, state: RobotState, command: Command) -> JointCommand:
        tau = self.act_normalised(state, command) * self.limits
        return JointCommand(
            tau_ff=tau,
            q_des=self.pd_target.copy(),
            kp=self.pd.kp.copy(),
            kd=self.pd.kd.copy(),
            stamp_s=state.stamp_s,
            seq=state.seq,
        )


def save_policy(path: Path, policy: TorquePolicy, cfg: LearnedLowLevelConfig, meta: dict[str, object]) -> None:
    """Write the weights and, beside them, the resolved config + provenance as JSON."""
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"state_dict": policy.state_dict(), "config": asdict(cfg), "meta": meta}, path)
    path.with_suffix(".json").write_text(json.dumps({"config": asdict(cfg), **meta}, indent=2, default=str))


def load_policy(path: Path) -> tuple[TorquePolicy, LearnedLowLevelConfig]:
    if not path.is_file():
        raise CheckpointError(
            f"learned low-level checkpoint not found: {path}; train one with `openheart distill` or use --low-level qp"
        )
    try:
        blob = torch.load(path, map_location="cpu", weights_only=False)
        cfg_d = dict(blob["config"])
        cfg_d["hidden"] = tuple(cfg_d["hidden"])
        cfg_d.setdefault("gait_clock", False)  # checkpoints from before the clock
        cfg = LearnedLowLevelConfig(**cfg_d)
        policy = TorquePolicy(cfg)
        policy.load_state_dict(blob["state_dict"])
    except Exception as e:  # any unreadable file is the user's to fix, not a traceback
        raise CheckpointError(f"{path}: not a learned low-level checkpoint ({e})") from e
    policy.eval()
    return policy, cfg
