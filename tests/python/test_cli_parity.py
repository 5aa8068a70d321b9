"""The bindings give what the command line gives, byte for byte where it writes text: a
route's JSON and GeoJSON, the map's GeoJSON, the picture, the validation report (skipped
when the osmag tool is not built in this build tree)."""

import json
import os
import subprocess

import pytest

import osmag
from conftest import data_dir


def cli(*args):
    tool = os.environ.get("OSMAG_CLI")
    if not tool or not os.path.exists(tool):
        pytest.skip("the osmag CLI is not built in this build tree")
    return subprocess.run([tool, *map(str, args)], capture_output=True, text=True).stdout


CAMPUS = data_dir() / "campus.osm"


def test_route_json_and_geojson(campus_planner):
    route = campus_planner.plan((2, 2, 1), (58, 10, 2))
    assert json.loads(cli("plan", CAMPUS, "--from", "2,2,1", "--to", "58,10,2", "--json")) == route.to_dict()
    assert json.loads(cli("plan", CAMPUS, "--from", "2,2,1", "--to", "58,10,2", "--geojson")) == route.to_geojson()
    lost = campus_planner.plan((2, 2, 1), (500, 10, 2))
    assert json.loads(cli("plan", CAMPUS, "--from", "2,2,1", "--to", "500,10,2", "--json")) == lost.to_dict()


def test_picture_is_the_same_svg(campus, campus_planner, tmp_path):
    out = tmp_path / "campus.svg"
    cli("render", CAMPUS, "--from", "2,2,1", "--to", "58,10,2", "--title", "T", "-o", out)
    route = campus_planner.plan((2, 2, 1), (58, 10, 2))
    assert campus.render_svg(route=route, title="T") == out.read_text()


def test_map_geojson(campus):
    assert json.loads(cli("export", CAMPUS, "--geojson")) == campus.to_geojson()


def test_validation_report(real_map_path, real_map):
    report = json.loads(cli("validate", real_map_path, "--json"))
    # The report has each measured value under its name as well as in "values".
    assert report["diagnostics"] == [d.to_dict() | d.values for d in real_map.validate()]
    assert json.loads(cli("validate", real_map_path, "--geojson")) == real_map.diagnostics_geojson()
