#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, FEATHERFOLD_FUZZ=ON, a build folder of its own) when needed and
# runs each for a given time, one process each, from a seed corpus made of the examples; prints the executions,
# corpus size and findings per target and appends them to <build>/fuzz_runs.tsv.
# Usage: scripts/fuzz.sh SECONDS [TARGET...]      (targets: case_yaml c81 airfoil_csv study history_csv)
# Environment: FEATHERFOLD_FUZZ_BUILD (default build-fuzz), FUZZ_ARGS (extra libFuzzer options),
# FUZZ_SANITIZERS=undefined: the targets without AddressSanitizer (UBSan only, in build-fuzz-ubsan; several
# times the executions per second), each run's corpus then replayed once by the AddressSanitizer build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_yaml c81 airfoil_csv study history_csv)
sanitizers=${FUZZ_SANITIZERS:-address,undefined}
case $sanitizers in
  address,undefined) asan=ON; default_build="$here/build-fuzz" ;;
  undefined) asan=OFF; default_build="$here/build-fuzz-ubsan" ;;
  *) echo "fuzz.sh: FUZZ_SANITIZERS is address,undefined (default) or undefined" >&2; exit 2 ;;
esac
asan_build=${FEATHERFOLD_FUZZ_BUILD:-"$here/build-fuzz"}
build=$asan_build
[ $asan = ON ] || build=${FEATHERFOLD_FUZZ_UBSAN_BUILD:-"$default_build"}

configure() {  # configure BUILD_DIR ASAN
  if [ ! -f "$1/CMakeCache.txt" ]; then
    command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (Debian: apt-get install clang)" >&2; exit 1; }
    cmake -S "$here" -B "$1" -DCMAKE_CXX_COMPILER=clang++ -DFEATHERFOLD_FUZZ=ON -DFEATHERFOLD_FUZZ_ASAN="$2" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DBUILD_TESTING=OFF \
      -DFEATHERFOLD_BUILD_BENCHMARKS=OFF -DFEATHERFOLD_PYTHON=OFF -DFEATHERFOLD_UNITY_BUILD=ON >/dev/null
  fi
}
configure "$build" $asan
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "fuzz_$t"); done
cmake --build "$build" -j"$(nproc)" "${build_targets[@]}"

# Seeds: the example cases (the d270a ones pointed at ../d270a/, as the targets' scratch folder holds them),
# the bundled C81 tables, the example study, the head of an example time history, fuzz/seeds/ and every kept
# regression input.
seeds="$build/seeds"
for t in "${targets[@]}"; do
  rm -rf "${seeds:?}/$t"
  mkdir -p "$seeds/$t"
  case $t in
    case_yaml)
      for f in "$here"/examples/semispan/*.yaml; do
        case $f in *study_*) ;; *) cp "$f" "$seeds/$t/semispan_$(basename "$f")" ;; esac
      done
      for f in "$here"/examples/d270a/*.yaml; do
        sed -e 's#^aircraft: aircraft.yaml#aircraft: ../d270a/aircraft.yaml#' \
            -e 's#folding_case: folding.yaml#folding_case: ../d270a/folding.yaml#' "$f" > "$seeds/$t/d270a_$(basename "$f")"
      done ;;
    c81) cp "$here"/data/airfoils/*.c81 "$seeds/$t/" ;;
    study) cp "$here"/examples/semispan/study_*.yaml "$seeds/$t/" ;;
    history_csv)
      for f in "$here"/examples/*/answers/featherstop_*/time_history.csv; do
        name=$(basename "$(dirname "$(dirname "$(dirname "$f")")")")_$(basename "$(dirname "$f")").csv
        head -n 30 "$f" > "$seeds/$t/$name"
      done ;;
  esac
  for d in "$here/fuzz/seeds/$t" "$here/fuzz/regressions/$t"; do
    [ -d "$d" ] && find "$d" -maxdepth 1 -type f -exec cp {} "$seeds/$t/" \;
  done
done

# Cheaper allocations under AddressSanitizer (most of a case-file run is allocation): shorter allocation stacks,
# no fill of new blocks, a smaller quarantine of freed ones. Detection is unchanged except that a use after
# free is caught only while the block is in the (32 MB) quarantine.
export ASAN_OPTIONS=${ASAN_OPTIONS:-malloc_context_size=5:max_malloc_fill_size=0:quarantine_size_mb=32}

log="$build/fuzz_runs.tsv"
[ -f "$log" ] || printf 'date\ttarget\tseconds\texecutions\tcorpus_files\tfindings\n' > "$log"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  findings="$build/findings/$t"
  work="$build/work/$t"
  mkdir -p "$corpus" "$findings" "$work"
  rm -f "$work"/fuzz-*.log
  touch "$work/start"
  start=$SECONDS
  # -jobs=1 -workers=1: one fuzzing process (its log in work/fuzz-0.log); -timeout=5: an input taking
  # longer is a hang (a finding); findings written to findings/<target>/.
  # Without AddressSanitizer, the AddressSanitizer build's corpus is read too (its inputs as seeds).
  extra=()
  [ $asan = ON ] || [ ! -d "$asan_build/corpus/$t" ] || extra=("$asan_build/corpus/$t")
  (cd "$work" && nice -n 10 "$build/fuzz/fuzz_$t" "$corpus" "$seeds/$t" "${extra[@]}" -max_total_time="$seconds" \
     -timeout=5 -rss_limit_mb=2048 -jobs=1 -workers=1 -artifact_prefix="$findings/" -print_final_stats=1 \
     ${FUZZ_ARGS:-} >/dev/null 2>&1) || true
  elapsed=$((SECONDS - start))
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/fuzz-0.log" | grep -o '[0-9]*$' | tail -n 1)
  if [ -z "$runs" ]; then  # stopped on a finding: the last status line
    runs=$(grep -o '^#[0-9]*' "$work/fuzz-0.log" | tail -n 1 | tr -d '#')
  fi
  files=$(find "$corpus" -type f | wc -l)
  found=$(find "$findings" -type f -newer "$work/start" | wc -l)
  printf '%s: %s s, %s executions, corpus %s files, %s new finding file(s) in %s\n' "$t" "$elapsed" "${runs:-0}" \
    "$files" "$found" "$findings"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$elapsed" "${runs:-0}" "$files" "$found" >> "$log"
  logs=("$work/fuzz-0.log")
  if [ $asan = OFF ]; then
    # every input of the corpus once through the AddressSanitizer build (-runs=0: the corpus, no mutation),
    # built after the run (so the run does not wait for it)
    configure "$asan_build" ON
    cmake --build "$asan_build" -j"$(nproc)" --target "fuzz_$t" >/dev/null
    replay_work="$work/asan_replay"
    mkdir -p "$replay_work"
    (cd "$replay_work" && nice -n 10 "$asan_build/fuzz/fuzz_$t" "$corpus" -runs=0 -timeout=5 -rss_limit_mb=2048 \
       -artifact_prefix="$findings/asan-" > "$replay_work/replay.log" 2>&1) || true
    replayed=$(grep -o '^#[0-9]*[[:space:]]*INITED' "$replay_work/replay.log" | grep -o '[0-9]*' | head -n 1)
    printf '  corpus replayed under AddressSanitizer: %s inputs (log: %s)\n' "${replayed:-0}" "$replay_work/replay.log"
    logs+=("$replay_work/replay.log")
  fi
  for l in "${logs[@]}"; do
    if grep -q -E 'ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer)|runtime error|deadly signal|timeout after' "$l"; then
      echo "  finding (log: $l):" >&2
      grep -m 3 -E 'ERROR|runtime error|==[0-9]+==' "$l" >&2 || true
      status=1
    fi
  done
done
exit $status
