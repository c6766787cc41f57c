#!/usr/bin/env bash
# Sets up, builds with warnings as errors and runs the whole test suite in two builds. The optimized build
# (-O3) runs every example in full against its stored answers, the command-line, study, bad-input, report and
# Python package tests and the optimized-code tests (tests/optimized/: no heap allocation per right-hand side).
# The sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer, -O1, no debug information, no benchmarks,
# no Python package) compiles and runs every GoogleTest case (unit, verification and validation tests) and a
# short run of each example (CTest labels `unit` and `example_quick`); the GoogleTest cases run there only, not
# twice. FEATHERFOLD_SKIP_SANITIZERS=1 skips the sanitizer build and runs the GoogleTest cases in the optimized
# build instead. Prints the time of each phase on stderr.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
# Chromium renders the HTML report in tests (only here: the run-example command does not need it).
export FEATHERFOLD_EXTRA_PACKAGES="chromium fonts-dejavu-core"
phase() { echo "test.sh: $1 done at $((SECONDS / 60)) min $((SECONDS % 60)) s" >&2; }
sanitizers=1
[ "${FEATHERFOLD_SKIP_SANITIZERS:-0}" != "1" ] || sanitizers=0
unit_tests=OFF
[ "$sanitizers" = 1 ] || unit_tests=ON
"$here/scripts/setup.sh" "$here/build" -DFEATHERFOLD_WERROR=ON -DBUILD_TESTING=ON -DFEATHERFOLD_BUILD_BENCHMARKS=ON \
  -DFEATHERFOLD_UNIT_TESTS="$unit_tests"
phase "set-up and build"
asan_log="$here/build-asan.log"
if [ "$sanitizers" = 1 ]; then
  # The sanitizer build runs beside the normal tests, which leave about half of the two cores idle (serial
  # example chains, Chromium, file output). -O1 (the sanitizers' recommended level): about half the compile
  # time of -O3 on this code. -Wmaybe-uninitialized is off in this pass only: at -O1 GCC 12's weaker flow
  # analysis reports it inside Eigen's headers; the -O3 pass keeps it. Without AddressSanitizer's use-after-scope
  # check (a stack variable used after its block ends; heap overflows and use-after-free, stack and global
  # overflows and leaks are all still caught): it poisons every Eigen temporary's stack slot and cost 30 % of
  # the compile time of the costliest file (docs/VALIDATION.md, "Test command"). Only what the pass runs is built.
  # Without MPI: its test (label example) runs in the normal pass only, and the pass then covers the build
  # without it.
  FEATHERFOLD_BUILD_TARGETS="featherfold_tests featherfold_cli featherfold_answers featherfold_fuzz" \
    "$here/scripts/setup.sh" "$here/build-asan" -DFEATHERFOLD_WERROR=ON -DFEATHERFOLD_SANITIZE=ON \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG -Wno-maybe-uninitialized -fno-sanitize-address-use-after-scope" \
    -DFEATHERFOLD_BUILD_BENCHMARKS=OFF -DFEATHERFOLD_PYTHON=OFF -DFEATHERFOLD_MPI=OFF -DBUILD_TESTING=ON > "$asan_log" 2>&1 &
  asan_build=$!
  trap 'kill "$asan_build" 2>/dev/null || true' EXIT
fi
ctest --test-dir "$here/build" --output-on-failure -j"$jobs" -LE example_quick
phase "tests"
if [ "$sanitizers" = 1 ]; then
  if ! wait "$asan_build"; then
    tail -n 60 "$asan_log" >&2
    echo "test.sh: the sanitizer build failed (whole log: $asan_log)" >&2
    exit 1
  fi
  trap - EXIT
  phase "sanitizer build"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$here/build-asan" --output-on-failure -j"$jobs" -L 'unit|example_quick'
  phase "sanitizer tests"
fi
