#!/usr/bin/env bash
# Configures and builds loci in build/ (Release unless BUILD_TYPE is set).
set -euo pipefail
cd "$(dirname "$0")/.."
type="${BUILD_TYPE:-Release}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$type" -DLOCI_WERROR="${LOCI_WERROR:-ON}" >/dev/null
cmake --build build -j "$(nproc)" "$@"
