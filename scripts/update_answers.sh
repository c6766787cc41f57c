#!/usr/bin/env bash
# Regenerates the stored regression answers of every example (examples/<name>/answers) from a full run of
# the example checks in a Release build (default: build/); a stored value the run matches within its tolerance is
# kept as stored, so the diff lists only values that moved beyond their tolerances. Review rule: commit the new answers only with a
# message that explains every difference (`git diff --stat examples/*/answers` lists them); tolerances live
# in examples/<name>/answers/tolerances.txt. Usage: scripts/update_answers.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
cmake --build "$build" -j"$(nproc)" --target featherfold_cli featherfold_answers
# The checks stop at the first difference from the old answers; every command has run by then.
ctest --test-dir "$build" -L '^example$' --output-on-failure || true
for dir in "$here"/examples/*/; do
  [ -f "$dir/check.cmake" ] || continue  # folders without answers (examples/python, examples/uniform_wing)
  name=$(basename "$dir")
  out="$build/tests/example_out/$name"
  if [ ! -f "$out.complete" ]; then
    echo "update_answers: example $name did not run to the end (see the ctest output above); answers kept" >&2
    exit 1
  fi
  "$build/tests/featherfold_answers" update "$out" "$dir/answers"
done
git -C "$here" status --short -- examples
