#!/usr/bin/env bash
# Create .venv with the project and its pipeline and test tools. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")"
python3 -m venv .venv
# The CPU build of torch first: a bare "torch" requirement would pull a multi-GB CUDA build.
.venv/bin/pip install --quiet --disable-pip-version-check "torch==2.13.0"
.venv/bin/pip install --quiet --disable-pip-version-check -e ".[dev]"
