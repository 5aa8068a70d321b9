#!/usr/bin/env bash
# Quick start: install, build, and run the main job on the bundled example campus.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
map=data/campus.osm
set -x
build/bin/osmag info "$map"
build/bin/osmag validate "$map"
# From a room on floor 1 of building B1, across the walkway, up B2's stairs, to a room on floor 2.
build/bin/osmag plan "$map" --from 2,2,1 --to 58,10,2
