#!/usr/bin/env bash
# Configures and builds loci with clang under AddressSanitizer and UndefinedBehaviorSanitizer,
# libFuzzer coverage in every library (LOCI_BUILD_FUZZ), in build-sanitize/: the build of
# scripts/test.sh --sanitize and scripts/fuzz.sh. Warnings are not errors here: the GCC
# build (build.sh) is the gate.
#
#   scripts/build-sanitize.sh [--light] [cmake --build ARGS: --target NAME ...]
#
# The default is -O2 -g (RelWithDebInfo). --light compiles at -O1 with line tables only,
# the CI's sanitizer build (.ci/run, docs/limits.md): reports still name file:line, and
# the build takes less time. The flags are passed on every run, so switching between the
# two rebuilds build-sanitize/ whole. LOCI_SANITIZE_BUILD_DIR names another build folder
# (relative to the source root), for scripts/test.sh --sanitize and scripts/fuzz.sh too.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${LOCI_SANITIZE_BUILD_DIR:-build-sanitize}"
flags="-O2 -g -DNDEBUG"
if [ "${1:-}" = "--light" ]; then
  flags="-O1 -gline-tables-only -DNDEBUG"
  shift
fi
need=()
command -v clang++ >/dev/null || need+=(clang)
ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 || need+=(libfuzzer-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# RelWithDebInfo: optimised enough that the suite runs in CI's time, with the line
# numbers sanitizer reports need. The Python module is built too: its tests preload the
# ASan runtime into the interpreter (tests/CMakeLists.txt).
cmake -S . -B "$dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DLOCI_BUILD_FUZZ=ON -DLOCI_BUILD_PYTHON=ON -DLOCI_BUILD_BENCH=OFF -DLOCI_WERROR=OFF "${launcher[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" "$@"
