#!/usr/bin/env bash
# Builds everything and the web page, and runs every test (unit, property, MuJoCo cross-check,
# command line, examples, the Python module's pytest suite, the page in Node and Chromium), then
# the same suite under AddressSanitizer and UndefinedBehaviorSanitizer (without the Python module
# and the page), then the fuzzer for 60 seconds (docs/reliability.md). Fails on the first failure of any.
set -euo pipefail
cd "$(dirname "$0")/.."
# the report tests render in headless Chromium (Debian chromium)
bash scripts/deps.sh chromium
# the release build holds the Python module too (python/, docs/python.md)
CMAKE_ARGS="-DGANTRY_PYTHON=ON ${CMAKE_ARGS:-}" bash scripts/build.sh
# the page (build/web, docs/web.md), which the web_ tests drive
bash scripts/build-web.sh
ctest --preset release -j2
# the sanitizer build (clang) holds the whole suite and the fuzz target; fuzz.sh installs clang
bash scripts/fuzz.sh 60
cmake --build --preset sanitize
ctest --preset sanitize -j2
