#!/usr/bin/env bash
# Set-up command 2: install what is missing, build, run every test.
#
#   scripts/test.sh                  the Release build (build/), every test
#   scripts/test.sh --sanitize [--no-build] [ARGS]
#                                    the clang ASan+UBSan build (build-sanitize/,
#                                    scripts/build-sanitize.sh), every test; ARGS go to
#                                    ctest (.ci/run passes -L to run a subset);
#                                    --no-build runs what build-sanitize/ holds (.ci/run
#                                    builds only its subset, scripts/build-sanitize.sh --light)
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
  ctest --output-on-failure -j "$(nproc)" --timeout 1800 -E '^install\.' "$@"
  exit
fi
scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 900
