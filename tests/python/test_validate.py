"""Map.validate: the validator's diagnostics, with the codes of `osmag validate`."""

import collections
import os
import pathlib

import pytest

import osmag

FIXTURES = pathlib.Path(os.environ.get("OSMAG_FIXTURE_DIR", pathlib.Path(__file__).resolve().parents[1] / "fixtures"))


def test_clean_maps_have_no_findings(two_rooms, campus):
    assert two_rooms.validate() == []
    assert campus.validate() == []


def test_isolated_area_is_reported(island_map):
    found = island_map.validate()
    codes = collections.Counter(d.code for d in found)
    assert codes["graph.isolated_area"] == 1
    isolated = next(d for d in found if d.code == "graph.isolated_area")
    assert isolated.elements == ["way/-5"]
    assert isolated.severity == "warning"
    d = isolated.to_dict()
    assert d["code"] == "graph.isolated_area" and d["elements"] == ["way/-5"]
    assert set(d) == {"code", "severity", "message", "elements", "file", "line", "location", "values"}


@pytest.mark.parametrize("code", ["reference.dangling", "hierarchy.child_outside_parent", "area.self_intersection",
                                  "passage.same_area", "osm.duplicate_id", "level.unparseable"])
def test_fixture_of_each_code_reports_it(code):
    m = osmag.load(FIXTURES / "validation" / f"{code}.osm")
    found = m.validate()
    assert code in {d.code for d in found}
    first = next(d for d in found if d.code == code)
    assert first.line > 0
    assert first.file.endswith(f"{code}.osm")
    assert first.message


def test_check_patterns_filter(island_map):
    assert [d.code for d in island_map.validate("graph.*")] == ["graph.isolated_area"]
    assert island_map.validate(["-graph.*"]) == []
    assert island_map.validate("hierarchy.*") == []


def test_location_and_values():
    m = osmag.load(FIXTURES / "validation" / "hierarchy.child_outside_parent.osm")
    d = next(d for d in m.validate() if d.code == "hierarchy.child_outside_parent")
    assert d.location is not None
    x, y, level = d.location
    assert isinstance(x, float) and isinstance(level, str)
    assert all(isinstance(v, float) for v in d.values.values())


def test_real_map_counts_match_the_cli(real_map):
    # `osmag validate ShanghaiTech_merge_2.osm --json`, counted by code.
    expected = {"area.near_duplicate_node": 2, "area.repeated_vertex": 1, "graph.disconnected": 4,
                "graph.isolated_area": 42, "hierarchy.child_outside_parent": 34, "hierarchy.leaf_type_parent": 1,
                "hierarchy.level_mismatch": 3, "overlap.contained": 238, "overlap.unrelated": 7,
                "passage.child_parent": 2, "passage.node_off_boundary": 10, "passage.not_on_shared_boundary": 6,
                "reference.dangling": 58, "vertical.unlinked": 10}
    found = real_map.validate()
    assert dict(collections.Counter(d.code for d in found)) == expected
    severities = collections.Counter(d.severity for d in found)
    assert (severities["error"], severities["warning"], severities["info"]) == (107, 70, 241)


def test_bad_arguments(two_rooms):
    with pytest.raises(TypeError):
        two_rooms.validate(42)
    with pytest.raises(ValueError):
        two_rooms.validate(outside_tolerance_m=-1)
    with pytest.raises(ValueError):
        two_rooms.validate("a\0b")


def test_check_catalog_lists_codes():
    codes = [c["code"] for c in osmag.check_catalog()]
    assert "hierarchy.child_outside_parent" in codes and "reference.dangling" in codes
    assert len(codes) == len(set(codes))


def test_diagnostics_geojson(island_map, campus):
    layer = island_map.diagnostics_geojson()
    assert layer["type"] == "FeatureCollection"
    (feature,) = layer["features"]
    assert feature["properties"]["code"] == "graph.isolated_area"
    assert feature["properties"]["elements"] == ["way/-5"]
    assert campus.diagnostics_geojson()["features"] == []
    assert island_map.diagnostics_geojson([])["features"] == []
    with pytest.raises(TypeError):
        island_map.diagnostics_geojson(["x"])
