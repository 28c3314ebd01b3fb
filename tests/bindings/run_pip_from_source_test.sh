#!/usr/bin/env bash
# pip installs the package loci from a COPY of the source tree with no build in it and
# without LOCI_BUILD_DIR, offline and without build isolation, so that setup.py configures
# CMake and builds the module's targets itself, as a user's `pip install .` does: into a
# fresh venv (--system-site-packages, for Debian's numpy), where test_python_package.py
# runs; then with --root into a staged system tree (the dist-packages layout), which
# must import and find its shipped data. The copy holds the working tree's files that git
# knows or would add (tracked, or untracked and not ignored), so uncommitted edits are
# tested too; without git, everything but build*/, out/ and .git.
#
# This compiles most of the project once more (about 10 minutes of CPU cold; ccache
# makes a rerun cheap, about 2, CCACHE_BASEDIR being the copy), so it runs only when
# LOCI_TEST_PIP_FULL=1; otherwise it exits 77 (skipped), as it does when PYTHON lacks
# venv, pip, numpy, setuptools or wheel, or cmake is missing.
# Usage: run_pip_from_source_test.sh SOURCE_DIR PYTHON
set -euo pipefail
src=$(cd "$1" && pwd)
python=$2
if [[ ${LOCI_TEST_PIP_FULL:-0} != 1 ]]; then
  echo "skipped: set LOCI_TEST_PIP_FULL=1 to pip install from a copy of the source (builds the module again)"
  exit 77
fi
for m in venv pip numpy setuptools wheel; do
  "$python" -c "import $m" 2>/dev/null || { echo "skipped: $python has no $m (scripts/install-deps.sh)"; exit 77; }
done
command -v cmake >/dev/null || { echo "skipped: no cmake"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/loci-pip-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/src"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  # --ignore-failed-read: a tracked file deleted in the working tree is left out.
  (cd "$src" && git ls-files -z --cached --others --exclude-standard |
     tar --null -T - --ignore-failed-read -cf - 2>/dev/null) | tar -C "$tmp/src" -xf -
else
  tar -C "$src" --exclude='./build*' --exclude=./out --exclude=./.git -cf - . | tar -C "$tmp/src" -xf -
fi
[[ -f $tmp/src/setup.py && ! -e $tmp/src/build ]] || fail "the copy of $src is not a clean source tree"

unset PYTHONPATH LOCI_DATA_DIR LOCI_BUILD_DIR
export PIP_NO_INDEX=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1 TMPDIR=$tmp CCACHE_BASEDIR=$tmp
# pip_install PYTHON [OPTION...]: PYTHON -m pip install --no-build-isolation OPTION... COPY
pip_install() {
  local py=$1
  shift
  (cd "$tmp/src" && "$py" -m pip install --no-build-isolation -v "$@" . >"$tmp/pip.log" 2>&1) ||
    { tail -60 "$tmp/pip.log" >&2; fail "pip install $*"; }
  compgen -G "$tmp/src/build/setuptools/*/cmake/CMakeCache.txt" >/dev/null || fail "setup.py configured no CMake build of its own"
}

start=$SECONDS
"$python" -m venv --system-site-packages "$tmp/venv"
pip_install "$tmp/venv/bin/python"
echo "pip install into a venv, building through CMake: $((SECONDS - start)) s"
cd "$tmp"
"$tmp/venv/bin/python" "$tmp/src/tests/bindings/test_python_package.py" "$tmp/src"  # the copy's test, for the copy's module

start=$SECONDS
pip_install "$python" --root "$tmp/root"
echo "pip install --root (the CMake build directory reused): $((SECONDS - start)) s"
site=$(dirname "$(find "$tmp/root" -path '*/loci/__init__.py' | head -1)")
[ -d "$site" ] || fail "pip install --root left no loci package"
[[ $(find "$site" -name '_loci*.so' | wc -l) == 1 ]] || fail "no compiled module under $site"
PYTHONPATH=$(dirname "$site") "$python" -c "
import loci, numpy, sys
assert loci.__file__.startswith(sys.argv[1]) and loci.KnowledgeBase.default_file().startswith(sys.argv[1])
g = loci.FactorGraph()
g.add_variable('a', 2)
g.add_factor(['a'], numpy.array([1.0, 3.0]))
assert numpy.allclose(loci.infer(g).marginal('a'), [0.25, 0.75])
print('pip from source, system layout: ok')
" "$site"
