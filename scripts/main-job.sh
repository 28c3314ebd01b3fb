#!/usr/bin/env bash
# loci's main job on the shipped default knowledge.
set -euo pipefail
cd "$(dirname "$0")/.."
build/cli/loci infer examples/engine/sprinkler.uai --method jt "$@"
