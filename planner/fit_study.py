"""Compare DAgger fitting settings offline, on the samples a run saved (``--save-data``).

Each setting fits a fresh copy of the initial actor to the pooled samples of the chosen rounds
(the same :func:`planner.imitation.fit_actor` as a DAgger round) and reports its train and
held-out loss and its wall-clock, one JSON line per setting:

``python -m planner.fit_study runs/dagger_cos_data --init planner/checkpoints/stage6/planner.pt
--rounds 1 2 3 --settings 20:1e-3 20:3e-3 20:3e-3:cos 20:1e-2 20:1e-2:cos 60:3e-3``

A setting is ``EPOCHS:LR``, optionally followed by ``:cos`` (cosine annealing to zero) and
``:bBATCH`` (its own mini-batch size instead of ``--batch``) and ``:wWARMUP`` (a linear warm-up
over that fraction of the steps) and ``:pWEIGHT`` (the fitting weight of the pull samples,
:func:`pull_mask`) and ``:aH1-H2-...`` (a freshly initialised actor with these hidden widths
instead of the initial one) and ``:hK1-K2-...`` (history taps: the actor, freshly initialised,
also sees the change of the proprioception part of its input over K steps of the same episode,
rebuilt from the saved samples; :func:`history_taps`), e.g. ``10:1e-2:cos:b256:w0.05``,
``20:5e-3:cos:b512:p5``, ``20:5e-3:cos:a512-256-128`` or ``20:5e-3:cos:h5-12-24``.

With ``--eval-round K`` each row also reports how the fitted actor pulls on round K's samples
(:func:`pull_metrics`; hold K out of ``--rounds`` for a held-out figure): the median lead of the
label's EE target ahead of the measured EE, the median lead of the fitted target projected on
the label's direction, their distance, and the gripper agreement. Stage 16 (docs/planner.md)
measured with it that a weight-1 fit keeps half of the pull lead:

``python -m planner.fit_study runs/dagger_bank_fresh --init runs/stage6_bank/planner.pt --rounds 1 2 3 4 5 6 7
8 9 10 11 --eval-round 12 --batch 512 --settings 20:5e-3:cos 20:5e-3:cos:p5``

``--check-fits`` fits nothing: it reports, per round, whether the run's own fit lowered the loss
on its pool (:func:`check_fits`), the check ``planner.imitation --reject-worse-fits`` makes:

``python -m planner.fit_study runs/dagger_pull5 --rounds 1 2 3 4 5 6 7 8 9 10 11 12 13 --check-fits``
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import torch

from openheart.contracts import DEFAULT_EE_POS_M
from openheart.errors import ConfigError
from planner.config import load_config, save_config
from planner.imitation import fit_actor, pool_loss
from planner.networks import EE_POS_IN_ACTOR_IN, EEResidualActor, EmpiricalNormalizer, mlp
from planner.observations import ACTION_DIM, EE_POS_SCALE_M, HISTORY_LEN, PROPRIO_DIM
from planner.policy import LearnedPlanner


@dataclass(frozen=True)
class FitSetting:
    epochs: int
    lr: float
    cosine: bool
    batch: int | None = None  # None: the study's --batch
    warmup: float = 0.0
    pull_weight: float | None = None  # None: the weights as saved
    actor_hidden: tuple[int, ...] | None = None  # None: the initial actor, warm
    history_lags: tuple[int, ...] = ()  # history taps (a fresh actor)
    ee_residual: bool = False  # the actor's EE outputs offset from the measured EE (EEResidualActor)

    @classmethod
    def parse(cls, text: str) -> FitSetting:
        parts = text.split(":")
        try:
            if len(parts) < 2:
                raise ValueError(text)
            cosine, batch, warmup, pull, residual = False, None, None, None, False
            hidden: tuple[int, ...] | None = None
            lags: tuple[int, ...] | None = None
            for extra in parts[2:]:
                if extra == "cos" and not cosine:
                    cosine = True
                elif extra == "r" and not residual:
                    residual = True
                elif extra.startswith("b") and batch is None:
                    batch = int(extra[1:])
                elif extra.startswith("w") and warmup is None:
                    warmup = float(extra[1:])
                elif extra.startswith("p") and pull is None:
                    pull = float(extra[1:])
                elif extra.startswith("a") and hidden is None:
                    hidden = tuple(int(h) for h in extra[1:].split("-"))
                elif extra.startswith("h") and lags is None:
                    lags = tuple(int(k) for k in extra[1:].split("-"))
                else:
                    raise ValueError(text)
            s = cls(int(parts[0]), float(parts[1]), cosine, batch, warmup or 0.0, pull, hidden, lags or (), residual)
        except ValueError as e:
            raise ConfigError(
                f"fit setting {text!r}: expected EPOCHS:LR[:cos][:r][:bBATCH][:wWARMUP][:pWEIGHT][:aH1-H2-...][:hK1-K2-...], "
                "e.g. 20:1e-2:cos or 10:1e-2:cos:b256:w0.05"
            ) from e
        bad_pull = s.pull_weight is not None and not s.pull_weight > 0
        bad_hidden = s.actor_hidden is not None and min(s.actor_hidden) < 1
        bad_batch = s.batch is not None and s.batch < 1
        bad_lags = any(not 1 <= k < HISTORY_LEN for k in s.history_lags)
        bad = s.epochs < 1 or not s.lr > 0 or bad_batch or not 0 <= s.warmup < 1 or bad_pull or bad_hidden or bad_lags
        if bad:
            raise ConfigError(
                f"fit setting {text!r}: epochs >= 1, lr > 0, batch >= 1, warmup in [0, 1), pull weight > 0, "
                f"hidden widths >= 1 and lags in [1, {HISTORY_LEN - 1}]"
            )
        return s


def episode_lengths(run_dir: Path, rounds: list[int], episode_steps: int) -> np.ndarray:
    """The length of every episode in the pool of ``rounds``, in order: saved with the samples
    (``episode_lengths``), or for a run saved before that, ``episode_steps`` each where every
    round's samples divide into such episodes (tracker rounds run their whole 15 s)."""
    out = []
    for k in rounds:
        with np.load(run_dir / f"round_{k}" / "data.npz") as z:
            if "episode_lengths" in z.files:
                out.append(z["episode_lengths"])
                continue
            n = len(z["labels"])
        if n % episode_steps:
            raise ConfigError(
                f"round {k}: {n} samples, not whole episodes of {episode_steps} steps, and no episode lengths saved"
            )
        out.append(np.full(n // episode_steps, episode_steps))
    return np.concatenate(out)


def history_taps(inputs: torch.Tensor, lengths: np.ndarray, lags: tuple[int, ...]) -> torch.Tensor:
    """``inputs`` with, for each lag K, the change of their proprioception part (the first
    ``PROPRIO_DIM`` columns) over K steps of the same episode appended; within K steps of an
    episode's start the change is from its first step, as the history is filled with it."""
    if int(lengths.sum()) != len(inputs):
        raise ConfigError(f"episode lengths sum to {int(lengths.sum())}, the pool has {len(inputs)} samples")
    pro = inputs[:, :PROPRIO_DIM]
    start = torch.from_numpy(np.repeat(np.cumsum(lengths) - lengths, lengths))
    idx = torch.arange(len(inputs))
    taps = [pro - pro[torch.maximum(idx - k, start)] for k in lags]
    return torch.cat([inputs, *taps], 1)


def load_pool(run_dir: Path, rounds: list[int]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The samples of ``rounds`` saved under ``run_dir/round_K/data.npz``, concatenated."""
    parts = []
    for k in rounds:
        f = run_dir / f"round_{k}" / "data.npz"
        if not f.is_file():
            raise ConfigError(f"{f} not found: run planner.imitation with --save-data")
        parts.append(np.load(f))
    cat = {key: torch.from_numpy(np.concatenate([p[key] for p in parts])) for key in ("inputs", "labels", "weights")}
    return cat["inputs"], cat["labels"], cat["weights"]


def pull_mask(labels: torch.Tensor, weights: torch.Tensor, pull_weight: float = 1.0) -> torch.Tensor:
    """The feedback teacher's pull samples in a run made with ``--pull-weight pull_weight``: the
    label closes the gripper and the sample carries that weight (its close labels carry the
    grasp weight; walk and release labels open the gripper)."""
    return (labels[:, 9] > 0) & (weights == pull_weight)


def run_pull_weight(run_dir: Path) -> float:
    """The ``--pull-weight`` a DAgger run was made with (its ``dagger.json``; 1 where the report
    predates the option), refused where its pull and close samples carry the same weight and so
    cannot be told apart."""
    f = run_dir / "dagger.json"
    if not f.is_file():
        raise ConfigError(f"{f} not found: not a planner.imitation run")
    try:
        report = json.loads(f.read_text())
        pull, grasp = float(report.get("pull_weight", 1.0)), float(report.get("grasp_weight", 1.0))
    except (json.JSONDecodeError, TypeError, ValueError, AttributeError) as e:
        raise ConfigError(f"{f}: not a DAgger report ({e})") from e
    if pull == grasp:
        raise ConfigError(
            f"{run_dir}: pull and close samples both carry weight {pull}; the pull samples can't be told apart"
        )
    return pull


def pull_metrics(
    actor: torch.nn.Module,
    normalizer: EmpiricalNormalizer,
    inputs: torch.Tensor,
    labels: torch.Tensor,
    weights: torch.Tensor,
    min_lead_m: float = 0.04,
    pull_weight: float = 1.0,
) -> dict[str, float]:
    """How ``actor`` pulls on the pull samples (:func:`pull_mask`) whose label leads the measured
    EE by more than ``min_lead_m`` (the pull proper, not its first steps): median label lead,
    median fitted lead along the label's direction, median distance between the two EE targets
    [m], gripper agreement, and the samples' MSE; all in the heading frame."""
    sd = torch.sqrt(normalizer.var + normalizer.eps)[EE_POS_IN_ACTOR_IN]
    ee = inputs[:, EE_POS_IN_ACTOR_IN] * sd + normalizer.mean[EE_POS_IN_ACTOR_IN]
    with torch.no_grad():
        pred = actor(inputs)
    base, scale = torch.tensor(DEFAULT_EE_POS_M), torch.from_numpy(EE_POS_SCALE_M).float()
    target = base + labels[:, 0:3].clamp(-1, 1) * scale
    fitted = base + pred[:, 0:3].clamp(-1, 1) * scale
    lead = target - ee
    m = pull_mask(labels, weights, pull_weight) & (lead.norm(dim=1) > min_lead_m)
    if not bool(m.any()):
        raise ConfigError(f"the evaluation round has no pull samples at weight {pull_weight} (a feedback-teacher run?)")
    u = lead[m] / lead[m].norm(dim=1, keepdim=True)
    return {
        "pull_samples": int(m.sum()),
        "pull_lead_label_m": float(lead[m].norm(dim=1).median()),
        "pull_lead_fit_m": float(((fitted[m] - ee[m]) * u).sum(1).median()),
        "pull_target_err_m": float((fitted[m] - target[m]).norm(dim=1).median()),
        "pull_gripper_agreement": float((pred[m, 9] > 0).float().mean()),
        "pull_mse": float(((pred[m] - labels[m]) ** 2).mean()),
    }


def study(
    init: Path,
    run_dir: Path,
    rounds: list[int],
    settings: list[FitSetting],
    batch: int = 1024,
    seed: int = 0,
    eval_round: int | None = None,
    save_dir: Path | None = None,
) -> list[dict[str, object]]:
    """Fit each setting; with ``save_dir``, setting k's fitted model is saved as a planner
    checkpoint ``save_dir/setting_k/student.pt`` (with its config), for ``openheart eval``."""
    x, y, w = load_pool(run_dir, rounds)
    needs_pull = eval_round is not None or any(s.pull_weight is not None for s in settings)
    pw = run_pull_weight(run_dir) if needs_pull else 1.0
    if any(s.pull_weight is not None for s in settings) and not bool(pull_mask(y, w, pw).any()):
        raise ConfigError(f"{run_dir}: no pull samples to reweight (a feedback-teacher run?)")
    held = None if eval_round is None else load_pool(run_dir, [eval_round])
    lengths = held_lengths = None
    if any(s.history_lags for s in settings):  # the episodes the taps must stay inside
        steps = round(load_config(init.parent / "config.json").env.episode_s / LearnedPlanner.control_dt_s)
        lengths = episode_lengths(run_dir, rounds, steps)
        held_lengths = None if eval_round is None else episode_lengths(run_dir, [eval_round], steps)
    out: list[dict[str, object]] = []
    for s in settings:
        torch.manual_seed(seed)
        model = LearnedPlanner.from_checkpoint(init).model
        xs, held_s = x, held
        if s.history_lags and lengths is not None:
            xs = history_taps(x, lengths, s.history_lags)
            if held is not None and held_lengths is not None:
                held_s = (history_taps(held[0], held_lengths, s.history_lags), held[1], held[2])
        if s.actor_hidden is not None or s.history_lags:
            hidden = model.cfg.actor_hidden if s.actor_hidden is None else s.actor_hidden
            model.actor = mlp(xs.shape[1], hidden, ACTION_DIM)
        if s.ee_residual and not model.cfg.ee_residual:
            # The initial actor's layers, its EE outputs now read as offsets from the measured EE.
            model.actor = EEResidualActor(model.actor, model.normalizer)  # type: ignore[arg-type]
        actor = model.actor
        t0 = time.time()
        b = batch if s.batch is None else s.batch
        ws = w if s.pull_weight is None else torch.where(pull_mask(y, w, pw), torch.tensor(s.pull_weight), w)
        fit = fit_actor(actor, xs, y, s.epochs, s.lr, seed, b, ws, cosine=s.cosine, warmup=s.warmup)
        row: dict[str, object] = {
            "epochs": s.epochs,
            "lr": s.lr,
            "cosine": s.cosine,
            "warmup": s.warmup,
            "batch": b,
            "pull_weight": s.pull_weight,
            "actor_hidden": None if s.actor_hidden is None else list(s.actor_hidden),
            "history_lags": list(s.history_lags),
            "ee_residual": s.ee_residual,
            "samples": len(x),
            **fit,
        }
        if held_s is not None:
            row |= {
                "eval_round": eval_round,
                "eval_loss": pool_loss(actor, *held_s),
                **pull_metrics(actor, model.normalizer, *held_s, pull_weight=pw),
            }
        row["wall_s"] = round(time.time() - t0, 1)
        if save_dir is not None:
            if s.actor_hidden is not None or s.history_lags:
                raise ConfigError("--save-dir saves warm actors only (no :a or :h settings)")
            cfg = load_config(init.parent / "config.json")
            cfg = replace(cfg, model=replace(cfg.model, ee_residual=cfg.model.ee_residual or s.ee_residual))
            dst = save_dir / f"setting_{len(out)}" / "student.pt"
            dst.parent.mkdir(parents=True, exist_ok=True)
            torch.save({"model": model.state_dict(), "iteration": 0}, dst)
            save_config(cfg, dst.parent / "config.json")
            row["checkpoint"] = str(dst)
        print(json.dumps(row), flush=True)
        out.append(row)
    return out


def check_fits(run_dir: Path, rounds: list[int]) -> list[dict[str, object]]:
    """For each of ``rounds`` K, the pool loss (:func:`planner.imitation.pool_loss`, saved weights)
    on the samples of rounds 1..K of the actor before round K's fit (``round_{K-1}``) and after
    it (``round_K``): the check ``--reject-worse-fits`` makes during a run, made afterwards on a
    run saved with ``--save-data``."""
    if min(rounds) < 1:
        raise ConfigError(f"round {min(rounds)}: rounds count from 1")
    per_round = [load_pool(run_dir, [j]) for j in range(1, max(rounds) + 1)]  # each file read once
    out: list[dict[str, object]] = []
    for k in rounds:
        x, y, w = (torch.cat([r[i] for r in per_round[:k]]) for i in range(3))
        before, after = (
            pool_loss(LearnedPlanner.from_checkpoint(run_dir / f"round_{j}" / "student.pt").model.actor, x, y, w)
            for j in (k - 1, k)
        )
        row: dict[str, object] = {
            "round": k,
            "pool_loss_before": before,
            "pool_loss_after": after,
            "fit_rejected": after > before,
        }
        print(json.dumps(row), flush=True)
        out.append(row)
    return out


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir", type=Path, help="a planner.imitation run made with --save-data")
    p.add_argument("--init", type=Path, default=Path("planner/checkpoints/stage6/planner.pt"))
    p.add_argument("--rounds", type=int, nargs="+", required=True)
    p.add_argument(
        "--settings",
        nargs="+",
        default=[],
        help="EPOCHS:LR[:cos][:r][:bBATCH][:wWARMUP][:pWEIGHT][:aH1-H2-...][:hK1-K2-...]",
    )
    p.add_argument("--batch", type=int, default=1024, help="mini-batch size of settings without :bBATCH")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--eval-round", type=int, default=None, help="report the fitted actor's pull on this round's samples"
    )
    p.add_argument("--save-dir", type=Path, default=None, help="save each fitted model as a planner checkpoint here")
    p.add_argument(
        "--check-fits",
        action="store_true",
        help="instead of fitting, report whether each round's saved fit lowered its pool's loss (check_fits)",
    )
    a = p.parse_args(argv)
    if a.check_fits:
        check_fits(a.run_dir, a.rounds)
        return
    if not a.settings:
        p.error("--settings is required (or --check-fits)")
    settings = [FitSetting.parse(s) for s in a.settings]
    study(a.init, a.run_dir, a.rounds, settings, a.batch, a.seed, a.eval_round, a.save_dir)


if __name__ == "__main__":
    main()
