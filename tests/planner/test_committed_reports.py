"""Every JSON file committed under planner/checkpoints is standard JSON: the eval and probe
reports, checkpoint provenance and experiment records read with any strict JSON reader (``jq``,
JavaScript, Rust's serde), not only with Python's, which also takes bare ``Infinity`` / ``NaN``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2] / "planner" / "checkpoints"


def _refuse(constant: str) -> float:
    raise ValueError(f"non-standard JSON constant {constant}")


def test_every_committed_report_is_standard_json() -> None:
    files = sorted(ROOT.rglob("*.json"))
    assert len(files) > 100  # the experiment records are there
    bad = []
    for f in files:
        try:
            json.loads(f.read_text(), parse_constant=_refuse)
        except ValueError as e:
            bad.append(f"{f.relative_to(ROOT)}: {e}")
    assert not bad, "\n".join(bad)


def test_the_strict_reader_refuses_what_python_alone_accepts() -> None:
    assert json.loads('{"a": Infinity}')["a"] == float("inf")
    with pytest.raises(ValueError, match="Infinity"):
        json.loads('{"a": Infinity}', parse_constant=_refuse)
