"""``openheart train``: train the PPO planner (SAFE + ArtIEst + beta-VAE) on the idealised tracker."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train the high-level planner (PPO, idealised low level)")
    p.add_argument("--run-dir", type=Path, default=Path("runs/planner"), help="logs + checkpoints folder")
    p.add_argument("--iterations", type=int, default=None, help="PPO iterations (default: the config's)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=2, help="env worker processes (0: in-process)")
    p.add_argument("--envs-per-worker", type=int, default=24)
    p.add_argument("--steps-per-env", type=int, default=24, help="rollout length per iteration")
    p.add_argument("--save-interval", type=int, default=25, help="iterations between checkpoints")
    p.add_argument(
        "--max-wall-h",
        type=float,
        default=None,
        help="stop once the run has trained this many hours (default 3; with --resume: the run's own "
        "limit, or this one to extend it)",
    )
    p.add_argument("--resume", type=Path, default=None, help="checkpoint to resume (its config is used)")
    p.add_argument(
        "--init-from",
        type=Path,
        default=None,
        help="start from this checkpoint's weights with a new config, at iteration 0 (fine-tuning)",
    )
    p.add_argument("--no-sampling", action="store_true", help='ablation "w/o sampling" (8 cuboid corners)')
    p.add_argument("--artiest", choices=("gated", "mono", "ext_only"), default="gated", help="ArtIEst variant")
    p.add_argument(
        "--collision-termination",
        choices=("trunk", "any", "none"),
        default="trunk",
        help="robot parts whose sustained contact with the object ends the episode",
    )
    p.add_argument(
        "--collision-grace-s", type=float, default=0.2, help="contact time before a collision ends the episode [s]"
    )
    p.add_argument(
        "--trunk-ramp-fraction",
        type=float,
        default=0.0,
        help="tighten the idealised trunk's limits from loose to the legged robot's over this fraction of the run",
    )
    p.add_argument(
        "--push-limit",
        action="store_true",
        help="end an episode when the object or floor pushes the robot harder than the legged robot takes",
    )
    p.add_argument(
        "--push-scale-start", type=float, default=1.0, help="push limits times this at the start of the run (>= 1)"
    )
    p.add_argument(
        "--push-ramp-fraction",
        type=float,
        default=0.0,
        help="fraction of the run over which the push limits tighten from --push-scale-start to 1",
    )
    p.add_argument(
        "--bounds-loss-coef",
        type=float,
        default=None,
        help="weight of the penalty on action means beyond +-1.1 (default: the config's, 0.1; 0 turns it off)",
    )
    p.add_argument(
        "--direction-focus",
        type=float,
        default=0.0,
        help="share of episodes drawn by opening direction in proportion to its recent failure rate (0: uniform)",
    )
    p.add_argument(
        "--directions",
        nargs="+",
        default=None,
        metavar="DIR",
        help="train only on the objects that open this way (e.g. out for the catalogue's drawers; default: all)",
    )
    p.add_argument(
        "--kickstart-coef",
        type=float,
        default=0.0,
        help="keep the state-feedback teacher's labels in the loss with this weight (kickstarting; 0: plain PPO)",
    )
    p.add_argument(
        "--teacher-grasp-weight",
        type=float,
        default=5.0,
        help="weight of the teacher's reach and close labels in the kickstarting loss (DAgger's --grasp-weight)",
    )
    p.add_argument(
        "--surrogate-warmup",
        type=int,
        default=0,
        help="updates with the PPO surrogate off at the start (the critic learns first)",
    )
    p.add_argument(
        "--freeze-estimators",
        action="store_true",
        help="fine-tune the actor (and critic) only: the normaliser, the beta-VAE and ArtIEst stay as loaded",
    )
    p.add_argument(
        "--learning-rate",
        type=float,
        default=None,
        help="actor/critic learning rate (default: the config's, 1e-3; the adaptive schedule's start)",
    )
    p.add_argument(
        "--schedule",
        choices=("adaptive", "fixed"),
        default="adaptive",
        help="adaptive: the KL rule sets the learning rate (rsl_rl's default); fixed: it stays at --learning-rate",
    )
    p.add_argument("--init-std", type=float, default=None, help="with --init-from: the action std to start at")
    p.add_argument(
        "--start-scale-min",
        type=float,
        default=None,
        help="start-box scale at the start of the curriculum (1: the paper's start distribution from the start)",
    )
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(handler=_train)


def _train(args: argparse.Namespace) -> int:
    from planner.config import TrainConfig, load_config
    from planner.runner import Runner

    if args.max_wall_h is not None and not args.max_wall_h > 0:
        raise SystemExit(f"--max-wall-h must be positive, got {args.max_wall_h}")
    if args.resume is not None:
        cfg = load_config(args.resume.parent / "config.json")
        if args.max_wall_h is not None:
            cfg = dataclasses.replace(cfg, max_wall_s=args.max_wall_h * 3600.0)
    else:
        base = TrainConfig()
        env = dataclasses.replace(
            base.env,
            safe=dataclasses.replace(base.env.safe, sampling=not args.no_sampling),
            collision_termination=args.collision_termination,
            collision_grace_s=args.collision_grace_s,
            push_limit=args.push_limit,
            teacher_labels=args.kickstart_coef > 0,
            teacher_grasp_weight=args.teacher_grasp_weight,
        )
        cfg = dataclasses.replace(
            base,
            seed=args.seed,
            num_workers=args.workers,
            envs_per_worker=args.envs_per_worker,
            num_steps_per_env=args.steps_per_env,
            save_interval=args.save_interval,
            directions=tuple(args.directions or ()),
            max_wall_s=(3.0 if args.max_wall_h is None else args.max_wall_h) * 3600.0,
            model=dataclasses.replace(base.model, artiest_mode=args.artiest),
            env=env,
            max_iterations=args.iterations or base.max_iterations,
            ppo=dataclasses.replace(
                base.ppo,
                bounds_loss_coef=base.ppo.bounds_loss_coef if args.bounds_loss_coef is None else args.bounds_loss_coef,
                kickstart_coef=args.kickstart_coef,
                surrogate_warmup_updates=args.surrogate_warmup,
                update_normalizer=not args.freeze_estimators,
                train_estimators=not args.freeze_estimators,
                schedule=args.schedule,
                learning_rate=base.ppo.learning_rate if args.learning_rate is None else args.learning_rate,
            ),
            curriculum=dataclasses.replace(
                base.curriculum,
                trunk_ramp_fraction=args.trunk_ramp_fraction,
                push_scale_start=args.push_scale_start,
                push_ramp_fraction=args.push_ramp_fraction,
                direction_focus=args.direction_focus,
                start_scale_min=base.curriculum.start_scale_min
                if args.start_scale_min is None
                else args.start_scale_min,
            ),
        )
    if args.resume is not None and args.init_from is not None:
        raise SystemExit("--resume and --init-from are exclusive")
    if args.init_std is not None and args.init_from is None:
        raise SystemExit("--init-std needs --init-from")
    if args.init_from is not None:
        # Same network as the source run; environment and training settings from this command.
        src = load_config(args.init_from.parent / "config.json")
        cfg = dataclasses.replace(cfg, model=src.model, env=dataclasses.replace(cfg.env, safe=src.env.safe))
    runner = Runner(cfg, args.run_dir, resume=args.resume, init_from=args.init_from, init_std=args.init_std)
    todo = (args.iterations or cfg.max_iterations) - (runner.iteration if args.resume is None else 0)
    last = runner.learn(max(todo, 0), progress=not args.no_progress)
    print(
        f"done: iteration {runner.iteration}, wall {runner.wall_s:.0f} s, success {last.get('train/success_rate', 0):.3f}"
    )
    return 0
