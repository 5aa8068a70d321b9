"""OccupancyGrid, osmag.generate / generate_from_yaml, Map.rasterize and osmag.merge."""

import numpy as np
import pytest

import osmag
from conftest import MapWriter


def two_room_grid():
    """10 x 5 m at 5 cm: a wall at x = 5 m with a 1 m gap, walls all round (True = free)."""
    free = np.ones((100, 200), dtype=bool)
    free[:2, :] = free[-2:, :] = False
    free[:, :2] = free[:, -2:] = False
    free[:, 98:102] = False
    free[40:60, 98:102] = True
    return free


def test_occupancy_grid_from_array():
    cells = np.array([[0, 1, 2], [2, 1, 0]], dtype=np.uint8)
    grid = osmag.OccupancyGrid(cells, 0.1, origin=(1.0, 2.0))
    assert (grid.width, grid.height, grid.resolution, grid.origin) == (3, 2, 0.1, (1.0, 2.0, 0.0))
    assert grid.cells.dtype == np.uint8 and grid.cells.shape == (2, 3)
    assert np.array_equal(grid.cells, cells) and np.array_equal(np.asarray(grid), cells)
    assert (grid.count(osmag.FREE), grid.count(osmag.OCCUPIED), grid.count(osmag.UNKNOWN)) == (2, 2, 2)
    with pytest.raises(ValueError, match="0 \\(free\\)"):
        osmag.OccupancyGrid(np.array([[3]], dtype=np.uint8), 0.1)
    with pytest.raises(TypeError, match="uint8"):
        osmag.OccupancyGrid(np.zeros((2, 2), dtype=np.float32), 0.1)
    with pytest.raises(ValueError):
        osmag.OccupancyGrid(np.zeros((2, 2, 2), dtype=np.uint8), 0.1)
    with pytest.raises(ValueError):
        osmag.OccupancyGrid(np.zeros((0, 4), dtype=np.uint8), 0.1)
    with pytest.raises(ValueError):
        osmag.OccupancyGrid(np.zeros((2, 2), dtype=np.uint8), 0.0)
    with pytest.raises(ValueError):
        osmag.OccupancyGrid(np.zeros((2, 2), dtype=np.uint8), float("nan"))


def test_generate_two_rooms_from_numpy():
    m = osmag.generate(two_room_grid(), 0.05, origin=(0.0, 0.0), level=1, name_prefix="T")
    rooms = [a for a in m.areas if a.type in ("room", "corridor")]
    assert len(rooms) == 2
    assert len(m.passages) == 1
    assert m.levels == [1.0]
    door = m.passages[0]
    assert {door.from_area, door.to_area} == set(rooms)
    assert np.allclose(door.points[:, 0], 5.0, atol=0.11)
    assert abs(door.points[0, 1] - door.points[1, 1]) == pytest.approx(1.0, abs=0.11)
    assert [d for d in m.validate() if d.severity == "error"] == []
    route = osmag.Planner(m).plan((2, 2.5, 1), (8, 2.5, 1))
    assert route.found and route.length_m == pytest.approx(6.0, abs=1e-6)


def test_generate_prunes_cracks_narrower_than_the_spur_width():
    free = two_room_grid()
    free[:, 98:102] = False
    free[40:42, 98:102] = True  # a 10 cm crack through the wall
    pruned = osmag.generate(free, 0.05)
    assert len(pruned.passages) == 0
    assert len([a for a in pruned.areas if a.type in ("room", "corridor")]) == 2
    kept = osmag.generate(free, 0.05, spur_width=0)
    assert len(kept.passages) == 1
    width = np.linalg.norm(kept.passages[0].points[0] - kept.passages[0].points[1])
    assert width == pytest.approx(0.1, abs=1e-9)


def test_generate_checks_its_grid():
    with pytest.raises(TypeError):
        osmag.generate(two_room_grid(), 0.05, bogus_option=1)
    with pytest.raises(TypeError):
        osmag.generate(two_room_grid())  # no resolution
    with pytest.raises(TypeError):
        osmag.generate(two_room_grid().astype(np.int64), 0.05)
    with pytest.raises(ValueError):
        osmag.generate(two_room_grid(), 0.05, door_width=float("nan"))


def test_rasterize_and_back(two_rooms, tmp_path):
    grid = two_rooms.rasterize(1, 0.05)
    assert isinstance(grid, osmag.OccupancyGrid)
    cells = np.asarray(grid)
    assert cells.dtype == np.uint8 and cells.shape == (grid.height, grid.width)
    assert grid.resolution == 0.05
    x0, y0, yaw = grid.origin
    assert yaw == 0.0 and x0 < 0 and y0 < 0
    # Free inside the rooms, a wall between them except at the door.
    def cell(x, y):
        return cells[int((y - y0) / 0.05), int((x - x0) / 0.05)]
    assert cell(5, 2.5) == osmag.FREE and cell(15, 2.5) == osmag.FREE
    assert cell(10.01, 1.0) == osmag.OCCUPIED and cell(10.01, 2.5) == osmag.FREE
    assert x0 == pytest.approx(-0.15) and cell(-0.12, 2.5) == osmag.UNKNOWN
    grid.save(tmp_path / "floor.yaml")
    assert (tmp_path / "floor.pgm").is_file()
    back = osmag.OccupancyGrid.read(tmp_path / "floor.yaml")
    assert np.array_equal(np.asarray(back), cells) and back.origin == pytest.approx(grid.origin)
    with pytest.raises(osmag.WriteError):
        grid.save(tmp_path / "floor.yaml")
    generated = osmag.generate_from_yaml(tmp_path / "floor.yaml", level="1", name_prefix="G")
    assert sum(a.type in ("room", "corridor") for a in generated.areas) == 2
    assert len(generated.passages) == 1
    again = osmag.generate(grid)
    assert again.to_xml() == osmag.generate(grid).to_xml()
    with pytest.raises(ValueError, match="level 2"):
        two_rooms.rasterize(2)
    with pytest.raises(ValueError):
        two_rooms.rasterize(1, resolution=0)
    with pytest.raises(osmag.GridError):
        osmag.OccupancyGrid.read(tmp_path / "missing.yaml")


def test_merge_two_pieces():
    left, right = MapWriter(), MapWriter()
    left.area(-1, [(0, 0), (10, 0), (10, 2), (10, 3), (10, 5), (0, 5)],
              **{"osmAG:areaType": "room", "name": "A", "level": "1"})
    right.area(-1, [(10.01, 0), (20, 0), (20, 5), (10.01, 5), (10.01, 3), (10.01, 2)],
               **{"osmAG:areaType": "room", "name": "B", "level": "1"})
    right.passage(-2, [(10.01, 2), (10.01, 3)], **{"osmAG:from": "A2", "osmAG:to": "B", "level": "1"})
    a, b = osmag.loads(left.text(), source_name="left"), osmag.loads(right.text(), source_name="right")
    merged = osmag.merge([a, b], snap=0.05)
    assert sorted(x.name for x in merged.areas) == ["A", "B"]
    assert len(merged.passages) == 1
    ids = [x.id for x in merged.areas]
    assert len(set(ids)) == 2  # the second -1 was renumbered
    # B's wall nodes moved onto A's within 5 cm: the two rooms share the wall's nodes.
    shared = set(merged.area("A").node_ids) & set(merged.area("B").node_ids)
    assert len(shared) == 4
    unsnapped = osmag.merge([a, b], snap=0.0)
    assert set(unsnapped.area("A").node_ids).isdisjoint(unsnapped.area("B").node_ids)
    with pytest.raises(ValueError):
        osmag.merge([a])
    with pytest.raises(TypeError):
        osmag.merge([a, "b"])
    with pytest.raises(ValueError):
        osmag.merge([a, b], snap=-1)


def test_grid_array_protocol():
    grid = osmag.OccupancyGrid(np.array([[0, 1], [2, 0]], dtype=np.uint8), 0.5)
    assert np.asarray(grid, dtype=np.int16).dtype == np.int16
    assert np.array_equal(np.asarray(grid, dtype=np.int16), [[0, 1], [2, 0]])
    assert grid.origin == (0.0, 0.0, 0.0)
    assert repr(grid) == "<osmag.OccupancyGrid 2 x 2 at 0.5 m>"
