#!/usr/bin/env bash
# pip installs the package loci from the source tree, offline and without build
# isolation, reusing BUILD_DIR's compiled objects (LOCI_BUILD_DIR): into a fresh venv
# (--system-site-packages, for Debian's numpy), where test_python_package.py then runs,
# and with --root into a staged system tree (Debian's dist-packages layout), where the
# package must import and find its shipped data. Nothing outside a temporary directory
# is written but BUILD_DIR/setuptools.
# Usage: run_python_package_test.sh BUILD_DIR SOURCE_DIR PYTHON. Exits 77 (skipped) when
# PYTHON has no venv, pip or numpy.
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
python=$3
for m in venv pip numpy setuptools wheel; do
  "$python" -c "import $m" 2>/dev/null || { echo "skipped: $python has no $m (scripts/install-deps.sh)"; exit 77; }
done
fail() { echo "FAILED: $*" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/loci-python-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
unset PYTHONPATH LOCI_DATA_DIR
export LOCI_BUILD_DIR=$build PIP_NO_INDEX=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 TMPDIR=$tmp
# pip_install PYTHON [OPTION...]: PYTHON -m pip install --no-build-isolation OPTION... SOURCE_DIR
pip_install() {
  local py=$1
  shift
  (cd "$src" && "$py" -m pip install --no-build-isolation "$@" . >"$tmp/pip.log" 2>&1) ||
    { cat "$tmp/pip.log" >&2; fail "pip install $*"; }
}

"$python" -m venv --system-site-packages "$tmp/venv"
pip_install "$tmp/venv/bin/python"
cd "$tmp"
"$tmp/venv/bin/python" "$src/tests/bindings/test_python_package.py" "$src"

pip_install "$python" --root "$tmp/root"
site=$(dirname "$(find "$tmp/root" -path '*/loci/__init__.py' | head -1)")
[ -d "$site" ] || fail "pip install --root left no loci package"
PYTHONPATH=$(dirname "$site") "$python" -c "
import loci, os, sys
kb = loci.KnowledgeBase.default_file()
assert loci.__file__.startswith(sys.argv[1]) and kb.startswith(sys.argv[1]), (loci.__file__, kb)
g = loci.ground(os.path.join(os.path.dirname(kb), '../../models/spatial_axioms.loci'), instances={'instances': {'Object': ['A', 'B']}})
assert 'On(A,B)' in g.graph.variables, g.graph.variables
print('python package, system layout: ok', os.path.relpath(loci.__file__, sys.argv[2]))
" "$site" "$tmp/root"
