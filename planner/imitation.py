"""Fit the actor to a teacher on the states it visits itself (DAgger), on any low level.

The scripted planner (:mod:`planner.scripted`) opens about half the test objects on the full
stack from the same perception the learned planner gets; the PPO actor opens a fifth. This
step fits the actor to the scripted planner's commands on the states the actor itself visits
(DAgger, Ross et al. 2011):

1. run episodes where, per episode, the scripted planner (probability ``beta``) or the current
   actor drives; every step records the actor's input and the scripted planner's command,
   mapped to the action space (:func:`planner.observations.command_to_action`);
2. fit the actor's mean to the pooled labels (MSE, Adam), with the normaliser, the history
   encoder and ArtIEst held fixed, so the actor's input is computed as at deployment;
3. repeat with the refitted actor, pooling all rounds.

Only the actor changes; its input comes from the same :class:`planner.policy.LearnedPlanner`
pipeline (SAFE, history, ArtIEst, base-velocity envelope) that deployment uses. The result is
a start for PPO (``openheart train --init-from``) or, with the feedback teacher, the last
stage of the committed checkpoint.

With the scripted teacher (docs/planner.md, "Imitating the scripted planner") the fitted actor does not
come near its teacher (0.00-0.06 success where the scripted planner gets 0.36 on the tracker),
because the scripted command follows a phase clock the actor cannot observe, or, with
``follow_sent``, is the previous command plus a step smaller than the fitting error.

With ``--teacher feedback`` (the default) the labels come from
:class:`planner.teacher.FeedbackTeacher`, a state-feedback teacher with privileged simulator
facts (0.82 on the tracker). With its 2 / 3 cm close region the students close on the handle
and pull (docs/planner.md, "Stage 9"). Ten rounds of two episodes per object from the stage-6
checkpoint, each fitted at rate 1e-2 with cosine annealing, made stage 11 (0.41 on the
full-stack test objects against stage 6's 0.23; docs/planner.md, "Stage 11"); at rate 1e-3 the
actor underfits ("Stage 10"). :mod:`planner.trace` shows where a student still fails, and
:mod:`planner.fit_study` compares fitting settings on the samples ``--save-data`` keeps.

With ``--fresh-objects N`` every round also runs on N objects drawn afresh by the object
generator from the **training** ranges (:func:`draw_fresh_objects`; seeds 40000+, disjoint from
the stored sets and the geometry bank, never the test ranges), so the student meets new geometry
every round instead of the same 45 training objects. Each fresh object is new to the student
that drives it, so the round's ``student_success_fresh`` is a held-out figure on training-range
geometry. Run after an ArtIEst consolidation with the geometry bank (``python -m
planner.consolidate ... --bank 1500``), it made the committed checkpoint (0.50 on the full-stack
test objects; docs/planner.md, "Stage 14"):

``python -m planner.imitation --init runs/stage6_bank/planner.pt --out-dir runs/dagger_bank_fresh
--rounds ideal:0.5:1 ideal:0.2:1 ideal:0.1:1x12 --fresh-objects 45 --teacher feedback --epochs 20 --batch 512
--grasp-weight 5 --lr 5e-3 --cosine --max-wall-s 2245``

``--pull-weight W`` weights the teacher's pull labels W in the fit, as ``--grasp-weight`` does its
reach and close labels: at weight 1 the fit keeps half of the pull's lead ("Stage 16"; it did not
raise full-stack success). ``--reject-worse-fits`` undoes a round's fit that ends with a higher
loss on its pool than the actor it started from (:func:`fit_round`). ``--keep-optimizer`` fits
every round with one Adam instead of a fresh one per round ("Stage 18").
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import multiprocessing as mp
import shutil
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from controllers.ideal import IdealConfig
from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.overrides import apply_overrides
from planner.alpha_track import AlphaTrackConfig, AlphaTracker
from planner.anchor_options import add_anchor_arguments
from planner.config import save_config
from planner.hinge_anchor import HingeAnchor
from planner.networks import with_history_taps
from planner.observations import PROPRIO_GROUPS, action_to_command, command_to_action
from planner.policy import HingeAnchoredPlanner, LearnedPlanner, OracleAlphaPlanner
from planner.scripted import ScriptedPlanner
from planner.teacher import FeedbackTeacher, Privileged, TeacherConfig, with_overrides

#: ``scripted``: :class:`planner.scripted.ScriptedPlanner` (a phase clock, perception only);
#: ``feedback``: :class:`planner.teacher.FeedbackTeacher` (state feedback, privileged facts);
#: ``feedback-regrasp``: the same, letting go of a stalled pull to grasp again
#: (``TeacherConfig.regrasp_on_stall``; docs/planner.md, "Stage 15").
TEACHERS = ("scripted", "feedback", "feedback-regrasp")


class DaggerPlanner:
    """A :class:`openheart.contracts.Planner` that records (actor input, scripted action) pairs.

    Either the scripted planner or the actor drives a whole episode; the actor's features are
    updated with the action actually sent either way, so its inputs are those it would see.
    When the actor drives, the scripted planner carries on from the EE target the actor sent
    (:meth:`ScriptedPlanner.follow_sent`), so each label is a step from what the actor did
    rather than a point on a trajectory it cannot see.
    """

    control_dt_s = 0.02

    def __init__(
        self, student: LearnedPlanner, beta: float, teacher: str = "scripted", teacher_set: tuple[str, ...] = ()
    ) -> None:
        """``teacher_set``: ``FIELD=VALUE`` overrides of the feedback teacher's
        :class:`planner.teacher.TeacherConfig` (:func:`planner.teacher.with_overrides`)."""
        if not 0.0 <= beta <= 1.0:
            raise ConfigError(f"beta must lie in [0, 1], got {beta}")
        if teacher not in TEACHERS:
            raise ConfigError(f"unknown teacher {teacher!r}; choose one of {', '.join(TEACHERS)}")
        self.student, self.beta, self.teacher = student, beta, teacher
        self.expert: ScriptedPlanner | FeedbackTeacher = (
            ScriptedPlanner("handle")
            if teacher == "scripted"
            else FeedbackTeacher(
                with_overrides(TeacherConfig(regrasp_on_stall=teacher == "feedback-regrasp"), teacher_set)
            )
        )
        self.expert_drives = True
        self.inputs: list[np.ndarray] = []
        self.labels: list[np.ndarray] = []
        self.weights: list[float] = []
        #: Fitting weight of the labels the feedback teacher gives while reaching for and
        #: closing on the handle: the few steps that need centimetre precision.
        self.grasp_weight = 1.0
        #: Fitting weight of its pull labels: the lead along the opening direction is a few
        #: centimetres on top of the EE position, and at weight 1 the fit keeps about half of it
        #: (docs/planner.md, "Stage 16").
        self.pull_weight = 1.0
        self.clipped = 0

    @property
    def last_alpha_mix(self) -> np.ndarray:
        return self.student.last_alpha_mix

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        self.student.reset(state, perception, seed)
        self.expert.reset(state, perception, seed)
        self.expert_drives = bool(np.random.default_rng(seed + 7).random() < self.beta)
        self.inputs, self.labels, self.weights, self.clipped = [], [], [], 0

    def see_privileged(self, priv: Privileged) -> None:
        """Simulator facts for the feedback teacher (the student never sees them)."""
        if isinstance(self.expert, FeedbackTeacher):
            self.expert.see_privileged(priv)
        if isinstance(self.student, OracleAlphaPlanner):
            self.student.see_privileged(priv)

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        obs = self.student.observation(state, perception)
        if isinstance(self.expert, FeedbackTeacher):
            # The teacher reads the gripper command that was sent, whoever sent it.
            expert_cmd = self.expert.act(state, perception, prev_close=bool(self.student.features.prev_action[9] > 0))
        else:
            if not self.expert_drives:
                self.expert.follow_sent(perception, action_to_command(self.student.features.prev_action).ee_pos_m)
            expert_cmd = self.expert.act(state, perception)
        label, clipped = command_to_action(expert_cmd)
        mode = self.expert.mode if isinstance(self.expert, FeedbackTeacher) else None
        self.weights.append(
            self.grasp_weight if mode in ("reach", "close") else self.pull_weight if mode == "pull" else 1.0
        )
        if self.student.alpha_track is not None:
            own = self.student.decide_tracked(obs, state)
        else:
            own = self.student.decide(obs, alpha=self.student.actor_alpha(state))
        self.inputs.append(self.student.last_actor_in)
        self.labels.append(label.astype(np.float32))
        self.clipped += int(clipped)
        return self.student.send(label if self.expert_drives else own, state)


@dataclass
class Round:
    """One DAgger round: ``episodes`` per training object on ``low_level`` with mixing ``beta``."""

    low_level: str
    beta: float
    episodes: int

    @classmethod
    def parse(cls, text: str) -> Round:
        """One round, ``LOW_LEVEL:BETA:EPISODES``; a repeat belongs to :meth:`parse_many`."""
        rounds = cls.parse_many(text)
        if len(rounds) != 1:
            raise ConfigError(f"round {text!r} names {len(rounds)} rounds; parse it with parse_many")
        return rounds[0]

    @classmethod
    def parse_many(cls, text: str) -> list[Round]:
        """``LOW_LEVEL:BETA:EPISODES``, or ``...xN`` for N such rounds in a row."""
        body, _, repeat = text.partition("x")
        try:
            low, beta, eps = body.split(":")
            r = cls(low, float(beta), int(eps))
            n = int(repeat) if repeat else 1
        except ValueError as e:
            raise ConfigError(
                f"round {text!r}: expected LOW_LEVEL:BETA:EPISODES[xN], e.g. ideal:0.5:4 or ideal:0.1:1x20"
            ) from e
        if r.low_level not in ("ideal", "qp") or not 0 <= r.beta <= 1 or r.episodes < 1 or n < 1:
            raise ConfigError(f"round {text!r}: low level ideal|qp, beta in [0, 1], episodes >= 1, repeats >= 1")
        return [r] * n


@dataclass
class EpisodeData:
    object: str
    seed: int
    expert_drives: bool
    success: bool
    fell: bool
    open_fraction: float
    clipped: int
    inputs: np.ndarray = field(repr=False)
    labels: np.ndarray = field(repr=False)
    weights: np.ndarray = field(repr=False)


#: First seed of the objects :func:`draw_fresh_objects` draws; the stored sets use 1000+ (train)
#: and 5000+ (test), the geometry bank 20000+. Round K draws from ``FRESH_SEED0 + 1000 K`` on.
FRESH_SEED0 = 40000
FRESH_SEEDS_PER_ROUND = 1000


def _check_fresh_count(n: int) -> None:
    if not 0 <= n <= FRESH_SEEDS_PER_ROUND // 2:
        raise ConfigError(f"fresh objects per round must lie in [0, {FRESH_SEEDS_PER_ROUND // 2}], got {n}")


def draw_fresh_objects(n: int, round_index: int, out_dir: Path, seed0: int = FRESH_SEED0) -> list[Path]:
    """Draw ``n`` objects from the training ranges for DAgger round ``round_index`` and write
    them (model ``.xml`` and annotation ``.json``) into ``out_dir``; returns the annotation paths.

    The objects cycle over the 15 (articulation, handle) types as the geometry bank's do
    (:func:`assets.sampling.cycled_type`); a seed with no valid draw is skipped. Deterministic in
    ``(n, round_index, seed0)``."""
    from assets.build import build
    from assets.generate import write_json
    from assets.sampling import cycled_type, sample_object
    from openheart.objects_format import annotation_to_dict

    _check_fresh_count(n)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths: list[Path] = []
    base = seed0 + FRESH_SEEDS_PER_ROUND * round_index
    for attempt in range(FRESH_SEEDS_PER_ROUND):
        if len(paths) == n:
            break
        k = len(paths)
        joint_type, direction, handle = cycled_type(k)
        token = "drawer" if joint_type == "prismatic" else direction
        name = f"fresh_r{round_index:02d}_{k:03d}_{token}_{handle}"
        try:
            xml, ann = build(sample_object(name, "train", base + attempt, joint_type, direction, handle))
        except RuntimeError:
            continue  # no valid draw for this seed
        (out_dir / f"{name}.xml").write_text(xml, encoding="utf-8")
        write_json(out_dir / f"{name}.json", annotation_to_dict(ann, f"{name}.xml"))
        paths.append(out_dir / f"{name}.json")
    if len(paths) < n:
        raise RuntimeError(f"round {round_index}: only {len(paths)} of {n} fresh objects drawn")
    return paths


def load_objects(split: str, extra: tuple[str, ...] = ()) -> list[Any]:
    """The objects of ``split`` followed by those whose annotation files ``extra`` names."""
    from openheart.objects import load_object
    from planner.articulated import from_catalogue, list_objects

    return list_objects(split) + [from_catalogue(load_object(Path(p))) for p in extra]


@dataclass(frozen=True)
class Collection:
    """How a round's episodes are run and labelled (the same for every worker).

    Attributes:
        teacher: ``scripted``, ``feedback`` or ``feedback-regrasp`` (:data:`TEACHERS`).
        grasp_weight, pull_weight: fitting weights of the feedback teacher's reach/close and
            pull labels (:class:`DaggerPlanner`).
        extra: annotation files of objects run besides the split's (fresh objects).
        teacher_set: ``FIELD=VALUE`` overrides of the feedback teacher's ``TeacherConfig``.
        tracker_set: ``FIELD=VALUE`` overrides of the idealised tracker in ``ideal`` rounds.
        oracle_alpha: the student's actor sees the true alpha (:class:`OracleAlphaPlanner`).
        oracle_alpha_noise_rad: ... turned by a steady error drawn per episode, half-normal of
            this scale (``OracleAlphaPlanner.alpha_error_scale_rad``).
        hinge_anchor: the student's actor sees ArtIEst's alpha carried round the hinge
            (:class:`HingeAnchoredPlanner`), and its samples record that alpha.
        hinge_anchor_mode, hinge_anchor_settle_steps: that anchor's settings
            (:class:`planner.hinge_anchor.HingeAnchor`).
        alpha_track: the student's actor sees :class:`planner.alpha_track.AlphaTracker`'s alpha
            (default settings), and its samples record that alpha.
    """

    teacher: str = "scripted"
    grasp_weight: float = 1.0
    pull_weight: float = 1.0
    extra: tuple[str, ...] = ()
    teacher_set: tuple[str, ...] = ()
    tracker_set: tuple[str, ...] = ()
    oracle_alpha: bool = False
    oracle_alpha_noise_rad: float = 0.0
    hinge_anchor: bool = False
    hinge_anchor_mode: str = "point"
    hinge_anchor_settle_steps: int = 0
    alpha_track: bool = False


_w: dict[str, Any] = {}


def _init(checkpoint: str, beta: float, split: str, c: Collection) -> None:
    torch.set_num_threads(1)
    kind = OracleAlphaPlanner if c.oracle_alpha else HingeAnchoredPlanner if c.hinge_anchor else LearnedPlanner
    student = kind.from_checkpoint(checkpoint)
    if isinstance(student, OracleAlphaPlanner):
        student.alpha_error_scale_rad = c.oracle_alpha_noise_rad
    if isinstance(student, HingeAnchoredPlanner):
        student.configure_anchor(c.hinge_anchor_mode, c.hinge_anchor_settle_steps)
    if c.alpha_track:
        student.alpha_track = AlphaTracker(AlphaTrackConfig())
    planner = DaggerPlanner(student, beta, c.teacher, c.teacher_set)
    planner.grasp_weight, planner.pull_weight = c.grasp_weight, c.pull_weight
    _w.update(planner=planner, objs=load_objects(split, c.extra), tracker_set=c.tracker_set)


def _episode(job: tuple[int, int, str]) -> EpisodeData:
    from openheart.evaluation import run_episode

    i, seed, low_level = job
    p: DaggerPlanner = _w["planner"]
    obj = _w["objs"][i]
    res = run_episode(obj, p, low_level, seed, tracker_set=_w["tracker_set"] if low_level == "ideal" else ())
    return EpisodeData(
        obj.name,
        seed,
        p.expert_drives,
        res.success,
        res.fell,
        res.open_fraction,
        p.clipped,
        np.stack(p.inputs),
        np.stack(p.labels),
        np.asarray(p.weights, dtype=np.float32),
    )


def collect(checkpoint: Path, rnd: Round, split: str, seed: int, workers: int, c: Collection) -> list[EpisodeData]:
    """Run one round's episodes in ``workers`` processes, on the objects of ``split`` and those
    whose annotation files ``c.extra`` names."""
    from tqdm import tqdm

    from openheart.evaluation import episode_seed

    n_obj = len(load_objects(split, c.extra))
    jobs = [(i, episode_seed(seed, i, e), rnd.low_level) for i in range(n_obj) for e in range(rnd.episodes)]
    out: list[EpisodeData] = []
    bar = tqdm(total=len(jobs), desc=f"collect {rnd.low_level} beta={rnd.beta}", unit="ep")
    with mp.get_context("spawn").Pool(workers, _init, (str(checkpoint), rnd.beta, split, c)) as pool:
        for d in pool.imap_unordered(_episode, jobs):
            out.append(d)
            bar.update(1)
            bar.set_postfix(success=f"{np.mean([x.success for x in out]):.2f}")
    bar.close()
    return out


def fit_actor(
    actor: torch.nn.Module,
    inputs: torch.Tensor,
    labels: torch.Tensor,
    epochs: int,
    lr: float,
    seed: int,
    batch: int = 2048,
    weights: torch.Tensor | None = None,
    max_steps: int | None = None,
    cosine: bool = False,
    warmup: float = 0.0,
    optimizer: torch.optim.Optimizer | None = None,
) -> dict[str, float]:
    """Fit ``actor`` (input -> action mean) to ``labels`` by MSE, each sample weighted by
    ``weights`` (default 1); returns the train and held-out (unweighted) loss.

    ``max_steps`` caps the gradient steps (the pool grows every round; the cap keeps a round's
    fit at a fixed cost). ``cosine`` anneals the learning rate from ``lr`` to zero over the
    fit, so the actor ends at a minimum rather than where a step of size ``lr`` left it.
    ``warmup`` (a fraction of the steps) ramps the rate linearly from zero first, the usual guard
    for a fresh Adam started at full rate on an already fitted actor. Off by default: against
    the divergence of a batch-256 fit at rate 1e-2 it made the loss worse, not better
    (docs/planner.md, "Stage 12"); a lower rate was the fix.

    ``optimizer``, an Adam over ``actor``'s parameters from an earlier fit, is used instead of a
    fresh one: its moment estimates carry over and its rate is set back to ``lr``. A fresh Adam's
    first steps move every weight by about ``lr`` whatever its gradient's scale."""
    g = torch.Generator().manual_seed(seed)
    n = len(inputs)
    w_all = torch.ones(n) if weights is None else weights.float()
    perm = torch.randperm(n, generator=g)
    n_val = max(1, n // 20)
    val, tr = perm[:n_val], perm[n_val:]
    opt: torch.optim.Optimizer
    if optimizer is None:
        opt = torch.optim.Adam(actor.parameters(), lr=lr)
    else:
        opt = optimizer
        for group in opt.param_groups:
            group["lr"] = lr
            group["initial_lr"] = lr  # what a new scheduler anneals from
    per_epoch = -(-len(tr) // batch)
    total_steps = epochs * per_epoch if max_steps is None else min(epochs * per_epoch, max_steps)
    if not 0.0 <= warmup < 1.0:
        raise ConfigError(f"warmup is a fraction of the fit's steps in [0, 1), got {warmup}")
    n_warm = int(warmup * total_steps)

    def rate(step: int) -> float:
        if step < n_warm:
            return (step + 1) / n_warm
        if not cosine:
            return 1.0
        return 0.5 * (1.0 + math.cos(math.pi * (step - n_warm) / max(1, total_steps - n_warm)))

    sched: torch.optim.lr_scheduler.LRScheduler | None = None
    if n_warm:
        sched = torch.optim.lr_scheduler.LambdaLR(opt, rate)
    elif cosine:  # the same schedule; kept so that runs made before warmup existed reproduce
        sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=total_steps)
    loss_tr = float("nan")
    step = 0
    while step < total_steps:
        order = tr[torch.randperm(len(tr), generator=g)]
        total, seen = 0.0, 0
        for k in range(0, len(order), batch):
            if step >= total_steps:
                break
            idx = order[k : k + batch]
            w = w_all[idx]
            per_sample = ((actor(inputs[idx]) - labels[idx]) ** 2).mean(-1)
            loss = (w * per_sample).sum() / w.sum()
            opt.zero_grad()
            loss.backward()
            opt.step()
            if sched is not None:
                sched.step()
            step += 1
            total += float(per_sample.detach().sum())
            seen += len(idx)
        loss_tr = total / seen
    with torch.no_grad():
        loss_val = float(torch.nn.functional.mse_loss(actor(inputs[val]), labels[val]))
    return {"loss_train": loss_tr, "loss_val": loss_val, "fit_steps": step, "lr_end": float(opt.param_groups[0]["lr"])}


@torch.no_grad()
def pool_loss(
    actor: torch.nn.Module, inputs: torch.Tensor, labels: torch.Tensor, weights: torch.Tensor, chunk: int = 65536
) -> float:
    """The weighted MSE of ``actor`` over the whole pool (the loss :func:`fit_actor` lowers)."""
    total, wsum = 0.0, float(weights.sum())
    for k in range(0, len(inputs), chunk):
        per_sample = ((actor(inputs[k : k + chunk]) - labels[k : k + chunk]) ** 2).mean(-1)
        total += float((weights[k : k + chunk] * per_sample).sum())
    return total / wsum


def fit_round(
    actor: torch.nn.Module,
    inputs: torch.Tensor,
    labels: torch.Tensor,
    weights: torch.Tensor,
    reject_worse: bool,
    **fit_kwargs: Any,
) -> dict[str, Any]:
    """:func:`fit_actor` on one round's pool; with ``reject_worse``, a fit that ends with a higher
    pool loss (:func:`pool_loss`) than the actor it started from is undone, the actor keeping its
    weights (``fit_rejected``). A fresh Adam at the rates DAgger uses now and then blows up late
    in a run: stage 16's last fit ended at three times the loss of the actor before it on every
    round's samples, its base-velocity error thirty times (docs/planner.md, "Stage 16")."""
    if not reject_worse:
        return fit_actor(actor, inputs, labels, weights=weights, **fit_kwargs)
    before_state = copy.deepcopy(actor.state_dict())
    opt = fit_kwargs.get("optimizer")
    before_opt = copy.deepcopy(opt.state_dict()) if opt is not None else None
    before = pool_loss(actor, inputs, labels, weights)
    fit = fit_actor(actor, inputs, labels, weights=weights, **fit_kwargs)
    after = pool_loss(actor, inputs, labels, weights)
    rejected = after > before
    if rejected:
        actor.load_state_dict(before_state)
        if opt is not None and before_opt is not None:
            opt.load_state_dict(before_opt)
    return {**fit, "pool_loss_before": before, "pool_loss_after": after, "fit_rejected": rejected}


def _rate(ds: list[EpisodeData], key: str) -> float | None:
    return float(np.mean([getattr(d, key) for d in ds])) if ds else None


def with_history_lags(
    student: LearnedPlanner, lags: tuple[int, ...], config_json: Path, groups: tuple[str, ...] | None = None
) -> LearnedPlanner:
    """``student`` with history taps ``lags`` on the proprioception ``groups`` (default all) added
    to its actor (acting as before until refitted), its config written to ``config_json``."""
    try:
        model = with_history_taps(student.model, tuple(lags), groups)
    except ValueError as e:
        raise ConfigError(f"--actor-history-lags {' '.join(map(str, lags))}: {e}") from e
    cfg = replace(student.cfg, model=model.cfg)
    config_json.parent.mkdir(parents=True, exist_ok=True)
    save_config(cfg, config_json)
    return LearnedPlanner(model, cfg, student.deterministic)


def save_student(model: torch.nn.Module, config_json: Path, dst: Path) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"model": model.state_dict(), "iteration": 0}, dst)
    if config_json.resolve() != (dst.parent / "config.json").resolve():
        shutil.copyfile(config_json, dst.parent / "config.json")


#: Settings a report made before they existed leaves out; their value then was the default.
_SETTING_DEFAULTS: dict[str, Any] = {
    "pull_weight": 1.0,
    "reject_worse_fits": False,
    "keep_optimizer": False,
    "teacher_set": [],
    "actor_history_lags": [],
    "actor_history_groups": None,
    "tracker_set": [],
    "oracle_alpha": False,
    "oracle_alpha_noise_deg": 0.0,
    "hinge_anchor": False,
    "hinge_anchor_mode": "point",
    "hinge_anchor_settle_steps": 0,
    "alpha_track": False,
}


def load_for_resume(
    out_dir: Path, settings: dict[str, Any], rounds: list[Round]
) -> tuple[dict[str, Any], tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]]:
    """The report of the run stopped in ``out_dir`` and its pool (inputs, labels, weights per
    round, read from ``round_K/data.npz``), after checking that it was made with ``settings``,
    that its rounds are the first of ``rounds`` and that some of ``rounds`` are left to run."""
    f = out_dir / "dagger.json"
    if not f.is_file():
        raise ConfigError(f"nothing to resume: {f} not found")
    try:
        report = json.loads(f.read_text())
        done = report["rounds"]
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise ConfigError(f"{f}: not a DAgger report ({e})") from e
    if not done:
        raise ConfigError(f"{f}: no round finished; start the run afresh")
    differ = [
        f"{key} {report.get(key, _SETTING_DEFAULTS.get(key))!r} (run) != {value!r} (now)"
        for key, value in settings.items()
        if report.get(key, _SETTING_DEFAULTS.get(key)) != value
    ]
    if differ:
        raise ConfigError(f"{f}: made with other settings; " + "; ".join(differ))
    if len(done) >= len(rounds):
        raise ConfigError(f"{f}: {len(done)} rounds done, {len(rounds)} asked for; nothing left to run")
    for k, entry in enumerate(done):
        if (entry["low_level"], entry["beta"]) != (rounds[k].low_level, rounds[k].beta):
            raise ConfigError(f"{f}: round {k + 1} ran {entry['low_level']}:{entry['beta']}, asked {rounds[k]}")
    pool: tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]] = ([], [], [])
    for k in range(1, len(done) + 1):
        data = out_dir / f"round_{k}" / "data.npz"
        if not data.is_file():
            raise ConfigError(f"{data} not found: only a run made with --save-data can be resumed")
        with np.load(data) as z:
            for part, key in zip(pool, ("inputs", "labels", "weights"), strict=True):
                part.append(z[key])
    return report, pool


def run(
    init: Path,
    out_dir: Path,
    rounds: list[Round],
    split: str = "train",
    seed: int = 0,
    workers: int = 2,
    epochs: int = 30,
    lr: float = 1e-3,
    action_std: float | None = None,
    teacher: str = "scripted",
    batch: int = 2048,
    grasp_weight: float = 1.0,
    max_fit_steps: int | None = None,
    cosine: bool = False,
    max_wall_s: float | None = None,
    save_data: bool = False,
    fresh_objects: int = 0,
    pull_weight: float = 1.0,
    reject_worse_fits: bool = False,
    teacher_set: tuple[str, ...] = (),
    keep_optimizer: bool = False,
    resume: bool = False,
    history_lags: tuple[int, ...] = (),
    history_groups: tuple[str, ...] | None = None,
    tracker_set: tuple[str, ...] = (),
    oracle_alpha: bool = False,
    oracle_alpha_noise_deg: float = 0.0,
    hinge_anchor: bool = False,
    hinge_anchor_mode: str = "point",
    hinge_anchor_settle_steps: int = 0,
    alpha_track: bool = False,
) -> dict[str, Any]:
    """All rounds; writes ``out_dir/round_K/student.pt`` and ``out_dir/dagger.json``.

    With ``fresh_objects`` N > 0, round K also runs on N objects drawn from the training ranges
    for it (:func:`draw_fresh_objects`, written to ``out_dir/round_K/objects/``).

    With ``max_wall_s``, a round starts only if the run's wall-clock after it, at the length of
    the round before, stays within ``max_wall_s``; the rounds not run are reported. With
    ``save_data`` each round's samples go to ``out_dir/round_K/data.npz`` (inputs, labels,
    weights), so fits can be studied without collecting again. With ``keep_optimizer`` one Adam
    fits every round, its moment estimates carried from round to round (:func:`fit_actor`).

    With ``resume``, a run stopped after round K (``out_dir/dagger.json``, made with the same
    settings and ``save_data``) goes on from round K + 1 of ``rounds``: the pool is read back from
    the saved samples, the student is round K's, and the wall-clock (and ``max_wall_s``) counts on
    from the stopped run's (:func:`load_for_resume`).

    With ``history_lags``, the student's actor also sees the change of its proprioception over
    those lags, on the proprioception groups ``history_groups`` (default all;
    :func:`planner.networks.with_history_taps`; the first round's student acts as ``init``'s).
    The run's config, ``out_dir/round_0/config.json``, records them.

    ``tracker_set``: ``FIELD=VALUE`` overrides of the idealised tracker's ``IdealConfig`` in the
    ``ideal`` rounds (``--tracker-set trot_sway_vel_mps=0.04,0.09``).

    ``oracle_alpha``, a diagnostic: the student's actor sees the true alpha in place of ArtIEst's
    ``alpha_mix`` while it acts and in its samples (:class:`planner.policy.OracleAlphaPlanner`),
    so the fit learns to rely on it; evaluate such a student with ``openheart eval
    --oracle-alpha``. What it opens estimates what a perfect ArtIEst would give this recipe.
    ``oracle_alpha_noise_deg`` > 0 turns that alpha by a steady error drawn per episode
    (half-normal of this scale): a student fitted to use alpha as far as an estimate of
    ArtIEst's accuracy deserves, which can then run on ArtIEst's ``alpha_mix``.

    ``hinge_anchor``: the student's actor sees ArtIEst's alpha carried round the hinge while its
    grasp holds (:class:`planner.policy.HingeAnchoredPlanner`), in its samples as well; evaluate
    such a student with ``openheart eval --hinge-anchor``; ``hinge_anchor_mode`` and
    ``hinge_anchor_settle_steps`` set that anchor (:class:`planner.hinge_anchor.HingeAnchor`).

    ``alpha_track``: the student's actor sees ArtIEst's alpha snapped onto the perceived
    object's possible joints and carried round the hinge (:class:`planner.alpha_track.AlphaTracker`,
    default settings), in its samples as well, so the fit learns the actor on that alpha;
    evaluate such a student with ``openheart eval --alpha-track``."""
    if (hinge_anchor_mode != "point" or hinge_anchor_settle_steps) and not hinge_anchor:
        raise ConfigError("--hinge-anchor-mode and --hinge-anchor-settle-steps need --hinge-anchor")
    try:
        HingeAnchor(1, hinge_anchor_mode, hinge_anchor_settle_steps)
    except ValueError as e:
        raise ConfigError(str(e)) from e
    if sum((hinge_anchor, oracle_alpha, alpha_track)) > 1:
        raise ConfigError(
            "--hinge-anchor, --oracle-alpha and --alpha-track each replace the student's alpha; choose one"
        )
    if oracle_alpha_noise_deg < 0 or (oracle_alpha_noise_deg and not oracle_alpha):
        raise ConfigError("--oracle-alpha-noise-deg must be >= 0 and needs --oracle-alpha")
    _check_fresh_count(fresh_objects)  # before any work
    with_overrides(TeacherConfig(), teacher_set)  # a bad --teacher-set is refused before any work
    apply_overrides(IdealConfig(), tracker_set, "tracker")  # and a bad --tracker-set
    if resume and keep_optimizer:
        raise ConfigError("--resume with --keep-optimizer: the optimizer's state is not saved with a round")
    torch.manual_seed(seed)
    t0 = time.time()
    config_json = init.parent / "config.json"
    pool_x: list[np.ndarray] = []
    pool_y: list[np.ndarray] = []
    pool_w: list[np.ndarray] = []
    settings: dict[str, Any] = {
        "init": str(init),
        "seed": seed,
        "teacher": teacher,
        "epochs": epochs,
        "lr": lr,
        "batch": batch,
        "grasp_weight": grasp_weight,
        "pull_weight": pull_weight,
        "reject_worse_fits": reject_worse_fits,
        "keep_optimizer": keep_optimizer,
        "teacher_set": list(teacher_set),
        "max_fit_steps": max_fit_steps,
        "cosine": cosine,
        "fresh_objects": fresh_objects,
        "actor_history_lags": list(history_lags),
        "actor_history_groups": None if history_groups is None else list(history_groups),
        "tracker_set": list(tracker_set),
        "oracle_alpha": oracle_alpha,
        "oracle_alpha_noise_deg": oracle_alpha_noise_deg,
        "hinge_anchor": hinge_anchor,
        "hinge_anchor_mode": hinge_anchor_mode,
        "hinge_anchor_settle_steps": hinge_anchor_settle_steps,
        "alpha_track": alpha_track,
    }
    if history_groups is not None and not history_lags:
        raise ConfigError("--actor-history-groups needs --actor-history-lags")
    if history_lags:
        config_json = out_dir / "round_0" / "config.json"
    last_round_s = 0.0
    if resume:
        report, (pool_x, pool_y, pool_w) = load_for_resume(out_dir, settings, rounds)
        report["max_wall_s"] = max_wall_s
        report.pop("rounds_skipped", None)
        report.setdefault("resumed_after_round", []).append(len(report["rounds"]))
        done = report["rounds"]
        t0 -= float(done[-1]["wall_s"])  # the clock counts on from where the run stopped
        last_round_s = float(done[-1]["wall_s"]) - (float(done[-2]["wall_s"]) if len(done) > 1 else 0.0)
        ckpt = out_dir / f"round_{len(done)}" / "student.pt"
        student = LearnedPlanner.from_checkpoint(ckpt)
    else:
        report = {**settings, "max_wall_s": max_wall_s, "rounds": []}
        student = LearnedPlanner.from_checkpoint(init)
        if history_lags:
            student = with_history_lags(student, history_lags, config_json, history_groups)
        ckpt = out_dir / "round_0" / "student.pt"
        save_student(student.model, config_json, ckpt)
    model = student.model
    optimizer = torch.optim.Adam(model.actor.parameters(), lr=lr) if keep_optimizer else None
    collection = Collection(
        teacher=teacher,
        grasp_weight=grasp_weight,
        pull_weight=pull_weight,
        teacher_set=teacher_set,
        tracker_set=tracker_set,
        oracle_alpha=oracle_alpha,
        oracle_alpha_noise_rad=float(np.deg2rad(oracle_alpha_noise_deg)),
        hinge_anchor=hinge_anchor,
        hinge_anchor_mode=hinge_anchor_mode,
        hinge_anchor_settle_steps=hinge_anchor_settle_steps,
        alpha_track=alpha_track,
    )
    for k, rnd in enumerate(rounds):
        if k < len(report["rounds"]):
            continue  # run before the resume
        t_round = time.time()
        if max_wall_s is not None and t_round - t0 + last_round_s > max_wall_s:
            report["rounds_skipped"] = len(rounds) - k
            print(f"stopping before round {k + 1}: the wall-clock budget of {max_wall_s:.0f} s would be exceeded")
            break
        extra: tuple[str, ...] = ()
        if fresh_objects:
            folder = out_dir / f"round_{k + 1}" / "objects"
            extra = tuple(str(q) for q in draw_fresh_objects(fresh_objects, k + 1, folder))
        fresh_names = {Path(q).stem for q in extra}
        data = collect(ckpt, rnd, split, seed + k, workers, replace(collection, extra=extra))
        pool_x += [d.inputs for d in data]
        pool_y += [d.labels for d in data]
        pool_w += [d.weights for d in data]
        x = torch.from_numpy(np.concatenate(pool_x))
        y = torch.from_numpy(np.concatenate(pool_y))
        w = torch.from_numpy(np.concatenate(pool_w))
        fit = fit_round(
            model.actor,
            x,
            y,
            w,
            reject_worse_fits,
            epochs=epochs,
            lr=lr,
            seed=seed + k,
            batch=batch,
            max_steps=max_fit_steps,
            cosine=cosine,
            optimizer=optimizer,
        )
        if action_std is not None:
            with torch.no_grad():
                model.log_std.fill_(float(np.log(action_std)))
        ckpt = out_dir / f"round_{k + 1}" / "student.pt"
        save_student(model, config_json, ckpt)
        if save_data:
            np.savez(
                ckpt.parent / "data.npz",
                inputs=np.concatenate([d.inputs for d in data]),
                labels=np.concatenate([d.labels for d in data]),
                weights=np.concatenate([d.weights for d in data]),
                episode_lengths=np.array([len(d.labels) for d in data]),
            )

        by_expert = [d for d in data if d.expert_drives]
        by_student = [d for d in data if not d.expert_drives]
        entry = {
            "round": k + 1,
            "low_level": rnd.low_level,
            "beta": rnd.beta,
            "episodes": len(data),
            "samples_pooled": len(x),
            "clipped_label_fraction": float(sum(d.clipped for d in data) / max(1, sum(len(d.labels) for d in data))),
            "expert_episodes": len(by_expert),
            "expert_success": _rate(by_expert, "success"),
            "expert_falls": int(sum(d.fell for d in by_expert)),
            "student_episodes": len(by_student),
            "student_success": _rate(by_student, "success"),
            "student_falls": int(sum(d.fell for d in by_student)),
            "student_success_split": _rate([d for d in by_student if d.object not in fresh_names], "success"),
            "student_success_fresh": _rate([d for d in by_student if d.object in fresh_names], "success"),
            **fit,
            "wall_s": time.time() - t0,
            "checkpoint": str(ckpt),
        }
        report["rounds"].append(entry)
        last_round_s = time.time() - t_round
        print(json.dumps(entry), flush=True)
        (out_dir / "dagger.json").write_text(json.dumps(report, indent=2))
    report["wall_s"] = time.time() - t0
    (out_dir / "dagger.json").write_text(json.dumps(report, indent=2))
    return report


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--init", type=Path, default=Path("planner/checkpoints/planner.pt"))
    p.add_argument("--out-dir", type=Path, required=True)
    p.add_argument(
        "--rounds",
        nargs="+",
        default=["ideal:1.0:4", "ideal:0.5:4"],
        help="LOW_LEVEL:BETA:EPISODES per training object, or LOW_LEVEL:BETA:EPISODESxN for N such rounds",
    )
    p.add_argument("--split", default="train")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--epochs", type=int, default=30)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--batch", type=int, default=2048, help="fitting mini-batch size")
    p.add_argument(
        "--grasp-weight",
        type=float,
        default=1.0,
        help="fitting weight of the feedback teacher's reach and close labels (the steps that need precision)",
    )
    p.add_argument(
        "--pull-weight",
        type=float,
        default=1.0,
        help="fitting weight of the feedback teacher's pull labels (their lead is a few cm on top of the EE)",
    )
    p.add_argument(
        "--teacher-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="override fields of the feedback teacher's TeacherConfig, e.g. back_up_x_m=0.45",
    )
    p.add_argument(
        "--tracker-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="override fields of the idealised tracker's IdealConfig in ideal rounds, "
        "e.g. trot_sway_vel_mps=0.04,0.09 (default: none)",
    )
    p.add_argument(
        "--reject-worse-fits",
        action="store_true",
        help="undo a round's fit that ends with a higher loss on the pool than the actor it started from",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="go on with the run stopped in --out-dir (same settings, made with --save-data) after its last round",
    )
    p.add_argument(
        "--keep-optimizer",
        action="store_true",
        help="fit every round with one Adam, its moment estimates carried over (default: a fresh Adam per round)",
    )
    p.add_argument(
        "--actor-history-lags",
        type=int,
        nargs="+",
        default=[],
        metavar="K",
        help="the actor also sees the change of its proprioception over the last K steps, for each K "
        "(ModelConfig.actor_history_lags; default: none, the paper's input)",
    )
    p.add_argument(
        "--actor-history-groups",
        nargs="+",
        default=None,
        choices=list(PROPRIO_GROUPS),
        help="the proprioception groups the history taps cover (default: all)",
    )
    p.add_argument("--max-fit-steps", type=int, default=None, help="cap on gradient steps per round's fit")
    p.add_argument("--cosine", action="store_true", help="anneal each fit's learning rate to zero (cosine)")
    p.add_argument(
        "--max-wall-s",
        type=float,
        default=None,
        help="start a round only if the run would still end within this many seconds (at the last round's length)",
    )
    p.add_argument("--save-data", action="store_true", help="write each round's samples to round_K/data.npz")
    p.add_argument(
        "--fresh-objects",
        type=int,
        default=0,
        help="per round, also run on this many objects drawn afresh from the training ranges",
    )
    p.add_argument("--action-std", type=float, default=None, help="set the actor's action std after fitting")
    p.add_argument(
        "--teacher",
        choices=TEACHERS,
        default="feedback",
        help="feedback: state-feedback teacher (planner.teacher); feedback-regrasp: the same, letting go of a "
        "stalled pull to grasp again; scripted: the phase-clock scripted planner",
    )
    p.add_argument(
        "--oracle-alpha",
        action="store_true",
        help="diagnostic: the student's actor sees the true alpha in place of ArtIEst's alpha_mix "
        "(evaluate it with openheart eval --oracle-alpha)",
    )
    p.add_argument(
        "--oracle-alpha-noise-deg",
        type=float,
        default=0.0,
        help="with --oracle-alpha: turn that alpha by a steady error drawn per episode, half-normal of this "
        "scale [deg] (mean 0.8 x scale), so the student learns to use alpha without trusting it fully",
    )
    p.add_argument(
        "--hinge-anchor",
        action="store_true",
        help="the student's actor sees ArtIEst's alpha carried round the hinge while its grasp holds "
        "(planner.hinge_anchor; evaluate it with openheart eval --hinge-anchor)",
    )
    add_anchor_arguments(p)
    p.add_argument(
        "--alpha-track",
        action="store_true",
        help="the student's actor sees ArtIEst's alpha snapped onto the perceived object's joints and carried "
        "round the hinge (planner.alpha_track), in its samples too; evaluate it with openheart eval --alpha-track",
    )
    a = p.parse_args(argv)
    run(
        a.init,
        a.out_dir,
        [r for text in a.rounds for r in Round.parse_many(text)],
        a.split,
        a.seed,
        a.workers,
        a.epochs,
        a.lr,
        a.action_std,
        a.teacher,
        a.batch,
        a.grasp_weight,
        a.max_fit_steps,
        a.cosine,
        a.max_wall_s,
        a.save_data,
        a.fresh_objects,
        a.pull_weight,
        a.reject_worse_fits,
        tuple(a.teacher_set),
        a.keep_optimizer,
        a.resume,
        tuple(a.actor_history_lags),
        None if a.actor_history_groups is None else tuple(a.actor_history_groups),
        tuple(a.tracker_set),
        a.oracle_alpha,
        a.oracle_alpha_noise_deg,
        a.hinge_anchor,
        a.hinge_anchor_mode,
        a.hinge_anchor_settle_steps,
        a.alpha_track,
    )


if __name__ == "__main__":
    main()
