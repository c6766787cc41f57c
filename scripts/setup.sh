#!/usr/bin/env bash
# Installs the Debian packages featherfold needs (only those missing), then configures and builds.
# Usage: scripts/setup.sh [build-dir] [extra cmake args...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
shift || true

packages=(build-essential cmake ninja-build libeigen3-dev libyaml-cpp-dev libfmt-dev nlohmann-json3-dev libcli11-dev
          libsundials-dev libgtest-dev libgmock-dev libbenchmark-dev
          liblapacke-dev libopenblas-dev
          libopenmpi-dev openmpi-bin  # mpirun -n N featherfold study (FEATHERFOLD_MPI)
          pybind11-dev python3-dev python3-numpy python3-pytest)  # the Python package (python/) and its tests
# Extra Debian packages a caller needs (scripts/test.sh: chromium, to render the HTML report in tests).
read -r -a extra <<< "${FEATHERFOLD_EXTRA_PACKAGES:-}"
packages+=("${extra[@]}")
missing=()
# npm (with Node.js) installs the report's plotting libraries; Debian's, unless an npm is already there.
command -v npm >/dev/null 2>&1 || missing+=(npm)
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing missing Debian packages: ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The HTML report's plotting libraries (Vega, Vega-Lite, vega-embed), pinned by web/package-lock.json.
if [ ! -f "$here/web/node_modules/.package-lock.json" ] ||
   [ "$here/web/package-lock.json" -nt "$here/web/node_modules/.package-lock.json" ]; then
  echo "setup: installing the report's plotting libraries (npm ci in web/)" >&2
  (cd "$here/web" && npm ci --no-audit --no-fund --loglevel=error)
fi

# Ninja for a new build folder: it starts a target's objects while the library they link still compiles (make
# waits for the link), so both cores stay busy; a folder configured before keeps its generator.
generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# FEATHERFOLD_BUILD_TARGETS: only these targets (scripts/test.sh's sanitizer pass); default: all.
read -r -a targets <<< "${FEATHERFOLD_BUILD_TARGETS:-}"
cmake --build "$build" -j"$(nproc)" ${targets[@]:+--target "${targets[@]}"}
