#!/usr/bin/env bash
# Installs what osmag needs from Debian's packages (only what is missing), then configures
# and builds in Release into build/ ($OSMAG_BUILD_DIR). Run as root on Debian 12. Used by
# example.sh and test.sh. Environment: OSMAG_BUILD_DIR, OSMAG_CMAKE_ARGS, OSMAG_JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libxml2-dev
          catch2 libgeographiclib-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev
          osmium-tool pkg-config librsvg2-dev libcairo2-dev libpng-dev zlib1g-dev libyaml-cpp-dev gdal-bin libxml2-utils
          libmimalloc-dev libxxhash-dev python3 pybind11-dev python3-dev python3-numpy python3-pytest clang libclang-rt-14-dev)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: missing packages and not root; run as root or install: ${missing[*]}" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir=${OSMAG_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${OSMAG_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "${OSMAG_JOBS:-$(nproc)}"
