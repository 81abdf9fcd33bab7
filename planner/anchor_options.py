"""The hinge anchor's command-line settings, shared by ``openheart eval`` and
``planner.imitation`` (no torch here, so ``openheart``'s parser stays quick to build)."""

from __future__ import annotations

import argparse

#: ``"point"``: alpha is ``hinge - EE`` (stage 26); ``"line"``: the same less its part along the
#: hinge axis, the perpendicular from the EE to the anchored axis.
ANCHOR_MODES = ("point", "line")


def add_anchor_arguments(p: argparse.ArgumentParser) -> None:
    """``--hinge-anchor-mode`` and ``--hinge-anchor-settle-steps`` (see :class:`planner.hinge_anchor.HingeAnchor`)."""
    p.add_argument(
        "--hinge-anchor-mode",
        choices=ANCHOR_MODES,
        default="point",
        help="with --hinge-anchor: point (stage 26), or line: drop the part of hinge - EE along the hinge axis",
    )
    p.add_argument(
        "--hinge-anchor-settle-steps",
        type=int,
        default=0,
        metavar="N",
        help="with --hinge-anchor: a grasp holds once the gripper has been closed N steps (0: the finger-gap "
        "test of stage 26, which misses grasps of grips thinner than 2 cm)",
    )
