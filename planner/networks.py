"""The planner's networks: beta-VAE history encoder, ArtIEst, actor and critic (ELU everywhere).

:class:`PlannerModel` wires them on the flat observation (:class:`planner.observations.ObsLayout`):

* history (25 x proprio) -> beta-VAE encoder -> latent z (mean used by the actor);
  the decoder reconstructs the last proprioception;
* ArtIEst: ``alpha_ext = f_ext(SAFE handle ++ panel, orientation, EE pose)``,
  ``alpha_prop = f_prop(proprio, z, SAFE handle ++ panel)``,
  ``gamma = sigmoid(f_gate(z, alpha_ext, alpha_prop))``,
  ``alpha_mix = (1 - gamma) alpha_ext + gamma alpha_prop``;
  variants: ``"mono"`` (one estimator on all inputs), ``"ext_only"`` (no proprioceptive estimator);
  with ``ModelConfig.artiest_frame = "panel"`` both estimators read the SAFE points relative to
  the panel's centre (and the proprioceptive one the EE-to-handle vector) instead of the base
  frame, and the exteroceptive one drops the EE pose: alpha does not depend on where the object
  stands, and so neither does the estimate; with ``"base_place"`` both read the base-frame
  inputs and also where the handle sits on the panel (:func:`handle_place`);
* actor input: proprio, z, SAFE handle, alpha_mix, EE-to-handle vector, heading, and with
  ``ModelConfig.actor_history_lags`` the change of the proprioception over those lags;
* critic input: the actor's plus the privileged group.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

import torch
from torch import nn

from openheart.contracts import DEFAULT_EE_POS_M
from planner.observations import (
    ACTION_DIM,
    EE_POS_SCALE_M,
    HISTORY_LEN,
    PRIVILEGED_DIM,
    PROPRIO_DIM,
    PROPRIO_GROUPS,
    ObsLayout,
)

ARTIEST_MODES = ("gated", "mono", "ext_only")
ARTIEST_FRAMES = ("base", "panel", "base_place")
#: Size of :func:`handle_place`'s output, which the ``"base_place"`` frame adds to both estimators.
HANDLE_PLACE_DIM = 4
#: Length scale of ArtIEst's panel-frame inputs (SAFE points less the panel's centre, the
#: EE-to-handle vector): they are read raw, in metres, divided by this.
PANEL_FRAME_SCALE_M = 0.3
#: EE position (3) + rotation columns (6) inside the proprioception vector.
EE_POSE_IN_PROPRIO = slice(30, 39)
#: The measured EE position (heading frame) inside the actor's input, which starts with the
#: normalised proprioception.
EE_POS_IN_ACTOR_IN = slice(EE_POSE_IN_PROPRIO.start, EE_POSE_IN_PROPRIO.start + 3)


def mlp(n_in: int, hidden: tuple[int, ...], n_out: int) -> nn.Sequential:
    layers: list[nn.Module] = []
    d = n_in
    for h in hidden:
        layers += [nn.Linear(d, h), nn.ELU()]
        d = h
    layers.append(nn.Linear(d, n_out))
    return nn.Sequential(*layers)


@dataclass(frozen=True)
class ModelConfig:
    """Attributes: layer sizes, latent size, beta, ArtIEst variant, initial action std."""

    latent_dim: int = 16
    vae_encoder: tuple[int, ...] = (256, 128)
    vae_decoder: tuple[int, ...] = (64, 128)
    vae_beta: float = 0.01
    artiest_hidden: tuple[int, ...] = (128, 64)
    gate_hidden: tuple[int, ...] = (64,)
    artiest_mode: str = "gated"
    #: Where ArtIEst reads the SAFE points: ``"base"`` (the paper: the normalised base-frame
    #: points, the exteroceptive estimator also the EE pose) or ``"panel"`` (the points less the
    #: panel's centre, so the estimate is the same wherever the object stands; the exteroceptive
    #: estimator sees no EE pose, the proprioceptive one also the EE-to-handle vector).
    #: docs/planner.md, "Stage 24". ``"base_place"``: the base-frame inputs and also where the
    #: handle sits on the panel (:func:`handle_place`; docs/planner.md, "Stage 27").
    artiest_frame: str = "base"
    actor_hidden: tuple[int, ...] = (256, 128, 64)
    #: Actor MLPs whose action means are averaged (:class:`MeanOfActors`); 1: a single actor.
    actor_members: int = 1
    critic_hidden: tuple[int, ...] = (256, 128, 64)
    #: History taps of the actor: for each lag k (in 50 Hz steps), the change of the
    #: proprioception channels of ``actor_history_groups`` over the last k steps, appended to the
    #: actor's input. Empty (the default): the actor sees the history only through the beta-VAE's
    #: latent, as in the paper. Tried in docs/planner.md, "Stage 20": better on the tracker,
    #: worse on the legged robot.
    actor_history_lags: tuple[int, ...] = ()
    #: The proprioception groups (:data:`planner.observations.PROPRIO_GROUPS`) the taps cover.
    actor_history_groups: tuple[str, ...] = tuple(PROPRIO_GROUPS)
    init_std: float = 0.6
    #: The actor's EE-position outputs are offsets from the measured EE (:class:`EEResidualActor`):
    #: the command keeps its meaning (an EE target in the heading frame), the network outputs
    #: the target less the EE position it reads in its input. Off: the paper's absolute target.
    ee_residual: bool = False
    extra: dict[str, float] = field(default_factory=dict)


class EEResidualActor(nn.Sequential):
    """An actor MLP whose EE-position action means are offsets from the measured EE.

    ``forward(x) = mlp(x) + [ee(x), 0...]``, where ``ee(x)`` is the measured EE position (heading
    frame) that ``x``, the actor's input, carries in its normalised proprioception, in action
    units (``(ee - DEFAULT_EE_POS_M) / EE_POS_SCALE_M``). A pull label asks for a few
    centimetres ahead of the EE, and an absolute fit keeps about half of that lead
    (docs/planner.md, "Stage 16"). The residual form was meant to keep it; fitted to the same
    samples it kept less (1.1 cm against 2.1 cm of 5 cm; "Stage 23"), so it is off by default.

    A subclass of ``nn.Sequential`` with the MLP's own layers, so its weights are named as an
    absolute actor's (``actor.0.weight``, ...). It reads the normaliser's statistics at each
    call (held by reference, not as a submodule: they are the model's).
    """

    _base: torch.Tensor
    _scale: torch.Tensor

    def __init__(self, net: nn.Sequential, normalizer: EmpiricalNormalizer) -> None:
        super().__init__(*net)
        object.__setattr__(self, "_normalizer", normalizer)  # not a submodule: no second copy
        self.register_buffer("_base", torch.tensor(DEFAULT_EE_POS_M, dtype=torch.float32), persistent=False)
        self.register_buffer("_scale", torch.from_numpy(EE_POS_SCALE_M).float(), persistent=False)

    def ee_offset(self, x: torch.Tensor) -> torch.Tensor:
        """The measured EE position in action units, read from the actor's input ``x``."""
        nrm: EmpiricalNormalizer = self._normalizer  # type: ignore[assignment]
        sl = EE_POS_IN_ACTOR_IN
        ee = x[..., sl] * torch.sqrt(nrm.var[sl] + nrm.eps) + nrm.mean[sl]
        return (ee - self._base) / self._scale

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        out = super().forward(x)
        return torch.cat([out[..., :3] + self.ee_offset(x), out[..., 3:]], -1)


class MeanOfActors(nn.Module):
    """Several actor MLPs on one input; the action mean is their average.

    An ensemble of students of one DAgger run (:mod:`planner.ensemble`). Averaging the outputs
    of policies fitted to the same labels is meant to cancel part of each one's fitting error;
    averaging their weights (:mod:`planner.average`) does not give a policy at all. On stage
    14's rounds 10-12 it did not beat the last round (docs/planner.md, "Stage 19").
    """

    def __init__(self, members: list[nn.Module]) -> None:
        super().__init__()
        self.members = nn.ModuleList(members)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.stack([m(x) for m in self.members]).mean(0)


class EmpiricalNormalizer(nn.Module):
    """Running mean / std of the flat observation (as rsl_rl's), frozen in eval mode."""

    mean: torch.Tensor
    var: torch.Tensor
    count: torch.Tensor

    def __init__(self, dim: int, eps: float = 1e-2) -> None:
        super().__init__()
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("var", torch.ones(dim))
        self.register_buffer("count", torch.zeros(()))
        self.eps = eps

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return ((x - self.mean) / torch.sqrt(self.var + self.eps)).clamp(-5.0, 5.0)

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        n = x.shape[0]
        m, v = x.mean(0), x.var(0, unbiased=False)
        tot = self.count + n
        delta = m - self.mean
        self.mean += delta * n / tot
        self.var = (self.var * self.count + v * n + delta**2 * self.count * n / tot) / tot
        self.count = tot


class HistoryVAE(nn.Module):
    def __init__(self, cfg: ModelConfig) -> None:
        super().__init__()
        self.enc = mlp(HISTORY_LEN * PROPRIO_DIM, cfg.vae_encoder, 2 * cfg.latent_dim)
        self.dec = mlp(cfg.latent_dim, cfg.vae_decoder, PROPRIO_DIM)
        self.latent_dim = cfg.latent_dim

    def encode(self, hist: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        mu, logvar = self.enc(hist).chunk(2, dim=-1)
        return mu, logvar.clamp(-8.0, 4.0)

    def loss(self, hist: torch.Tensor, last: torch.Tensor, beta: float) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """beta-VAE loss: reconstruction MSE of the last proprioception + beta KL(q(z|h) || N(0, I))."""
        mu, logvar = self.encode(hist)
        z = mu + torch.randn_like(mu) * torch.exp(0.5 * logvar)
        recon = nn.functional.mse_loss(self.dec(z), last)
        kl = -0.5 * torch.mean(torch.sum(1 + logvar - mu**2 - logvar.exp(), dim=-1))
        return recon + beta * kl, {"vae_recon": recon.detach(), "vae_kl": kl.detach()}


def handle_place(safe_handle: torch.Tensor, safe_panel: torch.Tensor) -> torch.Tensor:
    """Where the handle sits on the closed panel, from the raw SAFE points (..., 3k) of both in a
    frame whose z is up (the base frame): ``(u, v, half width, half height)``, the last two in
    metres / :data:`PANEL_FRAME_SCALE_M`.

    ``u`` and ``v`` are the offset of the handle's centre from the panel's centre, across the
    panel and up it, over the panel's half width and half height, so -1 and 1 are its edges.
    Every panel here is a vertical front, so "up" is z and "across" is the panel points' widest
    horizontal direction, signed as ``up x normal`` with the normal toward the frame's origin (the
    robot): ``u > 0`` is the same side as the robot sees it, whichever way the panel faces.
    Centres and extents are the mid-range and half-range of the points along each axis, which
    for points sampled inside a cuboid are much closer to its own than their mean is. A hinge
    lies on an edge and the handle usually sits near the opposite one; how far the handle is
    from each edge does not depend on its orientation or its kind.
    """
    lead = safe_panel.shape[:-1]
    panel = safe_panel.reshape(-1, safe_panel.shape[-1] // 3, 3)
    handle = safe_handle.reshape(-1, safe_handle.shape[-1] // 3, 3)
    xy = panel[..., :2] - panel[..., :2].mean(1, keepdim=True)
    _, vec = torch.linalg.eigh(xy.transpose(1, 2) @ xy)
    wide = vec[..., 1]  # (n, 2), the widest horizontal direction
    normal = torch.stack([-wide[:, 1], wide[:, 0]], -1)
    normal = normal * torch.where((normal * -panel[..., :2].mean(1)).sum(-1, keepdim=True) < 0.0, -1.0, 1.0)
    across = torch.stack([-normal[:, 1], normal[:, 0]], -1)  # z x normal

    def mid_half(points: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        a = (points[..., :2] * across[:, None]).sum(-1)
        z = points[..., 2]
        a_lo, a_hi, z_lo, z_hi = a.amin(-1), a.amax(-1), z.amin(-1), z.amax(-1)
        return (a_lo + a_hi) / 2, (a_hi - a_lo) / 2, (z_lo + z_hi) / 2, (z_hi - z_lo) / 2

    pa, half_w, pz, half_h = mid_half(panel)
    ha, _, hz, _ = mid_half(handle)
    half_w, half_h = half_w.clamp(min=1e-3), half_h.clamp(min=1e-3)
    out = torch.stack(
        [(ha - pa) / half_w, (hz - pz) / half_h, half_w / PANEL_FRAME_SCALE_M, half_h / PANEL_FRAME_SCALE_M], -1
    )
    return out.reshape(*lead, HANDLE_PLACE_DIM)


@dataclass
class ArtiestOut:
    alpha_ext: torch.Tensor
    alpha_prop: torch.Tensor
    gamma: torch.Tensor
    alpha_mix: torch.Tensor


class ArtIEst(nn.Module):
    def __init__(self, cfg: ModelConfig, safe_dim: int) -> None:
        super().__init__()
        if cfg.artiest_mode not in ARTIEST_MODES:
            raise ValueError(f"artiest_mode must be one of {ARTIEST_MODES}")
        if cfg.artiest_frame not in ARTIEST_FRAMES:
            raise ValueError(f"artiest_frame must be one of {ARTIEST_FRAMES}, got {cfg.artiest_frame!r}")
        self.mode = cfg.artiest_mode
        panel = cfg.artiest_frame == "panel"
        place = HANDLE_PLACE_DIM if cfg.artiest_frame == "base_place" else 0
        ext_in = 2 * safe_dim + 5 + (0 if panel else 9) + place
        prop_in = PROPRIO_DIM + cfg.latent_dim + 2 * safe_dim + (3 if panel else 0) + place
        if self.mode == "mono":
            self.ext = mlp(prop_in + 5, cfg.artiest_hidden, 3)
        else:
            self.ext = mlp(ext_in, cfg.artiest_hidden, 3)
        if self.mode == "gated":
            self.prop = mlp(prop_in, cfg.artiest_hidden, 3)
            self.gate = mlp(cfg.latent_dim + 6, cfg.gate_hidden, 1)

    def forward(self, ext_in: torch.Tensor, prop_in: torch.Tensor, z: torch.Tensor, orient: torch.Tensor) -> ArtiestOut:
        """The estimates from the inputs :meth:`PlannerModel.artiest_inputs` gives (``z``: the
        history latent, ``orient``: the robot's orientation, which the "mono" variant adds to
        the proprioceptive input)."""
        if self.mode == "mono":
            a = self.ext(torch.cat([prop_in, orient], -1))
            zero = torch.zeros_like(a[..., :1])
            return ArtiestOut(a, a, zero, a)
        a_ext = self.ext(ext_in)
        if self.mode == "ext_only":
            zero = torch.zeros_like(a_ext[..., :1])
            return ArtiestOut(a_ext, a_ext, zero, a_ext)
        a_prop = self.prop(prop_in)
        gamma = torch.sigmoid(self.gate(torch.cat([z, a_ext, a_prop], -1)))
        return ArtiestOut(a_ext, a_prop, gamma, (1 - gamma) * a_ext + gamma * a_prop)


def artiest_loss(
    out: ArtiestOut, alpha_gt: torch.Tensor, opening_mask: torch.Tensor, mode: str
) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """MSE of every estimate to the GT alpha; the proprioceptive head only where ``opening_mask`` is 1.

    Args:
        out: the estimates, each (B, 3).
        alpha_gt: (B, 3) ground truth.
        opening_mask: (B,) 1 while the object is opening, else 0.
    """
    ext = ((out.alpha_ext - alpha_gt) ** 2).sum(-1).mean()
    logs = {"artiest_ext_mse": ext.detach()}
    loss = ext
    if mode == "gated":
        m = opening_mask.float()
        prop = (((out.alpha_prop - alpha_gt) ** 2).sum(-1) * m).sum() / m.sum().clamp(min=1.0)
        mix = ((out.alpha_mix - alpha_gt) ** 2).sum(-1).mean()
        loss = loss + prop + mix
        logs.update({"artiest_prop_mse": prop.detach(), "artiest_mix_mse": mix.detach()})
    return loss, logs


def direction_error_rad(est: torch.Tensor, gt: torch.Tensor) -> torch.Tensor:
    """(B,) angle between estimated and true alpha [rad]."""
    c = (est * gt).sum(-1) / (est.norm(dim=-1) * gt.norm(dim=-1)).clamp(min=1e-8)
    return torch.arccos(c.clamp(-1.0, 1.0))


class PlannerModel(nn.Module):
    """Normaliser + VAE + ArtIEst + Gaussian actor + critic on the flat observation."""

    def __init__(self, cfg: ModelConfig, layout: ObsLayout) -> None:
        super().__init__()
        self.cfg, self.layout = cfg, layout
        self.sl = layout.slices()
        self.normalizer = EmpiricalNormalizer(layout.dim)
        self.vae = HistoryVAE(cfg)
        self.artiest = ArtIEst(cfg, layout.safe_dim)
        bad = [k for k in cfg.actor_history_lags if not 1 <= k < HISTORY_LEN]
        if bad:
            raise ValueError(f"actor_history_lags must lie in [1, {HISTORY_LEN - 1}] steps, got {bad}")
        unknown = [g for g in cfg.actor_history_groups if g not in PROPRIO_GROUPS]
        if unknown or not cfg.actor_history_groups:
            raise ValueError(f"actor_history_groups: {unknown or 'none'}; choose from {', '.join(PROPRIO_GROUPS)}")
        #: The proprioception channels the history taps cover.
        self.tap_channels = torch.cat(
            [torch.arange(PROPRIO_GROUPS[g].start, PROPRIO_GROUPS[g].stop) for g in cfg.actor_history_groups]
        )
        #: The actor's input without the history taps (they come last).
        self.actor_base_dim = PROPRIO_DIM + cfg.latent_dim + layout.safe_dim + 3 + 3 + 2
        self.actor_dim = self.actor_base_dim + len(cfg.actor_history_lags) * len(self.tap_channels)
        self.critic_dim = self.actor_dim + PRIVILEGED_DIM + 1
        if cfg.actor_members < 1:
            raise ValueError(f"actor_members must be >= 1, got {cfg.actor_members}")
        if cfg.ee_residual and cfg.actor_members != 1:
            raise ValueError("ee_residual needs a single actor (actor_members = 1)")
        self.actor: nn.Module = (
            mlp(self.actor_dim, cfg.actor_hidden, ACTION_DIM)
            if cfg.actor_members == 1
            else MeanOfActors([mlp(self.actor_dim, cfg.actor_hidden, ACTION_DIM) for _ in range(cfg.actor_members)])
        )
        if cfg.ee_residual:
            self.actor = EEResidualActor(self.actor, self.normalizer)  # type: ignore[arg-type]
        self.critic = mlp(self.critic_dim, cfg.critic_hidden, 1)
        self.log_std = nn.Parameter(torch.full((ACTION_DIM,), float(torch.log(torch.tensor(cfg.init_std)))))

    def groups(self, obs: torch.Tensor) -> dict[str, torch.Tensor]:
        n = self.normalizer(obs)
        return {k: n[..., s] for k, s in self.sl.items()} | {"raw_" + k: obs[..., s] for k, s in self.sl.items()}

    def artiest_inputs(self, g: dict[str, torch.Tensor], z: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(exteroceptive, proprioceptive) estimator inputs from the groups ``g``
        (:meth:`groups`) and the history latent ``z``, in ``ModelConfig.artiest_frame``."""
        if self.cfg.artiest_frame == "panel":
            n = g["raw_safe_handle"].shape[:-1]
            handle = g["raw_safe_handle"].reshape(*n, -1, 3)
            panel = g["raw_safe_panel"].reshape(*n, -1, 3)
            centre = panel.mean(-2, keepdim=True)
            safe = torch.cat([(handle - centre).flatten(-2), (panel - centre).flatten(-2)], -1) / PANEL_FRAME_SCALE_M
            ext_in = torch.cat([safe, g["orientation"]], -1)
            prop_in = torch.cat([g["proprio"], z, safe, g["raw_ee_to_handle"] / PANEL_FRAME_SCALE_M], -1)
            return ext_in, prop_in
        safe = torch.cat([g["safe_handle"], g["safe_panel"]], -1)
        ext_in = torch.cat([safe, g["orientation"], g["proprio"][..., EE_POSE_IN_PROPRIO]], -1)
        prop_in = torch.cat([g["proprio"], z, safe], -1)
        if self.cfg.artiest_frame == "base_place":
            place = handle_place(g["raw_safe_handle"], g["raw_safe_panel"])
            return torch.cat([ext_in, place], -1), torch.cat([prop_in, place], -1)
        return ext_in, prop_in

    def features(
        self, obs: torch.Tensor, detach: bool = True
    ) -> tuple[torch.Tensor, torch.Tensor, ArtiestOut, dict[str, torch.Tensor]]:
        """(actor input, critic input, ArtIEst outputs, groups). ``detach``: the history latent
        and ``alpha_mix`` enter the actor's input without their gradient, as training needs (the
        VAE and ArtIEst learn from their own losses); ``False`` keeps it (:meth:`action_mean`)."""
        g = self.groups(obs)
        mu, _ = self.vae.encode(g["history"])
        z = mu.detach() if detach else mu
        ext_in, prop_in = self.artiest_inputs(g, z)
        art = self.artiest(ext_in, prop_in, z, g["orientation"])
        actor_in = torch.cat(
            [
                g["proprio"],
                z,
                g["safe_handle"],
                art.alpha_mix.detach() if detach else art.alpha_mix,
                g["ee_to_handle"],
                g["heading"],
                *self.history_taps(g["history"]),
            ],
            -1,
        )
        critic_in = torch.cat([actor_in, g["privileged"], g["contact"]], -1)
        return actor_in, critic_in, art, g

    def history_taps(self, history: torch.Tensor) -> list[torch.Tensor]:
        """For each of ``actor_history_lags`` k, the newest normalised proprioception less the one
        k steps before it (the history is oldest first and ends with the current step), on the
        channels of ``actor_history_groups``. Laid out lag by lag (:meth:`tap_columns`)."""
        if not self.cfg.actor_history_lags:
            return []  # the default: nothing to gather on the planner's 50 Hz step
        h = history.reshape(*history.shape[:-1], HISTORY_LEN, PROPRIO_DIM)[..., self.tap_channels]
        return [h[..., -1, :] - h[..., -1 - k, :] for k in self.cfg.actor_history_lags]

    def tap_columns(self, groups: tuple[str, ...]) -> list[int]:
        """The actor-input columns of the history taps of the proprioception ``groups``, every lag
        (after the base input, one block of ``tap_channels`` per lag, as :meth:`history_taps`)."""
        ch = [int(c) for c in self.tap_channels]
        return [
            self.actor_base_dim + j * len(ch) + ch.index(c)
            for j in range(len(self.cfg.actor_history_lags))
            for g in groups
            for c in range(PROPRIO_GROUPS[g].start, PROPRIO_GROUPS[g].stop)
        ]

    def action_mean(self, obs: torch.Tensor) -> torch.Tensor:
        """The actor's action mean for ``obs``, differentiable with respect to every input along
        every path, ArtIEst and the history encoder included (saliency,
        :func:`planner.paper_figures.point_saliency`)."""
        actor_in, _, _, _ = self.features(obs, detach=False)
        return self.actor(actor_in)

    def distribution(self, actor_in: torch.Tensor) -> torch.distributions.Normal:
        mean = self.actor(actor_in)
        return torch.distributions.Normal(mean, self.log_std.exp().expand_as(mean))

    @property
    def alpha_in_actor(self) -> slice:
        """Where ``alpha_mix`` lies in the actor's input."""
        start = PROPRIO_DIM + self.cfg.latent_dim + self.layout.safe_dim
        return slice(start, start + 3)

    @torch.no_grad()
    def act(
        self,
        obs: torch.Tensor,
        deterministic: bool = False,
        generator: torch.Generator | None = None,
        alpha: torch.Tensor | Callable[[ArtiestOut, dict[str, torch.Tensor]], torch.Tensor] | None = None,
    ) -> tuple[torch.Tensor, ArtiestOut, torch.Tensor]:
        """(action, ArtIEst outputs, the actor's input). A sampled action draws from ``generator``
        when one is given (reproducible evaluation), else from torch's global generator. ``alpha``
        (batch, 3), or a function of the ArtIEst outputs and the observation groups that gives
        it: the actor sees it in place of ``alpha_mix`` (the ArtIEst outputs returned are still
        ArtIEst's)."""
        actor_in, _, art, g = self.features(obs)
        if callable(alpha):
            alpha = alpha(art, g)
        if alpha is not None:
            actor_in = actor_in.clone()
            actor_in[..., self.alpha_in_actor] = alpha.to(actor_in.dtype)
        dist = self.distribution(actor_in)
        if deterministic:
            return dist.mean, art, actor_in
        if generator is None:
            return dist.sample(), art, actor_in
        noise = torch.randn(dist.mean.shape, generator=generator, dtype=dist.mean.dtype)
        return dist.mean + dist.stddev * noise, art, actor_in


def with_history_taps(
    model: PlannerModel, lags: tuple[int, ...], groups: tuple[str, ...] | None = None
) -> PlannerModel:
    """A copy of ``model`` whose actor also sees the history taps ``lags`` on the proprioception
    groups ``groups`` (default: all; :attr:`ModelConfig.actor_history_lags`,
    ``actor_history_groups``), and acts exactly as ``model`` does until it is refitted: the new
    input columns of the actor's and the critic's first layers start at zero. Everything else
    (normaliser, VAE, ArtIEst, the other weights) is ``model``'s."""
    if model.cfg.actor_history_lags:
        raise ValueError(f"the model already has history taps {model.cfg.actor_history_lags}")
    if model.cfg.actor_members != 1:
        raise ValueError("history taps are added to a single actor, not to an ensemble")
    cfg = replace(model.cfg, actor_history_lags=tuple(lags))
    if groups is not None:
        cfg = replace(cfg, actor_history_groups=tuple(groups))
    out = PlannerModel(cfg, model.layout)
    state = model.state_dict()
    at = model.actor_base_dim
    for key, new_dim in (("actor.0.weight", out.actor_dim), ("critic.0.weight", out.critic_dim)):
        w = state[key]
        state[key] = torch.cat([w[:, :at], w.new_zeros(w.shape[0], new_dim - w.shape[1]), w[:, at:]], 1)
    out.load_state_dict(state)
    return out


def zero_history_taps(model: PlannerModel, groups: tuple[str, ...]) -> list[int]:
    """A run-time ablation, in place: the actor's first-layer weights on the history taps of the
    proprioception ``groups`` (every lag) set to zero, so the actor acts as if those channels had
    not changed. Returns the actor-input columns zeroed."""
    if not model.cfg.actor_history_lags or model.cfg.actor_members != 1:
        raise ValueError("the model has no history taps on a single actor to zero")
    missing = [g for g in groups if g not in model.cfg.actor_history_groups]
    if missing:
        raise ValueError(f"not among the model's tapped groups {model.cfg.actor_history_groups}: {missing}")
    cols = model.tap_columns(groups)
    first = model.actor[0] if isinstance(model.actor, nn.Sequential) else None
    if not isinstance(first, nn.Linear):
        raise ValueError("the actor does not start with a linear layer")
    with torch.no_grad():
        first.weight[:, cols] = 0.0
    return cols
