#!/usr/bin/env bash
# Builds the engine's concurrent tests (loci_tests_threads, tests/CMakeLists.txt) with
# clang under ThreadSanitizer in build-tsan/ and runs them; a data race or lock-order
# report fails the run (exit 66). Arguments go to the test binary (--gtest_filter=...).
# Only loci_engine and the four threaded test files are compiled, a few minutes on two
# cores. Warnings are not errors here: the GCC build (build.sh) is the gate.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || {
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends clang
}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-tsan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLOCI_TSAN=ON -DLOCI_BUILD_PYTHON=OFF -DLOCI_BUILD_BENCH=OFF -DLOCI_BUILD_EXAMPLES=OFF \
  -DLOCI_WERROR=OFF "${launcher[@]}" >/dev/null
cmake --build build-tsan -j "$(nproc)" --target loci_tests_threads
# halt_on_error: the first race fails the run; second_deadlock_stack: both stacks of a
# lock-order inversion.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
build-tsan/tests/loci_tests_threads "$@"
