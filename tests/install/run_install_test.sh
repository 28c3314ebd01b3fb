#!/usr/bin/env bash
# Installs a build into a temporary prefix, MOVES the prefix, then configures, builds and
# runs two outside projects against it: cpp/ (find_package(loci); junction tree against
# enumeration, the shipped knowledge and axiom model found under the moved prefix) and c/
# (pkg-config loci-c; the C API against enumeration); and runs the installed CLI.
# Usage: run_install_test.sh BUILD_DIR [CMAKE]. Exits 77 (ctest's SKIP_RETURN_CODE) when
# cmake or pkg-config is missing.
set -euo pipefail
build=$1
cmake=${2:-cmake}
command -v "$cmake" >/dev/null || { echo "skipped: no cmake"; exit 77; }
command -v pkg-config >/dev/null || { echo "skipped: no pkg-config"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAILED: $*" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/loci-install-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/staged" >"$tmp/install.log" || fail "cmake --install: $(tail -5 "$tmp/install.log")"
mv "$tmp/staged" "$tmp/moved"
prefix=$(cd "$tmp/moved" && pwd -P)
unset LOCI_DATA_DIR
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# ccache, when there, makes reruns cheap: paths under $tmp are hashed relative to it.
if command -v ccache >/dev/null; then
  generator+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$tmp
fi

# Configures and builds an outside project (no build type: -O0), printing its log on failure.
build_outside() {
  local name=$1
  shift
  "$cmake" -S "$here/$name" -B "$tmp/$name" "${generator[@]}" "$@" >"$tmp/$name.log" 2>&1 &&
    "$cmake" --build "$tmp/$name" >>"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; fail "building $name"; }
}

build_outside cpp -DCMAKE_PREFIX_PATH="$prefix"
out=$("$tmp/cpp/outside") || fail "cpp/outside: $out"
echo "$out"
grep -qF "knowledge: $prefix/share/loci/kb/default/conceptual-map.yaml " <<<"$out" || fail "knowledge not found under $prefix"
grep -qF "model: $prefix/share/loci/models/spatial_axioms.loci " <<<"$out" || fail "model not found under $prefix"

pc=$(find "$prefix" -name loci-c.pc)
[[ -n $pc ]] || fail "no loci-c.pc under $prefix"
export PKG_CONFIG_PATH=$(dirname "$pc")
[[ $(cd "$(pkg-config --variable=datadir loci-c)" && pwd -P) == "$prefix/share/loci" ]] || fail "loci-c.pc datadir"
build_outside c
out=$("$tmp/c/outside_c") || fail "c/outside_c: $out"
echo "$out"

"$prefix/bin/loci" check "$prefix/share/loci/models/spatial_axioms.loci" || fail "installed loci check"
[[ -f $prefix/share/doc/loci/README.md && -f $prefix/include/loci/engine/graph/factor_graph.h ]] || fail "docs or headers missing"
echo "install test passed"
