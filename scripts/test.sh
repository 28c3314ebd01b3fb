#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, run every test.
#
#   scripts/test.sh                  the Release build (build/), every test
#   scripts/test.sh --sanitize [--no-build] [ARGS]
#                                    the clang ASan+UBSan build (build-sanitize/,
#                                    scripts/build-sanitize.sh), every test; ARGS go to
#                                    ctest (.ci/run passes -L to run a subset);
#                                    --no-build runs what build-sanitize/ holds (.ci/run
#                                    builds only its subset, scripts/build-sanitize.sh --light);
#                                    any sanitizer report, of a test or of a process it ran,
#                                    fails the run
# Under the sanitizers the install test is left out: it builds outside projects
# against the installed (sanitized) libraries without the sanitizer runtime.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
if [ "${1:-}" = "--sanitize" ]; then
  shift
  if [ "${1:-}" = "--no-build" ]; then
    shift
  else
    scripts/build-sanitize.sh
  fi
  source scripts/sanitizer-env.sh
  cd "${LOCI_SANITIZE_BUILD_DIR:-build-sanitize}"
  # Every report goes to a file of its own (report.PID): many tests run the CLI as a child
  # and expect it to fail, so a child's report would otherwise pass as a failure exit.
  reports="$PWD/sanitizer-reports"
  rm -rf "$reports"
  mkdir -p "$reports"
  export ASAN_OPTIONS="$ASAN_OPTIONS:log_path=$reports/report" UBSAN_OPTIONS="$UBSAN_OPTIONS:log_path=$reports/report"
  status=0
  ctest --output-on-failure -j "$(nproc)" --timeout 1800 -E '^install\.' "$@" || status=$?
  if [ -n "$(ls -A "$reports")" ]; then
    echo "sanitizer reports, of the tests or of the processes they ran ($reports):" >&2
    cat "$reports"/* >&2
    status=1
  fi
  exit $status
fi
scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 900
