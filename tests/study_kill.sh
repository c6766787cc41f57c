#!/usr/bin/env bash
# A study killed with SIGKILL and rerun with the same command (docs/VALIDATION.md, "Studies"): the rerun skips
# exactly the cases whose manifest records the killed run wrote, runs the others (also the one it was in) and
# writes the same study.csv and study.json bytes as an uninterrupted run.
# Usage: study_kill.sh <featherfold> <examples dir> <work dir>
set -uo pipefail
. "$(dirname "$0")/cli_test_lib.sh"
cli_test_init "$@"
mkdir -p "$work/case"
cp "$ex/semispan/blade.yaml" "$ex/semispan/aircraft.yaml" "$work/case/"
n=24
{
  echo "baseline: blade.yaml"
  echo "command: modes blade"
  echo "overrides: {blade_modes.solver: myklestad, blade_modes.collective_deg: [0]}   # cheap cases"
  echo "sweeps:"
  echo "  - {key: rotor.precone_deg, name: precone, set: {from: 0, to: 7.5, count: $n}, unit: deg}"
  echo "collect:"
  echo "  - {name: f2_817rpm, path: \"cases[rotor_speed_rpm=817].modes[1].frequency_hz\", unit: Hz}"
} > "$work/case/study.yaml"
study=$work/case/study.yaml
records() { ls "$1/manifest" 2>/dev/null | grep -c '\.json$'; }

"$ff" study "$study" --out "$work/full" --jobs 2 > "$work/full.stdout" 2> "$work/full.stderr" ||
  fail "the uninterrupted run failed: $(cat "$work/full.stderr")"

# the run to kill: one case at a time, killed once the manifest holds its first two records
"$ff" study "$study" --out "$work/killed" --jobs 1 > /dev/null 2> "$work/killed.stderr" &
pid=$!
two_records() { [ "$(records "$work/killed")" -ge 2 ]; }
wait_until "$pid" two_records || true
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
k=$(records "$work/killed")
echo "  killed after $k of $n records"
[ "$k" -ge 2 ] || fail "fewer than 2 records before the kill ($k): $(cat "$work/killed.stderr")"
{ [ "$k" -lt "$n" ] && [ ! -e "$work/killed/study.csv" ]; } || fail "the study finished before the kill: nothing was interrupted"

"$ff" study "$study" --out "$work/killed" --jobs 2 > "$work/rerun.stdout" 2> "$work/rerun.stderr" ||
  fail "the rerun failed: $(cat "$work/rerun.stderr")"
grep -qF "$n cases ($((n - k)) run, $k finished before)" "$work/rerun.stdout" ||
  fail "the rerun should run $((n - k)) and skip $k: $(cat "$work/rerun.stdout")"
for f in study.csv study.json; do
  cmp -s "$work/full/$f" "$work/killed/$f" || fail "$f after kill and rerun differs from the uninterrupted run"
done
[ "$(records "$work/killed")" = "$n" ] || fail "the rerun did not record every case"

cli_test_finish "killed study resumed: $k skipped, $((n - k)) rerun, tables identical to the uninterrupted run"
