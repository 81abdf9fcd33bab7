"""Choose a planner by name: the config switch between high levels.

``scripted`` is :class:`planner.scripted.ScriptedPlanner` (stand, reach, or approach, grasp
and pull a handle from the perception); ``learned`` is the trained PPO planner
(``planner.policy.LearnedPlanner.from_checkpoint``).
"""

from __future__ import annotations

from pathlib import Path

from openheart.contracts import Planner
from openheart.errors import CheckpointError, ConfigError

PLANNERS = ("scripted", "learned")


def make_planner(name: str, **kwargs: object) -> Planner:
    """A fresh planner.

    Args:
        name: ``scripted`` or ``learned``.
        kwargs: ``scripted``: ``mode`` (``stand`` / ``reach`` / ``handle``), ``config``;
            ``learned``: ``checkpoint`` (path; the committed one by default), ``deterministic``,
            ``pull_assist`` (send its commands through :mod:`planner.pull_assist`; default ``True``,
            ``False``: the actor's commands as they are).
    """
    if name == "scripted":
        from planner.scripted import ScriptedPlanner

        return ScriptedPlanner(**kwargs)  # type: ignore[arg-type]
    if name == "learned":
        try:
            from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner
        except ImportError as e:
            raise ConfigError(
                f"the learned planner is not available in this installation ({e}); use --planner scripted"
            ) from e
        checkpoint = kwargs.pop("checkpoint", None) or DEFAULT_CHECKPOINT
        assist = bool(kwargs.pop("pull_assist", True))
        path = Path(str(checkpoint))
        if not path.is_file():
            raise CheckpointError(f"planner checkpoint not found: {path}; train one with `openheart train`")
        planner = LearnedPlanner.from_checkpoint(path, **kwargs)  # type: ignore[arg-type]
        if assist:
            from planner.pull_assist import PullAssist

            planner.pull_assist = PullAssist()
        return planner
    raise ConfigError(f"unknown planner {name!r}; choose one of {', '.join(PLANNERS)}")
