"""PPO with the beta-VAE and ArtIEst losses (rsl_rl's algorithm, extended).

The update follows rsl_rl's ``PPO`` (clipped surrogate, clipped value loss,
entropy bonus, GAE, KL-adaptive learning rate, grad-norm clipping) and adds, on
each mini-batch, the history encoder's beta-VAE loss (same optimiser as the
actor: the paper adapts its learning rate with the actor's) and the ArtIEst MSE
losses (own Adam at a fixed 5e-4). With ``PPOConfig.kickstart_coef`` it also keeps the
state-feedback teacher's labels in the loss (kickstarting; tried in docs/planner.md, "Stage
23"). The algorithm does no I/O: :meth:`update` returns a dict of losses.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from openheart.errors import ConfigError
from planner.networks import PlannerModel, artiest_loss
from planner.observations import PROPRIO_DIM

#: Bounds of the KL-adaptive learning rate (rsl_rl's).
MIN_LEARNING_RATE = 1e-5
MAX_LEARNING_RATE = 1e-2


@dataclass(frozen=True)
class PPOConfig:
    """rsl_rl / legged_gym defaults unless noted."""

    num_learning_epochs: int = 5
    num_mini_batches: int = 4
    clip_param: float = 0.2
    gamma: float = 0.99
    lam: float = 0.95
    value_loss_coef: float = 1.0
    entropy_coef: float = 0.005
    learning_rate: float = 1e-3
    max_grad_norm: float = 1.0
    desired_kl: float = 0.01
    #: ``adaptive``: the KL rule below sets the learning rate (rsl_rl's default); ``fixed``: it
    #: stays at ``learning_rate`` (rsl_rl's other schedule). The rule ties the step to the KL,
    #: which grows as 1/std^2: a fine-tune at a small std sits at the rate's floor.
    schedule: str = "adaptive"
    artiest_learning_rate: float = 5e-4
    vae_loss_coef: float = 1.0
    #: Penalty on action means beyond +-``action_mean_bound`` (rl_games' ``bounds_loss_coef``).
    #: The environment clips actions to [-1, 1]; a Gaussian mean that drifts past the clip gets
    #: no gradient from the surrogate (every sample clips to the same action), so nothing brings
    #: it back (docs/planner.md, Stage 6). Not in rsl_rl (added here).
    bounds_loss_coef: float = 0.1
    action_mean_bound: float = 1.1
    #: Kickstarting (Schmitt et al. 2018): weight of the teacher's labels in the loss, as the
    #: negative log-likelihood of the teacher's action under the policy (its std held fixed in
    #: that term), ``0.5 sum(((mean - label) / std)^2)``, label-weighted over the mini-batch.
    #: Needs ``EnvConfig.teacher_labels``. 0: plain PPO. Not in rsl_rl (added here).
    kickstart_coef: float = 0.0
    #: Updates at the start of a run in which the surrogate is off (the critic, and the actor
    #: on the teacher's labels alone, learn first; a critic carried over from another policy
    #: gives advantages of the wrong policy).
    surrogate_warmup_updates: int = 0
    #: Whether rollouts update the observation normaliser (rsl_rl does). Off for a fine-tune of
    #: a fitted actor: a normaliser that drifts moves the actor's inputs under it.
    update_normalizer: bool = True
    #: Whether the beta-VAE and ArtIEst keep training. Off for a fine-tune that should move the
    #: actor only (the actor's inputs then stay those it was fitted on).
    train_estimators: bool = True

    def __post_init__(self) -> None:
        if self.schedule not in ("adaptive", "fixed"):
            raise ConfigError(f"schedule must be 'adaptive' or 'fixed', got {self.schedule!r}")
        if self.kickstart_coef < 0 or self.surrogate_warmup_updates < 0:
            raise ConfigError("kickstart_coef and surrogate_warmup_updates must be >= 0")


def kickstart_loss(mean: torch.Tensor, std: torch.Tensor, labels: torch.Tensor, weights: torch.Tensor) -> torch.Tensor:
    """``0.5 sum_d ((mean - label) / std)^2`` per sample (the Gaussian policy's negative
    log-likelihood of the label, less its constant, std held fixed), ``weights``-averaged."""
    per_sample = 0.5 * (((mean - labels) / std.detach()) ** 2).sum(-1)
    return (weights * per_sample).sum() / weights.sum().clamp(min=1e-9)


def bounds_loss(mean: torch.Tensor, bound: float) -> torch.Tensor:
    """Sum over action dims of the squared excess of ``|mean|`` over ``bound``, batch-averaged."""
    return ((mean - bound).clamp(min=0.0) ** 2 + (-bound - mean).clamp(min=0.0) ** 2).sum(-1).mean()


@dataclass
class Transition:
    """One step of every env (tensors with leading dim = number of envs)."""

    obs: torch.Tensor
    actor_in: torch.Tensor
    critic_in: torch.Tensor
    actions: torch.Tensor
    log_prob: torch.Tensor
    values: torch.Tensor
    mean: torch.Tensor
    std: torch.Tensor
    rewards: torch.Tensor
    dones: torch.Tensor
    labels: torch.Tensor | None = None
    label_weights: torch.Tensor | None = None


@dataclass
class Batch:
    obs: torch.Tensor
    actor_in: torch.Tensor
    critic_in: torch.Tensor
    actions: torch.Tensor
    old_log_prob: torch.Tensor
    old_mean: torch.Tensor
    old_std: torch.Tensor
    values: torch.Tensor
    advantages: torch.Tensor
    returns: torch.Tensor
    labels: torch.Tensor
    label_weights: torch.Tensor


class RolloutStorage:
    """Fixed-size on-policy buffer of ``num_steps`` x ``num_envs`` transitions."""

    def __init__(
        self, num_steps: int, num_envs: int, obs_dim: int, action_dim: int, actor_dim: int, critic_dim: int
    ) -> None:
        t, e = num_steps, num_envs
        self.obs = torch.zeros(t, e, obs_dim)
        self.actor_in = torch.zeros(t, e, actor_dim)
        self.critic_in = torch.zeros(t, e, critic_dim)
        self.actions = torch.zeros(t, e, action_dim)
        self.log_prob = torch.zeros(t, e)
        self.values = torch.zeros(t, e)
        self.mean = torch.zeros(t, e, action_dim)
        self.std = torch.zeros(t, e, action_dim)
        self.rewards = torch.zeros(t, e)
        self.dones = torch.zeros(t, e)
        self.returns = torch.zeros(t, e)
        self.advantages = torch.zeros(t, e)
        #: The teacher's actions and their weights (zero weight: no label).
        self.labels = torch.zeros(t, e, action_dim)
        self.label_weights = torch.zeros(t, e)
        self.step = 0
        self.num_steps, self.num_envs = t, e

    def add(self, tr: Transition) -> None:
        if self.step >= self.num_steps:
            raise RuntimeError("rollout storage is full; call clear() after the update")
        i = self.step
        self.obs[i], self.actions[i], self.log_prob[i] = tr.obs, tr.actions, tr.log_prob
        self.actor_in[i], self.critic_in[i] = tr.actor_in, tr.critic_in
        self.values[i], self.mean[i], self.std[i] = tr.values, tr.mean, tr.std
        self.rewards[i], self.dones[i] = tr.rewards, tr.dones
        if tr.labels is not None and tr.label_weights is not None:
            self.labels[i], self.label_weights[i] = tr.labels, tr.label_weights
        else:
            self.label_weights[i] = 0.0
        self.step += 1

    def clear(self) -> None:
        self.step = 0

    def compute_returns(self, last_values: torch.Tensor, gamma: float, lam: float) -> None:
        """GAE: ``delta_t = r_t + gamma (1 - d_t) V_{t+1} - V_t``, ``A_t = delta_t + gamma lam (1 - d_t) A_{t+1}``."""
        adv = torch.zeros(self.num_envs)
        for t in reversed(range(self.num_steps)):
            next_v = last_values if t == self.num_steps - 1 else self.values[t + 1]
            not_done = 1.0 - self.dones[t]
            delta = self.rewards[t] + not_done * gamma * next_v - self.values[t]
            adv = delta + not_done * gamma * lam * adv
            self.returns[t] = adv + self.values[t]
        self.advantages = self.returns - self.values

    def mini_batches(self, num_mini_batches: int, epochs: int, generator: torch.Generator | None = None):
        n = self.num_steps * self.num_envs
        size = n // num_mini_batches
        adv = self.advantages.flatten()
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        flat = {
            "obs": self.obs.flatten(0, 1),
            "actor_in": self.actor_in.flatten(0, 1),
            "critic_in": self.critic_in.flatten(0, 1),
            "actions": self.actions.flatten(0, 1),
            "old_log_prob": self.log_prob.flatten(),
            "old_mean": self.mean.flatten(0, 1),
            "old_std": self.std.flatten(0, 1),
            "values": self.values.flatten(),
            "advantages": adv,
            "returns": self.returns.flatten(),
            "labels": self.labels.flatten(0, 1),
            "label_weights": self.label_weights.flatten(),
        }
        for _ in range(epochs):
            perm = torch.randperm(n, generator=generator)
            for k in range(num_mini_batches):
                idx = perm[k * size : (k + 1) * size]
                yield Batch(**{name: v[idx] for name, v in flat.items()})


class PPO:
    """The learner: acts, stores transitions, updates the model."""

    def __init__(self, model: PlannerModel, cfg: PPOConfig, num_steps: int, num_envs: int) -> None:
        self.model, self.cfg = model, cfg
        main = [*model.vae.parameters(), *model.actor.parameters(), *model.critic.parameters(), model.log_std]
        self.optimizer = torch.optim.Adam(main, lr=cfg.learning_rate)
        self.artiest_optimizer = torch.optim.Adam(model.artiest.parameters(), lr=cfg.artiest_learning_rate)
        self.learning_rate = cfg.learning_rate
        #: Updates done (the surrogate warm-up counts them).
        self.updates = 0
        self.storage = RolloutStorage(
            num_steps, num_envs, model.layout.dim, model.log_std.numel(), model.actor_dim, model.critic_dim
        )

    @torch.no_grad()
    def act(
        self, obs: torch.Tensor, labels: tuple[torch.Tensor, torch.Tensor] | None = None
    ) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """A sampled action per env; ``labels``: the teacher's actions for ``obs`` and their
        weights, stored for the kickstarting loss."""
        if self.cfg.kickstart_coef > 0 and labels is None:
            raise ConfigError("kickstart_coef > 0 needs the teacher's labels (EnvConfig.teacher_labels)")
        if self.cfg.update_normalizer:  # as rsl_rl: the observation statistics follow the rollouts
            self.model.normalizer.update(obs)
        actor_in, critic_in, art, _ = self.model.features(obs)
        dist = self.model.distribution(actor_in)
        a = dist.sample()
        self._pending = dict(
            obs=obs,
            actor_in=actor_in,
            critic_in=critic_in,
            actions=a,
            log_prob=dist.log_prob(a).sum(-1),
            values=self.model.critic(critic_in).squeeze(-1),
            mean=dist.mean,
            std=dist.stddev,
            labels=None if labels is None else labels[0],
            label_weights=None if labels is None else labels[1],
        )
        return a, {
            "alpha_mix": art.alpha_mix,
            "alpha_ext": art.alpha_ext,
            "alpha_prop": art.alpha_prop,
            "gamma": art.gamma,
        }

    def process_env_step(self, rewards: torch.Tensor, dones: torch.Tensor, time_outs: torch.Tensor) -> None:
        p = self._pending
        # Bootstrap on time-outs (rsl_rl): the episode was cut, not finished.
        r = rewards + self.cfg.gamma * p["values"] * time_outs.float()
        self.storage.add(Transition(rewards=r, dones=dones.float(), **p))

    @torch.no_grad()
    def compute_returns(self, last_obs: torch.Tensor) -> None:
        _, critic_in, _, _ = self.model.features(last_obs)
        self.storage.compute_returns(self.model.critic(critic_in).squeeze(-1), self.cfg.gamma, self.cfg.lam)

    def set_learning_rate(self, lr: float) -> None:
        """The actor/critic/encoder learning rate, kept in rsl_rl's [1e-5, 1e-2]."""
        self.learning_rate = float(min(MAX_LEARNING_RATE, max(MIN_LEARNING_RATE, lr)))
        for pg in self.optimizer.param_groups:
            pg["lr"] = self.learning_rate

    def update(self) -> dict[str, float]:
        c, m = self.cfg, self.model
        sums: dict[str, float] = {}
        n = 0
        for b in self.storage.mini_batches(c.num_mini_batches, c.num_learning_epochs):
            # The actor and critic see the encoded history and alpha_mix as they were at rollout
            # time (stored inputs), so the KL below measures the policy change only.
            _, _, art, g = m.features(b.obs)
            dist = m.distribution(b.actor_in)
            log_prob = dist.log_prob(b.actions).sum(-1)
            entropy = dist.entropy().sum(-1).mean()
            with torch.no_grad():
                kl = (
                    (
                        torch.log(dist.stddev / b.old_std)
                        + (b.old_std**2 + (b.old_mean - dist.mean) ** 2) / (2.0 * dist.stddev**2)
                        - 0.5
                    )
                    .sum(-1)
                    .mean()
                )
                if c.schedule == "adaptive" and kl > c.desired_kl * 2.0:
                    self.set_learning_rate(self.learning_rate / 1.5)
                elif c.schedule == "adaptive" and 0.0 < kl < c.desired_kl / 2.0:
                    self.set_learning_rate(self.learning_rate * 1.5)
            ratio = torch.exp(log_prob - b.old_log_prob)
            surrogate = torch.max(
                -b.advantages * ratio, -b.advantages * ratio.clamp(1 - c.clip_param, 1 + c.clip_param)
            ).mean()
            surrogate_on = 1.0 if self.updates >= c.surrogate_warmup_updates else 0.0
            kick = kickstart_loss(dist.mean, dist.stddev, b.labels, b.label_weights)
            values = m.critic(b.critic_in).squeeze(-1)
            v_clipped = b.values + (values - b.values).clamp(-c.clip_param, c.clip_param)
            value_loss = torch.max((values - b.returns) ** 2, (v_clipped - b.returns) ** 2).mean()
            hist = g["history"]
            vae_loss, vae_logs = m.vae.loss(hist, hist[..., -PROPRIO_DIM:], m.cfg.vae_beta)
            bounds = bounds_loss(dist.mean, c.action_mean_bound)
            loss = (
                surrogate_on * (surrogate - c.entropy_coef * entropy)
                + c.value_loss_coef * value_loss
                + c.bounds_loss_coef * bounds
                + c.kickstart_coef * kick
            )
            a_loss, a_logs = artiest_loss(art, g["raw_alpha_gt"], g["raw_opening_mask"].squeeze(-1), m.artiest.mode)
            if c.train_estimators:
                loss = loss + c.vae_loss_coef * vae_loss + a_loss
            self.optimizer.zero_grad()
            self.artiest_optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_([p for grp in self.optimizer.param_groups for p in grp["params"]], c.max_grad_norm)
            nn.utils.clip_grad_norm_(m.artiest.parameters(), c.max_grad_norm)
            self.optimizer.step()
            if c.train_estimators:
                self.artiest_optimizer.step()
            logs = {
                "surrogate": surrogate.detach(),
                "value": value_loss.detach(),
                "entropy": entropy.detach(),
                "vae": vae_loss.detach(),
                "bounds": bounds.detach(),
                "kickstart": kick.detach(),
                "label_mse": ((dist.mean.detach() - b.labels) ** 2).mean(-1)[b.label_weights > 0].mean()
                if bool((b.label_weights > 0).any())
                else torch.tensor(float("nan")),
                "mean_out_of_bounds": (dist.mean.detach().abs() > 1.0).float().mean(),
                "artiest": a_loss.detach(),
                "kl": kl,
                # The rule above moves the rate every mini-batch; the last value alone hides
                # that it climbs from the floor early in each update (KL to the rollout policy
                # is ~0 on the first mini-batches) and falls back as the KL accumulates.
                "learning_rate_mean": self.learning_rate,
                **vae_logs,
                **a_logs,
            }
            for k, v in logs.items():
                sums[k] = sums.get(k, 0.0) + float(v)
            n += 1
        self.storage.clear()
        self.updates += 1
        out = {k: v / max(n, 1) for k, v in sums.items()}
        out["learning_rate"] = self.learning_rate
        return out

    def state_dict(self) -> dict:
        return {
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "artiest_optimizer": self.artiest_optimizer.state_dict(),
            "learning_rate": self.learning_rate,
            "updates": self.updates,
        }

    def load_state_dict(self, d: dict) -> None:
        self.model.load_state_dict(d["model"])
        self.optimizer.load_state_dict(d["optimizer"])
        self.artiest_optimizer.load_state_dict(d["artiest_optimizer"])
        self.learning_rate = float(d["learning_rate"])
        self.updates = int(d.get("updates", 0))
