// costs benchmarks: every traversal cost of the real map ShanghaiTech_merge_2.osm (every
// free-space leaf, every passage pair, exact visibility-graph shortest paths), from
// scratch and through the cache. Target: <= 50 ms median for BM_AllTraversalCostsRealMap.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"

namespace {

using osmag::bench::load_real_map;

/// TraversalCosts::compute on the real map: 261 leaves, 1825 passage pairs, with paths.
void BM_AllTraversalCostsRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    for (auto _ : state) {
        osmag::costs::TraversalCosts costs;
        costs.compute(map->graph);
        benchmark::DoNotOptimize(costs.stats().pairs);
    }
}
BENCHMARK(BM_AllTraversalCostsRealMap)->Unit(benchmark::kMillisecond);

/// update() with nothing changed: every area comes from the cache.
void BM_TraversalCostsUpdateUnchangedRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    osmag::costs::TraversalCosts costs;
    costs.compute(map->graph);
    for (auto _ : state) benchmark::DoNotOptimize(costs.update(map->graph));
}
BENCHMARK(BM_TraversalCostsUpdateUnchangedRealMap)->Unit(benchmark::kMillisecond);

/// With a 0.3 m robot radius (CGAL straight-skeleton offsets of every leaf).
void BM_AllTraversalCostsRadiusRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    for (auto _ : state) {
        osmag::costs::TraversalCosts costs;
        costs.compute(map->graph, {0.3});
        benchmark::DoNotOptimize(costs.stats().pairs);
    }
}
BENCHMARK(BM_AllTraversalCostsRadiusRealMap)->Unit(benchmark::kMillisecond);

}  // namespace
