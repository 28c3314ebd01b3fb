#!/usr/bin/env bash
# Set-up command 1: install what is missing, build, run loci's main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec scripts/main-job.sh "$@"
