"""Fixtures shared by the planner tests."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
import torch

from openheart.contracts import RobotState
from planner.imitation import save_student
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner

#: ``make_students(n, edit)``: ``n`` copies of the committed planner saved as DAgger students
#: ``round_k/student.pt``, ``edit(model, k)`` applied to student k's model (under no_grad).
StudentFactory = Callable[[int, Callable[[torch.nn.Module, int], None]], list[Path]]


@pytest.fixture
def make_students(tmp_path: Path) -> StudentFactory:
    cfg = Path(DEFAULT_CHECKPOINT).parent / "config.json"

    def make(n: int, edit: Callable[[torch.nn.Module, int], None]) -> list[Path]:
        out = []
        for k in range(n):
            model = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT).model
            with torch.no_grad():
                edit(model, k)
            dst = tmp_path / f"round_{k}" / "student.pt"
            save_student(model, cfg, dst)
            out.append(dst)
        return out

    return make


#: ``on_send(planner, record)``: ``record(state)`` runs each time ``planner`` (a
#: :class:`LearnedPlanner`) sends a command, before the command goes out.
SendWatcher = Callable[[LearnedPlanner, Callable[[RobotState], None]], None]


@pytest.fixture
def on_send() -> SendWatcher:
    def watch(planner: LearnedPlanner, record: Callable[[RobotState], None]) -> None:
        send = planner.send

        def spy(action, state):  # type: ignore[no-untyped-def]
            record(state)
            return send(action, state)

        planner.send = spy  # type: ignore[method-assign]

    return watch
