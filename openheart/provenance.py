"""What a result was measured on: library versions and the machine.

The legged-robot episodes are chaotic (contacts, a QP per step): the same seed gives the same
episode on one install, but a different CPU or library build changes the rounding and, after a
few seconds, the outcome of single episodes. Results therefore record where they were measured;
aggregate figures compare across machines, per-episode records only within one.
"""

from __future__ import annotations

import os
import platform
from importlib import metadata

#: CPU vector extensions that change which code paths numerical libraries take (and so their
#: rounding); a CPU model string such as "AMD EPYC" does not tell them apart.
SIMD_FLAGS = ("sse4_2", "avx", "avx2", "fma", "avx512f", "avx512_bf16", "amx_tile")

#: Distributions whose build decides the numbers of a simulated episode.
NUMERIC_PACKAGES = ("mujoco", "pin", "placo", "proxsuite", "torch", "numpy", "scipy")


def versions(packages: tuple[str, ...] = NUMERIC_PACKAGES) -> dict[str, str | None]:
    """Installed version of each distribution (None where it is not installed)."""
    out: dict[str, str | None] = {}
    for name in packages:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def machine() -> dict[str, object]:
    """CPU model, its vector extensions (:data:`SIMD_FLAGS`), core count, OS and Python of this machine."""
    return {
        "cpu": _cpu_model() or platform.processor() or platform.machine(),
        "simd": _simd(),
        "cpus": os.cpu_count(),
        "platform": platform.platform(),
        "python": platform.python_version(),
    }


def _cpu_model() -> str | None:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def _simd() -> list[str] | None:
    """The :data:`SIMD_FLAGS` this CPU has (None where /proc/cpuinfo cannot be read)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    have = set(line.split(":", 1)[1].split())
                    return [x for x in SIMD_FLAGS if x in have]
    except OSError:
        pass
    return None
