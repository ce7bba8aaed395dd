#!/usr/bin/env bash
# Builds everything and runs every test (unit, MuJoCo cross-check, command line, examples).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j2
