#!/usr/bin/env bash
# Side-by-side timing of the C++ k-method sweep and its NumPy/SciPy peer in one run (ratios printed).
# Installs python3-numpy and python3-scipy (Debian) when missing, builds the C++ driver in build-dir, runs both.
# Usage: bench/peer/compare_kmethod.sh [build-dir] [--jobs J] [--repeat R]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$here/build"}
shift || true
missing=()
for p in python3-numpy python3-scipy; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake --build "$build" --target featherfold_kmethod_sweep -j"$(nproc)" >/dev/null
# the Debian interpreter, whose NumPy and SciPy the lines above install (not another python3 on PATH)
/usr/bin/python3 "$here/bench/peer/compare_kmethod.py" "$build" "$@"
