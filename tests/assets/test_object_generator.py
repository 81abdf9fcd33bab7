"""The procedural generator: deterministic, within reach and force limits, and the test split extrapolates."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from assets.build import static_opening_force_n
from assets.generate import OBJECTS_DIR, generate, plan
from assets.sampling import (
    BAR_LENGTH,
    HANDLE_Z_TEST,
    MAX_HOLD_FORCE_N,
    U_LENGTH,
    sample_object,
)
from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES


def _params(item):  # type: ignore[no-untyped-def]
    return sample_object(
        item.name, item.split, item.seed, item.joint_type, item.opening_direction, item.handle_type, item.ood
    )


def test_generation_is_deterministic_and_matches_the_stored_set(tmp_path: Path) -> None:
    generate(tmp_path)
    stored = sorted(p.relative_to(OBJECTS_DIR) for p in OBJECTS_DIR.rglob("*") if p.is_file())
    fresh = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    assert stored == fresh
    for rel in fresh:
        assert (tmp_path / rel).read_bytes() == (OBJECTS_DIR / rel).read_bytes(), (
            f"{rel} differs; run `openheart objects generate`"
        )


def test_plan_covers_every_combination_in_both_splits() -> None:
    items = plan()
    for split in ("train", "test"):
        combos = {(i.joint_type, i.opening_direction, i.handle_type) for i in items if i.split == split}
        assert len(combos) == len(ARTICULATION_TYPES) * len(HANDLE_TYPES)


def test_reach_and_force_limits() -> None:
    for item in plan():
        p = _params(item)
        assert HANDLE_Z_TEST[0] <= p.handle.z_m <= HANDLE_Z_TEST[1]
        assert static_opening_force_n(p) <= MAX_HOLD_FORCE_N + 1e-9
        h = p.handle
        if h.type in ("bar", "handle"):
            # Room behind the grip for the finger hooks (their back face is 29 mm behind the pinch point).
            assert h.standoff_m - h.depth_m / 2.0 >= 0.025
            assert 0.012 <= h.thickness_m <= 0.025
        else:
            stem = h.standoff_m - h.depth_m / 2.0
            assert stem >= 0.025 and h.post_radius_m <= h.thickness_m / 2.0 - 0.007


def test_test_split_reaches_outside_the_training_ranges() -> None:
    train = [_params(i) for i in plan() if i.split == "train"]
    test = [_params(i) for i in plan() if i.split == "test"]

    def span(objs, key):  # type: ignore[no-untyped-def]
        v = np.array([key(p) for p in objs])
        return v.min(), v.max()

    outside = 0
    for key in (lambda p: p.width_m, lambda p: p.height_m, lambda p: p.depth_m, lambda p: p.handle.standoff_m):
        lo, hi = span(train, key)
        outside += sum(not (lo <= key(p) <= hi) for p in test)
    bars = [p.handle.length_m for p in test if p.handle.type == "bar"]
    handles = [p.handle.length_m for p in test if p.handle.type == "handle"]
    assert outside >= 10
    assert any(not (BAR_LENGTH[0] <= v <= BAR_LENGTH[1]) for v in bars)
    assert any(not (U_LENGTH[0] <= v <= U_LENGTH[1]) for v in handles)
    # Placements the training set never shows: off-centre flap/drawer handles, horizontal grips on side doors.
    assert any(p.joint_type == "prismatic" and abs(p.handle.y_m) > 0.02 for p in test)
    assert all(abs(p.handle.y_m) < 1e-9 for p in train if p.opening_direction in ("up", "down", "out"))
