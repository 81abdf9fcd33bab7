"""Every stored object compiles, validates, starts closed, and opens under a pull at its handle."""

from __future__ import annotations

import pytest

from openheart.objects import list_objects, load_object
from openheart.objects_model import MAX_PENETRATION_M, PULL_FORCE_N, check_object, scripted_pull

NAMES = [o.name for o in list_objects()]


@pytest.mark.parametrize("name", NAMES)
def test_object_opens_under_a_pull_at_the_handle(name: str) -> None:
    report = check_object(name)  # compiles alone and in the world, and passes the validator
    assert report.max_penetration_m <= MAX_PENETRATION_M
    result = scripted_pull(load_object(name), force_n=PULL_FORCE_N, duration_s=3.0)
    assert result.xi_settled < 0.01, "the part must stay closed when nobody touches it"
    assert result.xi_max >= 1.0 / 3.0
    assert result.max_penetration_m <= MAX_PENETRATION_M


def test_a_weak_pull_does_not_open_a_heavy_flap() -> None:
    """The latch/spring/gravity model is real: 1 N barely moves an up-opening door."""
    result = scripted_pull(load_object("train_06_up_bar"), force_n=1.0, duration_s=2.0)
    assert result.xi_max < 0.1
