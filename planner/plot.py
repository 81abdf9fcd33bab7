"""Learning-curve figures.

``python -m planner.plot RUN_DIR OUT.png``: a PPO run's ``metrics.csv``;
``python -m planner.plot RUN_DIR/dagger.json OUT.png [--baseline OTHER.json]``: a DAgger run
(:mod:`planner.imitation`), success of the episodes the student and the teacher drove, and the
fitting loss, per round; ``--baseline`` overlays another run's student success and loss, dashed;
``python -m planner.plot OUT.png --evals LABEL=EVAL.json ...``: the success rates of several
``openheart eval --json`` reports side by side, with their 95 % intervals (``--paired``: on the
episodes all of them ran).
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path
from typing import Any

from openheart.errors import ConfigError


def load_metrics(run_dir: Path) -> list[dict[str, float]]:
    with (run_dir / "metrics.csv").open() as f:
        rows = list(csv.reader(f))[1:]
    return [json.loads(r[1]) for r in rows]


def smooth(values: list[float], window: int) -> list[float]:
    """Trailing moving average (per-iteration episode means are noisy: ~2 episodes end per iteration)."""
    out, acc = [], []
    for v in values:
        acc.append(v)
        if len(acc) > window:
            acc.pop(0)
        out.append(sum(acc) / len(acc))
    return out


def _pyplot() -> Any:
    """matplotlib's pyplot on the headless Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _label(ax: Any, title: str, xlabel: str) -> None:
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def _save(fig: Any, out: Path) -> None:
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)


def plot(run_dir: Path, out: Path, window: int = 25) -> None:
    plt = _pyplot()
    rows = load_metrics(run_dir)
    panels: list[tuple[str, tuple[str, ...]]] = [
        ("reward", ("reward/opening", "reward/ee_approach", "reward/ee_alignment", "reward/grasping")),
        ("success / start scale", ("train/success_rate", "curriculum/start_scale", "train/open_fraction")),
        ("ArtIEst error [rad]", ("artiest/err_before_rad", "artiest/err_during_rad", "artiest/err_entire_rad")),
    ]
    # Runs logged since per-direction success existed get a fourth panel.
    per_direction = sorted({k for r in rows for k in r if k.startswith("train/success_") and k != "train/success_rate"})
    if per_direction:
        panels.append(("success per opening direction", tuple(per_direction)))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.4 * len(panels), 3.6))
    for ax, (title, keys) in zip(axes, panels):
        for k in keys:
            pts = [(r["iteration"], r[k]) for r in rows if k in r and r[k] == r[k]]
            if pts:
                xs, ys = zip(*pts)
                ax.plot(xs, smooth(list(ys), window), label=k.split("/")[1])
        _label(ax, f"{title} ({window}-iteration mean)", "PPO iteration")
    _save(fig, out)


def plot_dagger(report: Path, out: Path, baseline: Path | None = None) -> None:
    """Per round of a DAgger run: student- and teacher-driven success, and the held-out fit loss.

    Round k's student-driven success is that of the student fitted after round k - 1. A run with
    fresh objects (``--fresh-objects``) also shows the success on them alone: geometry the
    student has not met before."""
    plt = _pyplot()
    rounds = json.loads(report.read_text())["rounds"]
    base = json.loads(baseline.read_text())["rounds"] if baseline is not None else []
    base_name = baseline.stem if baseline is not None else ""
    k = [r["round"] for r in rounds]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 3.6))
    for key, label in (
        ("student_success", "student drives"),
        ("student_success_fresh", "student drives, fresh objects only"),
        ("expert_success", "teacher drives"),
    ):
        pts = [(r["round"], r[key]) for r in rounds if r.get(key) is not None]
        if pts:
            a.plot(*zip(*pts), marker="o", label=label)
    base_pts = [(r["round"], r["student_success"]) for r in base if r.get("student_success") is not None]
    if base_pts:
        a.plot(*zip(*base_pts), "k--", marker=".", label=f"student drives, {base_name}")
    a.set_ylim(0.0, 1.0)
    _label(a, "success of the round's episodes", "DAgger round (student: the previous round's fit)")
    b.plot(k, [r["loss_val"] for r in rounds], marker="o", label="held-out")
    b.plot(k, [r["loss_train"] for r in rounds], marker=".", label="train")
    if base:
        b.plot(
            [r["round"] for r in base],
            [r["loss_val"] for r in base],
            "k--",
            marker=".",
            label=f"held-out, {base_name}",
        )
    _label(b, "fitting loss (MSE per action dimension)", "DAgger round")
    _save(fig, out)


def _episode_keys(d: dict[str, Any]) -> dict[tuple[str, int, int], bool]:
    return {(str(r["object"]), int(r["episode"]), int(r["seed"])): bool(r["success"]) for r in d["per_episode"]}


def plot_evals(reports: list[tuple[str, Path]], out: Path, paired: bool = False) -> None:
    """One bar per ``(label, openheart eval --json report)``: success rate, its 95 % interval and
    the episode count. With ``paired`` every report is cut to the episodes (object, episode,
    seed) that all of them ran, as ``openheart eval-compare`` pairs them, and the rate and its
    Wilson interval are recomputed there. A report without ``success_rate`` (or, with
    ``paired``, without ``per_episode`` records) is refused."""
    from openheart.evaluation import wilson_interval

    plt = _pyplot()
    rows = []
    per: list[dict[tuple[str, int, int], bool]] = []  # with paired: each report's episodes
    for label, f in reports:
        try:
            d = json.loads(f.read_text())
            rows.append((label, float(d["success_rate"]), d.get("success_ci95"), int(d["episodes"])))
            if paired:
                per.append(_episode_keys(d))
        except (OSError, json.JSONDecodeError, KeyError, TypeError, ValueError) as e:
            what = " with per-episode records" if paired else ""
            raise ConfigError(f"{f}: not an openheart eval --json report{what} ({e})") from e
    if paired:
        common = set.intersection(*(set(e) for e in per))
        if not common:
            raise ConfigError("the reports share no episodes (object, episode, seed) to pair")
        n = len(common)
        wins = [sum(eps[key] for key in common) for eps in per]
        rows = [(row[0], k / n, list(wilson_interval(k, n)), n) for row, k in zip(rows, wins, strict=True)]
    fig, ax = plt.subplots(figsize=(max(5.0, 0.9 * len(rows) + 2.0), 3.8))
    xs = range(len(rows))
    ax.bar(xs, [r[1] for r in rows], color="tab:blue", alpha=0.8)
    for x, (_, rate, ci, n) in zip(xs, rows, strict=True):
        if ci is not None:
            ax.errorbar(x, rate, yerr=[[rate - ci[0]], [ci[1] - rate]], color="k", capsize=3)
        inside = rate > 0.12  # the figures inside the bar, or above a short one
        y, shade = (0.02, "white") if inside else (rate + 0.06, "black")
        ax.text(x, y, f"{rate:.2f}\nn={n}", ha="center", va="bottom", fontsize=7, color=shade)
    ax.set_xticks(list(xs), [r[0] for r in rows], rotation=30, ha="right", fontsize=7)
    ax.set_ylim(0.0, 1.0)
    ax.set_ylabel("success rate (95 % interval)")
    ax.grid(alpha=0.3, axis="y")
    _save(fig, out)


def _parse_eval(text: str) -> tuple[str, Path]:
    label, sep, path = text.partition("=")
    if not sep or not label or not path:
        raise argparse.ArgumentTypeError(f"expected LABEL=EVAL.json, got {text!r}")
    return label, Path(path)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument(
        "paths",
        type=Path,
        nargs="+",
        help="SRC OUT.png: a PPO run directory (metrics.csv) or a DAgger report (.json), and the PNG to write; "
        "with --evals only OUT.png",
    )
    p.add_argument("--baseline", type=Path, default=None, help="DAgger only: another report to overlay, dashed")
    p.add_argument(
        "--evals", type=_parse_eval, nargs="+", default=None, metavar="LABEL=EVAL.json", help="eval reports to compare"
    )
    p.add_argument("--paired", action="store_true", help="with --evals: only the episodes every report ran")
    a = p.parse_args(argv)
    if a.evals is not None:
        if len(a.paths) != 1 or a.baseline is not None:
            p.error("with --evals give only OUT.png (and no --baseline)")
        plot_evals(a.evals, a.paths[0], a.paired)
        return
    if a.paired:
        p.error("--paired goes with --evals")
    if len(a.paths) != 2:
        p.error("give SRC and OUT.png")
    a.src, a.out = a.paths
    if a.src.suffix == ".json":
        plot_dagger(a.src, a.out, a.baseline)
    elif a.baseline is not None:
        p.error("--baseline overlays DAgger reports; SRC is a PPO run directory")
    else:
        plot(a.src, a.out)


if __name__ == "__main__":
    main()
