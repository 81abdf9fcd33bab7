"""The paper's two figures of what the planner reads, drawn from episodes of the committed planner.

* **ArtIEst's error transition** (:func:`record_episode`, :func:`plot_transition`): the direction
  error of ``alpha_ext``, ``alpha_prop`` and ``alpha_mix`` against the object's true alpha, and
  the belief gate's ``gamma``, at every planner step of one episode, with the steps the gripper
  touches the moving part shaded and the part's opening beneath. The paper shows one object
  whose cuboids leave the kind of joint ambiguous and one whose cuboids do not.
* **Saliency of the SAFE points** (:func:`point_saliency`, :func:`plot_saliency`): for every
  SAFE point of the handle and of the panel, the norm of the gradient of the actor's action
  (its mean, 10 numbers) with respect to the point's three coordinates, accumulated over 100
  planner steps (by default the 100 that end at the first touch: the approach and the grasp),
  drawn on the points as the robot sees them.

The episodes are :func:`openheart.evaluation.run_episode`'s, with the seed ``openheart eval``
gives the same object and episode, so a figure shows an episode of the committed report::

    openheart figures transition --object test_11_down_knob test_10_down_handle test_01_left_handle \\
        --out docs/images/artiest_transition.png
    openheart figures saliency --object test_03_right_bar test_07_up_handle test_14_drawer_knob \\
        --out docs/images/saliency.png

Each writes a JSON beside the PNG with the figures' numbers (per-phase mean errors and gate,
per-point saliency). ``openheart figures gate`` (:func:`split_summary`) gives the three
estimates by phase over a whole split, beside the best any gate could make of them
(:func:`best_gate_error`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from openheart.errors import ConfigError
from openheart.evaluation import EPISODE_S, StepView, angle_between, episode_seed, run_episode
from planner.policy import DEFAULT_CHECKPOINT, QP_BASE_VEL_LIMIT, LearnedPlanner

#: Planner steps the saliency is accumulated over (the paper's 100).
SALIENCY_STEPS = 100
ESTIMATES = ("ext", "prop", "mix")


class RecordingPlanner(LearnedPlanner):
    """The learned planner, keeping every step's observation and ArtIEst readouts."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.observations: list[np.ndarray] = []
        self.readouts: list[tuple[np.ndarray, np.ndarray, np.ndarray, float]] = []

    def decide(self, obs: np.ndarray, alpha: Any = None) -> np.ndarray:
        action = super().decide(obs, alpha)
        self.observations.append(np.array(obs, dtype=np.float32))
        self.readouts.append(
            (self.last_alpha_ext.copy(), self.last_alpha_prop.copy(), self.last_alpha_mix.copy(), self.last_gamma)
        )
        return action


@dataclass(frozen=True)
class EpisodeRecord:
    """One episode, step by step (``T`` planner steps at 50 Hz).

    Attributes:
        object: the object's name.
        episode, seed: the eval's episode index and its seed.
        success: opened at least a third of the range.
        t_s: (T,) time of each step [s].
        errors: estimate name (``ext``, ``prop``, ``mix``) -> (T,) direction error [rad].
        gamma: (T,) the belief gate's output.
        phase: (T,) ``before`` / ``during`` / ``after`` (as ``artiest_err_*`` split the steps).
        open_fraction: (T,) how far the part is open.
        observations: (T, D) the planner's observations (for :func:`point_saliency`).
        gate_best: (T,) the smallest direction error any gate value in [0, 1] would give
            ``(1 - gamma) alpha_ext + gamma alpha_prop`` at that step [rad]
            (:func:`best_gate_error`).
    """

    object: str
    episode: int
    seed: int
    success: bool
    t_s: np.ndarray
    errors: dict[str, np.ndarray]
    gamma: np.ndarray
    phase: np.ndarray
    open_fraction: np.ndarray
    observations: np.ndarray
    gate_best: np.ndarray

    def phase_means(self) -> dict[str, dict[str, float | None]]:
        """Per phase (and ``entire``): mean error of each estimate, mean gamma, share of steps."""
        return phase_means([self])

    def first_touch(self) -> int | None:
        """Index of the first step that touches the moving part (``None``: never)."""
        hit = np.flatnonzero(self.phase != "before")
        return int(hit[0]) if hit.size else None


def phase_means(records: list[EpisodeRecord]) -> dict[str, dict[str, float | None]]:
    """Over every step of ``records``, per phase (and ``entire``): the share of the steps, the
    mean error of each estimate and of the best gate, and the mean gamma."""
    phase = np.concatenate([r.phase for r in records])
    series = {f"err_{k}_rad": np.concatenate([r.errors[k] for r in records]) for k in ESTIMATES}
    series["err_best_gate_rad"] = np.concatenate([r.gate_best for r in records])
    series["gamma"] = np.concatenate([r.gamma for r in records])
    out: dict[str, dict[str, float | None]] = {}
    for ph in ("before", "during", "after", "entire"):
        m = np.ones(len(phase), bool) if ph == "entire" else phase == ph
        row: dict[str, float | None] = {"share": float(m.mean()) if len(m) else 0.0}
        row.update({k: float(v[m].mean()) if m.any() else None for k, v in series.items()})
        out[ph] = row
    return out


def load_planner(
    checkpoint: Path | str = DEFAULT_CHECKPOINT, pull_assist: bool = True, low_level: str = "qp"
) -> RecordingPlanner:
    """The planner ``openheart eval`` runs on ``low_level`` (its pull assist included; on the
    legged robot, the base-velocity command held inside the QP's trotting envelope)."""
    limit = QP_BASE_VEL_LIMIT if low_level == "qp" else None
    planner = RecordingPlanner.from_checkpoint(checkpoint, base_vel_limit=limit)
    if pull_assist:
        from planner.pull_assist import PullAssist

        planner.pull_assist = PullAssist()
    assert isinstance(planner, RecordingPlanner)
    return planner


def find_object(name: str) -> tuple[int, Any, str]:
    """(index in its split, the object, split) of the object called ``name``."""
    from planner.articulated import list_objects

    for split in ("train", "test"):
        for i, o in enumerate(list_objects(split)):
            if o.name == name:
                return i, o, split
    raise ConfigError(f"no object called {name!r} in the train or test split (see `openheart objects list`)")


def record_episode(
    name: str,
    episode: int = 0,
    low_level: str = "qp",
    seed: int = 0,
    episode_s: float = EPISODE_S,
    checkpoint: Path | str = DEFAULT_CHECKPOINT,
) -> EpisodeRecord:
    """Run the eval's episode ``episode`` of object ``name`` and record it step by step."""
    index, obj, _ = find_object(name)
    planner = load_planner(checkpoint, low_level=low_level)
    views: list[StepView] = []
    ep_seed = episode_seed(seed, index, episode)
    res = run_episode(obj, planner, low_level, ep_seed, episode_s=episode_s, on_step=views.append)
    if len(views) != len(planner.readouts):
        raise RuntimeError(f"{name}: {len(views)} steps measured, {len(planner.readouts)} read out")
    errors: dict[str, list[float]] = {k: [] for k in ESTIMATES}
    best: list[float] = []
    for v, (ext, prop, mix, _) in zip(views, planner.readouts, strict=True):
        for k, est in zip(ESTIMATES, (ext, prop, mix), strict=True):
            errors[k].append(angle_between(est, v.truth_b))
        best.append(best_gate_error(ext, prop, v.truth_b))
    return EpisodeRecord(
        object=name,
        episode=episode,
        seed=ep_seed,
        success=bool(res.success),
        t_s=np.array([v.step for v in views], dtype=float) * planner.control_dt_s,
        errors={k: np.array(e) for k, e in errors.items()},
        gamma=np.array([r[3] for r in planner.readouts]),
        phase=np.array([v.phase for v in views]),
        open_fraction=np.array([v.open_fraction for v in views]),
        observations=np.stack(planner.observations),
        gate_best=np.array(best),
    )


#: Gate values :func:`best_gate_error` tries.
GATE_GRID = np.linspace(0.0, 1.0, 101)


def best_gate_error(ext: np.ndarray, prop: np.ndarray, truth: np.ndarray) -> float:
    """The smallest direction error [rad] of ``(1 - gamma) ext + gamma prop`` over gamma in [0, 1]
    (on a 0.01 grid): what a perfect belief gate would make of these two estimates."""
    mixes = (1.0 - GATE_GRID)[:, None] * ext[None] + GATE_GRID[:, None] * prop[None]
    norms = np.maximum(np.linalg.norm(mixes, axis=1) * np.linalg.norm(truth), 1e-9)
    return float(np.arccos(np.clip(mixes @ truth / norms, -1.0, 1.0)).min())


def _record_job(job: tuple[str, int, str]) -> EpisodeRecord:
    torch.set_num_threads(1)
    name, episode, low_level = job
    rec = record_episode(name, episode, low_level)
    return replace(rec, observations=rec.observations[:0])  # keep the pickle small


def split_summary(split: str, episodes: int = 1, low_level: str = "qp", workers: int = 2) -> dict[str, Any]:
    """ArtIEst's three estimates, its gate and the best gate (:func:`best_gate_error`) over the
    ``episodes`` first eval episodes of every object of ``split``, pooled over the steps of each
    phase: how much of ``alpha_mix``'s error a better belief gate could remove."""
    import multiprocessing as mp

    from tqdm import tqdm

    from planner.articulated import list_objects

    if episodes < 1 or workers < 1:
        raise ConfigError("--episodes and --workers must be >= 1")
    jobs = [(o.name, e, low_level) for o in list_objects(split) for e in range(episodes)]
    with mp.get_context("spawn").Pool(min(workers, len(jobs))) as pool:
        records = list(tqdm(pool.imap(_record_job, jobs), total=len(jobs), desc=f"{split} episodes", leave=False))
    return {
        "split": split,
        "episodes": len(records),
        "low_level": low_level,
        "success_rate": float(np.mean([r.success for r in records])),
        "by_phase": phase_means(records),
    }


def point_saliency(
    planner: LearnedPlanner, observations: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Saliency of the SAFE points over ``observations`` (S, D).

    Returns ``(handle_saliency (N,), panel_saliency (N,), handle_points (N, 3),
    panel_points (N, 3))``: the saliency of point ``j`` is ``sum_s ||d a_s / d p_j||_F``, the
    Frobenius norm of the (10 x 3) Jacobian of step ``s``'s action mean with respect to the
    point, summed over the steps; the points are the first step's, base frame [m]. Gradients
    run through everything the points reach: the actor directly (handle points) and ArtIEst's
    ``alpha_mix`` (handle and panel points).
    """
    if observations.ndim != 2 or len(observations) == 0:
        raise ConfigError("point_saliency needs a (steps, dim) array of at least one observation")
    sl = planner.model.layout.slices()
    x = torch.as_tensor(observations, dtype=torch.float32).clone().requires_grad_(True)
    with torch.enable_grad():
        mean = planner.model.action_mean(x)
    n_act = mean.shape[1]
    sq = {k: torch.zeros(len(x), sl[k].stop - sl[k].start) for k in ("safe_handle", "safe_panel")}
    # A channel that never varied in training is held at its mean when the planner runs, so the
    # deployed action does not depend on it.
    live = torch.as_tensor(~planner.frozen_channels, dtype=torch.float32)
    for i in range(n_act):
        (g,) = torch.autograd.grad(mean[:, i].sum(), x, retain_graph=i < n_act - 1)
        g = g * live
        for k in sq:
            sq[k] += g[:, sl[k]] ** 2
    out = []
    for k in ("safe_handle", "safe_panel"):
        per_point = sq[k].reshape(len(x), -1, 3).sum(-1).sqrt()  # (S, N)
        out.append(per_point.sum(0).numpy().astype(float))
    pts = [observations[0, sl[k]].reshape(-1, 3).astype(float) for k in ("safe_handle", "safe_panel")]
    return out[0], out[1], pts[0], pts[1]


def saliency_window(record: EpisodeRecord, start: int | None = None, steps: int = SALIENCY_STEPS) -> slice:
    """The ``steps`` planner steps from ``start``; ``None``: the ones that end at the first touch
    (or the episode's first ``steps`` when it never touches)."""
    n = len(record.t_s)
    if start is None:
        touch = record.first_touch()
        start = 0 if touch is None else max(0, touch - steps)
    if not 0 <= start < n:
        raise ConfigError(f"saliency window start {start} is outside the episode's {n} steps")
    return slice(start, min(n, start + steps))


# -- figures ---------------------------------------------------------------------------------


def _pyplot() -> Any:
    from planner.plot import _pyplot as pyplot

    return pyplot()


def _shade_contact(ax: Any, record: EpisodeRecord) -> None:
    touching = record.phase == "during"
    dt = float(record.t_s[1] - record.t_s[0]) if len(record.t_s) > 1 else 0.02
    k = 0
    labelled = False
    while k < len(touching):
        if touching[k]:
            j = k
            while j < len(touching) and touching[j]:
                j += 1
            ax.axvspan(
                record.t_s[k], record.t_s[j - 1] + dt, color="0.85", lw=0, label=None if labelled else "in contact"
            )
            labelled = True
            k = j
        else:
            k += 1


def plot_transition(records: list[EpisodeRecord], out: Path) -> None:
    """One column per episode: the three estimates' errors and gamma over time, and the opening."""
    plt = _pyplot()
    fig, axes = plt.subplots(
        2, len(records), figsize=(5.2 * len(records), 5.2), squeeze=False, gridspec_kw={"height_ratios": [3, 1]}
    )
    colours = {"ext": "tab:blue", "prop": "tab:orange", "mix": "tab:green"}
    names = {"ext": r"$\alpha_{ext}$", "prop": r"$\alpha_{prop}$", "mix": r"$\alpha_{mix}$"}
    for c, rec in enumerate(records):
        ax, ax_open = axes[0, c], axes[1, c]
        _shade_contact(ax, rec)
        for k in ESTIMATES:
            ax.plot(rec.t_s, rec.errors[k], color=colours[k], lw=1.2 if k == "mix" else 0.9, label=f"{names[k]} error")
        ax.plot(rec.t_s, rec.gate_best, color="0.4", ls="--", lw=0.7, label="best any gate could give")
        ax.set_ylabel("direction error [rad]")
        ax.set_ylim(0, np.pi)
        ax_g = ax.twinx()
        ax_g.plot(rec.t_s, rec.gamma, color="k", ls=":", lw=1.0, label=r"gate $\gamma$")
        ax_g.set_ylim(0, 1)
        ax_g.set_ylabel(r"$\gamma$")
        means = rec.phase_means()
        ax.set_title(
            f"{rec.object}, episode {rec.episode} ({'opened' if rec.success else 'not opened'})\n"
            f"mean error of alpha_mix: before {_fmt(means['before']['err_mix_rad'])}, "
            f"in contact {_fmt(means['during']['err_mix_rad'])}, whole {_fmt(means['entire']['err_mix_rad'])} rad",
            fontsize=8,
        )
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax_g.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
        ax_open.plot(rec.t_s, rec.open_fraction, color="tab:purple", lw=1.0)
        ax_open.axhline(1 / 3, color="0.5", ls="--", lw=0.8)
        ax_open.set_ylim(0, 1.05)
        ax_open.set_ylabel("open fraction")
        ax_open.set_xlabel("time [s]")
        ax_open.grid(alpha=0.3)
    _save(fig, out)


def plot_saliency(panels: list[tuple[str, np.ndarray, np.ndarray, np.ndarray, np.ndarray]], out: Path) -> None:
    """One column per object: the SAFE points seen from behind the robot (base frame, y to the
    left, z up), coloured by saliency (normalised to the object's largest); handle points ringed."""
    plt = _pyplot()
    from matplotlib.lines import Line2D

    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels) + 0.8, 4.0), squeeze=False)
    sc = None
    for c, (title, s_h, s_p, p_h, p_p) in enumerate(panels):
        ax = axes[0, c]
        top = max(float(s_h.max()), float(s_p.max()), 1e-12)
        ax.scatter(-p_p[:, 1], p_p[:, 2], c=s_p / top, cmap="viridis", vmin=0, vmax=1, s=16, marker="s")
        sc = ax.scatter(
            -p_h[:, 1], p_h[:, 2], c=s_h / top, cmap="viridis", vmin=0, vmax=1, s=40, edgecolors="r", linewidths=0.8
        )
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("right of the base [m]")
        ax.set_ylabel("height [m]")
        ax.set_title(f"{title}\nhandle points: {s_h.sum() / (s_h.sum() + s_p.sum()):.0%} of the saliency", fontsize=8)
        ax.grid(alpha=0.3)
    marks = [
        Line2D([], [], ls="", marker="s", color="0.5", label="panel point"),
        Line2D([], [], ls="", marker="o", color="0.5", markeredgecolor="r", label="handle point"),
    ]
    axes[0, 0].legend(handles=marks, fontsize=7, loc="best")
    fig.colorbar(sc, ax=list(axes[0]), fraction=0.03, pad=0.02, label="saliency / the object's largest")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.2f}"


def _save(fig: Any, out: Path) -> None:
    from planner.plot import _save as save

    save(fig, out)
    _pyplot().close(fig)


def _summary(rec: EpisodeRecord) -> dict[str, Any]:
    return {
        "object": rec.object,
        "episode": rec.episode,
        "seed": rec.seed,
        "success": rec.success,
        "steps": len(rec.t_s),
        "first_touch_step": rec.first_touch(),
        "by_phase": rec.phase_means(),
    }


def transition_figure(
    names: list[str], out: Path, episode: int = 0, low_level: str = "qp", episode_s: float = EPISODE_S
) -> dict[str, Any]:
    """Record each object's episode, draw :func:`plot_transition` to ``out`` and return (and
    write beside it as JSON) the per-phase numbers."""
    records = [record_episode(n, episode, low_level, episode_s=episode_s) for n in names]
    plot_transition(records, out)
    report = {"figure": str(out), "low_level": low_level, "episodes": [_summary(r) for r in records]}
    out.with_suffix(".json").write_text(json.dumps(report, indent=2, allow_nan=False))
    return report


def saliency_figure(
    names: list[str],
    out: Path,
    episode: int = 0,
    low_level: str = "qp",
    start: int | None = None,
    steps: int = SALIENCY_STEPS,
    episode_s: float = EPISODE_S,
) -> dict[str, Any]:
    """Record each object's episode, accumulate the saliency over its window, draw
    :func:`plot_saliency` to ``out`` and return (and write beside it as JSON) the numbers."""
    planner = load_planner()
    panels, rows = [], []
    for n in names:
        rec = record_episode(n, episode, low_level, episode_s=episode_s)
        win = saliency_window(rec, start, steps)
        s_h, s_p, p_h, p_p = point_saliency(planner, rec.observations[win])
        panels.append((f"{n}, steps {win.start}-{win.stop - 1}", s_h, s_p, p_h, p_p))
        rows.append(
            {
                **_summary(rec),
                "window": [win.start, win.stop],
                "handle_share": float(s_h.sum() / (s_h.sum() + s_p.sum())),
                "handle_saliency": s_h.tolist(),
                "panel_saliency": s_p.tolist(),
            }
        )
    plot_saliency(panels, out)
    report = {"figure": str(out), "low_level": low_level, "episodes": rows}
    out.with_suffix(".json").write_text(json.dumps(report, indent=2, allow_nan=False))
    return report
