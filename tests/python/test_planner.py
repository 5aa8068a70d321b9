"""osmag.Planner: plan, plan_many, threads, blocking, profiles, on tiny maps and the campus."""

import concurrent.futures
import json
import math

import numpy as np
import pytest

import osmag


def test_straight_route_through_the_door(two_rooms):
    route = osmag.Planner(two_rooms).plan((2, 2.5, 1), (18, 2.5, 1))
    assert route.found and route
    assert route.reason == "plan.found"
    assert route.length_m == pytest.approx(16.0, abs=1e-6)
    assert route.time_s == pytest.approx(16.0 / 1.4, abs=1e-6)  # pedestrian: 1.4 m/s
    assert route.climbed_m == 0.0
    assert [a.name for a in route.areas] == ["A", "B"]
    assert [p.name for p in route.passages] == ["door"]
    assert route.start_area.name == "A" and route.goal_area.name == "B"
    path = route.path
    assert path.dtype == np.float64 and path.ndim == 2 and path.shape[1] == 4
    assert np.allclose(path[0], (2, 2.5, 3.0, 1), atol=1e-6)
    assert np.allclose(path[-1], (18, 2.5, 3.0, 1), atol=1e-6)


def test_route_is_pulled_to_the_door_post(two_rooms):
    route = osmag.Planner(two_rooms).plan((2, 1, 1), (18, 1, 1))
    # Through the door's end (10, 2), not its midpoint.
    assert route.length_m == pytest.approx(2 * math.hypot(8, 1), abs=1e-6)
    assert route.unrefined_length_m == pytest.approx(2 * math.hypot(8, 1.5), abs=1e-6)
    assert route.cost == pytest.approx(2 * math.hypot(8, 1.5) / 1.4, abs=1e-6)
    assert route.refinement == "funnel"
    unrefined = osmag.Planner(two_rooms, refine=False).plan((2, 1, 1), (18, 1, 1))
    assert unrefined.length_m == pytest.approx(2 * math.hypot(8, 1.5), abs=1e-6)
    assert unrefined.refinement == "none"


def test_no_route_and_outside(island_map):
    planner = osmag.Planner(island_map)
    route = planner.plan((2, 2, 1), (32, 2, 1))
    assert not route.found and not route
    assert route.reason == "plan.no_route"
    assert route.length_m is None and route.cost is None and route.time_s is None
    assert route.path.shape == (0, 4)
    assert route.areas == []
    outside = planner.plan((-50, -50, 1), (2, 2, 1))
    assert outside.reason == "plan.start_outside_map"
    assert outside.start_area is None


def test_locate(two_rooms):
    planner = osmag.Planner(two_rooms)
    assert planner.locate((5, 2, 1)).name == "A"
    assert planner.locate((15, 2, 1)).name == "B"
    assert planner.locate((50, 2, 1)) is None


def test_latlon_places(two_rooms):
    planner = osmag.Planner(two_rooms)
    start = two_rooms.frame.to_latlon(2, 2.5)
    goal = two_rooms.frame.to_latlon(18, 2.5)
    route = planner.plan((*start, 1), (*goal, 1), latlon=True)
    assert route.length_m == pytest.approx(16.0, abs=1e-6)
    with pytest.raises(ValueError, match="latitude"):
        planner.plan((95, 0, 1), (*goal, 1), latlon=True)


def test_block_and_unblock(two_rooms):
    planner = osmag.Planner(two_rooms)
    assert planner.block("door") == ["way/-4"]
    assert planner.plan((2, 2.5, 1), (18, 2.5, 1)).reason == "plan.start_isolated"  # A has no other door
    assert planner.unblock("D-AB") == ["way/-4"]
    assert planner.plan((2, 2.5, 1), (18, 2.5, 1)).found
    assert planner.block("B") == ["way/-3"]
    assert planner.plan((2, 2.5, 1), (18, 2.5, 1)).reason == "plan.goal_area_forbidden"
    planner.unblock_all()
    assert planner.plan((2, 2.5, 1), (18, 2.5, 1)).found
    with pytest.raises(KeyError):
        planner.block("no such door")


def test_to_dict_and_geojson(two_rooms):
    route = osmag.Planner(two_rooms).plan((2, 2.5, 1), (18, 2.5, 1))
    d = route.to_dict()
    assert d["found"] is True and d["areas"] == ["way/-2", "way/-3"] and d["area_names"] == ["A", "B"]
    assert d["passages"] == ["way/-4"] and d["passage_names"] == ["door"]
    assert d["length_m"] == pytest.approx(16.0, abs=1e-6)
    assert d["start"] == {"area": "way/-2"} and d["goal"] == {"area": "way/-3"}
    json.dumps(d)
    g = route.to_geojson()
    assert g["type"] == "FeatureCollection"
    line, start, goal = g["features"]
    assert line["geometry"]["type"] == "LineString"
    assert len(line["geometry"]["coordinates"][0]) == 3  # lon, lat, z
    assert line["properties"]["length_m"] == pytest.approx(16.0, abs=1e-6)
    assert start["properties"]["role"] == "start" and goal["properties"]["role"] == "goal"
    lon, lat, z = start["geometry"]["coordinates"]
    assert two_rooms.frame.to_local(lat, lon) == pytest.approx((2, 2.5), abs=1e-6)


def test_profiles(two_rooms, tmp_path):
    assert osmag.builtin_profiles() == ["pedestrian", "wheeled", "legged"]
    assert osmag.Planner(two_rooms).profile == "pedestrian"
    slow = osmag.Planner(two_rooms, {"extends": "pedestrian", "name": "slow", "speed_mps": 0.5})
    assert slow.profile == "slow"
    assert slow.plan((2, 2.5, 1), (18, 2.5, 1)).time_s == pytest.approx(32.0, abs=1e-6)
    path = tmp_path / "fast.json"
    path.write_text(json.dumps({"name": "fast", "speed_mps": 2.0}))
    fast = osmag.Planner(two_rooms, path)
    assert fast.plan((2, 2.5, 1), (18, 2.5, 1)).time_s == pytest.approx(8.0, abs=1e-6)
    with pytest.raises(osmag.ProfileError):
        osmag.Planner(two_rooms, {"speed_mps": -1})
    with pytest.raises(osmag.ProfileError):
        osmag.Planner(two_rooms, {"no_such_key": 1})
    with pytest.raises(ValueError):  # ProfileError is a ValueError
        osmag.Planner(two_rooms, "no-such-profile")
    with pytest.raises(TypeError):
        osmag.Planner(two_rooms, 42)


def test_plan_many_matches_plan(two_rooms):
    planner = osmag.Planner(two_rooms)
    starts = np.array([(2, 2.5, 1), (2, 1, 1), (15, 4, 1), (-5, 0, 1)])
    goals = np.array([(18, 2.5, 1), (18, 1, 1), (5, 4, 1), (2, 2, 1)])
    routes = planner.plan_many(starts, goals)
    assert len(routes) == 4
    for route, s, g in zip(routes, starts, goals):
        single = planner.plan(tuple(s), tuple(g))
        assert route.found == single.found and route.reason == single.reason
        if route.found:
            assert route.length_m == single.length_m
            assert np.array_equal(route.path, single.path)
    assert routes[3].reason == "plan.start_outside_map"
    assert planner.plan_many(np.zeros((0, 3)), np.zeros((0, 3))) == []
    ints = planner.plan_many(np.array([[2, 2, 1]], dtype=np.int32), [[18, 2, 1]], threads=1)
    assert ints[0].length_m == pytest.approx(16.0, abs=1e-6)


def test_campus_route_as_the_cli(campus_planner):
    # `osmag plan data/campus.osm --from 2,2,1 --to 58,10,2 --json`
    route = campus_planner.plan((2, 2, 1), (58, 10, 2))
    assert route.found and route.hierarchical
    assert route.length_m == pytest.approx(70.66488919054524, abs=1e-6)
    assert route.unrefined_length_m == pytest.approx(72.60850474428393, abs=1e-6)
    assert route.cost == pytest.approx(57.5168641811569, abs=1e-6)
    assert route.time_s == pytest.approx(56.148585996280254, abs=1e-6)
    assert route.climbed_m == pytest.approx(3.2, abs=1e-9)
    assert [a.ref for a in route.areas] == ["way/-5", "way/-4", "way/-96", "way/-51", "way/-64", "way/-87",
                                            "way/-73", "way/-94"]
    assert [a.name for a in route.areas] == ["B1-F1-S1", "B1 corridor 1", "Walkway 1", "B2 corridor 1", "B2 stairs",
                                             "B2 stairs", "B2 corridor 2", "B2-F2-N3"]
    assert [p.ref for p in route.passages] == ["way/-6", "way/-97", "way/-98", "way/-65", "way/-89", "way/-88",
                                               "way/-95"]
    path = route.path
    assert path.shape == (10, 4)
    assert np.allclose(path[0], (2, 2, 3.0, 1)) and np.allclose(path[-1], (58, 10, 6.2, 2))
    flat = campus_planner.plan((2, 2, 1), (58, 10, 2), flat=True)
    assert not flat.hierarchical and flat.cost == pytest.approx(route.cost, abs=1e-6)


def test_eight_threads_at_once(campus_planner):
    queries = [((2, 2, 1), (58, 10, 2)), ((58, 10, 2), (2, 2, 1)), ((2, 2, 1), (2, 4, 1))] * 40
    expected = [campus_planner.plan(s, g) for s, g in queries]
    with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda q: campus_planner.plan(*q), queries))
    for got, want in zip(results, expected):
        assert got.found == want.found
        assert got.length_m == want.length_m
        assert [a.ref for a in got.areas] == [a.ref for a in want.areas]


def test_block_waits_for_queries_from_other_threads(campus):
    planner = osmag.Planner(campus)
    free = planner.plan((2, 2, 1), (58, 10, 2))

    def query(_):
        return planner.plan((2, 2, 1), (58, 10, 2)).reason

    with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
        futures = [pool.submit(query, k) for k in range(200)]
        for _ in range(20):
            planner.block("way/-97")
            planner.unblock("way/-97")
        # Found, or not while the walkway door is closed: never anything else, never a crash.
        assert {f.result() for f in futures} <= {"plan.found", "plan.no_route"}
    assert planner.plan((2, 2, 1), (58, 10, 2)).length_m == free.length_m


def test_routes_planners_and_costs_keep_their_map_alive(tmp_path):
    import gc

    from conftest import two_rooms_text

    path = tmp_path / "m.osm"
    path.write_text(two_rooms_text())
    m = osmag.load(path)
    planner = osmag.Planner(m)
    costs = osmag.traversal_costs(m)
    del m
    gc.collect()
    route = planner.plan((2, 2.5, 1), (18, 2.5, 1))
    del planner
    gc.collect()
    assert [a.name for a in route.areas] == ["A", "B"]
    assert route.to_dict()["passage_names"] == ["door"]
    assert route.passages[0].map.area("A").name == "A"
    table = costs["A"]
    del costs
    gc.collect()
    assert table.area.name == "A" and table.passages[0].name == "door"


def test_plan_many_with_absurd_thread_counts(two_rooms):
    planner = osmag.Planner(two_rooms)
    starts = np.tile([2, 2.5, 1], (50, 1))
    goals = np.tile([18, 2.5, 1], (50, 1))
    for threads in (1, 3, 1000, 10**9):
        routes = planner.plan_many(starts, goals, threads=threads)
        assert [r.length_m for r in routes] == pytest.approx([16.0] * 50, abs=1e-6)


def test_table_cells_equal_plan(campus_planner):
    points = np.array([(2, 2, 1), (58, 10, 2), (2, 4, 1), (-100, -100, 1)])
    table = campus_planner.table(points)
    assert table.shape == (4, 4)
    assert table.found.dtype == np.bool_ and table.cost.dtype == np.float64
    for i, s in enumerate(points):
        for j, g in enumerate(points):
            route = campus_planner.plan(tuple(s), tuple(g))
            assert table.found[i, j] == route.found
            assert table.reasons[i][j] == route.reason
            if route.found:
                assert table.cost[i, j] == pytest.approx(route.cost, abs=1e-9)
                assert table.length_m[i, j] == pytest.approx(route.unrefined_length_m, abs=1e-9)
            else:
                assert table.cost[i, j] == math.inf and table.length_m[i, j] == math.inf
    assert table.cost[0, 1] == pytest.approx(57.5168641811569, abs=1e-6)
    areas = table.source_areas
    assert (areas[0].name, areas[1].name, areas[3]) == ("B1-F1-S1", "B2-F2-N3", None)
    assert table.destination_areas == areas
    rect = campus_planner.table(points[:2], points[1:], threads=1)
    assert rect.shape == (2, 3)
    assert np.array_equal(rect.cost, campus_planner.table(points[:2], points[1:], threads=2).cost)
    with pytest.raises(ValueError, match=r"destinations\[0\]"):
        campus_planner.table(points, np.array([(0, 0, 9)]))


def test_prepared_planner_answers_as_the_one_saved(tmp_path, campus):
    planner = osmag.Planner(campus, "wheeled")
    path = tmp_path / "campus.osmagp"
    planner.save_prepared(path)
    with pytest.raises(osmag.WriteError):
        planner.save_prepared(path)  # never over a file without overwrite
    planner.save_prepared(path, overwrite=True)
    loaded = osmag.Planner.load_prepared(path)
    assert loaded.profile == "wheeled"
    assert loaded.stats["edges"] == planner.stats["edges"]
    a, b = planner.plan((2, 2, 1), (58, 10, 2)), loaded.plan((2, 2, 1), (58, 10, 2))
    assert a.found and b.found
    assert b.cost == a.cost and b.length_m == a.length_m
    assert np.array_equal(a.path, b.path)
    assert [x.name for x in b.areas] == [x.name for x in a.areas]
    huge = osmag.Planner.load_prepared(path, huge_pages=True).plan((2, 2, 1), (58, 10, 2))
    assert huge.cost == a.cost and np.array_equal(huge.path, a.path)
    in_place = osmag.Planner.load_prepared(path, in_place=True)
    planner.save_prepared(path, overwrite=True)  # a new file renamed over the mapped one
    c = in_place.plan((2, 2, 1), (58, 10, 2))
    assert c.cost == a.cost and np.array_equal(c.path, a.path)
    unrefined = osmag.Planner.load_prepared(path, refine=False).plan((2, 2, 1), (58, 10, 2))
    assert unrefined.refinement == "none"


def test_prepared_planner_refusals(tmp_path, campus):
    path = tmp_path / "campus.osmagp"
    osmag.Planner(campus).save_prepared(path)
    with pytest.raises(osmag.PreparedError) as mismatch:
        osmag.Planner.load_prepared(path, profile="wheeled")
    assert mismatch.value.kind == "mismatch"
    with pytest.raises(osmag.PreparedError) as not_prepared:
        osmag.Planner.load_prepared(campus.path)
    assert not_prepared.value.kind == "not_prepared"
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(osmag.PreparedError) as truncated:
        osmag.Planner.load_prepared(path)
    assert truncated.value.kind == "truncated"
    assert isinstance(truncated.value, osmag.Error)
