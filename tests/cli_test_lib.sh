# Shared part of the command-line shell tests (sourced, not run): the arguments, a fresh work folder, failure
# counting and polling a background run.
# cli_test_init <featherfold> <examples dir> <work dir>: sets ff, ex (absolute), work (emptied), failures=0.
cli_test_init() {
  ff=$1
  ex=$(cd "$2" && pwd)
  work=$3
  rm -rf "$work"
  mkdir -p "$work"
  failures=0
}
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# cli_test_finish <message>: exits 1 after any failure, else prints the message.
cli_test_finish() {
  if [ "$failures" -gt 0 ]; then
    echo "$failures failure(s)" >&2
    exit 1
  fi
  echo "$1"
}
# wait_until <pid> <command...>: polls the command every 0.05 s for at most 60 s; 0 once it succeeds, 1 when
# the process <pid> has ended first or the time is up.
wait_until() {
  local pid=$1
  shift
  for _ in $(seq 1200); do
    "$@" && return 0
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}
