"""A run-time ablation of a student with history taps: its actor's weights on the taps of some
proprioception groups set to zero (:func:`planner.networks.zero_history_taps`), written as a
new student for ``openheart eval --checkpoint``.

``python -m planner.ablate_taps runs/dagger_s20_lags/round_13/student.pt runs/s20_no_basevel/student.pt
--groups base_lin_vel base_ang_vel``
"""

from __future__ import annotations

import argparse
from pathlib import Path

from openheart.errors import ConfigError
from planner.imitation import save_student
from planner.networks import zero_history_taps
from planner.observations import PROPRIO_GROUPS
from planner.policy import LearnedPlanner


def ablate(src: Path, dst: Path, groups: tuple[str, ...]) -> int:
    """Write ``src`` with the taps of ``groups`` zeroed to ``dst`` (its config beside it); returns
    the number of actor-input columns zeroed."""
    if src.resolve() == dst.resolve():
        raise ConfigError(f"{dst}: would overwrite the student it is made from")
    model = LearnedPlanner.from_checkpoint(src).model
    try:
        cols = zero_history_taps(model, groups)
    except ValueError as e:
        raise ConfigError(f"{src}: {e}") from e
    save_student(model, src.parent / "config.json", dst)
    return len(cols)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("src", type=Path, help="a student with history taps")
    p.add_argument("dst", type=Path)
    p.add_argument("--groups", nargs="+", required=True, choices=list(PROPRIO_GROUPS))
    a = p.parse_args(argv)
    n = ablate(a.src, a.dst, tuple(a.groups))
    print(f"{n} tap columns zeroed: {a.dst}")


if __name__ == "__main__":
    main()
