#!/usr/bin/env bash
# Create .venv, install the project, and run the main demo (writes out/demo.*).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
. .venv/bin/activate
pip install -q --upgrade pip
pip install -q torch==2.13.0
pip install -q -e .
export MUJOCO_GL=egl
openheart demo --out out "$@"
