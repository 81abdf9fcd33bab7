"""The eval report records the whole-body QP's whole configuration, not only its overrides."""

from __future__ import annotations

import dataclasses
import json

import pytest

from controllers.wbc import WbcConfig
from openheart.errors import ConfigError
from openheart.evaluation import EvalConfig, controller_record, strict_json


def test_a_qp_report_records_the_resolved_controller_config() -> None:
    full = controller_record(EvalConfig(low_level="qp"))
    assert full == dataclasses.asdict(WbcConfig())
    assert full is not None and full["ee_force_push_max_n"] == 0.0 and full["grasp_wrist_yaw"] is True
    old = controller_record(EvalConfig(low_level="qp", controller_set=("ee_force_push_max_n=inf",)))
    assert old is not None and old["ee_force_push_max_n"] == float("inf")
    assert {k for k in full if full[k] != old[k]} == {"ee_force_push_max_n"}
    # The report is standard JSON (no bare Infinity), and the value reads back with float().
    text = json.dumps(strict_json({"controller": old}), allow_nan=False)
    assert "Infinity" not in text
    assert float(json.loads(text)["controller"]["ee_force_push_max_n"]) == float("inf")
    assert controller_record(EvalConfig(low_level="ideal")) is None


def test_a_bad_controller_setting_is_refused() -> None:
    with pytest.raises(ConfigError, match="ee_force_push_max_n"):
        controller_record(EvalConfig(low_level="qp", controller_set=("ee_force_push_max_n=-3",)))


def test_strict_json_writes_non_finite_floats_as_strings_and_keeps_the_rest() -> None:
    report = {"a": [1.5, float("-inf"), (float("nan"), 2)], "b": {"c": float("inf"), "d": "x"}, "e": None, "f": 3}
    out = strict_json(report)
    assert out == {"a": [1.5, "-inf", ["nan", 2]], "b": {"c": "inf", "d": "x"}, "e": None, "f": 3}
    assert json.loads(json.dumps(out, allow_nan=False)) == out
    with pytest.raises(ValueError):
        json.dumps(report, allow_nan=False)
