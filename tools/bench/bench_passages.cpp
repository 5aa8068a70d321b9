// passages benchmarks: the shared boundaries of every neighbouring leaf pair of the real
// map ShanghaiTech_merge_2.osm, with passage placement and the validator's passage checks.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/model/map.hpp"
#include "osmag/passages/shared_boundaries.hpp"
#include "osmag/passages/suggest.hpp"

namespace {

using osmag::bench::load_real_map;

/// passages::analyse on the real map (graph built once, outside the loop).
void BM_SharedBoundariesRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    const auto& graph = map->graph;
    std::size_t pairs = 0;
    for (auto _ : state) {
        const auto result = osmag::passages::analyse(graph);
        pairs = result.pairs.size();
        benchmark::DoNotOptimize(result.pairs.data());
    }
    state.counters["pairs"] = static_cast<double>(pairs);
}
BENCHMARK(BM_SharedBoundariesRealMap)->Unit(benchmark::kMillisecond);

/// suggest_passages with 0.9 m openings on every wall of the real map (on a copy of the
/// document each iteration; the analysis is done once).
void BM_SuggestPassagesRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    const auto& graph = map->graph;
    const auto analysis = osmag::passages::analyse(graph);
    osmag::passages::SuggestOptions options;
    options.door_width = 0.9;
    for (auto _ : state) {
        state.PauseTiming();
        auto document = map->document;
        state.ResumeTiming();
        const auto report = osmag::passages::suggest_passages(document, graph, analysis, options);
        benchmark::DoNotOptimize(report.passages.data());
    }
}
BENCHMARK(BM_SuggestPassagesRealMap)->Unit(benchmark::kMillisecond);

}  // namespace
