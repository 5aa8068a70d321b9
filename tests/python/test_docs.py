"""The walk-through of docs/python.md runs as written (its Python blocks, in order, in one
namespace), so the guide cannot drift from the API."""

import pathlib
import re

import pytest

from conftest import REPO, data_dir, real_dir

DOC = REPO / "docs" / "python.md"


def python_blocks():
    return re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)


@pytest.mark.real
def test_walk_through_runs(tmp_path, monkeypatch):
    real = real_dir() / "ShanghaiTech_merge_2.osm"
    if not real.is_file():
        pytest.skip(f"the walk-through uses the real map {real}")
    blocks = python_blocks()
    assert len(blocks) >= 6
    monkeypatch.chdir(tmp_path)  # files the guide writes go here
    namespace = {}
    for k, block in enumerate(blocks):
        code = block.replace('"data/campus.osm"', repr(str(data_dir() / "campus.osm")))
        code = code.replace('"../shared/data/real/ShanghaiTech_merge_2.osm"', repr(str(real)))
        exec(compile(code, f"{DOC}:block {k + 1}", "exec"), namespace)
    # What the guide says the cells give.
    assert namespace["route"].length_m == pytest.approx(70.66488919054524, abs=1e-6)
    assert len(namespace["problems"]) == 418
    assert namespace["table"].shape == (3, 3)
    assert (tmp_path / "floor1.yaml").is_file() and (tmp_path / "floor1.pgm").is_file()
    assert len(namespace["both"].areas) == len(namespace["campus"].areas) + len(namespace["floor"].areas)
