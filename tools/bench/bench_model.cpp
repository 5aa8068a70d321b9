// Benchmarks of stage 2 (the model): reading + building the real map, and building alone.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"

namespace {

const std::string& real_map_path() {
    static const std::string path = std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm";
    return path;
}

void BM_LoadAndBuildRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) {
        state.SkipWithError(("real map not found: " + real_map_path()).c_str());
        return;
    }
    for (auto _ : state) {
        auto read = osmag::io::read_file(real_map_path());
        osmag::Diagnostics diagnostics;
        auto graph = osmag::model::AreaGraph::build(read.document, diagnostics);
        benchmark::DoNotOptimize(graph.areas().data());
    }
}
BENCHMARK(BM_LoadAndBuildRealMap)->Unit(benchmark::kMillisecond);

void BM_BuildModelRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) {
        state.SkipWithError(("real map not found: " + real_map_path()).c_str());
        return;
    }
    const auto read = osmag::io::read_file(real_map_path());
    for (auto _ : state) {
        osmag::Diagnostics diagnostics;
        auto graph = osmag::model::AreaGraph::build(read.document, diagnostics);
        benchmark::DoNotOptimize(graph.areas().data());
    }
}
BENCHMARK(BM_BuildModelRealMap)->Unit(benchmark::kMillisecond);

}  // namespace
