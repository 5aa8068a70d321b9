#!/usr/bin/env bash
# Regenerates the README pictures in docs/pictures/ with the tool itself:
#   campus-route.png     the bundled example, both floors, the route of tools/example.sh
#   real-route.png       the real map, a route from building F (level 1) to SIST (level 2)
#   real-validation.png  the real map's validation errors and warnings
#   generate-grid.png    the bundled campus's floor 1 as an occupancy grid (osmag rasterize)
#   generate-campus.png  that grid segmented back into an osmAG floor (osmag generate)
#   generate-depot.png   Nav2's depot map segmented (when ../shared/data/grids is there)
#   merge-floors.png     the campus's two floors generated apart, merged under one
#                        building, their stairs marked, linked, and a route between them
#   nav2-route-graph.svg the campus's floor 1 with its Nav2 route graph (osmag export)
#   real-floor-drawn.png     SIST_1's level 1 as its authors drew it (when the real maps are there)
#   real-floor-generated.png that floor rasterised and generated back at the defaults
# Usage: tools/pictures.sh   (after building; OSMAG=path/to/osmag and OSMAG_REAL_DATA=folder
# of the real maps override the defaults build/bin/osmag and ../shared/data/real)
set -euo pipefail
cd "$(dirname "$0")/.."
osmag=${OSMAG:-build/bin/osmag}
real=${OSMAG_REAL_DATA:-../shared/data/real}/ShanghaiTech_merge_2.osm
out=docs/pictures
mkdir -p "$out"
set -x
"$osmag" render data/campus.osm --from 2,2,1 --to 58,10,2 --width 1600 -O -o "$out/campus-route.png"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$osmag" rasterize data/campus.osm --level 1 -o "$scratch/floor.yaml"
python3 tools/pgm_to_png.py "$scratch/floor.pgm" "$out/generate-grid.png"
"$osmag" generate "$scratch/floor.yaml" --origin 31.178,121.59 -o "$scratch/floor.osm"
"$osmag" render "$scratch/floor.osm" --width 1600 -O -o "$out/generate-campus.png"
# docs/merge.md's workflow: floors → generate → merge → (mark the stairs, as in JOSM) →
# link-floors → plan.
for level in 1 2; do
  "$osmag" rasterize data/campus.osm --level $level -o "$scratch/f$level.yaml"
  "$osmag" generate "$scratch/f$level.yaml" --origin 31.178,121.59 --level $level --name F$level --height 3.2 \
    -o "$scratch/g$level.osm"
done
"$osmag" merge "$scratch/g1.osm" "$scratch/g2.osm" --building B -o "$scratch/merged.osm"
python3 - "$scratch/merged.osm" <<'PY'
import sys, xml.etree.ElementTree as ET
tree = ET.parse(sys.argv[1])
for way in tree.getroot().iter("way"):
    for tag in way.iter("tag"):
        if tag.get("k") == "name" and tag.get("v") in ("F1-R12", "F1-R15", "F2-R07", "F2-R16"):
            ET.SubElement(way, "tag", k="osmAG:areaType", v="stairs")
            for t in list(way.iter("tag")):
                if t.get("k") == "osmAG:areaType" and t.get("v") != "stairs": way.remove(t)
tree.write(sys.argv[1], encoding="UTF-8", xml_declaration=True)
PY
"$osmag" link-floors "$scratch/merged.osm" -o "$scratch/linked.osm"
"$osmag" render "$scratch/linked.osm" --from 2,2,1 --to 5,10,2 --width 1600 -O -o "$out/merge-floors.png"
"$osmag" export data/campus.osm --geojson --level 1 --leaves -o "$scratch/areas.geojson"
"$osmag" export data/campus.osm --nav2-route-graph --crs wgs84 --level 1 -o "$scratch/graph.geojson"
python3 tools/nav2_graph_picture.py "$scratch/areas.geojson" "$scratch/graph.geojson" "$out/nav2-route-graph.svg"
depot=${OSMAG_GRID_DATA:-../shared/data/grids}/depot.yaml
if [ -f "$depot" ]; then
  "$osmag" generate "$depot" --origin 31.178,121.59 -o "$scratch/depot.osm"
  "$osmag" render "$scratch/depot.osm" --width 1600 -O -o "$out/generate-depot.png"
fi
sist=$(dirname "$real")/SIST_1.osm
if [ -f "$sist" ]; then
  "$osmag" render "$sist" --level 1 --width 1600 -O -o "$out/real-floor-drawn.png"
  "$osmag" rasterize "$sist" --level 1 -o "$scratch/sist1.yaml"
  info=$("$osmag" info "$sist" --json 2>/dev/null || true)  # exit 1: the map has errors
  origin=$(python3 -c 'import json, sys; r = json.loads(sys.argv[1])["root"]; print("{},{}".format(r["lat"], r["lon"]))' "$info")
  "$osmag" generate "$scratch/sist1.yaml" --origin "$origin" -o "$scratch/sist1.osm"
  "$osmag" render "$scratch/sist1.osm" --width 1600 -O -o "$out/real-floor-generated.png"
fi
if [ -f "$real" ]; then
  # Query 1 of ShanghaiTech_merge_2.queries.csv (the paper's kind of route), planned, then drawn.
  route="$scratch/route.json"
  "$osmag" plan "$real" --from-latlon 31.17860395941,121.59029510275,1 \
    --to-latlon 31.17948951096,121.59117248704,2 --json -O -o "$route"
  "$osmag" render "$real" --route "$route" --width 1600 -O -o "$out/real-route.png"
  "$osmag" render "$real" --diagnostics --width 1600 -O -o "$out/real-validation.png"
else
  echo "real map $real not found: skipping its pictures" >&2
fi
