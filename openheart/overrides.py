"""``FIELD=VALUE`` overrides of a frozen settings dataclass, from the command line.

``--teacher-set back_up_x_m=0.45`` or ``--tracker-set trot_sway_vel_mps=0.02,0.05``: a
``bool`` takes ``true``/``false``, an ``int`` or ``float`` a number, a tuple of floats as many
comma-separated numbers as it has. Anything else (an unknown field, a value of the wrong type or
length, a field of another type) is a :class:`~openheart.errors.ConfigError` naming the item.
"""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

from openheart.errors import ConfigError

T = TypeVar("T")


def _parse(kind: str, text: str, current: Any) -> Any:
    if kind == "bool":
        if text not in ("true", "false"):
            raise ValueError(text)
        return text == "true"
    if kind == "float":
        return float(text)
    if kind == "int":
        return int(text)
    if kind.startswith("tuple[float") and isinstance(current, tuple):
        parts = text.split(",")
        if len(parts) != len(current):
            raise ValueError(f"{len(current)} comma-separated numbers")
        return tuple(float(t) for t in parts)
    raise TypeError(kind)


def apply_overrides(cfg: T, items: list[str] | tuple[str, ...], what: str) -> T:
    """``cfg`` (a dataclass) with the ``FIELD=VALUE`` items applied; ``what`` names the settings
    in errors (``"teacher"``, ``"tracker"``)."""
    if not dataclasses.is_dataclass(cfg) or isinstance(cfg, type):
        raise TypeError(f"{cfg!r} is not a dataclass instance")
    kinds = {f.name: str(f.type) for f in dataclasses.fields(cfg)}
    out: dict[str, object] = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or name not in kinds:
            raise ConfigError(f"{what} setting {item!r}: expected FIELD=VALUE with FIELD one of {', '.join(kinds)}")
        kind = kinds[name]
        try:
            out[name] = _parse(kind, text, getattr(cfg, name))
        except TypeError as e:
            raise ConfigError(f"{what} setting {item!r}: {name} ({kind}) cannot be set from the command line") from e
        except ValueError as e:
            hint = f" ({e})" if "comma-separated" in str(e) else ""
            raise ConfigError(f"{what} setting {item!r}: {name} takes a {kind}{hint}") from e
    try:
        return dataclasses.replace(cfg, **out)  # type: ignore[type-var]
    except ConfigError as e:
        raise ConfigError(f"{what} settings {list(items)}: {e}") from e
