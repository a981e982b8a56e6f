#!/usr/bin/env bash
# Install what is missing (Debian 12 packages, Python packages), then
# configure and build vbeltcore into build/. Safe to run again: it only
# installs what `dpkg -s` / `pip` report missing, and rebuilds incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(build-essential cmake ninja-build ccache pkg-config libeigen3-dev libsuitesparse-dev
              libsundials-dev libyaml-cpp-dev libgtest-dev libcli11-dev nlohmann-json3-dev)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

PY=$(command -v python3)
if ! "$PY" -c "import numpy, pytest, matplotlib, pybind11, scikit_build_core" >/dev/null 2>&1; then
  echo "setup: installing Python packages (numpy pytest matplotlib pybind11 scikit-build-core)"
  "$PY" -m pip install -q --disable-pip-version-check "numpy" "pytest" "matplotlib" "pybind11>=2.12" "scikit-build-core>=0.10"
fi
PY_EXE=$("$PY" -c 'import sys; print(sys.executable)')
PYBIND11_DIR=$("$PY" -m pybind11 --cmakedir)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DPython_EXECUTABLE="$PY_EXE" -Dpybind11_DIR="$PYBIND11_DIR" >/dev/null
cmake --build build -j2
echo "setup: build complete (build/)"
