#!/usr/bin/env bash
# Runs the fuzz targets of tests/fuzz (one per reader, tests/fuzz/targets.txt) for a given
# time each, at low priority, and prints the executions and coverage each reached.
#
#   scripts/fuzz.sh --seconds N [--no-build] [TARGET...]    (default: every target)
#
# --no-build runs the targets as they were last built (while a build runs elsewhere).
# Builds them in build-sanitize/ (scripts/build-sanitize.sh: clang, libFuzzer, ASan and
# UBSan). Each target's corpus, build-sanitize/fuzz/TARGET/corpus, starts from its seeds
# and keeps what earlier runs found. A finding (a crash, a sanitizer report, an exception
# other than loci::Error, an input slower than 10 s or over 2 GB) is saved as
# build-sanitize/fuzz/TARGET/crash-* (or timeout-*, oom-*) and makes the script exit 1.
# LOCI_SANITIZE_BUILD_DIR names another build folder (scripts/build-sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${LOCI_SANITIZE_BUILD_DIR:-build-sanitize}"
seconds=""
build=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ -n "$seconds" ] || { echo "usage: scripts/fuzz.sh --seconds N [TARGET...]" >&2; exit 2; }
declare -A seeds
while read -r name _library globs; do
  seeds[$name]="$globs"
done < <(grep '^[a-z]' tests/fuzz/targets.txt)
[ ${#targets[@]} -gt 0 ] || targets=($(grep -o '^[a-z_]*' tests/fuzz/targets.txt))
for t in "${targets[@]}"; do
  [ -n "${seeds[$t]:-}" ] || { echo "fuzz.sh: no target '$t' in tests/fuzz/targets.txt" >&2; exit 2; }
done
[ $build -eq 0 ] || scripts/build-sanitize.sh $(printf -- '--target fuzz_%s ' "${targets[@]}") >/dev/null
source scripts/sanitizer-env.sh
status=0
printf '%-16s %12s %10s %8s %8s  %s\n' target executions exec/s cov features result
for t in "${targets[@]}"; do
  work="$dir/fuzz/$t"
  mkdir -p "$work/corpus"
  for f in ${seeds[$t]}; do [ -f "$f" ] && cp -n "$f" "$work/corpus/seed-$(basename "$f")"; done
  log="$work/last-run.log"
  result=ok
  nice -n 10 "$dir/tests/fuzz/fuzz_$t" "$work/corpus" -dict="tests/fuzz/dict/$t.dict" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$work/" \
    -print_final_stats=1 >"$log" 2>&1 || { result="FINDING (see $log)"; status=1; }
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  last=$(grep -E '^#[0-9]+' "$log" | grep 'cov:' | tail -1)
  cov=$(grep -o 'cov: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo "?")
  ft=$(grep -o 'ft: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo "?")
  printf '%-16s %12s %10s %8s %8s  %s\n' "$t" "$execs" "$rate" "$cov" "$ft" "$result"
done
exit $status
