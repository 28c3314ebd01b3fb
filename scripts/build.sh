#!/usr/bin/env bash
# Configures and builds loci in build/ (Release unless BUILD_TYPE is set).
set -euo pipefail
cd "$(dirname "$0")/.."
type="${BUILD_TYPE:-Release}"
launcher=()
# ccache, when installed, makes rebuilds in several checkouts cheap; it is optional.
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$type" -DLOCI_WERROR="${LOCI_WERROR:-ON}" "${launcher[@]}" >/dev/null
cmake --build build -j "$(nproc)" "$@"
