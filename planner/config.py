"""The training configuration (frozen dataclasses) and its JSON round trip.

The resolved config is written as ``config.json`` beside every checkpoint;
:func:`load_config` rebuilds it, so a checkpoint always knows how it was made.
"""

from __future__ import annotations

import dataclasses
import json
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from controllers.ideal import IdealConfig
from openheart.errors import CheckpointError, ConfigError
from planner.env import EnvConfig
from planner.networks import ModelConfig
from planner.ppo import PPOConfig
from planner.safe import SafeConfig


@dataclass(frozen=True)
class CurriculumConfig:
    """Attributes:
    start_scale_min: start-box scale at the beginning (see :mod:`planner.env`).
    success_gain: scale added per unit of average success rate.
    time_gain: scale added over the whole run (linear in iterations).
    success_window: finished episodes averaged for the success rate (and lambda_t).
    trunk_ramp_fraction: fraction of the run over which the idealised trunk's limits tighten
        from ``controllers.ideal.LOOSE_TRUNK_LIMITS`` to ``env.ideal``'s (0: tight from the
        start), so a policy trained with a strong trunk can be fine-tuned toward the legged one.
    direction_focus: share of episodes whose object is drawn by opening direction in proportion
        to that direction's recent failure rate (the rest uniformly over the objects); 0 is the
        paper's uniform sampling. Counters a policy that masters one hinge side and stops
        trying the others (see :func:`planner.env.direction_probabilities`).
    """

    start_scale_min: float = 0.25
    success_gain: float = 1.0
    time_gain: float = 0.9
    success_window: int = 200
    trunk_ramp_fraction: float = 0.0
    push_scale_start: float = 1.0
    push_ramp_fraction: float = 0.0
    direction_focus: float = 0.0

    def __post_init__(self) -> None:
        if self.push_scale_start < 1.0:
            raise ConfigError(f"push_scale_start must be >= 1, got {self.push_scale_start}")
        if not 0.0 <= self.direction_focus <= 1.0:
            raise ConfigError(f"direction_focus must be in [0, 1], got {self.direction_focus}")


@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run depends on."""

    seed: int = 0
    split: str = "train"
    num_workers: int = 2
    envs_per_worker: int = 24
    num_steps_per_env: int = 24
    max_iterations: int = 3000
    save_interval: int = 25
    max_wall_s: float = 3 * 3600.0
    #: opening directions of the split's objects to train on (empty: all of them)
    directions: tuple[str, ...] = ()
    model: ModelConfig = field(default_factory=ModelConfig)
    ppo: PPOConfig = field(default_factory=PPOConfig)
    env: EnvConfig = field(default_factory=EnvConfig)
    curriculum: CurriculumConfig = field(default_factory=CurriculumConfig)


def to_dict(cfg: TrainConfig) -> dict[str, Any]:
    return dataclasses.asdict(cfg)


def _build(cls: type, d: dict[str, Any]) -> Any:
    kwargs = {}
    hints = {f.name: f for f in dataclasses.fields(cls)}
    nested = {
        "model": ModelConfig,
        "ppo": PPOConfig,
        "env": EnvConfig,
        "curriculum": CurriculumConfig,
        "safe": SafeConfig,
        "ideal": IdealConfig,
    }
    for k, v in d.items():
        if k not in hints:
            raise CheckpointError(f"unknown config key {k!r} for {cls.__name__}")
        if k in nested and isinstance(v, dict):
            v = _build(nested[k], v)
        elif isinstance(v, list):
            v = tuple(v)
        kwargs[k] = v
    return cls(**kwargs)


#: Options whose default changed after runs were saved: a config written before the option
#: existed gets the value the code of its time behaved as, not today's default, so resuming an
#: old run continues the run it was. (section, key) -> value that reproduces the old behaviour.
LEGACY_VALUES: dict[tuple[str, str], Any] = {
    ("ppo", "bounds_loss_coef"): 0.0,
}

_log = logging.getLogger(__name__)


def from_dict(d: dict[str, Any]) -> TrainConfig:
    d = dict(d)
    for (section, key), value in LEGACY_VALUES.items():
        sub = d.get(section)
        if isinstance(sub, dict) and key not in sub:
            d[section] = sub = dict(sub)
            sub[key] = value
            _log.warning("config predates %s.%s: using %r, the behaviour it was saved with", section, key, value)
    return _build(TrainConfig, d)


def save_config(cfg: TrainConfig, path: Path) -> None:
    path.write_text(json.dumps(to_dict(cfg), indent=2, sort_keys=True))


def load_config(path: Path) -> TrainConfig:
    if not path.is_file():
        raise CheckpointError(f"config not found beside the checkpoint: {path}")
    try:
        return from_dict(json.loads(path.read_text()))
    except (json.JSONDecodeError, TypeError) as e:
        raise CheckpointError(f"{path}: malformed config: {e}") from e
