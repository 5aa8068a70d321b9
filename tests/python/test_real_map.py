"""The real map ShanghaiTech_merge_2.osm (../shared/data/real): the 22 reference queries give
the routes `osmag plan --queries` gives; skipped when the folder is absent."""

import os
import re
import subprocess

import numpy as np
import pytest

import osmag

# `osmag plan ShanghaiTech_merge_2.osm --queries ShanghaiTech_merge_2.queries.csv`: per id,
# found, length_m, climbed_m, number of areas, first area, last area.
EXPECTED = {
    1: (True, 183.90900599277336, 3.2, 8, 'way/-178420', 'way/-177814'),
    2: (True, 228.45867945252252, 3.2, 12, 'way/-179000', 'way/-177858'),
    3: (True, 283.68432758558913, 3.2, 15, 'way/-178409', 'way/-177905'),
    4: (True, 294.9290064343605, 3.2, 16, 'way/-178358', 'way/-178015'),
    5: (True, 164.07218482176825, 0.0, 6, 'way/-178346', 'way/-177828'),
    6: (True, 168.0493770862446, 0.0, 7, 'way/-179002', 'way/-177969'),
    7: (True, 91.99665716454518, 0.0, 6, 'way/-178310', 'way/-178000'),
    8: (True, 159.57690578888113, 0.0, 6, 'way/-179000', 'way/-178409'),
    9: (True, 91.55775251411357, 0.0, 4, 'way/-178346', 'way/-178413'),
    10: (True, 107.0033193302636, 0.0, 5, 'way/-177828', 'way/-177974'),
    11: (True, 86.6973147679406, 0.0, 7, 'way/-178007', 'way/-177844'),
    12: (True, 192.9905779992965, 0.0, 10, 'way/-177811', 'way/-177922'),
    13: (True, 69.46903858763204, 0.0, 7, 'way/-177857', 'way/-177903'),
    14: (True, 140.8771207448788, 0.0, 12, 'way/-177879', 'way/-177799'),
    15: (True, 111.33688047365506, 3.2, 11, 'way/-177970', 'way/-177858'),
    16: (True, 136.21419379306494, 3.2, 10, 'way/-177952', 'way/-177825'),
    17: (True, 269.94323189992707, 3.2, 17, 'way/-177954', 'way/-178497'),
    18: (True, 3.7888861879453892, 0.0, 2, 'way/-178453', 'way/-178494'),
    19: (False, None, None, 0, None, None),
    20: (False, None, None, 0, None, None),
    21: (True, 15.469667495504837, 3.2, 4, 'way/-178014', 'way/-177814'),
    22: (True, 183.90900599277333, 3.2, 8, 'way/-177814', 'way/-178420'),
}


def query_places(row):
    start = (float(row["start_lat"]), float(row["start_lon"]), float(row["start_level"]))
    goal = (float(row["goal_lat"]), float(row["goal_lon"]), float(row["goal_level"]))
    return start, goal


def test_counts(real_map):
    assert len(real_map.areas) == 270
    assert len(real_map.passages) == 313
    assert real_map.levels == [1.0, 2.0]
    assert (real_map.root.lat, real_map.root.lon) == (31.17947960453, 121.59139728492)
    types = [a.type for a in real_map.areas]
    assert (types.count("room"), types.count("structure")) == (262, 8)


def test_queries_match_the_cli(real_planner, real_queries):
    assert len(real_queries) == 22
    for row in real_queries:
        found, length, climbed, n_areas, first, last = EXPECTED[int(row["id"])]
        route = real_planner.plan(*query_places(row), latlon=True)
        assert route.found == found, row["id"]
        if not found:
            assert route.reason == "plan.no_route"
            continue
        assert route.length_m == pytest.approx(length, abs=1e-6), row["id"]
        assert route.climbed_m == pytest.approx(climbed, abs=1e-9), row["id"]
        assert len(route.areas) == n_areas and len(route.passages) == n_areas - 1
        assert (route.areas[0].ref, route.areas[-1].ref) == (first, last)


def test_plan_many_gives_the_same_routes(real_planner, real_queries):
    starts = np.array([query_places(r)[0] for r in real_queries])
    goals = np.array([query_places(r)[1] for r in real_queries])
    routes = real_planner.plan_many(starts, goals, latlon=True)
    for row, route in zip(real_queries, routes):
        found, length, *_ = EXPECTED[int(row["id"])]
        assert route.found == found
        if found:
            assert route.length_m == pytest.approx(length, abs=1e-6)


def test_live_cli_agrees(real_map_path, real_planner, real_queries):
    cli = os.environ.get("OSMAG_CLI")
    if not cli or not os.path.exists(cli):
        pytest.skip("the osmag CLI is not built in this build tree")
    row = real_queries[0]
    start, goal = query_places(row)
    out = subprocess.run([cli, "plan", str(real_map_path), "--from-latlon", ",".join(map(repr, start)),
                          "--to-latlon", ",".join(map(repr, goal)), "--json"], capture_output=True, text=True)
    import json

    expected = json.loads(out.stdout)
    route = real_planner.plan(start, goal, latlon=True)
    assert route.to_dict()["areas"] == expected["areas"]
    assert route.length_m == pytest.approx(expected["length_m"], abs=1e-9)


def test_render_and_costs_on_the_real_map(real_map):
    svg = real_map.render_svg(level=1)
    assert len(re.findall(r'<path class="area[ "]', svg)) == len(real_map.areas_on_level(1))
    costs = osmag.traversal_costs(real_map)
    assert len(costs) == costs.stats["areas"] > 200
    for table in costs.areas:
        m = table.matrix
        assert m.shape == (len(table), len(table))
        finite = np.isfinite(m)
        assert np.allclose(m[finite], m.T[finite])
