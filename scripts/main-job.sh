#!/usr/bin/env bash
# loci's main job: the conceptual-map exploration demo on the shipped floor plan and
# default knowledge (per-room truth, MAP category, accuracy; plots in out/demo).
set -euo pipefail
cd "$(dirname "$0")/.."
build/cli/loci map demo --out out/demo "$@"
