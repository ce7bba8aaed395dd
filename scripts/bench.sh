#!/usr/bin/env bash
# Builds the bench preset (Release, benchmarks on, tests off) and runs the benchmarks; extra
# arguments go to Google Benchmark (e.g. --benchmark_repetitions=5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset bench >/dev/null
cmake --build --preset bench
build/bench/bench/gantry_bench "$@"
