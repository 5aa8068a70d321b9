"""Mutated maps through every entry point: any outcome but a crash (a fixed seed, so a
failure reproduces)."""

import random

import numpy as np
import pytest

import osmag
from conftest import two_rooms_text

TEXT = two_rooms_text(island=True)


def mutate(rng, text):
    chars = list(text)
    for _ in range(rng.randint(1, 4)):
        k = rng.randrange(len(chars))
        choice = rng.random()
        if choice < 0.4:
            chars[k] = rng.choice("0123456789-.;'\"<>/= x")
        elif choice < 0.7:
            del chars[k]
        else:
            chars.insert(k, rng.choice(["1", "-", "'", "level", "<", "\0", "\u00e9", "9" * 30]))
    return "".join(chars)


def exercise(m, rng):
    m.validate()
    m.to_geojson()
    for level in m.levels[:2]:
        m.render_svg(level=level)
        try:
            m.rasterize(level, 0.25)
        except osmag.RasterizeError:
            pass
    planner = osmag.Planner(m)
    for level in m.levels[:2]:
        starts = np.array([(rng.uniform(-5, 40), rng.uniform(-5, 10), level) for _ in range(5)])
        goals = starts[::-1].copy()
        for route in planner.plan_many(starts, goals):
            assert route.reason.startswith("plan.")
            route.to_geojson()
    osmag.traversal_costs(m, radius=rng.choice([0.0, 0.3]))


def test_mutated_maps_never_crash():
    rng = random.Random(16)
    loaded = failed = 0
    for _ in range(400):
        text = mutate(rng, TEXT)
        try:
            m = osmag.loads(text)
        except osmag.ReadError:
            failed += 1
            continue
        loaded += 1
        exercise(m, rng)
    assert loaded > 100 and failed > 30  # both kinds were tried


@pytest.mark.parametrize("seed", range(3))
def test_random_grids_generate_valid_maps(seed):
    rng = np.random.default_rng(seed)
    free = rng.random((60, 80)) > 0.25
    m = osmag.generate(free, 0.1, min_area=0.5)
    assert all(a.levels == [1.0] for a in m.areas)
    m.validate()
    if m.levels:
        osmag.Planner(m).plan((1.0, 1.0, 1), (7.0, 5.0, 1))
