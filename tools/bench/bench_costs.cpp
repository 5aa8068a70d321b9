// costs benchmarks: every traversal cost of the real map ShanghaiTech_merge_2.osm (every
// free-space leaf, every passage pair, exact visibility-graph shortest paths), from
// scratch and through the cache. Target: <= 50 ms median for BM_AllTraversalCostsRealMap.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "osmag/costs/traversal_costs.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"

namespace {

struct RealMap {
    osmag::io::Document document;
    osmag::Diagnostics diagnostics;
    osmag::model::AreaGraph graph;
};

std::unique_ptr<RealMap> load_real_map(benchmark::State& state) {
    const std::string path = std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError(("real map not found: " + path).c_str());
        return nullptr;
    }
    auto read = osmag::io::read_file(path);
    auto map = std::unique_ptr<RealMap>(new RealMap{std::move(read.document), std::move(read.diagnostics), {}});
    map->graph = osmag::model::AreaGraph::build(map->document, map->diagnostics);
    return map;
}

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
