#!/usr/bin/env bash
# Quick start: install, build, and run the main job on the bundled example campus.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
map=data/campus.osm
set -x
build/bin/osmag info "$map"
build/bin/osmag validate "$map"
if build/bin/osmag plan -h >/dev/null 2>&1; then
  build/bin/osmag plan "$map" --from 2,2,1 --to 58,10,2
fi
