"""The ArtIEst geometry probe runs on the committed checkpoint and reports sane errors."""

from __future__ import annotations

import numpy as np
import pytest

from planner.geometry_bank import bank_geometry
from planner.policy import DEFAULT_CHECKPOINT
from planner.probe_artiest import probe


def test_bank_geometry_cycles_types_and_has_alpha() -> None:
    geo = bank_geometry(5)
    assert len(geo) == 5
    for handle, panel, alpha in geo:
        assert handle.shape == (8, 3) and panel.shape == (8, 3)
        assert np.linalg.norm(alpha) > 0.05
    assert np.allclose(geo[4][2], [0.0, 0.0, -1.0])  # the 5th type is the drawer


def test_probe_reports_errors_in_range() -> None:
    out = probe(DEFAULT_CHECKPOINT, bank=2, steps=20, seed=0, per_train=1, per_test=1)
    for group in ("checkpoint_ext_err_rad", "probe_ext_err_rad"):
        for split in ("train", "test"):
            assert 0.0 <= out[group][split] <= np.pi
    assert out["samples"] == {"train": 45, "test": 30, "fit": 45 + 8}


def test_probe_in_the_panel_frame_reports_each_test_object() -> None:
    out = probe(DEFAULT_CHECKPOINT, bank=0, steps=5, seed=0, per_train=1, per_test=1, frame="panel")
    assert out["artiest_frame"] == "panel"
    per = out["probe_ext_err_rad_per_test_object"]
    assert len(per) == 30 and all(0.0 <= e <= np.pi for e in per.values())
    assert np.mean(list(per.values())) == pytest.approx(out["probe_ext_err_rad"]["test"], abs=1e-3)
