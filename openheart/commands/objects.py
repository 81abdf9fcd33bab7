"""``openheart objects``: list, check, generate and picture the articulated objects."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from openheart.errors import ObjectFileError

DEFAULT_SHEET = Path("docs/images/objects.png")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("objects", help="the articulated objects: list, check, generate, render")
    osub = p.add_subparsers(dest="objects_command", metavar="SUBCOMMAND", required=True)

    ls = osub.add_parser("list", help="the stored train/test objects")
    ls.add_argument("--split", choices=("train", "test"), help="only this split")
    ls.add_argument("--json", action="store_true", help="print one JSON list")
    ls.set_defaults(handler=_list)

    check = osub.add_parser("check", help="validate an object file (annotation + MuJoCo model)")
    check.add_argument("path", help="annotation (.json/.yaml) or model (.xml) file, or a stored object's name")
    check.add_argument("--pull", action="store_true", help="also pull the handle in simulation and require 1/3 opening")
    check.add_argument("--json", action="store_true", help="print the result as JSON")
    check.set_defaults(handler=_check)

    gen = osub.add_parser("generate", help="regenerate the stored set (deterministic) from assets/generate.py")
    gen.add_argument("--out", type=Path, default=None, help="folder to write (default: assets/objects)")
    gen.add_argument("--no-check", action="store_true", help="skip validating every written object")
    gen.set_defaults(handler=_generate)

    render = osub.add_parser("render", help="write a contact sheet (one PNG grid) of the objects")
    render.add_argument("--out", type=Path, default=DEFAULT_SHEET, help=f"PNG to write (default: {DEFAULT_SHEET})")
    render.add_argument("--split", choices=("train", "test"), help="only this split")
    render.add_argument("--cols", type=int, default=10, help="tiles per row")
    render.add_argument("--xi", type=float, default=0.5, help="opening fraction to picture the objects at")
    render.add_argument("paths", nargs="*", help="object files or names to render instead of the stored set")
    render.set_defaults(handler=_render)


def _list(args: argparse.Namespace) -> int:
    from openheart.objects import list_objects

    items = list_objects(args.split)
    if args.json:
        print(json.dumps([o.to_dict() for o in items]))
        return 0
    for o in items:
        print(
            f"{o.name:26s} {o.split:5s} {o.joint_type:9s} {o.opening_direction:5s} {o.handle_type:6s} {o.mount or ''}"
        )
    return 0


def _check(args: argparse.Namespace) -> int:
    from openheart.objects import load_object
    from openheart.objects_model import PULL_FORCE_N, check_object, scripted_pull

    report = check_object(args.path)
    out: dict[str, object] = {"ok": True, "name": report.name, "max_penetration_m": report.max_penetration_m}
    if args.pull:
        pull = scripted_pull(load_object(args.path))
        out.update(xi_settled=pull.xi_settled, xi_max=pull.xi_max, time_to_third_s=pull.time_to_third_s)
        if pull.xi_settled > 0.02:
            raise ObjectFileError(
                f"{args.path}: the part does not stay closed (xi_norm {pull.xi_settled:.2f} untouched)"
            )
        if pull.xi_max < 1.0 / 3.0:
            raise ObjectFileError(
                f"{args.path}: a {PULL_FORCE_N:.0f} N pull at the handle opened it only {pull.xi_max:.0%} of its range (needs 33%)"
            )
    if args.json:
        print(json.dumps(out))
    else:
        line = report.line()
        if args.pull:
            line += f"; pull opens {out['xi_max']:.0%} of the range"
        print(line)
    return 0


def _generate(args: argparse.Namespace) -> int:
    from assets.generate import OBJECTS_DIR, generate
    from openheart.objects_model import check_object

    out_dir = args.out or OBJECTS_DIR
    manifest = generate(out_dir)
    if not args.no_check:
        for entry in manifest["objects"]:
            check_object(out_dir / entry["annotation"])
    counts: dict[str, int] = {}
    for entry in manifest["objects"]:
        counts[entry["split"]] = counts.get(entry["split"], 0) + 1
    print(
        f"wrote {counts.get('train', 0)} train and {counts.get('test', 0)} test objects to {out_dir}", file=sys.stderr
    )
    return 0


def _render(args: argparse.Namespace) -> int:
    from openheart.objects import list_objects, load_object
    from openheart.objects_render import contact_sheet

    names = args.paths or [o.name for o in list_objects(args.split)]
    objects = [load_object(n) for n in names]
    if not objects:
        raise ObjectFileError("no objects to render")
    path = contact_sheet(objects, args.out, cols=args.cols, xi=args.xi)
    print(f"wrote {path} ({len(objects)} objects)", file=sys.stderr)
    return 0
