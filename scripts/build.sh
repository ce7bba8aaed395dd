#!/usr/bin/env bash
# Installs what is missing, then configures and builds the release preset (the library, the
# gantry command and, unless GANTRY_BUILD_TESTS=OFF is passed through CMAKE_ARGS, the tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset release ${CMAKE_ARGS:-} >/dev/null
cmake --build --preset release
