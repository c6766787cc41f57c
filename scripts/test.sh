#!/usr/bin/env bash
# Sets up, builds with warnings as errors, runs the whole test suite (unit, verification and validation tests,
# every example in full against its stored answers), then builds again under AddressSanitizer +
# UndefinedBehaviorSanitizer (-O1, no debug information, no benchmarks, no Python package) and runs the unit
# tests and a short run of each example there (CTest labels `unit` and `example_quick`; skip that pass with
# FEATHERFOLD_SKIP_SANITIZERS=1). Prints the time of each phase on stderr.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
# Chromium renders the HTML report in tests (only here: the run-example command does not need it).
export FEATHERFOLD_EXTRA_PACKAGES="chromium fonts-dejavu-core"
phase() { echo "test.sh: $1 done at $((SECONDS / 60)) min $((SECONDS % 60)) s" >&2; }
"$here/scripts/setup.sh" "$here/build" -DFEATHERFOLD_WERROR=ON -DBUILD_TESTING=ON -DFEATHERFOLD_BUILD_BENCHMARKS=ON
phase "set-up and build"
ctest --test-dir "$here/build" --output-on-failure -j"$jobs" -LE example_quick
phase "tests"
if [ "${FEATHERFOLD_SKIP_SANITIZERS:-0}" != "1" ]; then
  # -O1 (the sanitizers' recommended level): about half the compile time of -O3 on this code (Eigen
  # templates), which is most of this pass's time on 2 cores. -Wmaybe-uninitialized is off in this pass only:
  # at -O1 GCC 12's weaker flow analysis reports it inside Eigen's headers; the -O3 pass above keeps it.
  "$here/scripts/setup.sh" "$here/build-asan" -DFEATHERFOLD_WERROR=ON -DFEATHERFOLD_SANITIZE=ON \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG -Wno-maybe-uninitialized" -DFEATHERFOLD_BUILD_BENCHMARKS=OFF -DFEATHERFOLD_PYTHON=OFF -DBUILD_TESTING=ON
  phase "sanitizer build"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$here/build-asan" --output-on-failure -j"$jobs" -L 'unit|example_quick'
  phase "sanitizer tests"
fi
