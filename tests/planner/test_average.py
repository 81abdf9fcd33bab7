"""planner.average: the actor weights of several DAgger students averaged."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
import torch

from openheart.errors import ConfigError
from planner.average import average_students, main
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

if TYPE_CHECKING:
    from conftest import StudentFactory


def _fill(model: torch.nn.Module, k: int) -> None:
    for p in model.actor.parameters():
        p.fill_(float(k))  # student k: every actor weight k


def test_the_actor_is_averaged_and_the_rest_kept(
    tmp_path: Path, make_students: StudentFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    srcs = make_students(3, _fill)
    dst = tmp_path / "swa" / "student.pt"
    main([*map(str, srcs), str(dst)])
    assert json.loads(capsys.readouterr().out)["dst"] == str(dst)
    avg = LearnedPlanner.from_checkpoint(dst).model  # loads as any planner checkpoint (config.json beside it)
    ref = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
    for p in avg.actor.parameters():
        assert torch.all(p == 1.0)  # (0 + 1 + 2) / 3
    for (k, v), (_, w) in zip(avg.state_dict().items(), ref.state_dict().items(), strict=True):
        if not k.startswith("actor."):
            assert torch.equal(v, w), k


def test_students_that_differ_beyond_the_actor_are_refused(tmp_path: Path, make_students: StudentFactory) -> None:
    srcs = make_students(2, _fill)
    with pytest.raises(ConfigError, match="two or more"):
        average_students(srcs[:1], tmp_path / "out.pt")
    with pytest.raises(ConfigError, match="not found"):
        average_students([srcs[0], tmp_path / "missing.pt"], tmp_path / "out.pt")
    sd = torch.load(srcs[1], weights_only=True)
    key = next(k for k in sd["model"] if k.startswith("normalizer.") or k.startswith("artiest."))
    sd["model"][key] = sd["model"][key] + 1.0
    torch.save(sd, srcs[1])
    with pytest.raises(ConfigError, match="only the actor may differ"):
        average_students(srcs, tmp_path / "out.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(ConfigError, match="not a planner checkpoint"):
        average_students([srcs[0], bad], tmp_path / "out.pt")
    assert not (tmp_path / "out.pt").exists()
