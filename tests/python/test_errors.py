"""Errors as Python exceptions, and hostile values that must never crash the interpreter."""

import math
import os
import pathlib

import numpy as np
import pytest

import osmag

FIXTURES = pathlib.Path(os.environ.get("OSMAG_FIXTURE_DIR", pathlib.Path(__file__).resolve().parents[1] / "fixtures"))


def test_exception_hierarchy():
    assert issubclass(osmag.ReadError, osmag.Error) and issubclass(osmag.WriteError, osmag.Error)
    assert issubclass(osmag.ProfileError, ValueError) and issubclass(osmag.GridError, ValueError)
    assert issubclass(osmag.RenderError, ValueError) and issubclass(osmag.RasterizeError, ValueError)


def test_read_error_names_file_and_line(tmp_path):
    path = tmp_path / "bad.osm"
    path.write_text("<?xml version='1.0'?>\n<osm version='0.6'>\n  <node id='1' lat='0' lon='0'>\n</osm>\n")
    with pytest.raises(osmag.ReadError) as info:
        osmag.load(path)
    error = info.value
    assert error.file == str(path)
    assert error.line == 4
    assert str(error).startswith(f"{path}:4: ")
    assert "malformed XML" in error.problem


def test_missing_file_is_a_read_error(tmp_path):
    with pytest.raises(osmag.ReadError, match="no-such.osm"):
        osmag.load(tmp_path / "no-such.osm")


@pytest.mark.parametrize("name", ["not_xml.osm", "truncated.osm", "billion_laughs.osm", "xxe.osm", "empty.osm",
                                  "wrong_root.osm", "non_utf8.osm"])
def test_adversarial_files_raise_read_error(name):
    with pytest.raises(osmag.ReadError):
        osmag.load(FIXTURES / "adversarial" / name)


@pytest.mark.parametrize("name", ["bad_coordinates.osm", "all_nodes_identical.osm", "collinear.osm", "level_abc.osm",
                                  "self_parent.osm", "passage_node_counts.osm",
                                  "duplicate_node_different_position.osm"])
def test_adversarial_maps_load_validate_plan_and_draw(name):
    m = osmag.load(FIXTURES / "adversarial" / name)
    found = m.validate()
    assert all(d.code for d in found)
    planner = osmag.Planner(m)
    for level in m.levels:
        planner.plan((0, 0, level), (1, 1, level))
        m.render_svg(level=level)
    m.to_geojson()
    osmag.traversal_costs(m)


def test_hostile_loads_text():
    for text in ["", "\0", "<osm", "<osm version='0.6'>\0</osm>", b"\xff\xfe<osm/>", "<osm/>" * 3]:
        with pytest.raises(osmag.ReadError):
            osmag.loads(text)
    with pytest.raises(TypeError):
        osmag.loads(42)
    empty = osmag.loads("<osm version='0.6'></osm>")
    assert empty.areas == [] and empty.levels == []


def test_bad_paths(two_rooms):
    with pytest.raises(TypeError):
        osmag.load(42)
    with pytest.raises(ValueError, match="null"):
        osmag.load("a\0b.osm")
    with pytest.raises(osmag.ReadError, match="bytes.osm"):
        osmag.load(b"bytes.osm")  # bytes are a path too, as for open()
    with pytest.raises(ValueError):
        two_rooms.save("x\0y")


def test_lone_surrogates_are_value_errors(two_rooms, tmp_path):
    planner = osmag.Planner(two_rooms)
    for call in [lambda: two_rooms.area("\udcff"), lambda: osmag.loads("\udcff"), lambda: two_rooms.validate("\udcff"),
                 lambda: planner.block("\udcff"),
                 lambda: osmag.generate(np.ones((4, 4), bool), 0.05, level="\udcff")]:
        with pytest.raises(ValueError):
            call()
    # A surrogate-escaped file name is a file name (os.fsencode), as open() takes it.
    odd = tmp_path / "\udcff.osm"  # the file name is the byte 0xff, not UTF-8
    with pytest.raises(osmag.ReadError) as info:
        osmag.load(str(odd))
    assert info.value.file == str(odd) and "\ufffd.osm" in str(info.value)
    two_rooms.save(odd)
    m = osmag.load(os.fsencode(odd))
    assert m.area("A").name == "A"
    assert m.path == str(odd) and "\ufffd.osm" in repr(m)
    assert all(d.file == str(odd) for d in osmag.load(odd).validate())


def test_bad_references(two_rooms):
    for ref in ["", "way/", "way/abc", "way/99999999999999999999", "\u00e9\u00e8", "way/-4"]:
        with pytest.raises(KeyError):
            two_rooms.area(ref)
    with pytest.raises(ValueError):
        two_rooms.area("A\0")
    with pytest.raises(TypeError):
        two_rooms.area(None)
    with pytest.raises(TypeError):
        two_rooms.area(1.5)


@pytest.mark.parametrize("bad, error", [
    ((math.nan, 0, 1), ValueError), ((0, math.inf, 1), ValueError), ((0, 0, math.nan), ValueError),
    ((1, 2), ValueError), ((1, 2, 3, 4), ValueError), ((1, 2, 7), ValueError), (("a", 2, 1), TypeError),
    ("abc", TypeError), (None, TypeError), (42, TypeError), ((None, 1, 1), TypeError), ((1e308 * 10, 0, 1), ValueError),
])
def test_bad_places(two_rooms, bad, error):
    planner = osmag.Planner(two_rooms)
    with pytest.raises(error):
        planner.plan(bad, (2, 2, 1))
    with pytest.raises(error):
        planner.plan((2, 2, 1), bad)


def test_unknown_level_names_the_levels(two_rooms):
    with pytest.raises(ValueError, match=r"level 7 is not a level of the map \(levels 1\)"):
        osmag.Planner(two_rooms).plan((2, 2, 7), (3, 3, 1))


def test_plan_many_bad_arrays(two_rooms):
    planner = osmag.Planner(two_rooms)
    good = np.array([[2, 2, 1]], dtype=float)
    with pytest.raises(ValueError, match="shape"):
        planner.plan_many(np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="shape"):
        planner.plan_many(np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match="same number"):
        planner.plan_many(good, np.repeat(good, 2, axis=0))
    with pytest.raises(TypeError):
        planner.plan_many(np.array([["a", "b", "c"]]), good)
    with pytest.raises(TypeError):
        planner.plan_many(np.array([[1 + 1j, 2, 1]]), good)
    with pytest.raises(ValueError, match=r"starts\[1\]"):
        planner.plan_many(np.array([[2, 2, 1], [math.nan, 2, 1]]), np.repeat(good, 2, axis=0))
    with pytest.raises(ValueError, match=r"goals\[0\]: level 3"):
        planner.plan_many(good, np.array([[2, 2, 3]]))
    with pytest.raises(ValueError):
        planner.plan_many(good, good, threads=-1)
    # Non-contiguous and big-endian arrays are fine.
    wide = np.array([[2, 0, 2, 0, 1, 0]], dtype=">f8")[:, ::2]
    assert planner.plan_many(wide, good)[0].found


def test_bad_planner_arguments(two_rooms):
    with pytest.raises(TypeError):
        osmag.Planner(None)
    with pytest.raises(ValueError):
        osmag.Planner(two_rooms, snap_distance_m=-1)
    with pytest.raises(ValueError):
        osmag.Planner(two_rooms, snap_distance_m=math.nan)
    planner = osmag.Planner(two_rooms)
    with pytest.raises(TypeError):
        planner.block(None)
    with pytest.raises(KeyError):
        planner.unblock("")


def test_hostile_grids_and_options(two_rooms):
    # Degenerate grids give a map (one area at most), never a crash.
    for cells in [np.ones((1, 1), bool), np.zeros((5, 5), bool), np.full((50, 50), osmag.UNKNOWN, np.uint8)]:
        m = osmag.generate(cells, 0.05)
        assert len(m.areas) <= 1 and m.passages == []
    with pytest.raises(ValueError, match="one number"):
        osmag.generate(np.ones((40, 40), bool), 0.05, level="abc")
    with pytest.raises(ValueError, match="door width"):
        osmag.generate(np.ones((40, 40), bool), 0.05, door_width=-1)
    with pytest.raises(ValueError, match="out of range"):
        osmag.generate(np.ones((40, 40), bool), 0.05, geo_origin=(91, 0))
    with pytest.raises(TypeError):
        osmag.generate(np.ones((40, 40), bool), 0.05, level=None)
    with pytest.raises(osmag.RasterizeError, match="limit"):
        two_rooms.rasterize(1, 1e-9)
    with pytest.raises(ValueError):
        two_rooms.rasterize(float("nan"))
    with pytest.raises(ValueError, match="30000"):
        osmag.OccupancyGrid(np.zeros((1, 30001), np.uint8), 0.05)


@pytest.mark.parametrize("cls", ["Map", "Area", "Passage", "Route", "Diagnostic", "RootNode", "AreaCosts",
                                 "TraversalCosts", "CostTable"])
def test_handles_cannot_be_made_empty(cls):
    # Only the library makes these (each holds its map): no half-made object to crash on.
    with pytest.raises(TypeError):
        getattr(osmag, cls)()


def test_objects_do_not_pickle(two_rooms):
    import pickle

    for obj in [two_rooms, two_rooms.area("A"), osmag.Planner(two_rooms)]:
        with pytest.raises(TypeError):
            pickle.dumps(obj)
