"""``FIELD=VALUE`` overrides of a settings dataclass, as ``--teacher-set`` and ``--tracker-set`` take them."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from openheart.errors import ConfigError
from openheart.overrides import apply_overrides


@dataclass(frozen=True)
class _Cfg:
    gain: float = 1.0
    steps: int = 3
    on: bool = False
    band: tuple[float, float] = (0.0, 1.0)
    name: str = "a"

    def __post_init__(self) -> None:
        if self.band[0] > self.band[1]:
            raise ConfigError(f"band must be increasing, got {self.band}")


def test_sets_each_kind_and_leaves_the_rest() -> None:
    cfg = apply_overrides(_Cfg(), ["gain=2.5", "steps=7", "on=true", "band=0.2,0.4"], "demo")
    assert cfg == _Cfg(gain=2.5, steps=7, on=True, band=(0.2, 0.4))
    assert apply_overrides(_Cfg(), [], "demo") == _Cfg()


@pytest.mark.parametrize(
    ("item", "says"),
    [
        ("gian=2", "FIELD one of gain, steps, on, band, name"),
        ("gain", "expected FIELD=VALUE"),
        ("gain=fast", "gain takes a float"),
        ("steps=1.5", "steps takes a int"),
        ("on=1", "on takes a bool"),
        ("band=0.3", "2 comma-separated numbers"),
        ("band=0.1,0.2,0.3", "2 comma-separated numbers"),
        ("name=b", "cannot be set from the command line"),
        ("band=0.9,0.1", "band must be increasing"),
    ],
)
def test_refuses_a_bad_item_naming_it(item: str, says: str) -> None:
    with pytest.raises(ConfigError, match="demo setting") as e:
        apply_overrides(_Cfg(), [item], "demo")
    assert says in str(e.value)
