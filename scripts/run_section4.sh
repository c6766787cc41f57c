#!/usr/bin/env bash
# Runs the report's section IV (the D270A design analysis and parametric study) in one command: every D270A
# case and every study under examples/d270a, each into its own folder of OUT (default out/section4), then the
# HTML report of all of them and the report's Table IX computed from the studies (scripts/table_ix.py).
# Writes OUT/section4.csv (item, report figure or table, command, case file, exit code, wall time) and prints
# each item's wall time and the total on stderr. Sets up and builds first, as scripts/run_example.sh does,
# unless FEATHERFOLD_CLI names a built featherfold. Exit 0 when every item ran (exit codes 5 and 7, some points
# or cases failed with their reasons written, included), 1 otherwise (the other items still run).
# Usage: scripts/run_section4.sh [OUT]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$here/out/section4"}
cli=${FEATHERFOLD_CLI:-}
if [ -z "$cli" ]; then
  "$here/scripts/setup.sh" "$here/build" -DBUILD_TESTING=OFF -DFEATHERFOLD_BUILD_BENCHMARKS=OFF
  cli="$here/build/featherfold"
fi
d270a="$here/examples/d270a"
mkdir -p "$out"
table="$out/section4.csv"
echo "item,figure,command,case,exit_code,wall_time_s" > "$table.tmp"
failed=0
start_all=$SECONDS

# run ITEM FIGURE COMMAND... CASE: one command into $out/ITEM, timed and recorded.
run() {
  local item=$1 figure=$2
  shift 2
  local case=${*: -1}
  local t0=$SECONDS rc=0
  echo "section4: $item ($figure): featherfold $*" >&2
  "$cli" "$@" --out "$out/$item" > "$out/$item.log" 2>&1 || rc=$?
  local dt=$((SECONDS - t0))
  # Exit 5 (stability: some points failed) and 7 (study: some cases not ok) write every result with each
  # failure's reason: recorded in the table, not a failure of the set.
  case $rc in
    0) ;;
    5 | 7) echo "section4: $item: some points or cases failed (exit $rc), each with its reason in its outputs" >&2 ;;
    *) failed=1; echo "section4: $item failed (exit $rc): see $out/$item.log" >&2 ;;
  esac
  echo "section4: $item done in $dt s" >&2
  echo "$item,\"$figure\",\"${*:1:$#-1}\",${case#"$here/"},$rc,$dt" >> "$table.tmp"
}

# The design analysis (IV.A): modes, stability, flutter, gust, feathering.
run modes_blade "Figures 70-72" modes blade "$d270a/blade.yaml"
run fan "Figures 70-72, 91" fan "$d270a/blade.yaml"
run modes_airframe "Figure 68, Table V" modes airframe "$d270a/airframe.yaml"
# The reconstructed elastic fuselage (examples/d270a/elastic_fuselage: Figure II-4 is lost): Table V's fuselage modes.
run modes_airframe_elastic_fuselage "Table V (elastic fuselage)" modes airframe "$d270a/elastic_fuselage/airframe.yaml"
run modes_airframe_elastic_fuselage_antisymmetric "Figure 69, Table V (elastic fuselage)" modes airframe \
  "$d270a/elastic_fuselage/airframe_antisymmetric.yaml"
for c in "$d270a"/stability_*.yaml; do
  n=$(basename "$c" .yaml)
  case $n in stability_locked) f="Figures 75-76" ;; *) f="Figures 73-74" ;; esac
  run "$n" "$f" stability "$c"
done
run flutter "Figures 77-80" flutter "$d270a/folding.yaml"
run gust "Figures 86-87 (folding), Table VI" gust "$d270a/gust.yaml"
run gust_alternate_fold_hinge "Figure 108" gust "$d270a/gust_alternate_fold_hinge.yaml"
run limits_feathering "Figures 86-87 (feathering)" limits "$d270a/limits_feathering.yaml"
for c in "$d270a"/featherstop_*.yaml; do
  run "$(basename "$c" .yaml)" "Figures 81-83" featherstop "$c"
done
# The hingeless soft-inplane deck (IV.B.2; its comparisons with the D270A are studies below).
run hingeless_modes_blade "Figure 91" modes blade "$d270a/hingeless/blade.yaml"
run hingeless_fan "Figure 91" fan "$d270a/hingeless/blade.yaml"
run hingeless_stability "Figure 92" stability "$d270a/hingeless/stability.yaml"
# The parametric study (IV.B): every study file (a file with a top-level `baseline:` key), two cases at once;
# not the `_short` versions (the tests' subsets of the full studies run here).
for c in "$d270a"/study_*.yaml "$d270a"/studies/*.yaml "$d270a"/elastic_fuselage/study_*.yaml; do
  [ -f "$c" ] && grep -q '^baseline:' "$c" || continue
  case $c in *_short.yaml) continue ;; esac
  n=$(basename "$c" .yaml)
  n=${n#study_}
  f=$(grep -m1 -o -E '(Figures?|Table) [0-9IVX]+([-, ]+[0-9]+)*' "$c" | head -n1 || true)
  [ -n "$f" ] || f="section IV.B"
  run "study_$n" "$f" study --jobs 2 "$c"
done

"$cli" report "$out" > "$out/report.log" 2>&1 || { failed=1; echo "section4: the HTML report failed: $out/report.log" >&2; }
mv "$table.tmp" "$table"
# Table IX from the studies' tables (OUT/table_ix.md, .csv; in the report's form OUT/table_ix_form.csv).
python3 "$here/scripts/table_ix.py" "$out" > /dev/null || { failed=1; echo "section4: Table IX failed" >&2; }
echo "section4: all items in $((SECONDS - start_all)) s; table $table, report $out/report.html" >&2
exit "$failed"
