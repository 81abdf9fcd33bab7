"""planner.paper_figures: ArtIEst's error transition and the SAFE points' saliency."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.errors import ConfigError
from openheart.evaluation import episode_seed, run_episode
from planner.paper_figures import (
    ESTIMATES,
    best_gate_error,
    load_planner,
    phase_means,
    plot_saliency,
    plot_transition,
    point_saliency,
    record_episode,
    saliency_window,
)

OBJECT = "train_13_drawer_handle"


@pytest.fixture(scope="module")
def record():  # type: ignore[no-untyped-def]
    return record_episode(OBJECT, episode=0, low_level="ideal", episode_s=4.0)


def test_the_recorded_episode_is_the_evals_and_every_step_is_read(record) -> None:  # type: ignore[no-untyped-def]
    from planner.articulated import list_objects

    k = next(i for i, o in enumerate(list_objects("train")) if o.name == OBJECT)
    assert record.seed == episode_seed(0, k, 0)
    res = run_episode(list_objects("train")[k], load_planner(low_level="ideal"), "ideal", record.seed, episode_s=4.0)
    # alpha_mix's error is the one the eval measures, step for step.
    assert np.allclose(record.errors["mix"], res.err_entire)
    assert res.success == record.success
    n = len(record.t_s)
    assert n == 200 and record.observations.shape[0] == n  # 4 s at 50 Hz
    assert all(record.errors[k].shape == (n,) for k in ESTIMATES)
    assert np.all((record.gamma >= 0) & (record.gamma <= 1))
    assert set(record.phase) <= {"before", "during", "after"}
    means = record.phase_means()
    assert sum(means[p]["share"] for p in ("before", "during", "after")) == pytest.approx(1.0)  # type: ignore[misc]
    assert means["entire"]["err_mix_rad"] == pytest.approx(float(np.mean(res.err_entire)))
    # No gate does worse than the best one; at gamma 0 or 1 the mix is one of the two estimates.
    assert np.all(record.gate_best <= np.minimum(record.errors["ext"], record.errors["prop"]) + 1e-6)
    assert np.all(record.gate_best <= record.errors["mix"] + 0.02)  # the gate's own gamma, to the 0.01 grid
    assert means["entire"]["err_best_gate_rad"] <= means["entire"]["err_mix_rad"] + 1e-3  # type: ignore[operator]
    # Pooled over episodes, the means are over all their steps: the same episode twice is itself.
    assert phase_means([record, record]) == means
    # Where the gate gives the proprioceptive estimate no weight, alpha_mix is alpha_ext.
    shut = record.gamma < 1e-4
    assert shut.any()
    assert np.allclose(record.errors["mix"][shut], record.errors["ext"][shut], atol=2e-3)


def test_saliency_is_the_gradient_the_deployed_actor_has(record) -> None:  # type: ignore[no-untyped-def]
    """A finite difference through the planner's own no-grad path (ArtIEst's alpha_mix and the
    actor, as it runs) agrees with the gradient the saliency sums, for the most salient point."""
    planner = load_planner()
    obs = record.observations[50:51]
    s_h, s_p, p_h, p_p = point_saliency(planner, obs)
    assert s_h.shape == (len(p_h),) and s_p.shape == (len(p_p),) and p_h.shape[1] == 3
    assert np.all(np.isfinite(s_h)) and np.all(s_h >= 0) and s_h.max() > 0 and s_p.max() > 0
    with torch.no_grad():  # the differentiable mean is the deployed one
        deployed = planner.model.act(torch.as_tensor(obs), deterministic=True)[0]
        assert torch.allclose(planner.model.action_mean(torch.as_tensor(obs)), deployed, atol=1e-6)
    sl = planner.model.layout.slices()
    for group, sal in (("safe_handle", s_h), ("safe_panel", s_p)):
        j = int(np.argmax(sal))
        cols = np.arange(sl[group].start + 3 * j, sl[group].start + 3 * j + 3)
        x = torch.as_tensor(obs, dtype=torch.float32).clone().requires_grad_(True)
        with torch.enable_grad():
            jac = torch.autograd.functional.jacobian(lambda v: planner.model.action_mean(v)[0], x)[:, 0, cols]
        assert float(torch.linalg.norm(jac)) == pytest.approx(sal[j], rel=1e-4)
        d = np.zeros(obs.shape[1], dtype=np.float32)
        d[cols] = jac.norm(dim=0).numpy() / float(jac.norm(dim=0).norm())  # along the steepest coordinates
        eps = 1e-3
        with torch.no_grad():
            a_plus = planner.model.act(torch.as_tensor(obs + eps * d), deterministic=True)[0][0]
            a_minus = planner.model.act(torch.as_tensor(obs - eps * d), deterministic=True)[0][0]
        fd = (a_plus - a_minus) / (2 * eps)
        lin = jac @ torch.as_tensor(d[cols])
        assert float(torch.linalg.norm(fd - lin)) < 0.1 * float(torch.linalg.norm(lin)) + 1e-3


def test_the_saliency_window_ends_at_the_first_touch_and_checks_its_start(record) -> None:  # type: ignore[no-untyped-def]
    touch = record.first_touch()
    win = saliency_window(record)
    if touch is None:
        assert win == slice(0, 100)
    else:
        assert win.stop == min(len(record.t_s), max(0, touch - 100) + 100)
    assert saliency_window(record, start=150, steps=100) == slice(150, 200)  # clipped to the episode
    with pytest.raises(ConfigError, match="outside"):
        saliency_window(record, start=len(record.t_s))
    with pytest.raises(ConfigError, match="at least one"):
        point_saliency(load_planner(), record.observations[:0])


def test_both_figures_are_drawn(record, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    plot_transition([record, record], tmp_path / "t.png")
    s_h, s_p, p_h, p_p = point_saliency(load_planner(), record.observations[:20])
    plot_saliency([("a", s_h, s_p, p_h, p_p)], tmp_path / "s.png")
    for f in ("t.png", "s.png"):
        assert (tmp_path / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_command_writes_the_figure_and_its_numbers_and_names_an_unknown_object(tmp_path: Path) -> None:
    def run(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "openheart.cli", "figures", *args], capture_output=True, text=True, timeout=300
        )

    out = tmp_path / "sal.png"
    r = run("saliency", "--object", OBJECT, "--low-level", "ideal", "--episode-s", "1", "--out", str(out))
    assert r.returncode == 0, r.stderr
    printed = json.loads(r.stdout)
    (row,) = printed["episodes"]
    assert row["object"] == OBJECT and 0.0 < row["handle_share"] < 1.0
    assert "handle_saliency" not in row  # the per-point numbers go to the file only
    saved = json.loads(out.with_suffix(".json").read_text())
    assert len(saved["episodes"][0]["handle_saliency"]) > 0 and out.is_file()
    r = run("transition", "--object", "no_such_object", "--low-level", "ideal", "--out", str(tmp_path / "t.png"))
    assert r.returncode == 2 and "no_such_object" in r.stderr and "Traceback" not in r.stderr


def test_the_best_gate_error_by_hand() -> None:
    ext, prop = np.array([1.0, 0.0, 0.0]), np.array([0.0, 2.0, 0.0])  # lengths do not matter to a direction
    assert best_gate_error(ext, prop, np.array([1.0, 0.0, 0.0])) == pytest.approx(0.0, abs=1e-6)  # gamma 0
    assert best_gate_error(ext, prop, np.array([0.0, 1.0, 0.0])) == pytest.approx(0.0, abs=1e-6)  # gamma 1
    # (1, 1, 0) lies between them: gamma 1/3 gives (2/3, 2/3, 0); the grid's 0.33 and 0.34 come within 0.01 rad.
    assert best_gate_error(ext, prop, np.array([1.0, 1.0, 0.0])) < 0.01
    # Behind both: the nearest the segment gets is prop, a right angle away.
    assert best_gate_error(ext, prop, np.array([-1.0, 0.0, 0.0])) == pytest.approx(np.pi / 2, abs=1e-6)
    # Out of their plane by 30 degrees above ext.
    up = np.array([np.cos(np.pi / 6), 0.0, np.sin(np.pi / 6)])
    assert best_gate_error(ext, prop, up) == pytest.approx(np.pi / 6, abs=1e-6)


def test_the_gate_summary_refuses_no_episodes() -> None:
    r = subprocess.run(
        [sys.executable, "-m", "openheart.cli", "figures", "gate", "--episodes", "0"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and "--episodes" in r.stderr and "Traceback" not in r.stderr
