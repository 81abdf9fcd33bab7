"""The ``openheart`` command line.

Each command group lives in ``openheart/commands/<group>.py`` and exposes
``register(subparsers)``; this module discovers them, so adding a command never
touches this file. A handler returns an exit code; project errors
(:class:`openheart.errors.OpenHeartError`) become one clear line on stderr.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import pkgutil
import sys
from collections.abc import Sequence

from openheart.errors import OpenHeartError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="openheart",
        description="OpenHEART: a Go2 + ViperX 300 legged manipulator that opens doors, "
        "cabinets and drawers (whole-body QP low level, PPO planner with SAFE and ArtIEst).",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    from openheart import commands

    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"openheart.commands.{info.name}")
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="%(asctime)s %(name)s %(levelname)s: %(message)s",
        stream=sys.stderr,
    )
    logging.getLogger("OpenGL").setLevel(logging.WARNING)  # PyOpenGL's import chatter
    if not getattr(args, "handler", None):
        parser.print_help()
        return 0
    try:
        return int(args.handler(args) or 0)
    except OpenHeartError as e:
        print(f"openheart: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("openheart: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (``openheart eval-compare A B | head``): stop quietly, as a shell
        # tool does, and keep Python's exit-time flush from failing on the closed pipe again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
