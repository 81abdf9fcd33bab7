"""planner.plot draws a DAgger run's rounds."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from planner.plot import main, plot_dagger


def test_a_dagger_report_becomes_a_png(tmp_path: Path) -> None:
    rounds = [
        {
            "round": 1,
            "student_success": 0.3,
            "student_success_fresh": 0.2,
            "expert_success": 0.8,
            "loss_val": 0.01,
            "loss_train": 0.009,
        },
        {"round": 2, "student_success": None, "expert_success": 0.7, "loss_val": 0.008, "loss_train": 0.008},
    ]
    (tmp_path / "dagger.json").write_text(json.dumps({"rounds": rounds}))
    out = tmp_path / "img" / "dagger.png"
    plot_dagger(tmp_path / "dagger.json", out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_cli_overlays_a_baseline_run(tmp_path: Path) -> None:
    for name, success in (("run", 0.4), ("base", None)):
        rounds = [{"round": 1, "student_success": success, "expert_success": 0.8, "loss_val": 0.01, "loss_train": 0.01}]
        (tmp_path / f"{name}.json").write_text(json.dumps({"rounds": rounds}))
    main([str(tmp_path / "run.json"), str(tmp_path / "out.png"), "--baseline", str(tmp_path / "base.json")])
    assert (tmp_path / "out.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(SystemExit):  # a PPO run directory has no rounds to overlay
        main([str(tmp_path), str(tmp_path / "ppo.png"), "--baseline", str(tmp_path / "base.json")])


def test_eval_reports_side_by_side(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from openheart.errors import ConfigError
    from planner.plot import plot_evals

    def ep(obj: str, k: int, success: bool) -> dict:
        return {"object": obj, "episode": k, "seed": k, "success": success}

    # a: 4 episodes, the first two successes; b: 2 episodes (a's first two), no success.
    a_eps = [ep("o", 0, True), ep("o", 1, True), ep("o", 2, False), ep("o", 3, False)]
    b_eps = [ep("o", 0, False), ep("o", 1, False)]
    for name, eps in (("a", a_eps), ("b", b_eps)):
        rate = sum(e["success"] for e in eps) / len(eps)
        report = {"success_rate": rate, "success_ci95": [0.0, 1.0], "episodes": len(eps), "per_episode": eps}
        (tmp_path / f"{name}.json").write_text(json.dumps(report))
    out = tmp_path / "evals.png"
    main([str(out), "--evals", f"stage a={tmp_path / 'a.json'}", f"b={tmp_path / 'b.json'}"])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    seen: list[list[float]] = []
    import matplotlib.axes

    bar = matplotlib.axes.Axes.bar

    def spy(self, x, height, *args, **kwargs):  # the heights drawn
        seen.append(list(height))
        return bar(self, x, height, *args, **kwargs)

    monkeypatch.setattr(matplotlib.axes.Axes, "bar", spy)
    plot_evals([("a", tmp_path / "a.json"), ("b", tmp_path / "b.json")], tmp_path / "p.png", paired=True)
    plot_evals([("a", tmp_path / "a.json"), ("b", tmp_path / "b.json")], tmp_path / "u.png")
    assert seen == [[1.0, 0.0], [0.5, 0.0]]  # paired: a on episodes 0 and 1 only (2 of 2)
    (tmp_path / "bad.json").write_text(json.dumps({"rounds": []}))
    with pytest.raises(ConfigError, match="not an openheart eval"):
        plot_evals([("bad", tmp_path / "bad.json")], tmp_path / "bad.png")
    for argv in (
        [str(out), "--evals", "no-label.json"],
        [str(out), str(tmp_path / "x.png"), "--evals", f"a={tmp_path / 'a.json'}"],
        [str(tmp_path / "a.json")],
        [str(tmp_path / "a.json"), str(tmp_path / "x.png"), "--paired"],
    ):
        with pytest.raises(SystemExit):
            main(argv)
