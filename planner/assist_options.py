"""The pull assist's command-line settings, shared by ``openheart eval`` and ``planner.trace``
(no torch here, so ``openheart``'s parser stays quick to build)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from planner.pull_assist import PullAssistConfig


def add_pull_assist_arguments(p: argparse.ArgumentParser) -> None:
    """``--pull-assist [FIELD=VALUE ...]`` and ``--no-pull-assist`` (see :mod:`planner.pull_assist`)."""
    p.add_argument(
        "--pull-assist",
        nargs="*",
        default=None,
        metavar="FIELD=VALUE",
        help="the learned planner lengthens its EE lead while a grasp pulls and turns it toward the way the "
        "handle moves (planner.pull_assist; deployable; on by default for the learned planner); optional "
        "PullAssistConfig overrides, e.g. follow_weight=0",
    )
    p.add_argument(
        "--no-pull-assist",
        action="store_true",
        help="the learned planner's actor alone, without planner.pull_assist",
    )


def pull_assist_from_args(args: argparse.Namespace) -> PullAssistConfig | None:
    """The assist's settings the parsed ``args`` ask for (``None``: ``--no-pull-assist``).

    Raises:
        SystemExit: both flags given, or an override that :func:`openheart.overrides.apply_overrides`
            refuses (the message names it).
    """
    if args.no_pull_assist and args.pull_assist is not None:
        raise SystemExit("--pull-assist and --no-pull-assist: choose one")
    if args.no_pull_assist:
        return None
    from openheart.errors import ConfigError
    from openheart.overrides import apply_overrides
    from planner.pull_assist import PullAssistConfig

    try:
        return apply_overrides(PullAssistConfig(), args.pull_assist or [], "pull assist")
    except ConfigError as e:
        raise SystemExit(str(e)) from e
