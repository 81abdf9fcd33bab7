"""openheart.provenance: what a result records about where it was measured."""

from __future__ import annotations

import sys

import pytest

from openheart.provenance import NUMERIC_PACKAGES, SIMD_FLAGS, machine, versions


def test_versions_name_every_numeric_package() -> None:
    v = versions()
    assert list(v) == list(NUMERIC_PACKAGES)
    assert all(v.values())  # every one is installed (pyproject.toml requires them)
    assert versions(("no-such-distribution",)) == {"no-such-distribution": None}


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/cpuinfo")
def test_the_machine_record_names_the_cpus_vector_extensions() -> None:
    m = machine()
    assert isinstance(m["simd"], list) and set(m["simd"]) <= set(SIMD_FLAGS)
    assert [f for f in SIMD_FLAGS if f in m["simd"]] == m["simd"]  # in the order of SIMD_FLAGS
    assert m["cpus"] and m["python"] == ".".join(map(str, sys.version_info[:3]))
