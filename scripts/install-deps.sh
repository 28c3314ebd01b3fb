#!/usr/bin/env bash
# Installs the Debian 12 packages loci needs, skipping those already present.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev libnlopt-cxx-dev libboost-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev libpng-dev libcairo2-dev graphviz
  python3-numpy python3-venv python3-pip python3-setuptools python3-wheel
  libbullet-dev doxygen
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
