"""OpenHEART: shared contracts, the MuJoCo world, services and the command line."""

import os

# MuJoCo picks its GL backend at import: render headless unless the user chose one.
os.environ.setdefault("MUJOCO_GL", "egl")
