"""Where does an actor fail? Trace it against the feedback teacher, on the tracker or the legged robot.

``python -m planner.trace CHECKPOINT --objects train_13_drawer_handle train_07_up_handle --episodes 1``

The actor drives; at every step the feedback teacher (:class:`planner.teacher.FeedbackTeacher`)
reads the same state, with the gripper command the actor sent, and says what it would do. Per
episode the trace reports the teacher's mode histogram over the actor's states (``walk``,
``reach``, ``close``, ``pull``, ``release``), the closest and the final EE-to-handle distance
(the median over the last 5 s), how often the actor's gripper is closed and agrees with the
teacher's (overall and per mode), how often both fingers are on the handle, and, over the
``pull`` steps, how often both are, the median gap between the finger pads, how many separate
pulls there were, and the median EE lead the actor commands (its EE target less the measured
EE; the teacher's is ``pull_lead_m``, 6 cm) with its cosine to the true opening direction. A student that
parks in front of the handle shows ``reach`` to the end; one that reaches but does not close,
``close`` with a low agreement; one that closes in front of the bar, ``pull`` with the fingers
off the handle; one hooked beside the handle by one finger, ``pull`` with a finger gap but
seldom both fingers on it; one that does not let go when the teacher does, ``release`` with a
low agreement (``--teacher feedback-regrasp``). Each line names the episode's outcome class
(:func:`classify`); ``--summary`` ends with their counts, overall and by handle type. Per mode it
also gives how often the actor's base command, and the label's, would make the legged robot trot.

``--low-level qp`` traces on the legged robot under the whole-body QP (the actor's base command
held in the QP's range, as ``openheart eval`` holds it), so an episode there is the eval's
episode of the same seed; ``--objects all`` traces every object of the split. As in the eval, the
actor's commands go through :mod:`planner.pull_assist` (``--pull-assist FIELD=VALUE ...`` to
change its settings, ``--no-pull-assist`` for the actor alone, as the traces before "Stage 29"
ran): the leads and gripper commands traced are the ones sent, and each trace counts the steps
the assist changed (``pull_assist_steps``) and the releases it held back (``pull_assist_held``),
per step too with ``--every``.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from controllers.gait import GaitConfig
from openheart.contracts import Command, ObjectPerception, RobotState
from openheart.errors import ConfigError
from openheart.rotations import rot_z, yaw_of_quat
from planner.assist_options import add_pull_assist_arguments, pull_assist_from_args
from planner.imitation import TEACHERS, DaggerPlanner
from planner.observations import action_to_command
from planner.policy import LearnedPlanner
from planner.pull_assist import PullAssist, PullAssistConfig
from planner.teacher import FeedbackTeacher, Privileged
from robots import spec

#: The final distance is the median over this many 50 Hz steps (5 s).
FINAL_STEPS = 250
#: A failed pull with both fingers on the handle on fewer of its steps than this is "hooked".
HOOKED_ON_HANDLE = 0.1
#: The teachers that can shadow an actor (they read the privileged facts a trace reports).
FEEDBACK_TEACHERS = tuple(t for t in TEACHERS if t.startswith("feedback"))
#: Whether a base command makes the legged robot trot (the gait's default start speed).
trots = GaitConfig().trots
#: The outcome classes of :func:`classify`, in order.
OUTCOMES = ("opened", "never_closed", "closed_no_pull", "hooked", "grasped_short")
#: The pull assist's settings a trace runs with unless told otherwise: the eval's.
DEFAULT_ASSIST = PullAssistConfig()


@dataclass
class Trace:
    """One traced episode."""

    object: str
    seed: int
    success: bool
    open_fraction: float
    modes: dict[str, int]
    min_ee_to_handle_m: float
    final_ee_to_handle_m: float
    closed_fraction: float
    gripper_agreement: float
    on_handle_fraction: float
    agreement_by_mode: dict[str, float]
    pull_on_handle_fraction: float | None
    pull_finger_gap_m: float | None
    pull_segments: int = 0
    pull_lead_m: float | None = None
    pull_alignment: float | None = None
    #: With ``every`` N > 0, every N-th step (:func:`step_row`).
    steps: list[dict[str, Any]] | None = None
    #: Per teacher mode, the fraction of steps whose base command would make the legged robot
    #: trot (:func:`trots`): the actor's, and the teacher's label's.
    trot_by_mode: dict[str, float] | None = None
    label_trot_by_mode: dict[str, float] | None = None
    #: Steps whose command :mod:`planner.pull_assist` changed, and releases it held back (``None``:
    #: traced without the assist).
    pull_assist_steps: int | None = None
    pull_assist_held: int | None = None


class Step(NamedTuple):
    """One traced step."""

    mode: str  # the teacher's
    ee_to_handle_m: float
    close: bool  # the actor's gripper command
    teacher_close: bool
    on_handle: bool  # both fingers
    finger_gap_m: float
    lead_m: float  # the actor's EE target less the measured EE
    lead_alignment: float  # that lead's cosine with the true opening direction
    lead_along_m: float  # the actor's lead along the true opening direction
    label_lead_along_m: float  # the teacher's label's EE target less the measured EE, along it
    trot: bool = False  # the actor's base command would make the legged robot trot
    label_trot: bool = False  # the label's would
    assist: str = ""  # what the pull assist did to the command: "" nothing, "pull", "hold"
    handle_moved_m: float = 0.0  # the handle centre's distance from where it was at the episode's start


class TracingPlanner(DaggerPlanner):
    """The DAgger wrapper with the student always driving (beta 0), recording per step the
    teacher's mode, the EE-to-handle distance, both gripper commands and the finger contact."""

    def __init__(self, student: LearnedPlanner, teacher: str = "feedback", teacher_set: tuple[str, ...] = ()) -> None:
        super().__init__(student, beta=0.0, teacher=teacher, teacher_set=teacher_set)
        self.rows: list[Step] = []
        self._priv: Privileged | None = None
        self._handle_start: np.ndarray | None = None

    def reset(self, state: RobotState, perception: ObjectPerception, seed: int) -> None:
        super().reset(state, perception, seed)
        self.rows, self._priv, self._handle_start = [], None, None

    def see_privileged(self, priv: Privileged) -> None:
        super().see_privileged(priv)
        self._priv = priv
        if self._handle_start is None:
            self._handle_start = np.array(priv.handle_centre, dtype=float)

    def act(self, state: RobotState, perception: ObjectPerception) -> Command:
        assist = self.student.pull_assist
        before = (assist.active_steps, assist.held_releases) if assist is not None else (0, 0)
        cmd = super().act(state, perception)
        did = ""
        if assist is not None:
            did = "hold" if assist.held_releases > before[1] else "pull" if assist.active_steps > before[0] else ""
        teacher = self.expert
        if self._priv is not None and isinstance(teacher, FeedbackTeacher):
            ee = teacher.ee_world(state)
            d = float(np.linalg.norm(ee - self._priv.handle_centre))
            teacher_close = bool(self.labels[-1][9] > 0)
            gap = spec.finger_gap_m(state.joint_pos)
            r_wh = rot_z(yaw_of_quat(state.base_quat_xyzw))
            base = np.asarray(state.base_pos_world)
            lead = base + r_wh @ np.asarray(cmd.ee_pos_m) - ee
            label_lead = base + r_wh @ np.asarray(action_to_command(self.labels[-1]).ee_pos_m) - ee
            n = float(np.linalg.norm(lead))
            u = self._priv.opening_dir
            cos = float(lead @ u) / n if n > 1e-9 else 0.0
            on = self._priv.on_handle
            along, label_along = float(lead @ u), float(label_lead @ u)
            label_base = action_to_command(self.labels[-1]).base_vel
            start = self._handle_start if self._handle_start is not None else self._priv.handle_centre
            moved = float(np.linalg.norm(np.asarray(self._priv.handle_centre) - start))
            self.rows.append(
                Step(
                    teacher.mode,
                    d,
                    cmd.gripper_close,
                    teacher_close,
                    on,
                    gap,
                    n,
                    cos,
                    along,
                    label_along,
                    trots(cmd.base_vel),
                    trots(label_base),
                    did,
                    moved,
                )
            )
        return cmd


def step_row(k: int, r: Step, dt_s: float) -> dict[str, Any]:
    """One traced step for the ``steps`` list: its time, the teacher's mode, both gripper
    commands (the sent one, after the pull assist), the EE's distance to the handle, the gap
    between the finger pads, whether both fingers touch the handle, the actor's and the label's EE lead along the
    true opening direction, what the pull assist did (``""``, ``"pull"``, ``"hold"``), and how far
    the handle has moved since the episode's start."""
    return {
        "t_s": round(k * dt_s, 2),
        "mode": r.mode,
        "close": bool(r.close),
        "teacher_close": bool(r.teacher_close),
        "ee_to_handle_m": round(r.ee_to_handle_m, 4),
        "finger_gap_m": round(r.finger_gap_m, 4),
        "on_handle": bool(r.on_handle),
        "lead_along_m": round(r.lead_along_m, 4),
        "label_lead_along_m": round(r.label_lead_along_m, 4),
        "assist": r.assist,
        "handle_moved_m": round(r.handle_moved_m, 4),
    }


def trace(
    checkpoint: Path,
    objects: list[str],
    episodes: int,
    split: str = "train",
    seed: int = 0,
    teacher: str = "feedback",
    every: int = 0,
    low_level: str = "ideal",
    pull_assist: PullAssistConfig | None = DEFAULT_ASSIST,
    teacher_set: tuple[str, ...] = (),
    controller_set: tuple[str, ...] = (),
) -> list[Trace]:
    """Trace ``episodes`` episodes of the actor in ``checkpoint`` on each named object (``["all"]``:
    every object of ``split``), shadowed by ``teacher`` (a feedback teacher of
    :data:`planner.imitation.TEACHERS`), on ``low_level`` (``ideal``: the tracker; ``qp``: the
    legged robot under the whole-body QP, the actor's base command held in the QP's range as
    ``openheart eval`` holds it); with ``every`` N > 0, each trace also lists every N-th step
    (:func:`step_row`). The actor's commands go through :mod:`planner.pull_assist` with settings
    ``pull_assist`` (the eval's default; ``None``: the actor alone). ``teacher_set``: ``FIELD=VALUE``
    overrides of the shadowing teacher's :class:`planner.teacher.TeacherConfig` (the ones the
    actor's DAgger ran with). ``controller_set``: ``FIELD=VALUE`` overrides of the whole-body QP's
    :class:`controllers.wbc.WbcConfig` (``low_level="qp"`` only), as ``openheart eval
    --controller-set`` takes them."""
    if every < 0:
        raise ConfigError(f"--every {every}: a step count >= 0")
    from openheart.evaluation import controller_config, episode_seed, run_episode
    from planner.articulated import list_objects

    if low_level not in ("ideal", "qp"):
        raise ConfigError(f"--low-level {low_level!r}: ideal or qp")
    if controller_set:
        if low_level != "qp":
            raise ConfigError("--controller-set applies to --low-level qp only")
        controller_config(tuple(controller_set))  # refused before any episode
    catalogue = {o.name: (i, o) for i, o in enumerate(list_objects(split))}
    if list(objects) == ["all"]:
        objects = list(catalogue)
    missing = [n for n in objects if n not in catalogue]
    if missing:
        raise ConfigError(f"not in the {split} split: {', '.join(missing)}")
    if teacher not in FEEDBACK_TEACHERS:
        raise ConfigError(f"trace needs a feedback teacher, got {teacher!r}")
    from planner.policy import QP_BASE_VEL_LIMIT

    limit = QP_BASE_VEL_LIMIT if low_level == "qp" else None
    student = LearnedPlanner.from_checkpoint(checkpoint, base_vel_limit=limit)
    if pull_assist is not None:
        student.pull_assist = PullAssist(pull_assist)
    planner = TracingPlanner(student, teacher, tuple(teacher_set))
    out: list[Trace] = []
    for name in objects:
        i, obj = catalogue[name]
        for e in range(episodes):
            s = episode_seed(seed, i, e)
            res = run_episode(obj, planner, low_level, s, controller_set=tuple(controller_set))
            rows = planner.rows
            dist = np.array([r.ee_to_handle_m for r in rows])
            by_mode: dict[str, list[bool]] = {}
            trot: dict[str, list[tuple[bool, bool]]] = {}
            for r in rows:
                by_mode.setdefault(r.mode, []).append(r.close == r.teacher_close)
                trot.setdefault(r.mode, []).append((r.trot, r.label_trot))
            pulls = [r for r in rows if r.mode == "pull"]
            out.append(
                Trace(
                    name,
                    s,
                    bool(res.success),
                    round(float(res.open_fraction), 3),
                    dict(Counter(r.mode for r in rows)),
                    round(float(dist.min()), 4),
                    round(float(np.median(dist[-FINAL_STEPS:])), 4),
                    round(float(np.mean([r.close for r in rows])), 3),
                    round(float(np.mean([r.close == r.teacher_close for r in rows])), 3),
                    round(float(np.mean([r.on_handle for r in rows])), 3),
                    {m: round(float(np.mean(v)), 3) for m, v in by_mode.items()},
                    round(float(np.mean([r.on_handle for r in pulls])), 3) if pulls else None,
                    round(float(np.median([r.finger_gap_m for r in pulls])), 4) if pulls else None,
                    sum(1 for k, r in enumerate(rows) if r.mode == "pull" and (k == 0 or rows[k - 1].mode != "pull")),
                    round(float(np.median([r.lead_m for r in pulls])), 4) if pulls else None,
                    round(float(np.median([r.lead_alignment for r in pulls])), 3) if pulls else None,
                    [step_row(k, rows[k], planner.control_dt_s) for k in range(0, len(rows), every)] if every else None,
                    {m: round(float(np.mean([a for a, _ in v])), 3) for m, v in trot.items()},
                    {m: round(float(np.mean([b for _, b in v])), 3) for m, v in trot.items()},
                    student.pull_assist.active_steps if student.pull_assist is not None else None,
                    student.pull_assist.held_releases if student.pull_assist is not None else None,
                )
            )
    return out


def classify(t: Trace) -> str:
    """The episode's outcome, one of :data:`OUTCOMES`: ``opened`` (a success); ``never_closed``
    (the teacher never saw a closed gripper at the handle); ``closed_no_pull`` (closed, never
    holding); ``hooked`` (pulled, with both fingers on the handle on fewer than
    :data:`HOOKED_ON_HANDLE` of the pull steps: one finger beside the grip); ``grasped_short``
    (pulled with a grasp, and the part stopped short of the success line)."""
    if t.success:
        return "opened"
    if not t.modes.get("pull"):
        return "closed_no_pull" if t.modes.get("close") else "never_closed"
    if t.pull_on_handle_fraction is not None and t.pull_on_handle_fraction < HOOKED_ON_HANDLE:
        return "hooked"
    return "grasped_short"


def summarise(traces: list[Trace]) -> dict[str, Any]:
    """Episodes per outcome class, overall and by handle type (the last token of a catalogue
    object's name, e.g. ``knob``)."""
    total = {k: 0 for k in OUTCOMES}
    by_handle: dict[str, dict[str, int]] = {}
    for t in traces:
        k = classify(t)
        total[k] += 1
        counts = by_handle.setdefault(t.object.rsplit("_", 1)[-1], {c: 0 for c in OUTCOMES})
        counts[k] += 1
    return {"episodes": len(traces), "outcomes": total, "by_handle": by_handle}


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("checkpoint", type=Path)
    p.add_argument(
        "--objects", nargs="+", required=True, help="object names, e.g. train_13_drawer_handle; all: the whole split"
    )
    p.add_argument(
        "--low-level",
        choices=("ideal", "qp"),
        default="ideal",
        help="ideal: the idealised tracker; qp: the legged robot under the whole-body QP (slower)",
    )
    p.add_argument("--episodes", type=int, default=1)
    p.add_argument("--split", default="train")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--teacher",
        choices=FEEDBACK_TEACHERS,
        default="feedback",
        help="the teacher that shadows the actor (the one its DAgger ran with)",
    )
    p.add_argument("--summary", action="store_true", help="end with a line of episodes per outcome class")
    p.add_argument(
        "--every",
        type=int,
        default=0,
        metavar="N",
        help="also list every N-th step: mode, gripper commands, the actor's and the label's EE lead along the opening",
    )
    p.add_argument(
        "--teacher-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="overrides of the shadowing teacher's TeacherConfig (those its DAgger ran with)",
    )
    p.add_argument(
        "--controller-set",
        nargs="+",
        default=[],
        metavar="FIELD=VALUE",
        help="--low-level qp only: overrides of the whole-body QP's WbcConfig, as openheart eval takes them",
    )
    add_pull_assist_arguments(p)
    a = p.parse_args(argv)
    assist = pull_assist_from_args(a)
    traces = trace(
        a.checkpoint,
        a.objects,
        a.episodes,
        a.split,
        a.seed,
        a.teacher,
        a.every,
        a.low_level,
        assist,
        a.teacher_set,
        tuple(a.controller_set),
    )
    for t in traces:
        print(json.dumps({**asdict(t), "outcome": classify(t)}))
    if a.summary:
        print(json.dumps({"summary": summarise(traces)}))


if __name__ == "__main__":
    main()
