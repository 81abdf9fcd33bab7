"""What an episode reports, whichever runner ran it."""

from __future__ import annotations

from collections import deque
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

#: An object counts as opened at this fraction of its range (the paper's success criterion).
SUCCESS_FRACTION = 0.33

#: ``aborted`` of an episode ended by SIGINT/SIGTERM (``openheart run`` exits 130 on it, as on Ctrl-C).
ABORTED_BY_SIGNAL = "stopped by a signal"


class Timings:
    """Durations of one repeated operation [s] (the last ``keep``); percentiles in microseconds."""

    def __init__(self, keep: int = 200_000) -> None:
        self._s: deque[float] = deque(maxlen=keep)

    def add(self, seconds: float) -> None:
        self._s.append(seconds)

    def __len__(self) -> int:
        return len(self._s)

    def clear(self) -> None:
        self._s.clear()

    def percentile_us(self, q: float) -> float | None:
        return float(np.percentile(self._s, q) * 1e6) if self._s else None

    def count_over(self, limit_s: float) -> int:
        return int(np.count_nonzero(np.asarray(self._s) > limit_s)) if self._s else 0

    def to_dict(self, limit_s: float | None = None) -> dict[str, Any]:
        out: dict[str, Any] = {
            "n": len(self._s),
            "p50_us": self.percentile_us(50),
            "p99_us": self.percentile_us(99),
            "max_us": float(max(self._s) * 1e6) if self._s else None,
        }
        if limit_s is not None:
            out["over_limit"] = self.count_over(limit_s)
        return out


@dataclass(frozen=True)
class EpisodeSummary:
    """One episode, as the in-process runner and the simulator service report it.

    Attributes:
        object: object name (None: robot only).
        seed: episode seed.
        clock: ``inprocess``, ``lockstep`` or ``realtime``.
        sim_s: simulated time [s]; wall_s: wall time of the stepping loop [s];
        rtf: real-time factor (sim_s / wall_s).
        physics_steps, planner_steps: how many of each ran.
        fell: the trunk dropped below the fall height (the episode stops there).
        base_height_min_m, base_height_final_m: trunk height [m].
        open_fraction_max, open_fraction_final: the object's opening over its range (None: no object).
        success: ``open_fraction_max >= SUCCESS_FRACTION`` (None: no object).
        missed_deadlines: real time: control periods whose joint command came too late.
        stale_messages: messages for an earlier step, dropped.
        rejected_messages: malformed messages the simulator received.
        aborted: why the episode stopped early (None: it ran to the end or fell).
        final_digest: SHA-256 of the final physics state (qpos, qvel, act, time): equal digests
            mean bit-identical runs.
        extra: runner-specific details (controller timings, peers, ...).
    """

    object: str | None
    seed: int
    clock: str
    sim_s: float
    wall_s: float
    rtf: float
    physics_steps: int
    planner_steps: int
    fell: bool
    base_height_min_m: float
    base_height_final_m: float
    open_fraction_max: float | None
    open_fraction_final: float | None
    success: bool | None
    missed_deadlines: int = 0
    stale_messages: int = 0
    rejected_messages: int = 0
    aborted: str | None = None
    final_digest: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> EpisodeSummary:
        names = {f for f in cls.__dataclass_fields__}
        return cls(**{k: v for k, v in d.items() if k in names})
