"""The push probe runs a checkpoint's policy under the push limit and reports what it measured."""

from __future__ import annotations

import pytest

from planner.policy import DEFAULT_CHECKPOINT
from planner.push_probe import main, probe


def test_probe_on_the_committed_checkpoint() -> None:
    out = probe(DEFAULT_CHECKPOINT, "train", objects=1, scales=[1.0, 1000.0], seed=0)
    assert out["episodes"] == 1
    assert set(out["by_scale"]) == {"1", "1000"}
    for row in (out["no_limit"], *out["by_scale"].values()):
        assert row["success_rate"] in (0.0, 1.0) and row["push_terminated"] in (0.0, 1.0)
    assert out["no_limit"]["push_terminated"] == 0.0  # no limit, nothing ends on a push
    # Loosened a thousand times, only a lifting wrench could end it; and a tighter limit ends
    # at least whatever a looser one ends.
    assert out["by_scale"]["1"]["push_terminated"] >= out["by_scale"]["1000"]["push_terminated"]
    assert out["contact_force_p95_n"] >= 0.0


def test_bad_arguments_are_refused() -> None:
    with pytest.raises(SystemExit):
        main(["--scales", "0.5"])
