"""Fixtures of the osmag Python tests: tiny maps written into tmp_path, the bundled
campus, and the real maps of ../shared/data/real (skipped when absent)."""

import os
import pathlib

import pytest

import osmag

REPO = pathlib.Path(__file__).resolve().parents[2]
ORIGIN = (31.0, 121.0)


def data_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("OSMAG_DATA_DIR", REPO / "data"))


def real_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("OSMAG_REAL_DATA", REPO.parent / "shared" / "data" / "real"))


class MapWriter:
    """Writes osmAG XML from local coordinates: nodes at (x, y) metres from ORIGIN (one node
    per distinct point, so neighbouring areas share their walls' nodes)."""

    def __init__(self, origin=ORIGIN):
        self.frame = osmag.Frame(*origin)
        self.nodes = {}
        self.ways = []
        lat, lon = origin
        self.root = f"  <node id='-1' lat='{lat!r}' lon='{lon!r}' root='true'>\n    <tag k='name' v='root' />\n  </node>\n"

    def node(self, point):
        if point not in self.nodes:
            self.nodes[point] = -1000 - len(self.nodes)
        return self.nodes[point]

    def way(self, way_id, points, tags, closed):
        refs = [self.node(p) for p in points]
        if closed:
            refs.append(refs[0])
        self.ways.append((way_id, refs, tags))

    def area(self, way_id, points, **tags):
        self.way(way_id, points, {"osmAG:type": "area", **tags}, closed=True)

    def passage(self, way_id, points, **tags):
        self.way(way_id, points, {"osmAG:type": "passage", **tags}, closed=False)

    def text(self):
        out = ["<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='osmag tests'>\n", self.root]
        for (x, y), node_id in self.nodes.items():
            lat, lon = self.frame.to_latlon(x, y)
            out.append(f"  <node id='{node_id}' lat='{lat!r}' lon='{lon!r}' />\n")
        for way_id, refs, tags in self.ways:
            out.append(f"  <way id='{way_id}'>\n")
            out.extend(f"    <nd ref='{r}' />\n" for r in refs)
            out.extend(f"    <tag k='{k.replace('_', ':', 1) if k.startswith('osmAG_') else k}' v='{v}' />\n"
                       for k, v in tags.items())
            out.append("  </way>\n")
        out.append("</osm>\n")
        return "".join(out)


def two_rooms_text(island=False):
    """Floor 'floor' (22 x 7 m, level 1) holding rooms A (x 0..10, osmAG:id R-A) and
    B (x 10..20), joined by the door 'door' (osmAG:id D-AB) from (10, 2) to (10, 3). With
    `island`, a room Z at x 30..35 that nothing reaches."""
    w = MapWriter()
    w.area(-1, [(-1, -1), (21, -1), (21, 6), (-1, 6)], **{"osmAG:areaType": "structure", "name": "floor", "level": "1"})
    w.area(-2, [(0, 0), (10, 0), (10, 2), (10, 3), (10, 5), (0, 5)],
           **{"osmAG:areaType": "room", "name": "A", "osmAG:id": "R-A", "level": "1", "osmAG:parent": "floor",
              "height": "3.5"})
    w.area(-3, [(10, 0), (20, 0), (20, 5), (10, 5), (10, 3), (10, 2)],
           **{"osmAG:areaType": "room", "name": "B", "level": "1", "osmAG:parent": "floor"})
    w.passage(-4, [(10, 2), (10, 3)],
              **{"name": "door", "osmAG:id": "D-AB", "osmAG:from": "A", "osmAG:to": "B", "level": "1"})
    if island:
        w.area(-5, [(30, 0), (35, 0), (35, 5), (30, 5)], **{"osmAG:areaType": "room", "name": "Z", "level": "1"})
    return w.text()


@pytest.fixture
def two_rooms_path(tmp_path):
    path = tmp_path / "two_rooms.osm"
    path.write_text(two_rooms_text(), encoding="utf-8")
    return path


@pytest.fixture
def two_rooms(two_rooms_path):
    return osmag.load(two_rooms_path)


@pytest.fixture
def island_map(tmp_path):
    path = tmp_path / "island.osm"
    path.write_text(two_rooms_text(island=True), encoding="utf-8")
    return osmag.load(path)


@pytest.fixture(scope="session")
def campus():
    return osmag.load(data_dir() / "campus.osm")


@pytest.fixture(scope="session")
def campus_planner(campus):
    return osmag.Planner(campus)


@pytest.fixture(scope="session")
def real_map_path():
    path = real_dir() / "ShanghaiTech_merge_2.osm"
    if not path.is_file():
        pytest.skip(f"real map {path} not found (set OSMAG_REAL_DATA_DIR)")
    return path


@pytest.fixture(scope="session")
def real_map(real_map_path):
    return osmag.load(real_map_path)


@pytest.fixture(scope="session")
def real_planner(real_map):
    return osmag.Planner(real_map)


@pytest.fixture(scope="session")
def real_queries(real_map_path):
    import csv

    path = real_map_path.with_name("ShanghaiTech_merge_2.queries.csv")
    if not path.is_file():
        pytest.skip(f"{path} not found")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# The real maps' tests run as a ctest test of their own (tests/python/CMakeLists.txt:
# `-m real`), which ctest reports as skipped, not passed, when the maps are absent.
def pytest_configure(config):
    config.addinivalue_line("markers", "real: needs the real maps of ../shared/data/real")


def pytest_collection_modifyitems(config, items):
    for item in items:
        if {"real_map_path", "real_queries"} & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.real)


def pytest_sessionfinish(session, exitstatus):
    if session.config.getoption("-m") == "real" and not (real_dir() / "ShanghaiTech_merge_2.osm").is_file():
        session.exitstatus = 77
