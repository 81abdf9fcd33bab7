"""``openheart eval``: success rate and ArtIEst errors of the planner (full stack by default)."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("eval", help="evaluate the planner: success rate, open fraction, ArtIEst errors")
    p.add_argument("--split", choices=("train", "test"), default="test")
    p.add_argument("--episodes", type=int, default=10, help="episodes per object")
    p.add_argument("--objects", type=int, default=None, help="evaluate a random subset of N objects")
    p.add_argument(
        "--only",
        nargs="+",
        default=[],
        metavar="TEXT",
        help="evaluate only the objects whose name contains one of these, e.g. knob or test_05_right_knob "
        "(their episodes are the full run's)",
    )
    p.add_argument("--low-level", choices=("qp", "ideal"), default="qp", help="qp: full legged stack")
    p.add_argument(
        "--planner",
        choices=("learned", "scripted", "teacher", "teacher-regrasp"),
        default="learned",
        help="learned: the PPO planner; scripted: approach, grasp and pull straight back (a baseline); "
        "teacher: the state-feedback imitation teacher, which reads simulator facts (a reference, not deployable); "
        "teacher-regrasp: the same, letting go of a stalled pull to grasp again",
    )
    p.add_argument(
        "--teacher-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="--planner teacher / teacher-regrasp: override fields of its TeacherConfig, e.g. back_up_x_m=0.45",
    )
    p.add_argument("--checkpoint", type=Path, default=None, help="planner checkpoint (default: committed)")
    p.add_argument(
        "--trunk-limits",
        choices=("legged", "loose"),
        default="legged",
        help="--low-level ideal only: the legged robot's trunk limits, or the loose ones of the first checkpoints",
    )
    p.add_argument(
        "--tracker-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="--low-level ideal only: override fields of the tracker's IdealConfig, e.g. trot_sway_vel_mps=0.04,0.09",
    )
    p.add_argument(
        "--controller-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="--low-level qp only: override fields of the whole-body QP's WbcConfig, e.g. grasp_wrist_yaw=false",
    )
    p.add_argument(
        "--no-envelope",
        action="store_true",
        help="send the learned planner's base-velocity command without its training clip and slew",
    )
    p.add_argument(
        "--stochastic",
        action="store_true",
        help="sample the learned planner's actions from its Gaussian (seeded per episode) instead of the mean",
    )
    p.add_argument(
        "--oracle-alpha",
        action="store_true",
        help="diagnostic: feed the learned planner's actor the ground-truth alpha in place of ArtIEst's "
        "(reads simulator facts; not deployable); artiest_err_* still measure ArtIEst",
    )
    p.add_argument(
        "--oracle-alpha-error-deg",
        type=float,
        default=0.0,
        help="with --oracle-alpha: turn the true alpha by this angle, about an axis drawn per episode",
    )
    p.add_argument(
        "--hinge-anchor",
        action="store_true",
        help="the learned planner carries ArtIEst's alpha round the hinge while its grasp holds and the part "
        "opens (planner.hinge_anchor; deployable); artiest_err_* measure that alpha",
    )
    p.add_argument(
        "--alpha-track",
        nargs="*",
        default=None,
        metavar="FIELD=VALUE",
        help="the learned planner snaps ArtIEst's alpha onto the perceived object's five possible joints and "
        "carries it round the hinge by the EE (planner.alpha_track; deployable; the actor and the pull assist "
        "see it); artiest_err_* measure that alpha, artiest_own_err_* ArtIEst's own; optional "
        "AlphaTrackConfig overrides, e.g. radial_tol_m=0.03",
    )
    from planner.anchor_options import add_anchor_arguments
    from planner.assist_options import add_pull_assist_arguments

    add_anchor_arguments(p)
    add_pull_assist_arguments(p)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=1, help="episodes run in this many processes (same results)")
    p.add_argument("--json", action="store_true", help="print one JSON object only")
    p.add_argument("--out", type=Path, default=None, help="also write the JSON here")
    p.set_defaults(handler=_eval)

    c = sub.add_parser(
        "eval-compare",
        help="compare two eval reports episode by episode: episodes gained and lost, McNemar's exact p",
    )
    c.add_argument("a", type=Path, help="the first report (openheart eval --out, or its --json output)")
    c.add_argument("b", type=Path, help="the second report, evaluated with the same --seed")
    c.add_argument("--json", action="store_true", help="print one JSON object only")
    c.set_defaults(handler=_compare)


def _eval(args: argparse.Namespace) -> int:
    from functools import partial

    import torch

    # One sample per step: intra-op threads only contend with MuJoCo (and with a second eval).
    torch.set_num_threads(1)
    from openheart.evaluation import EvalConfig, evaluate, strict_json
    from planner.policy import (
        DEFAULT_CHECKPOINT,
        QP_BASE_VEL_LIMIT,
        HingeAnchoredPlanner,
        LearnedPlanner,
        OracleAlphaPlanner,
    )

    if args.trunk_limits == "loose" and args.low_level != "ideal":
        raise SystemExit("--trunk-limits loose applies to --low-level ideal only")
    if args.workers < 1 or args.episodes < 1:
        raise SystemExit("--workers and --episodes must be >= 1")
    if args.tracker_set:
        from controllers.ideal import IdealConfig

        _check_overrides(IdealConfig(), args.tracker_set, "tracker", args.low_level, "ideal")
    if args.controller_set:
        from controllers.wbc import WbcConfig

        _check_overrides(WbcConfig(), args.controller_set, "controller", args.low_level, "qp")
    cfg = EvalConfig(
        split=args.split,
        episodes=args.episodes,
        objects=args.objects,
        only=tuple(args.only),
        low_level=args.low_level,
        seed=args.seed,
        trunk_blend=0.0 if args.trunk_limits == "loose" else 1.0,
        tracker_set=tuple(args.tracker_set),
        controller_set=tuple(args.controller_set),
    )
    if args.planner in ("scripted", "teacher", "teacher-regrasp"):
        if (
            args.checkpoint is not None
            or args.stochastic
            or args.oracle_alpha
            or args.hinge_anchor
            or args.pull_assist is not None
            or args.no_pull_assist
            or args.alpha_track is not None
        ):
            raise SystemExit(
                "--checkpoint, --stochastic, --oracle-alpha, --hinge-anchor, --pull-assist and --alpha-track "
                "apply to --planner learned only"
            )
        from openheart.errors import ConfigError
        from planner.scripted import ScriptedPlanner
        from planner.teacher import FeedbackTeacher, TeacherConfig, with_overrides

        if args.teacher_set and args.planner == "scripted":
            raise SystemExit("--teacher-set applies to --planner teacher / teacher-regrasp only")
        try:
            regrasp = with_overrides(
                TeacherConfig(regrasp_on_stall=args.planner == "teacher-regrasp"), args.teacher_set
            )
        except ConfigError as e:
            raise SystemExit(str(e)) from e
        make_fixed = (
            partial(ScriptedPlanner, "handle") if args.planner == "scripted" else partial(FeedbackTeacher, regrasp)
        )
        out = evaluate(cfg, make_fixed, progress=not args.json, workers=args.workers)
        out["planner"] = args.planner
        if args.teacher_set:
            out["teacher_set"] = list(args.teacher_set)
    else:
        if args.teacher_set:
            raise SystemExit("--teacher-set applies to --planner teacher / teacher-regrasp only")
        ckpt = args.checkpoint or DEFAULT_CHECKPOINT
        LearnedPlanner.from_checkpoint(ckpt)  # fail early on a bad checkpoint
        deterministic = not args.stochastic
        # On the legged robot the base-velocity command is held inside the QP's trotting envelope.
        limit = QP_BASE_VEL_LIMIT if args.low_level == "qp" else None
        # The training envelope (clip and slew of the base velocity) is the tight trunk's.
        envelope = not args.no_envelope and args.trunk_limits != "loose"
        if args.oracle_alpha_error_deg and not args.oracle_alpha:
            raise SystemExit("--oracle-alpha-error-deg needs --oracle-alpha")
        if sum((args.hinge_anchor, args.oracle_alpha, args.alpha_track is not None)) > 1:
            raise SystemExit(
                "--hinge-anchor, --oracle-alpha and --alpha-track each replace the actor's alpha; choose one"
            )
        track = _alpha_track_config(args.alpha_track)
        anchor = (args.hinge_anchor_mode, args.hinge_anchor_settle_steps)
        if anchor != ("point", 0) and not args.hinge_anchor:
            raise SystemExit("--hinge-anchor-mode and --hinge-anchor-settle-steps need --hinge-anchor")
        if args.hinge_anchor_settle_steps < 0:
            raise SystemExit("--hinge-anchor-settle-steps must be >= 0")
        kind = (
            OracleAlphaPlanner if args.oracle_alpha else HingeAnchoredPlanner if args.hinge_anchor else LearnedPlanner
        )
        from planner.assist_options import pull_assist_from_args

        assist = pull_assist_from_args(args)
        load = partial(kind.from_checkpoint, ckpt, deterministic=deterministic, base_vel_limit=limit, envelope=envelope)
        make = partial(
            _configured_planner,
            load,
            math.radians(args.oracle_alpha_error_deg),
            assist,
            anchor if args.hinge_anchor else None,
            track,
        )
        out = evaluate(cfg, make, progress=not args.json, workers=args.workers)
        out["planner"] = "learned"
        if args.hinge_anchor:
            out["hinge_anchor"] = True
            out["hinge_anchor_mode"], out["hinge_anchor_settle_steps"] = anchor
        from dataclasses import asdict

        out["pull_assist"] = False if assist is None else asdict(assist)
        out["alpha_track"] = False if track is None else asdict(track)
        if args.oracle_alpha:
            out["oracle_alpha"] = True
            out["oracle_alpha_error_deg"] = args.oracle_alpha_error_deg
        out["envelope"] = envelope
        out["deterministic"] = deterministic
        out["checkpoint"] = _shown(ckpt)
    if args.tracker_set:
        out["tracker_set"] = list(args.tracker_set)
    if args.controller_set:
        out["controller_set"] = list(args.controller_set)
    out = strict_json(out)
    text = json.dumps(out, indent=None if args.json else 2, allow_nan=False)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(out, indent=2, allow_nan=False))
    print(text)
    return 0


def _alpha_track_config(overrides: list[str] | None) -> Any:
    """The :class:`planner.alpha_track.AlphaTrackConfig` that ``--alpha-track`` asks for
    (``None``: not given)."""
    if overrides is None:
        return None
    from openheart.errors import ConfigError
    from openheart.overrides import apply_overrides
    from planner.alpha_track import AlphaTrackConfig

    try:
        return apply_overrides(AlphaTrackConfig(), overrides, "alpha track")
    except ConfigError as e:
        raise SystemExit(str(e)) from e


def _configured_planner(
    load: Callable[[], Any],
    error_rad: float,
    assist: Any = None,
    anchor: tuple[str, int] | None = None,
    track: Any = None,
) -> Any:
    """``load()``'s planner with ``alpha_error_rad`` set where it is an oracle, a
    :class:`planner.pull_assist.PullAssist` of config ``assist`` where one is given, its hinge
    anchor set to ``anchor`` (mode, settle steps) where one is given, and a
    :class:`planner.alpha_track.AlphaTracker` of config ``track`` where one is given (module
    level, so the eval's worker processes can unpickle it)."""
    planner = load()
    if track is not None:
        from planner.alpha_track import AlphaTracker

        planner.alpha_track = AlphaTracker(track)
    if anchor is not None:
        planner.configure_anchor(*anchor)
    if error_rad:
        planner.alpha_error_rad = error_rad
    if assist is not None:
        from planner.pull_assist import PullAssist

        planner.pull_assist = PullAssist(assist)
    return planner


def _shown(path: Path) -> str:
    """``path`` relative to the working directory where it lies below it (results name the
    checkpoint the way the command did, not the machine's folders)."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _compare(args: argparse.Namespace) -> int:
    from openheart.errors import ConfigError
    from openheart.evaluation import extrapolation_groups, paired_comparison

    reports = []
    for name, path in (("A", args.a), ("B", args.b)):
        try:
            reports.append(json.loads(path.read_text()))
        except (OSError, json.JSONDecodeError) as e:
            raise ConfigError(f"report {name} ({path}): not a readable eval JSON: {e}") from e
    out = paired_comparison(reports[0], reports[1], ood=extrapolation_groups())
    if args.json:
        print(json.dumps(out))
        return 0
    print(f"{out['pairs']} paired episodes (only in A: {out['only_in_a']}, only in B: {out['only_in_b']})")
    rows = [("all", out), *out["by_direction"].items(), *out.get("by_extrapolation", {}).items()]
    print(f"{'':13} {'pairs':>5} {'A':>6} {'B':>6} {'gained':>6} {'lost':>5} {'McNemar p':>9}")
    for name, r in rows:
        print(
            f"{name:13} {r['pairs']:5d} {r['success_a']:6.3f} {r['success_b']:6.3f} "
            f"{r['gained']:6d} {r['lost']:5d} {r['mcnemar_p']:9.3f}"
        )
    return 0


def _check_overrides(cfg: object, items: list[str], what: str, low_level: str, needs: str) -> None:
    """Refuse ``--{what}-set`` items before any episode: a wrong low level, or a bad FIELD=VALUE."""
    from openheart.errors import ConfigError
    from openheart.overrides import apply_overrides

    if low_level != needs:
        raise SystemExit(f"--{what}-set applies to --low-level {needs} only")
    try:
        apply_overrides(cfg, items, what)
    except ConfigError as e:
        raise SystemExit(str(e)) from e
