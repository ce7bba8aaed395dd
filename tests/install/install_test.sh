#!/usr/bin/env bash
# Installs the build tree into a fresh prefix and builds a consumer project against it with
# find_package(gantry CONFIG REQUIRED), with the build's own compiler and flags (a sanitized
# library needs a sanitized link). Usage: install_test.sh BUILD_DIR WORK_DIR CXX "CXX_FLAGS" BUILD_TYPE
set -euo pipefail
build=$1 work=$2 cxx=$3 flags=$4 type=$5
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
cmake -S "$here/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_BUILD_TYPE="$type" >"$work/configure.log"
cmake --build "$work/build" -j2 >"$work/build.log"
"$work/build/app"
