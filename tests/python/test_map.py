"""osmag.load / loads, Map, Area, Passage, Frame: the model from Python."""

import gc
import math
import pathlib

import numpy as np
import pytest

import osmag
from conftest import ORIGIN, two_rooms_text


def test_version_is_the_project_version():
    cmake = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    line = next(l for l in cmake.splitlines() if l.startswith("project(osmag VERSION"))
    assert osmag.__version__ == line.split()[2]


def test_load_counts_and_levels(two_rooms):
    assert [a.ref for a in two_rooms.areas] == ["way/-1", "way/-2", "way/-3"]
    assert [p.ref for p in two_rooms.passages] == ["way/-4"]
    assert two_rooms.levels == [1.0]
    assert [a.name for a in two_rooms.root_areas] == ["floor"]
    assert [a.name for a in two_rooms.leaves] == ["A", "B"]
    assert two_rooms.diagnostics == []


def test_loads_matches_load(two_rooms):
    m = osmag.loads(two_rooms_text(), source_name="two.osm")
    assert m.path == "two.osm"
    assert [a.name for a in m.areas] == [a.name for a in two_rooms.areas]
    assert osmag.loads(two_rooms_text().encode()).areas[1].name == "A"


def test_area_properties(two_rooms):
    a = two_rooms.area("A")
    assert a.ref == "way/-2" and a.id == -2
    assert a.osmag_id == "R-A"
    assert a.type == "room"
    assert a.levels == [1.0] and a.level_text == "1"
    assert a.height == 3.5
    assert a.parent.name == "floor"
    assert a.children == []
    assert a.is_leaf and a.closed
    assert a.tags == {"osmAG:type": "area", "osmAG:areaType": "room", "name": "A", "osmAG:id": "R-A",
                      "level": "1", "osmAG:parent": "floor", "height": "3.5"}
    assert [p.name for p in a.passages] == ["door"]
    floor = two_rooms.area("floor")
    assert floor.type == "structure" and not floor.is_leaf
    assert [c.name for c in floor.children] == ["A", "B"]
    assert floor.parent is None and floor.height is None


def test_polygon_is_float64_n_by_2_in_local_metres(two_rooms):
    polygon = two_rooms.area("A").polygon
    assert polygon.dtype == np.float64 and polygon.shape == (6, 2)
    expected = np.array([(0, 0), (10, 0), (10, 2), (10, 3), (10, 5), (0, 5)], dtype=float)
    assert np.allclose(polygon, expected, atol=1e-6)
    polygon[0, 0] = 99.0  # a copy: the map does not change
    assert two_rooms.area("A").polygon[0, 0] == pytest.approx(0.0, abs=1e-6)


def test_passage_properties(two_rooms):
    door = two_rooms.passage("door")
    assert door.ref == "way/-4" and door.osmag_id == "D-AB"
    assert door.from_area == two_rooms.area("A") and door.to_area == two_rooms.area("B")
    assert door.from_text == "A" and door.to_text == "B"
    assert door.level == 1.0 and door.levels == [1.0]
    assert door.points.shape == (2, 2) and door.points.dtype == np.float64
    assert np.allclose(door.points, [(10, 2), (10, 3)], atol=1e-6)
    assert door.tags["osmAG:from"] == "A"


def test_area_resolves_references_like_the_cli(two_rooms):
    a = two_rooms.area("A")
    assert two_rooms.area("way/-2") == a
    assert two_rooms.area("R-A") == a
    assert two_rooms.area(-2) == a
    assert two_rooms.area("-2") == a
    assert hash(two_rooms.area("R-A")) == hash(a)
    assert a != two_rooms.area("B")
    with pytest.raises(KeyError, match="no area or passage"):
        two_rooms.area("nowhere")
    with pytest.raises(KeyError, match="no area"):
        two_rooms.area("door")  # a passage, not an area
    with pytest.raises(KeyError):
        two_rooms.passage("A")


def test_ambiguous_name_is_a_key_error(tmp_path):
    text = two_rooms_text().replace("v='B'", "v='A'")
    m = osmag.loads(text)
    with pytest.raises(KeyError, match="ambiguous"):
        m.area("A")
    assert m.area("way/-3").name == "A"


def test_root_and_frame(two_rooms):
    root = two_rooms.root
    assert root.ref == "node/-1" and (root.lat, root.lon) == ORIGIN
    frame = two_rooms.frame
    assert frame.origin == ORIGIN
    x, y = frame.to_local(*ORIGIN)
    assert (x, y) == (0.0, 0.0)
    lat, lon = frame.to_latlon(10.0, 5.0)
    assert frame.to_local(lat, lon) == pytest.approx((10.0, 5.0), abs=1e-9)
    assert lat > ORIGIN[0] and lon > ORIGIN[1]
    # 1e-5 degrees of latitude is about 1.1 m here.
    assert frame.to_local(ORIGIN[0] + 1e-5, ORIGIN[1])[1] == pytest.approx(1.1085, abs=1e-3)


def test_map_without_root_takes_origin():
    text = two_rooms_text().replace(" root='true'", "").replace("<tag k='name' v='root' />", "")
    m = osmag.loads(text, origin=ORIGIN)
    assert m.root is None
    assert np.allclose(m.area("A").polygon[1], (10, 0), atol=1e-6)


def test_elevation_uses_heights(two_rooms):
    assert two_rooms.elevation(0) == 0.0
    assert two_rooms.elevation(1) == 3.0  # floor 0's height: the default
    assert two_rooms.elevation(2) == pytest.approx(6.5)  # + floor 1's (3.5 on A)


def test_save_is_lossless_and_atomic(two_rooms, two_rooms_path, tmp_path):
    out = tmp_path / "copy.osm"
    two_rooms.save(out)
    assert out.read_bytes() == two_rooms_path.read_bytes()
    with pytest.raises(osmag.WriteError, match="exists"):
        two_rooms.save(out)
    two_rooms.save(str(out), overwrite=True)
    assert out.read_bytes() == two_rooms_path.read_bytes()
    with pytest.raises(osmag.WriteError):
        two_rooms.save(tmp_path / "no" / "such" / "folder.osm")
    assert two_rooms.to_xml() == two_rooms_path.read_text()


def test_campus_round_trip_is_byte_identical(campus, tmp_path):
    out = tmp_path / "campus.osm"
    campus.save(out)
    assert out.read_bytes() == pathlib.Path(campus.path).read_bytes()


def test_campus_counts(campus):
    # As `osmag info data/campus.osm` counts them.
    assert len(campus.areas) == 52
    assert len(campus.passages) == 46
    assert len(campus.leaves) == 45
    types = [a.type for a in campus.areas]
    assert (types.count("room"), types.count("corridor"), types.count("structure")) == (32, 5, 7)
    assert (types.count("stairs"), types.count("elevator")) == (4, 4)
    assert campus.levels == [1.0, 2.0]
    assert len({a.ref for a in campus.areas}) == 52
    assert campus.area("B1-F1-S1").ref == "way/-5"
    assert all(a.polygon.shape[1] == 2 for a in campus.areas)


def test_objects_keep_their_map_alive(tmp_path):
    path = tmp_path / "m.osm"
    path.write_text(two_rooms_text())
    m = osmag.load(path)
    area = m.area("A")
    door = m.passage("door")
    frame = m.frame
    del m
    gc.collect()
    assert area.name == "A"
    assert area.parent.name == "floor"
    assert door.to_area.name == "B"
    assert area.map.area("B").name == "B"
    assert frame.to_local(*ORIGIN) == (0.0, 0.0)
    assert np.allclose(area.polygon[1], (10, 0), atol=1e-6)


def test_frame_standalone_and_bad_values():
    frame = osmag.Frame(31.0, 121.0)
    assert frame.to_local(31.0, 121.0) == (0.0, 0.0)
    with pytest.raises(ValueError):
        osmag.Frame(91.0, 0.0)
    with pytest.raises(ValueError):
        osmag.Frame(math.nan, 0.0)
    with pytest.raises(ValueError):
        frame.to_local(95.0, 0.0)
    with pytest.raises(ValueError):
        frame.to_latlon(math.inf, 0.0)
    with pytest.raises(TypeError):
        frame.to_local("31", 121.0)


def test_areas_compare_with_anything(two_rooms):
    a = two_rooms.area("A")
    assert a != None  # noqa: E711 (the comparison itself is under test)
    assert not (a == "A")
    assert a in [None, "x", a]
    assert two_rooms.passage("door") != a
    assert {a, two_rooms.area("R-A"), two_rooms.area("B")} == {a, two_rooms.area("B")}
    assert repr(a) == "<osmag.Area way/-2 'A' room level 1>"


def test_frame_converts_arrays(two_rooms):
    frame = two_rooms.frame
    xy = np.array([(0.0, 0.0), (10.0, 5.0), (-3.5, 2.25)])
    latlon = frame.to_latlon(xy)
    assert latlon.shape == (3, 2) and latlon.dtype == np.float64
    assert tuple(latlon[1]) == frame.to_latlon(10.0, 5.0)
    assert np.allclose(frame.to_local(latlon), xy, atol=1e-9)
    assert frame.to_local([[31.0, 121.0]]).tolist() == [[0.0, 0.0]]
    assert frame.to_local(np.zeros((0, 2))).shape == (0, 2)
    with pytest.raises(ValueError, match="row 1"):
        frame.to_local([[31.0, 121.0], [91.0, 0.0]])
    with pytest.raises(ValueError, match="shape"):
        frame.to_latlon(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="row 0"):
        frame.to_latlon([[math.nan, 0.0]])


def test_areas_on_level(campus):
    first = campus.areas_on_level(1)
    second = campus.areas_on_level(2)
    assert all(1.0 in a.levels for a in first) and all(2.0 in a.levels for a in second)
    assert (len(first), len(second)) == (28, 27)
    assert first == [a for a in campus.areas if 1.0 in a.levels]
    assert campus.areas_on_level(7) == []
    with pytest.raises(ValueError):
        campus.elevation(math.nan)
