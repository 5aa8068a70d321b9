// osmag validate's speed: the real map with all checks, and a synthetic map of 10,000
// areas built in memory (tests/validation/synthetic_map.hpp). The lead's bench main
// provides BENCHMARK_MAIN.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "../../tests/validation/synthetic_map.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/validation/validator.hpp"

namespace {

struct LoadedForBench {
    osmag::io::Document document;
    osmag::Diagnostics load;
    osmag::model::AreaGraph graph;
};

void BM_ValidateRealMap(benchmark::State& state) {
    const std::string path = std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm";
    std::unique_ptr<LoadedForBench> map;
    try {
        auto read = osmag::io::read_file(path);
        map.reset(new LoadedForBench{std::move(read.document), std::move(read.diagnostics), {}});
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    map->graph = osmag::model::AreaGraph::build(map->document, map->load);
    std::size_t found = 0;
    for (auto _ : state) {
        const auto diagnostics = osmag::validation::validate(map->graph, map->load);
        found = diagnostics.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["diagnostics"] = static_cast<double>(found);
    state.counters["areas"] = static_cast<double>(map->graph.areas().size());
}
BENCHMARK(BM_ValidateRealMap)->Unit(benchmark::kMillisecond);

void BM_ValidateGenerated(benchmark::State& state) {
    // 99 rows of 100 rooms + 99 corridors + spine + building = 10,001 areas.
    const auto document = osmag::test::synthetic_map(99, 100);
    osmag::Diagnostics load;
    const auto graph = osmag::model::AreaGraph::build(document, load);
    std::size_t found = 0;
    for (auto _ : state) {
        const auto diagnostics = osmag::validation::validate(graph, load);
        found = diagnostics.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["diagnostics"] = static_cast<double>(found);
    state.counters["areas"] = static_cast<double>(graph.areas().size());
}
BENCHMARK(BM_ValidateGenerated)->Unit(benchmark::kMillisecond);

}  // namespace
