#!/usr/bin/env python3
"""Draws a floor's areas and its Nav2 route graph as SVG (docs/interop.md's picture).

Usage: tools/nav2_graph_picture.py AREAS.geojson GRAPH.geojson OUT.svg
AREAS: `osmag export MAP --geojson --level L --leaves`; GRAPH: `osmag export MAP
--nav2-route-graph --crs wgs84 --level L`. Both in WGS84; drawn in a local equirectangular
projection (metres), north up. Python's standard library only.
"""
import json
import math
import sys


def main(areas_path, graph_path, out_path):
    areas = json.load(open(areas_path))["features"]
    graph = json.load(open(graph_path))["features"]
    points = [c for f in areas if f["geometry"]["type"] == "Polygon" for c in f["geometry"]["coordinates"][0]]
    lon0 = sum(p[0] for p in points) / len(points)
    lat0 = sum(p[1] for p in points) / len(points)
    k = math.cos(math.radians(lat0)) * 111320.0

    def xy(p):
        return ((p[0] - lon0) * k, (p[1] - lat0) * 110540.0)

    xs = [xy(p)[0] for p in points]
    ys = [xy(p)[1] for p in points]
    scale, margin = 1400.0 / (max(xs) - min(xs)), 10.0
    width = (max(xs) - min(xs)) * scale + 2 * margin
    height = (max(ys) - min(ys)) * scale + 2 * margin

    def px(p):
        x, y = xy(p)
        return "%.1f,%.1f" % ((x - min(xs)) * scale + margin, (max(ys) - y) * scale + margin)

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (width, height),
           '<rect width="100%" height="100%" fill="white"/>']
    for f in areas:
        if f["geometry"]["type"] != "Polygon":
            continue
        kind = f["properties"].get("osmAG:areaType", "")
        fill = {"corridor": "#dde8f3", "stairs": "#e5d9f2", "elevator": "#e5d9f2"}.get(kind, "#fbe3bf")
        ring = " ".join(px(p) for p in f["geometry"]["coordinates"][0])
        out.append('<polygon points="%s" fill="%s" stroke="#555" stroke-width="1"/>' % (ring, fill))
    for f in graph:
        if f["geometry"]["type"] == "LineString":
            line = " ".join(px(p) for p in f["geometry"]["coordinates"])
            out.append('<polyline points="%s" fill="none" stroke="#1f5fbf" stroke-width="0.8" '
                       'stroke-opacity="0.45"/>' % line)
    for f in graph:
        if f["geometry"]["type"] == "Point":
            x, y = px(f["geometry"]["coordinates"]).split(",")
            out.append('<circle cx="%s" cy="%s" r="3" fill="#c0392b"/>' % (x, y))
    out.append("</svg>")
    open(out_path, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
