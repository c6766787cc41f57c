#!/usr/bin/env bash
# Outputs that cannot mislead (docs/VALIDATION.md, "Outputs, interruption and write errors"): a feather-stop
# run killed with SIGKILL leaves a folder whose summary.json (when there is one) describes complete files;
# SIGINT stops it with status "interrupted" and what it computed written; a bad --out fails before the
# analysis starts and writes nothing; a write error (file-size limit: EFBIG, as a full disk) is reported
# with the file name, a non-zero exit and no summary.json; a gust sweep whose airspeeds differ in the first
# decimal writes one history file per airspeed.
# Usage: output_safety.sh <featherfold> <examples dir> <work dir>
set -uo pipefail
. "$(dirname "$0")/cli_test_lib.sh"
cli_test_init "$@"
case_fs="$ex/semispan/featherstop_feather.yaml"

# Waits until the file holds a progress line of the feather-stop integration (at most ~60 s).
has_progress() { grep -q "featherstop: t = " "$1" 2>/dev/null; }
wait_progress() { wait_until "$2" has_progress "$1"; }

# A folder's summary.json, when present, has a status and a time_history.csv with exactly `samples` rows,
# every row as wide as the header.
check_consistent() {
  local dir=$1 what=$2
  if [ ! -f "$dir/summary.json" ]; then
    if [ -f "$dir/time_history.csv" ]; then echo "  $what: time_history.csv without summary.json (killed between the renames)"; fi
    return 0
  fi
  local status samples
  status=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$dir/summary.json") || { fail "$what: summary.json unreadable"; return; }
  samples=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["samples"])' "$dir/summary.json")
  [ -f "$dir/time_history.csv" ] || { fail "$what: summary.json ($status) without time_history.csv"; return; }
  local rows widths
  rows=$(($(wc -l < "$dir/time_history.csv") - 1))
  widths=$(awk -F, '{print NF}' "$dir/time_history.csv" | sort -u | wc -l)
  [ "$rows" = "$samples" ] || fail "$what: time_history.csv has $rows rows, summary.json ($status) says $samples"
  [ "$widths" = 1 ] || fail "$what: time_history.csv rows of different widths (a truncated file)"
  [ -z "$(tail -c 1 "$dir/time_history.csv")" ] || fail "$what: time_history.csv does not end with a newline"
  echo "  $what: summary.json status $status, $rows rows"
}

echo "1. SIGKILL during a feather-stop run"
out="$work/killed"
"$ff" featherstop "$case_fs" --end-time 0.02 --out "$out" > /dev/null 2>&1 || fail "the short run failed"
check_consistent "$out" "after a completed short run"
for delay in 0 0.3 1.0; do
  "$ff" featherstop "$case_fs" --out "$out" > "$work/killed.stdout" 2> "$work/killed.stderr" &
  pid=$!
  if wait_progress "$work/killed.stderr" "$pid"; then
    sleep "$delay"
    kill -KILL "$pid" 2>/dev/null
  fi
  wait "$pid" 2>/dev/null
  check_consistent "$out" "killed $delay s after the first progress line"
  grep -q "results written" "$work/killed.stdout" && echo "  (the run had finished before the kill)"
done

echo "2. SIGINT during a feather-stop run"
out="$work/interrupted"
"$ff" featherstop "$case_fs" --out "$out" > "$work/int.stdout" 2> "$work/int.stderr" &
pid=$!
wait_progress "$work/int.stderr" "$pid" || fail "no progress line before the run ended"
kill -INT "$pid" 2>/dev/null
wait "$pid"
rc=$?
[ "$rc" = 130 ] || fail "SIGINT: exit code $rc, expected 130"
check_consistent "$out" "after SIGINT"
status=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$out/summary.json" 2>/dev/null)
[ "$status" = interrupted ] || fail "SIGINT: summary status '$status', expected interrupted"
grep -q "interrupted" "$work/int.stderr" || fail "SIGINT: stderr does not say the run was interrupted"

echo "3. a bad --out fails before the analysis and writes nothing"
echo "not a folder" > "$work/a_file"
for bad in "$work/a_file" "$work/a_file/sub"; do
  "$ff" featherstop "$case_fs" --out "$bad" > "$work/bad.stdout" 2> "$work/bad.stderr"
  rc=$?
  [ "$rc" = 6 ] || fail "--out $bad: exit code $rc, expected 6"
  grep -q "output folder $bad" "$work/bad.stderr" || fail "--out $bad: message does not name the folder: $(cat "$work/bad.stderr")"
  grep -q "featherstop: t = " "$work/bad.stderr" && fail "--out $bad: the analysis ran before the folder was checked"
  grep -q "results written" "$work/bad.stdout" && fail "--out $bad: says results written"
done
[ "$(cat "$work/a_file")" = "not a folder" ] || fail "the file given as --out was changed"
# a folder without write permission (not testable as root, who may write anyway)
mkdir -p "$work/read_only"
chmod 555 "$work/read_only"
if ! touch "$work/read_only/probe" 2>/dev/null; then
  "$ff" modes blade "$ex/semispan/blade.yaml" --out "$work/read_only/modes" > /dev/null 2> "$work/ro.stderr"
  rc=$?
  [ "$rc" = 6 ] || fail "read-only parent: exit code $rc, expected 6"
  grep -q "read_only/modes" "$work/ro.stderr" || fail "read-only parent: message does not name the folder"
else
  rm -f "$work/read_only/probe"
  echo "  (running as root: the read-only folder case is not testable here)"
fi
chmod 755 "$work/read_only"
# an input error leaves no output folder behind
"$ff" modes blade "$work/a_file" --out "$work/not_created/modes" > /dev/null 2>&1
[ -e "$work/not_created" ] && fail "an input error left the output folder $work/not_created"

echo "4. a write error (file-size limit) is reported with the file name"
out="$work/efbig"
(ulimit -f 2; "$ff" modes blade "$ex/semispan/blade.yaml" --out "$out" > "$work/efbig.stdout" 2> "$work/efbig.stderr")
rc=$?
[ "$rc" = 6 ] || fail "write error: exit code $rc, expected 6"
grep -q "cannot write $out/.*csv" "$work/efbig.stderr" || fail "write error: message does not name the file: $(cat "$work/efbig.stderr")"
grep -q "results written" "$work/efbig.stdout" && fail "write error: says results written"
[ -e "$out/summary.json" ] && fail "write error: summary.json written"
ls -a "$out" 2>/dev/null | grep -q "\.tmp-" && fail "write error: a temporary file was left"
echo "  $(cat "$work/efbig.stderr")"

echo "5. a gust sweep with airspeeds differing in the first decimal writes every case"
cat > "$work/gust_sweep.yaml" <<EOF
title: three airspeeds 0.1 in/s apart
units: in-lbf-s
gust:
  folding_case: $ex/semispan/folding.yaml
  fold_angles_deg: [0]
  airspeeds: [1293.1, 1293.2, 1293.3]
  density: 1.1463e-7
  modal_basis: 10
  shapes: [sharp_edged]
  amplitude: 219
  wing_chord: 12
  methods: [state_space]
  maneuver: false
  loads:
    - {name: wing root, element: wing element 1, end: i, quantity: bending_normal}
EOF
"$ff" gust "$work/gust_sweep.yaml" --out "$work/gust" --jobs 1 > /dev/null 2> "$work/gust.stderr" || fail "gust sweep failed: $(cat "$work/gust.stderr")"
for v in 1293.1 1293.2 1293.3; do
  [ -s "$work/gust/history_000.0_${v}_sharp_state_space.csv" ] || fail "gust sweep: no history file for $v in/s"
done
n=$(ls "$work/gust" | grep -c '^history_')
[ "$n" = 3 ] || fail "gust sweep: $n history files, expected 3"

cli_test_finish "all output-safety checks passed"
