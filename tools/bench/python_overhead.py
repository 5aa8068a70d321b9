#!/usr/bin/env python3
"""What Python costs on top of the C++ planner (issue #16's figures).

1. planner.plan called from Python vs the same query looped in C++ (Planner._plan_loop):
   the difference per call is the binding's overhead (argument checks, GIL release,
   the Route object).
2. plan_many of N real-map queries (random pairs of passage midpoints of the real map)
   on every core vs one thread.

Run from a build with the Python package (PYTHONPATH=build/python):
    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_overhead.py \
        [--map ../shared/data/real/ShanghaiTech_merge_2.osm] [--queries 10000]
"""

import argparse
import os
import pathlib
import random
import statistics
import time

import numpy as np

import osmag

REPO = pathlib.Path(__file__).resolve().parents[2]


def query_points(planner, count, seed):
    """`count` start/goal pairs at passage midpoints, on the passage's level (or its
    areas'), drawn at random and kept when the planner finds a route between them (the
    real map is not connected: about 40 % of random pairs have none)."""
    m = planner.map
    points = []
    for p in m.passages:
        levels = p.levels or (p.from_area.levels if p.from_area else [])
        if len(p.points) >= 2 and levels:
            x, y = p.points[:2].mean(axis=0)
            if planner.locate((x, y, levels[0])) is not None:
                points.append((float(x), float(y), float(levels[0])))
    rng = random.Random(seed)
    starts, goals = np.zeros((0, 3)), np.zeros((0, 3))
    while len(starts) < count:
        s = np.array([rng.choice(points) for _ in range(count)])
        g = np.array([rng.choice(points) for _ in range(count)])
        found = np.array([r.found for r in planner.plan_many(s, g)], dtype=bool)
        starts, goals = np.vstack([starts, s[found]]), np.vstack([goals, g[found]])
    return starts[:count], goals[:count]


def per_call_overhead(planner, start, goal, repeats):
    """Median over rounds of (Python per-call time, C++ per-call time) in microseconds."""
    python_us, cpp_us = [], []
    for _ in range(7):
        begin = time.perf_counter()
        for _ in range(repeats):
            planner.plan(start, goal)
        python_us.append((time.perf_counter() - begin) / repeats * 1e6)
        cpp_us.append(planner._plan_loop(start, goal, repeats) / repeats * 1e6)
    return statistics.median(python_us), statistics.median(cpp_us)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--map", default=os.environ.get("OSMAG_BENCH_MAP",
                                                        REPO.parent / "shared/data/real/ShanghaiTech_merge_2.osm"))
    parser.add_argument("--queries", type=int, default=10000)
    parser.add_argument("--repeats", type=int, default=2000, help="calls per round for the overhead")
    args = parser.parse_args()

    m = osmag.load(args.map)
    begin = time.perf_counter()
    planner = osmag.Planner(m)
    print(f"map {args.map}: {len(m.areas)} areas, {len(m.passages)} passages; "
          f"planner built in {(time.perf_counter() - begin) * 1e3:.1f} ms")

    starts, goals = query_points(planner, args.queries, seed=16)
    print(f"\nplan() from Python vs the same query looped in C++ (median of 7 rounds of {args.repeats}):")
    print(f"{'query':>28} {'python us':>10} {'c++ us':>10} {'overhead us':>12}")
    overheads = []
    for k in range(5):
        start, goal = tuple(starts[k]), tuple(goals[k])
        route = planner.plan(start, goal)
        py_us, cpp_us = per_call_overhead(planner, start, goal, args.repeats)
        overheads.append(py_us - cpp_us)
        label = f"{len(route.areas)} areas, {route.length_m or 0:.0f} m"
        print(f"{label:>28} {py_us:10.2f} {cpp_us:10.2f} {py_us - cpp_us:12.2f}")
    print(f"median overhead: {statistics.median(overheads):.2f} us per call")

    print(f"\nplan_many of {args.queries} queries (best of 5 interleaved rounds; "
          f"load average {os.getloadavg()[0]:.2f}: another busy process halves the speedup):")
    planner.plan_many(starts, goals)  # warm up the per-thread search states
    best = {1: (float("inf"), 0.0), 0: (float("inf"), 0.0)}
    for _ in range(5):
        for threads in (1, 0):
            wall, cpu = time.perf_counter(), time.process_time()
            routes = planner.plan_many(starts, goals, threads=threads)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            if wall < best[threads][0]:
                best[threads] = (wall, cpu)
    for threads, (wall, cpu) in best.items():
        name = "1 thread" if threads == 1 else f"all cores ({os.cpu_count()})"
        print(f"  {name:>16}: {wall * 1e3:8.1f} ms ({cpu * 1e3:.0f} ms CPU), {args.queries / wall:9.0f} queries/s")
    print(f"  speedup: {best[1][0] / best[0][0]:.2f}x ({sum(r.found for r in routes)} of {len(routes)} found)")

if __name__ == "__main__":
    main()
