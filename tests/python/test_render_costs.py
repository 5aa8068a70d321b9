"""Map.render_svg / render_png / to_geojson and osmag.traversal_costs."""

import math
import re

import numpy as np
import pytest

import osmag


def count(svg, tag, cls):
    """Elements <tag class="cls ..."> (the SVG's classes, docs/render.md)."""
    return len(re.findall(rf'<{tag} class="{cls}[" ]', svg))


def test_render_svg_counts_areas_and_route(two_rooms):
    svg = two_rooms.render_svg()
    assert svg.startswith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ")
    assert count(svg, "path", "area") == 3
    assert count(svg, "polyline", "passage") == 1
    assert count(svg, "polyline", "route") == 0
    route = osmag.Planner(two_rooms).plan((2, 2.5, 1), (18, 2.5, 1))
    with_route = two_rooms.render_svg(level=1, route=route, width=800)
    assert count(with_route, "polyline", "route") == 1
    assert 'width="800"' in with_route.split(">", 2)[1]
    leaves = two_rooms.render_svg(leaves_only=True, labels=False, legend=False, title="T")
    assert count(leaves, "path", "area") == 2


def test_render_diagnostics(island_map):
    found = island_map.validate()
    svg = island_map.render_svg(diagnostics=True, min_severity="info")
    assert count(svg, "g", "diagnostic") == len(found)
    assert count(island_map.render_svg(diagnostics=found[:1], min_severity="info"), "g", "diagnostic") == 1
    assert count(island_map.render_svg(diagnostics=False), "g", "diagnostic") == 0


def test_render_png_is_png(two_rooms):
    png = two_rooms.render_png(width=400)
    assert isinstance(png, bytes)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width = int.from_bytes(png[16:20], "big")
    assert width == 400


def test_render_bad_arguments(two_rooms, campus_planner):
    with pytest.raises(ValueError, match="level 3"):
        two_rooms.render_svg(level=3)
    with pytest.raises(ValueError):
        two_rooms.render_svg(width=10)
    with pytest.raises(ValueError):
        two_rooms.render_svg(min_severity="fatal")
    with pytest.raises(TypeError):
        two_rooms.render_svg(route="route")
    with pytest.raises(ValueError, match="another map"):
        two_rooms.render_svg(route=campus_planner.plan((2, 2, 1), (58, 10, 2)))
    with pytest.raises(TypeError):
        two_rooms.render_svg(diagnostics=[1, 2])


def test_campus_picture_with_route(campus, campus_planner):
    route = campus_planner.plan((2, 2, 1), (58, 10, 2))
    svg = campus.render_svg(route=route)
    # One run of the route on each floor.
    assert count(svg, "polyline", "route") == 2


def test_to_geojson(two_rooms):
    g = two_rooms.to_geojson()
    assert g["type"] == "FeatureCollection"
    kinds = [f["properties"]["kind"] for f in g["features"]]
    assert kinds == ["area", "area", "area", "passage"]
    a = g["features"][1]
    assert a["id"] == "way/-2" and a["properties"]["name"] == "A" and a["properties"]["parent"] == "way/-1"
    ring = a["geometry"]["coordinates"][0]
    assert ring[0] == ring[-1]
    lon, lat = ring[0]
    assert two_rooms.frame.to_local(lat, lon) == pytest.approx((0, 0), abs=1e-6)
    door = g["features"][3]["properties"]
    assert door["from"] == "way/-2" and door["to"] == "way/-3"
    assert len(two_rooms.to_geojson(leaves_only=True)["features"]) == 3
    assert len(two_rooms.to_geojson(passages=False)["features"]) == 3
    with pytest.raises(ValueError):
        two_rooms.to_geojson(level=5)


def test_traversal_costs_two_rooms(two_rooms):
    costs = osmag.traversal_costs(two_rooms)
    assert len(costs) == 2
    assert [t.area.name for t in costs.areas] == ["A", "B"]
    table = costs["A"]
    assert table.area == two_rooms.area("A")
    assert [p.name for p in table.passages] == ["door"]
    assert table.crossing_points.shape == (1, 2) and table.crossing_points.dtype == np.float64
    assert np.allclose(table.crossing_points, [(10, 2.5)], atol=1e-6)
    assert table.matrix.shape == (1, 1) and table.matrix[0, 0] == 0.0
    assert table.passage_status == [None]
    assert costs.of(two_rooms.area("B")).area.name == "B"
    with pytest.raises(KeyError, match="no cost table"):
        costs["floor"]
    with pytest.raises(KeyError):
        costs["nowhere"]
    with pytest.raises(IndexError):
        table.path(0, 1)


def test_traversal_costs_campus_matrix(campus):
    costs = osmag.traversal_costs(campus)
    # As `osmag costs data/campus.osm` counts them.
    assert len(costs) == 45
    assert costs.stats == {"areas": 45, "areas_with_pairs": 13, "pairs": 209, "unreachable_pairs": 0,
                           "unreachable_by_reason": {}}
    corridor = costs["B1 corridor 1"]
    n = len(corridor)
    m = corridor.matrix
    assert m.shape == (11, 11) and m.dtype == np.float64
    assert m[0, 1] == pytest.approx(4.0, abs=1e-9) and m[0, 5] == pytest.approx(2.5, abs=1e-9)
    assert m[0, 6] == pytest.approx(math.hypot(4, 2.5), abs=1e-9)
    assert np.all(np.diag(m) == 0)
    assert np.allclose(m, m.T)
    # Each cost is the length of its path, and at least the straight distance.
    for i in range(n):
        for j in range(n):
            path = corridor.path(i, j)
            assert path.shape[1] == 2 and path.dtype == np.float64
            length = float(np.sum(np.hypot(*np.diff(path, axis=0).T))) if len(path) > 1 else 0.0
            assert length == pytest.approx(m[i, j], abs=1e-9)
            straight = math.dist(corridor.crossing_points[i], corridor.crossing_points[j])
            assert m[i, j] >= straight - 1e-9
    wide = osmag.traversal_costs(campus, radius=0.3)
    assert wide.radius == 0.3
    assert np.all(wide["B1 corridor 1"].matrix >= m - 1e-9)
    with pytest.raises(ValueError):
        osmag.traversal_costs(campus, radius=-1)
