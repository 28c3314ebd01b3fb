#!/usr/bin/env bash
# Configures and builds loci with clang under AddressSanitizer and UndefinedBehaviorSanitizer,
# libFuzzer coverage in every library (LOCI_BUILD_FUZZ), in build-sanitize/: the build of
# scripts/test.sh --sanitize and scripts/fuzz.sh. Arguments go to cmake --build
# (--target NAME ...). Warnings are not errors here: the GCC build (build.sh) is the gate.
set -euo pipefail
cd "$(dirname "$0")/.."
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
# numbers sanitizer reports need. The Python module is left out (it would need the
# sanitizer runtime preloaded into the interpreter).
cmake -S . -B build-sanitize -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLOCI_BUILD_FUZZ=ON -DLOCI_BUILD_PYTHON=OFF -DLOCI_BUILD_BENCH=OFF -DLOCI_WERROR=OFF "${launcher[@]}" >/dev/null
cmake --build build-sanitize -j "$(nproc)" "$@"
