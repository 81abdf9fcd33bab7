"""Consolidate ArtIEst after PPO: refit it on pooled, shuffled rollouts of the trained policy.

During PPO, ArtIEst takes 20 optimiser steps per iteration (5 epochs x 4 mini-batches) on the
current rollout, and each environment keeps its object for a whole episode (~31 iterations).
The estimator therefore tracks the objects that are in the batch right now: the error the
training log shows (~0.1 rad) is measured on objects it has just fitted, while on a fresh
episode it is ~0.5 rad (``python -m planner.probe_artiest`` measures the exteroceptive part).
This step collects rollouts of the trained policy on every training object, pools them and
refits the ArtIEst modules on the shuffled pool with the same loss and learning rate. Actor,
critic, history encoder and normaliser are not touched, so the policy sees the same inputs,
only a better ``alpha_mix``.

With ``--bank N`` the pool also holds episode-start observations of N objects drawn by the
object generator from the training ranges (:mod:`planner.geometry_bank`), oversampled to
``--bank-fraction`` of every epoch: more geometry for the exteroceptive estimator, which is what
the probe says limits it on unseen objects. The report gives the direction error of
``alpha_mix`` on held-out rollouts and at episode start on the test objects (never fitted).

With ``--pull-bank N`` the pool also holds ``--pull-bank-steps`` steps per env of the policy
on N such generated objects: pulls on far more geometry than the training objects', for the
proprioceptive estimator, which learns the opening from them (docs/planner.md, "Stage 25").

``python -m planner.consolidate SRC.pt DST.pt --steps 1500 --epochs 8 --bank 1500``
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch

from planner.config import save_config
from planner.networks import ARTIEST_FRAMES, PlannerModel, artiest_loss, direction_error_rad

if TYPE_CHECKING:
    from planner.articulated import Articulated


def collect(
    model: PlannerModel,
    cfg: Any,
    steps: int,
    workers: int,
    envs_per_worker: int,
    seed: int,
    oracle_alpha: bool = False,
    objects: list[Articulated] | None = None,
) -> torch.Tensor:
    """(N, obs_dim) observations from ``steps`` steps of every env; half the envs act with the
    policy mean (as in evaluation), half sample (as in training). ``oracle_alpha``: the actor
    acts on the true alpha in place of ``alpha_mix`` (a student fitted with ``planner.imitation
    --oracle-alpha`` then opens, and the pool holds its pulls). ``objects``: where to collect
    (default: the objects of ``cfg.split``)."""
    from tqdm import tqdm

    from planner.articulated import list_objects
    from planner.env import Curriculum
    from planner.vecenv import VecEnv

    env = VecEnv(objects if objects is not None else list_objects(cfg.split), cfg.env, envs_per_worker, workers, seed)
    try:
        env.set_curriculum(Curriculum(1.0, 1.0, 1.0))  # the paper's start distribution, the legged trunk limits
        obs = torch.from_numpy(env.reset()).float()
        mean_mask = (torch.arange(env.num_envs) % 2 == 0)[:, None]
        rows = []
        for _ in tqdm(range(steps), desc="collect", unit="step"):
            with torch.no_grad():
                actor_in, _, _, g = model.features(obs)
                if oracle_alpha:
                    actor_in[..., model.alpha_in_actor] = g["raw_alpha_gt"]
                dist = model.distribution(actor_in)
                act = torch.where(mean_mask, dist.mean, dist.sample())
            rows.append(obs)
            nobs, _, _, _, _ = env.step(act.numpy())
            obs = torch.from_numpy(nobs).float()
        return torch.cat(rows)
    finally:
        env.close()


def fit(
    model: PlannerModel,
    obs: torch.Tensor,
    epochs: int,
    lr: float,
    seed: int,
    batch: int = 512,
    bank: torch.Tensor | None = None,
    bank_fraction: float = 0.25,
    test: torch.Tensor | None = None,
) -> dict[str, Any]:
    """Refit ``model.artiest`` on ``obs`` (shuffled mini-batches); 10 % held out for the report.

    ``bank`` rows are repeated so that they make about ``bank_fraction`` of each epoch;
    ``test`` rows are only measured.
    """
    if not 0.0 <= bank_fraction < 1.0:
        raise ValueError(f"bank_fraction must be in [0, 1), got {bank_fraction}")
    gen = torch.Generator().manual_seed(seed)
    perm = torch.randperm(len(obs), generator=gen)
    n_val = max(1, len(obs) // 10)
    val, train = obs[perm[:n_val]], obs[perm[n_val:]]
    if bank is not None and len(bank) and bank_fraction > 0.0:
        repeats = max(1, round(bank_fraction / (1.0 - bank_fraction) * len(train) / len(bank)))
        train = torch.cat([train, bank.repeat(repeats, 1)])

    def err(x: torch.Tensor) -> tuple[float, float]:
        """Mean direction error of alpha_mix on ``x``, and on its rows of an opening object (nan
        without any)."""
        with torch.no_grad():
            errs, opening = [], []
            for i in range(0, len(x), 4096):
                _, _, art, g = model.features(x[i : i + 4096])
                errs.append(direction_error_rad(art.alpha_mix, g["raw_alpha_gt"]))
                opening.append(g["raw_opening_mask"][:, 0] > 0.5)
            e, m = torch.cat(errs), torch.cat(opening)
            return float(e.mean()), float(e[m].mean()) if m.any() else float("nan")

    before, open_before = err(val)
    test_before = err(test)[0] if test is not None else None
    opt = torch.optim.Adam(model.artiest.parameters(), lr=lr)
    for _ in range(epochs):
        order = torch.randperm(len(train), generator=gen)
        for i in range(0, len(train), batch):
            xb = train[order[i : i + batch]]
            _, _, art, g = model.features(xb)
            loss, _ = artiest_loss(art, g["raw_alpha_gt"], g["raw_opening_mask"].squeeze(-1), model.artiest.mode)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.artiest.parameters(), 1.0)
            opt.step()
    after, open_after = err(val)
    out: dict[str, Any] = {
        "samples": len(obs),
        "val_err_before_rad": before,
        "val_err_after_rad": after,
        "val_opening_err_before_rad": open_before,
        "val_opening_err_after_rad": open_after,
    }
    if bank is not None:
        out["bank_samples"] = len(bank)
    if test is not None:
        out.update({"test_start_err_before_rad": test_before, "test_start_err_after_rad": err(test)[0]})
    return out


def with_fresh_artiest(model: PlannerModel, cfg: Any, frame: str, seed: int) -> tuple[PlannerModel, Any]:
    """A copy of ``model`` (and ``cfg``) whose ArtIEst reads ``frame``, freshly initialised
    (seeded); every other weight is ``model``'s. From ``"base"`` to ``"base_place"`` the
    ArtIEst is ``model``'s, widened (:func:`widened_artiest`), not fresh."""
    new_cfg = replace(cfg, model=replace(cfg.model, artiest_frame=frame))
    torch.manual_seed(seed)
    new = PlannerModel(new_cfg.model, model.layout)
    keep = {k: v for k, v in model.state_dict().items() if not k.startswith("artiest.")}
    if (cfg.model.artiest_frame, frame) == ("base", "base_place"):
        keep |= widened_artiest(model.state_dict(), new.state_dict())
    missing, unexpected = new.load_state_dict(keep, strict=False)
    if unexpected or any(not k.startswith("artiest.") for k in missing):
        raise RuntimeError(f"reframing ArtIEst: unexpected {unexpected}, missing {missing}")
    return new, new_cfg


def widened_artiest(old: dict[str, torch.Tensor], new: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """ArtIEst's weights of ``old`` (frame ``"base"``) for ``new`` (``"base_place"``), whose
    estimators read the same inputs followed by :func:`planner.networks.handle_place`: every
    weight is copied, and the first layers' columns for the added inputs start at zero, so the
    widened ArtIEst starts out giving exactly the old one's estimates."""
    out = {}
    for k, w in new.items():
        if not k.startswith("artiest."):
            continue
        o = old[k]
        if o.shape == w.shape:
            out[k] = o.clone()
        elif o.dim() == 2 and o.shape[0] == w.shape[0] and o.shape[1] < w.shape[1]:
            out[k] = torch.cat([o, torch.zeros(o.shape[0], w.shape[1] - o.shape[1])], 1)
        else:
            raise RuntimeError(f"widening ArtIEst: {k} is {tuple(o.shape)}, the new one {tuple(w.shape)}")
    return out


def consolidate(
    src: Path,
    dst: Path,
    steps: int,
    epochs: int,
    workers: int = 2,
    envs_per_worker: int = 24,
    seed: int = 0,
    bank: int = 0,
    bank_starts: int = 4,
    bank_fraction: float = 0.25,
    test_starts: int = 10,
    artiest_frame: str | None = None,
    oracle_alpha: bool = False,
    pull_bank: int = 0,
    pull_bank_steps: int = 7500,
) -> dict:
    """Collect ``steps`` steps per env with ``src``'s policy, refit ArtIEst, write ``dst``.

    ``pull_bank`` > 0: also ``pull_bank_steps`` steps per env on that many generated objects
    (:func:`planner.geometry_bank.bank_objects`, the bank's first ones).

    ``artiest_frame`` (``ModelConfig.artiest_frame``) other than the source's: the rollouts are
    collected with the source's ArtIEst, which is then replaced by a freshly initialised one
    that reads the other frame, and ``dst``'s config.json says so."""
    from planner.geometry_bank import bank_geometry, bank_observations, split_observations
    from planner.policy import LearnedPlanner

    t0 = time.time()
    torch.manual_seed(seed)
    lp = LearnedPlanner.from_checkpoint(src)  # checks the checkpoint against its config.json
    reframed = artiest_frame is not None and artiest_frame != lp.cfg.model.artiest_frame
    if reframed and dst.parent.resolve() == src.parent.resolve():
        raise ValueError("a consolidation into another ArtIEst frame needs its own directory (config.json changes)")
    model, cfg = lp.model, lp.cfg
    d = torch.load(src, map_location="cpu", weights_only=False)
    frozen = {k: v.clone() for k, v in model.state_dict().items() if not k.startswith("artiest.")}
    obs = collect(model, cfg, steps, workers, envs_per_worker, seed, oracle_alpha)
    if pull_bank > 0:
        from planner.geometry_bank import bank_objects

        with tempfile.TemporaryDirectory(prefix="openheart_bank_") as folder:
            objs = bank_objects(pull_bank, Path(folder))
            pulls = collect(model, cfg, pull_bank_steps, workers, envs_per_worker, seed + 5, oracle_alpha, objs)
        obs = torch.cat([obs, pulls])
        del pulls
    if reframed:
        model, cfg = with_fresh_artiest(model, cfg, str(artiest_frame), seed)
    bank_obs = bank_observations(cfg, bank_geometry(bank), bank_starts, seed + 3) if bank > 0 else None
    test_obs = split_observations(cfg, "test", test_starts, seed + 2) if test_starts > 0 else None
    report = fit(
        model,
        obs,
        epochs,
        cfg.ppo.artiest_learning_rate,
        seed,
        bank=bank_obs,
        bank_fraction=bank_fraction,
        test=test_obs,
    )
    for k, v in model.state_dict().items():  # only ArtIEst moved
        if k in frozen and not torch.equal(frozen[k], v):
            raise RuntimeError(f"consolidation changed {k}")
    new_state = model.state_dict()
    if reframed:  # the optimisers' moments belong to the old ArtIEst's shapes: keep the weights only
        d = {k: v for k, v in d.items() if k != "ppo"} | {"model": new_state}
    elif "ppo" in d:
        d["ppo"]["model"] = new_state
    else:
        d["model"] = new_state
    d.setdefault("extra", {})["artiest_consolidation"] = {
        "steps": steps,
        "epochs": epochs,
        "seed": seed,
        "bank": bank,
        "bank_starts": bank_starts,
        "bank_fraction": bank_fraction,
        "artiest_frame": cfg.model.artiest_frame,
        "collect_oracle_alpha": oracle_alpha,
        "pull_bank": pull_bank,
        "pull_bank_steps": pull_bank_steps if pull_bank > 0 else 0,
        **report,
    }
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save(d, dst)
    if reframed:
        save_config(cfg, dst.parent / "config.json")
    elif dst.parent.resolve() != src.parent.resolve():
        shutil.copyfile(src.parent / "config.json", dst.parent / "config.json")
    report.update(
        {"src": str(src), "dst": str(dst), "steps_per_env": steps, "epochs": epochs, "wall_s": time.time() - t0}
    )
    return report


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("src", type=Path, help="trained checkpoint (config.json beside it)")
    p.add_argument("dst", type=Path, help="where to write the consolidated checkpoint")
    p.add_argument("--steps", type=int, default=1500, help="steps per env to collect (750 = one 15 s episode)")
    p.add_argument("--epochs", type=int, default=8)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--envs-per-worker", type=int, default=24)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--bank", type=int, default=0, help="generated training-range objects added at episode start")
    p.add_argument("--bank-starts", type=int, default=4, help="random robot starts per bank object")
    p.add_argument(
        "--artiest-frame",
        choices=ARTIEST_FRAMES,
        default=None,
        help="refit a fresh ArtIEst that reads this frame (ModelConfig.artiest_frame); default: the source's",
    )
    p.add_argument(
        "--collect-oracle-alpha",
        action="store_true",
        help="the source's actor collects acting on the true alpha (a student fitted with planner.imitation "
        "--oracle-alpha), so the pool holds its pulls",
    )
    p.add_argument(
        "--pull-bank",
        type=int,
        default=0,
        help="also collect on this many generated training-range objects (pulls for the proprioceptive estimator)",
    )
    p.add_argument("--pull-bank-steps", type=int, default=7500, help="steps per env on the --pull-bank objects")
    p.add_argument("--bank-fraction", type=float, default=0.25, help="share of every epoch drawn from the bank")
    p.add_argument("--test-starts", type=int, default=10, help="episode starts per test object for the report (0: off)")
    a = p.parse_args(argv)
    if a.bank < 0 or a.bank_starts < 1 or not 0.0 <= a.bank_fraction < 1.0:
        p.error("--bank must be >= 0, --bank-starts >= 1 and --bank-fraction in [0, 1)")
    if a.pull_bank < 0 or a.pull_bank_steps < 1:
        p.error("--pull-bank must be >= 0 and --pull-bank-steps >= 1")
    out = consolidate(
        a.src,
        a.dst,
        a.steps,
        a.epochs,
        a.workers,
        a.envs_per_worker,
        a.seed,
        bank=a.bank,
        bank_starts=a.bank_starts,
        bank_fraction=a.bank_fraction,
        test_starts=a.test_starts,
        artiest_frame=a.artiest_frame,
        oracle_alpha=a.collect_oracle_alpha,
        pull_bank=a.pull_bank,
        pull_bank_steps=a.pull_bank_steps,
    )
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
