#!/usr/bin/env bash
# Create/refresh .venv, install the project with dev tools, lint, type-check, test.
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -m venv .venv
. .venv/bin/activate
pip install -q --upgrade pip
pip install -q torch==2.13.0   # CPU build first, so the range in pyproject admits it
pip install -q -e '.[dev]'
export MUJOCO_GL=egl
ruff check .
ruff format --check .
mypy
python -m pytest -m "not slow" -q --timeout=900 "$@"
