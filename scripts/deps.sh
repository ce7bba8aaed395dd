#!/usr/bin/env bash
# Installs the Debian packages gantry-loads builds and tests with, and any named as arguments
# (scripts/fuzz.sh adds clang and its libFuzzer runtime), when any is missing. The Python module
# (python/, -DGANTRY_PYTHON=ON) builds with pybind11 for Debian's python3 and tests with pytest.
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libtomlplusplus-dev libfmt-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libmujoco-dev libqhull-dev libbenchmark-dev libcsv-dev pkg-config libcairo2-dev
          fonts-dejavu-core libplplot-dev libtinyxml2-dev liburdfdom-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-jsonschema "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
