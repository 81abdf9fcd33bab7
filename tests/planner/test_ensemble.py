"""planner.ensemble: several DAgger students combined into one planner averaging their actions."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
import torch

from openheart.errors import ConfigError
from planner.config import load_config
from planner.ensemble import ensemble_students, main
from planner.policy import LearnedPlanner

if TYPE_CHECKING:
    from conftest import StudentFactory


def _scale_output(model: torch.nn.Module, k: int) -> None:
    """Actor k's output layer scaled by k + 1."""
    last = model.actor[-1]
    last.weight.mul_(k + 1.0)
    last.bias.mul_(k + 1.0)


def test_the_ensemble_commands_the_mean_of_its_members(
    tmp_path: Path, make_students: StudentFactory, capsys: pytest.CaptureFixture[str]
) -> None:
    srcs = make_students(3, _scale_output)
    dst = tmp_path / "ens" / "student.pt"
    main([*map(str, srcs), str(dst)])
    assert json.loads(capsys.readouterr().out)["actor_members"] == 3
    assert load_config(dst.parent / "config.json").model.actor_members == 3
    ens = LearnedPlanner.from_checkpoint(dst).model  # loads as any planner checkpoint
    members = [LearnedPlanner.from_checkpoint(s).model for s in srcs]
    x = torch.randn(8, ens.actor_dim, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        outs = [m.actor(x) for m in members]
        # actor k is actor 0 with its output scaled by k + 1: the mean is twice actor 0's
        torch.testing.assert_close(ens.actor(x), 2.0 * outs[0], rtol=1e-5, atol=1e-5)
        torch.testing.assert_close(ens.actor(x), torch.stack(outs).mean(0))
        assert not torch.allclose(outs[0], outs[2])
    for k, v in members[0].state_dict().items():
        if not k.startswith("actor."):
            assert torch.equal(v, ens.state_dict()[k]), k


def test_an_ensemble_of_ensembles_and_mismatched_students_are_refused(
    tmp_path: Path, make_students: StudentFactory
) -> None:
    srcs = make_students(2, _scale_output)
    ens = tmp_path / "ens" / "student.pt"
    ensemble_students(srcs, ens)
    with pytest.raises(ConfigError, match="two or more"):
        ensemble_students(srcs[:1], tmp_path / "out.pt")
    with pytest.raises(ConfigError, match="its parameters are not"):
        ensemble_students([srcs[0], ens], tmp_path / "out.pt")
    other = tmp_path / "ens2" / "student.pt"
    ensemble_students(srcs, other)
    with pytest.raises(ConfigError, match="already an ensemble"):
        ensemble_students([ens, other], tmp_path / "out.pt")
    assert not (tmp_path / "out.pt").exists()
