"""The trained planner behind :class:`openheart.contracts.Planner`.

``LearnedPlanner.from_checkpoint(path)`` loads a checkpoint and the
``config.json`` beside it; :data:`DEFAULT_CHECKPOINT` is the committed one.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import CheckpointError
from openheart.rotations import axis_angle_matrix, quat_to_matrix
from planner.alpha_track import AlphaTracker
from planner.config import TrainConfig, load_config
from planner.features import FeatureBuilder
from planner.hinge_anchor import HingeAnchor
from planner.networks import ArtiestOut, PlannerModel
from planner.observations import PROPRIO_GROUPS, ObsLayout, action_to_command
from planner.pull_assist import PullAssist

#: What :meth:`LearnedPlanner.decide` may take in place of an alpha: a function of the ArtIEst
#: outputs and the observation groups that gives it.
AlphaFn = Callable[[ArtiestOut, dict[str, torch.Tensor]], torch.Tensor]

if TYPE_CHECKING:
    from planner.teacher import Privileged

DEFAULT_CHECKPOINT = Path(__file__).resolve().parent / "checkpoints" / "planner.pt"
#: A diagnostic: the student fitted and run on the true alpha (``planner.imitation --oracle-alpha``;
#: docs/planner.md, "Stage 23"). Not deployable.
ORACLE_STUDENT_CHECKPOINT = DEFAULT_CHECKPOINT.parent / "oracle_alpha" / "student.pt"

#: Observation channels whose training variance is below this are held at their training mean
#: at deployment (the idealised tracker's trunk never rolls, pitches or bobs; on the legged robot
#: those channels would be far out of distribution).
FROZEN_CHANNEL_VAR = 1e-6
#: Base-velocity range the whole-body QP was benchmarked on (lower row, upper row): vx, vy [m/s],
#: yaw rate [rad/s]; the same range the idealised tracker trains in (``IdealConfig``).
QP_BASE_VEL_LIMIT = np.array([[-0.3, -0.3, -0.8], [0.6, 0.3, 0.8]])


class BaseVelocityEnvelope:
    """Clip and rate-limit the base-velocity command as the idealised tracker did in training.

    The policy was trained on a low level that clipped its base-velocity command to
    ``IdealConfig.base_vel_min`` / ``base_vel_limit`` and slewed it at ``base_acc_limit``. A
    bang-bang policy flips, say, vy from -0.3 to +0.3 m/s in one 20 ms step; the tracker turned
    that into a 0.2 s ramp, the whole-body QP would take it as a step. Applied by the planner, the
    same envelope holds on every low level. On the tracker the tracker's own clip and slew then
    pass the command through unchanged (same limits, same zero start); only its command lag now
    acts after the slew instead of before."""

    def __init__(self, lower: np.ndarray, upper: np.ndarray, acc_limit: np.ndarray, dt_s: float) -> None:
        self.lower, self.upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
        self.step_max = np.asarray(acc_limit, dtype=float) * dt_s
        self._last = np.zeros(3)

    @classmethod
    def of(cls, cfg: TrainConfig, dt_s: float) -> BaseVelocityEnvelope:
        ideal = cfg.env.ideal
        return cls(np.array(ideal.base_vel_min), np.array(ideal.base_vel_limit), np.array(ideal.base_acc_limit), dt_s)

    def reset(self) -> None:
        self._last = np.zeros(3)

    def __call__(self, base_vel: np.ndarray) -> np.ndarray:
        v = np.clip(np.asarray(base_vel, dtype=float), self.lower, self.upper)
        self._last = self._last + np.clip(v - self._last, -self.step_max, self.step_max)
        return self._last.copy()


class LearnedPlanner:
    """PPO actor + SAFE + ArtIEst + history encoder, one command per 0.02 s.

    The base-velocity command passes through the training envelope
    (:class:`BaseVelocityEnvelope`) unless ``envelope=False``.

    Attributes:
        last_alpha_mix, last_alpha_ext, last_alpha_prop: (3,) latest ArtIEst estimates (base frame).
            With an :attr:`alpha_track`, ``last_alpha_mix`` is the alpha the actor saw (the
            tracker's), and ``last_alpha_artiest`` ArtIEst's own ``alpha_mix``.
        last_alpha_artiest: (3,) ArtIEst's own ``alpha_mix`` of the latest step.
        last_gamma: latest belief-gate output.
    """

    control_dt_s = 0.02

    def __init__(
        self,
        model: PlannerModel,
        cfg: TrainConfig,
        deterministic: bool = True,
        base_vel_limit: np.ndarray | None = None,
        envelope: bool = True,
    ) -> None:
        """``base_vel_limit``: (3,) symmetric bound or (2, 3) lower/upper rows, applied after the
        envelope; ``None``: no further clip."""
        self.model = model.eval()
        self.base_vel_limit = base_vel_limit
        self.envelope = BaseVelocityEnvelope.of(cfg, self.control_dt_s) if envelope else None
        var = model.normalizer.var.numpy()
        count = float(model.normalizer.count)
        self._frozen = (var < FROZEN_CHANNEL_VAR) if count > 0 else np.zeros_like(var, dtype=bool)
        self._frozen_value = model.normalizer.mean.numpy().astype(np.float32)
        self.cfg = cfg
        self.deterministic = deterministic
        self.features = FeatureBuilder(cfg.env.safe)
        self._seq = 0
        self.last_alpha_mix = np.zeros(3)
        self.last_alpha_artiest = np.zeros(3)
        self.last_alpha_ext = np.zeros(3)
        self.last_alpha_prop = np.zeros(3)
        self.last_gamma = 0.0
        self.last_actor_in = np.zeros(model.actor_dim, dtype=np.float32)
        #: Draws of a stochastic planner, reseeded by every :meth:`reset`.
        self._generator = torch.Generator().manual_seed(0)
        #: A filter on the sent EE command while a grasp pulls (:mod:`planner.pull_assist`);
        #: ``None`` (here, the actor alone): the actor's command as it is. The planner the CLIs
        #: and :func:`openheart.planners.make_planner` build carries one unless asked not to.
        self.pull_assist: PullAssist | None = None
        #: ArtIEst's alpha snapped onto the perceived object's possible joints and carried round
        #: the hinge by the EE (:mod:`planner.alpha_track`); the actor (and the pull assist) see
        #: it in place of ``alpha_mix``. ``None``: ArtIEst's own alpha.
        self.alpha_track: AlphaTracker | None = None

    @classmethod
    def from_checkpoint(
        cls,
        path: Path | str = DEFAULT_CHECKPOINT,
        deterministic: bool = True,
        base_vel_limit: np.ndarray | None = None,
        envelope: bool = True,
    ) -> LearnedPlanner:
        path = Path(path)
        if not path.is_file():
            raise CheckpointError(f"planner checkpoint not found: {path}; train one with `openheart train`")
        cfg = load_config(path.parent / "config.json")
        model = PlannerModel(cfg.model, ObsLayout(cfg.env.safe.dim))
        try:
            d = torch.load(path, map_location="cpu", weights_only=False)
            model.load_state_dict(d["ppo"]["model"] if "ppo" in d else d["model"])
        except (KeyError, RuntimeError) as e:
            raise CheckpointError(f"{path}: does not match its config.json ({e})") from e
        return cls(model, cfg, deterministic, base_vel_limit, envelope)

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        rng = np.random.default_rng(seed)
        self._generator.manual_seed(int(seed))
        self.features.reset(state, perception.handle_corners_world, perception.panel_corners_world, rng)
        self._seq = 0
        if self.envelope is not None:
            self.envelope.reset()
        if self.pull_assist is not None:
            self.pull_assist.reset(perception)
        if self.alpha_track is not None:
            self.alpha_track.reset(
                perception.handle_corners_world, perception.panel_corners_world, state.base_pos_world[:2]
            )

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        obs = self.observation(state, perception)
        if self.alpha_track is None:
            return self.send(self.decide(obs), state)
        return self.send(self.decide_tracked(obs, state), state)

    def decide_tracked(self, obs: np.ndarray, state: RobotState) -> np.ndarray:
        """As :meth:`decide`, with the actor fed :attr:`alpha_track`'s alpha for this step
        (odometry from ``state``); call it once per step."""
        if self.alpha_track is None:
            raise RuntimeError("decide_tracked needs an alpha_track")
        tracked = tracked_alpha(self.alpha_track, state)
        action = self.decide(obs, alpha=lambda art, g: torch.as_tensor(tracked(art, g), dtype=torch.float32)[None])
        self.last_alpha_artiest = self.last_alpha_mix
        self.last_alpha_mix = self.last_actor_in[self.model.alpha_in_actor].astype(float)
        return action

    @property
    def frozen_channels(self) -> np.ndarray:
        """(D,) bool: the observation channels that never varied in training, which
        :meth:`hold_frozen` holds at their training mean."""
        return self._frozen.copy()

    def observation(self, state: RobotState, perception: ObjectPerception) -> np.ndarray:
        """This step's flat observation, with the frozen channels held at their training mean."""
        obs, _ = self.features.observe(state, perception.base_pos_world, perception.base_quat_xyzw)
        return self.hold_frozen(obs)

    def hold_frozen(self, obs: np.ndarray) -> np.ndarray:
        """``obs`` (..., dim) with the channels that never varied in training held at their
        training mean (float32)."""
        return np.where(self._frozen, self._frozen_value, obs).astype(np.float32)

    def decide(self, obs: np.ndarray, alpha: np.ndarray | AlphaFn | None = None) -> np.ndarray:
        """The policy's action (10,) for ``obs``; updates the ArtIEst readouts and
        ``last_actor_in`` (the actor's input for it). ``alpha`` (3,), or a function of the
        ArtIEst outputs and the observation groups giving it (batch, 3): the actor sees it in
        place of ``alpha_mix`` (:class:`OracleAlphaPlanner`, :class:`HingeAnchoredPlanner`)."""
        with torch.no_grad():
            action, art, actor_in = self.model.act(
                torch.from_numpy(obs)[None],
                deterministic=self.deterministic,
                generator=self._generator,
                alpha=alpha if alpha is None or callable(alpha) else torch.as_tensor(alpha, dtype=torch.float32)[None],
            )
        self.last_actor_in = actor_in[0].numpy()
        self.last_alpha_mix = art.alpha_mix[0].numpy().astype(float)
        self.last_alpha_artiest = self.last_alpha_mix
        self.last_alpha_ext = art.alpha_ext[0].numpy().astype(float)
        self.last_alpha_prop = art.alpha_prop[0].numpy().astype(float)
        self.last_gamma = float(art.gamma[0, 0])
        return action[0].numpy().astype(float)

    def actor_alpha(self, state: RobotState) -> np.ndarray | None:
        """What the actor sees in place of ``alpha_mix`` (:meth:`decide`'s ``alpha``): nothing
        here (ArtIEst's own estimate); the true alpha in :class:`OracleAlphaPlanner`."""
        del state
        return None

    def send(self, action: np.ndarray, state: RobotState) -> Command:
        """Record ``action`` as the one taken and turn it into the command, through the envelope."""
        self.features.record_action(action, state)
        self._seq += 1
        cmd = action_to_command(action, seq=self._seq, stamp_s=state.stamp_s)
        if self.envelope is not None:
            cmd = Command(
                cmd.ee_pos_m, cmd.ee_quat_xyzw, self.envelope(cmd.base_vel), cmd.gripper_close, cmd.seq, cmd.stamp_s
            )
        if self.base_vel_limit is not None:
            lim = np.asarray(self.base_vel_limit, dtype=float)
            lo, hi = (lim[0], lim[1]) if lim.ndim == 2 else (-lim, lim)
            cmd = Command(
                cmd.ee_pos_m,
                cmd.ee_quat_xyzw,
                np.clip(cmd.base_vel, lo, hi),
                cmd.gripper_close,
                cmd.seq,
                cmd.stamp_s,
            )
        if self.pull_assist is not None:
            cmd = self.pull_assist(cmd, state, self.last_actor_in[self.model.alpha_in_actor])
        return cmd


def tracked_alpha(
    tracker: AlphaTracker, state: RobotState
) -> Callable[[ArtiestOut, dict[str, torch.Tensor]], np.ndarray]:
    """This step's alpha of ``tracker`` (3,), base frame, as a function of the step's ArtIEst
    outputs and observation groups (batch 1), with odometry from ``state``: ArtIEst's
    ``alpha_mix``, the EE position and the finger gap of the proprioception go in. Call the
    function once per step (the tracker follows the EE)."""
    rot = quat_to_matrix(state.base_quat_xyzw)
    pos = np.asarray(state.base_pos_world, dtype=float)

    def alpha(art: ArtiestOut, g: dict[str, torch.Tensor]) -> np.ndarray:
        pro = g["raw_proprio"][0].numpy().astype(float)
        ee, finger = pro[PROPRIO_GROUPS["ee_pos"]], float(pro[PROPRIO_GROUPS["finger"].start])
        return tracker(art.alpha_mix[0].numpy().astype(float), pos, rot, ee, finger)

    return alpha


class HingeAnchoredPlanner(LearnedPlanner):
    """The learned planner whose actor sees :class:`planner.hinge_anchor.HingeAnchor`'s alpha
    in place of ``alpha_mix``: ArtIEst's estimate carried round the hinge by the EE while the
    grasp holds and the part opens. It reads only what the planner observes (deployable), and
    reports that alpha as ``last_alpha_mix``, so the eval's ``artiest_err_*`` measure it
    (``last_alpha_artiest`` keeps ArtIEst's own).
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.anchor = HingeAnchor(1)

    def configure_anchor(self, mode: str = "point", settle_steps: int = 0) -> None:
        """Use a :class:`~planner.hinge_anchor.HingeAnchor` of this ``mode`` and grasp test
        (``settle_steps``; see there) from the next episode on."""
        self.anchor = HingeAnchor(1, mode, settle_steps)

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        super().reset(state, perception, seed)
        self.anchor.reset()

    def decide(self, obs: np.ndarray, alpha: np.ndarray | AlphaFn | None = None) -> np.ndarray:
        """As :meth:`LearnedPlanner.decide`, with the anchored alpha unless ``alpha`` is given;
        call it once per step (the anchor follows the grasp from step to step)."""
        if alpha is not None:
            return super().decide(obs, alpha)
        action = super().decide(obs, alpha=lambda art, g: self.anchor(g, art.alpha_mix))
        self.last_alpha_artiest = self.last_alpha_mix
        self.last_alpha_mix = self.last_actor_in[self.model.alpha_in_actor].astype(float)
        return action


class OracleAlphaPlanner(LearnedPlanner):
    """A diagnostic, not deployable: the learned planner with its actor fed the ground-truth
    ``alpha`` (base frame, from the simulator) in place of ArtIEst's ``alpha_mix``.

    It reads the simulator through ``see_privileged`` (as :mod:`planner.teacher` does), which
    :func:`openheart.evaluation.run_episode` calls before every step. The gap between its
    success and the learned planner's is what ArtIEst's error costs the policy. Its ArtIEst
    readouts (and so the eval's ``artiest_err_*``) are still ArtIEst's own.
    """

    _alpha_world: np.ndarray | None = None
    #: A diagnostic of the diagnostic: the alpha the actor sees is turned by this angle [rad],
    #: about an axis normal to it drawn once per episode (a steady direction error, as
    #: ArtIEst's on an unseen object); 0: the true alpha.
    alpha_error_rad: float = 0.0
    #: Adds to :attr:`alpha_error_rad` an angle drawn once per episode from a half-normal
    #: distribution of this scale [rad] (mean 0.8 x scale): errors of ArtIEst's kind and size,
    #: for a student fitted to use alpha without trusting it more than ArtIEst deserves
    #: (``planner.imitation --oracle-alpha-noise-deg``).
    alpha_error_scale_rad: float = 0.0
    _error_dir: np.ndarray | None = None
    _error_angle: float = 0.0

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        super().reset(state, perception, seed)
        self._alpha_world = None
        rng = np.random.default_rng([seed, 7919])
        self._error_dir = rng.normal(size=3)
        self._error_angle = self.alpha_error_rad + self.alpha_error_scale_rad * abs(float(rng.normal()))

    def see_privileged(self, priv: Privileged) -> None:
        self._alpha_world = np.asarray(priv.alpha, dtype=float)

    def actor_alpha(self, state: RobotState) -> np.ndarray:
        """The ground-truth alpha in the base frame (turned by this episode's error angle:
        :attr:`alpha_error_rad`, :attr:`alpha_error_scale_rad`), for :meth:`decide`."""
        if self._alpha_world is None:
            raise RuntimeError("OracleAlphaPlanner needs see_privileged before each act (openheart.evaluation)")
        alpha = self._alpha_world
        if self._error_angle and self._error_dir is not None:
            axis = np.cross(alpha, self._error_dir)
            n = float(np.linalg.norm(axis))
            if n > 1e-9:
                alpha = axis_angle_matrix(axis / n, self._error_angle) @ alpha
        return quat_to_matrix(state.base_quat_xyzw).T @ alpha

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        obs = self.observation(state, perception)
        return self.send(self.decide(obs, alpha=self.actor_alpha(state)), state)
