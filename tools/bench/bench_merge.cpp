// merge benchmarks: the real map's two levels as separate pieces merged back (target
// <= 100 ms, issue #15), and fitting an alignment to 10,000 pairs robustly.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bench_support.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/align.hpp"
#include "osmag/merge/merge.hpp"
#include "osmag/model/map.hpp"

namespace {

/// ShanghaiTech_merge_2.osm cut into its level-1 and level-2 pieces (each read and built
/// beforehand), merged into one document.
/// The real map's level-1 and level-2 pieces, read and built.
struct RealPieces {
    std::unique_ptr<osmag::model::Map> one, two;
    std::vector<osmag::merge::MergeInput> inputs;
    explicit RealPieces(const osmag::model::Map& map)
        : one(osmag::model::Map::from_string(osmag::io::write_string(osmag::merge::extract_level(map.document, 1.0)),
                                             "level1.osm")),
          two(osmag::model::Map::from_string(osmag::io::write_string(osmag::merge::extract_level(map.document, 2.0)),
                                             "level2.osm")),
          inputs{{"level1.osm", &one->document, &one->graph}, {"level2.osm", &two->document, &two->graph}} {}
};

void BM_MergeRealMapPieces(benchmark::State& state) {
    const auto map = osmag::bench::load_real_map(state);
    if (!map) return;
    const RealPieces pieces(*map);
    const auto& inputs = pieces.inputs;
    for (auto _ : state) benchmark::DoNotOptimize(osmag::merge::merge_documents(inputs).document.ways.size());
    state.counters["ways"] = static_cast<double>(map->document.ways.size());
}
BENCHMARK(BM_MergeRealMapPieces)->Unit(benchmark::kMillisecond);

/// The same pieces merged, consolidated at 5 cm (with the ring, door and overlap checks)
/// and stitched: `osmag merge --stitch` without reading and writing.
void BM_MergeSnapStitchRealMapPieces(benchmark::State& state) {
    const auto map = osmag::bench::load_real_map(state);
    if (!map) return;
    const RealPieces pieces(*map);
    const auto& inputs = pieces.inputs;
    std::size_t stitched = 0;
    for (auto _ : state) {
        auto result = osmag::merge::merge_documents(inputs);
        osmag::merge::consolidate_nodes(result);
        stitched = osmag::merge::stitch_seams(result, {}).suggested.passages.size();
    }
    state.counters["stitched"] = static_cast<double>(stitched);
}
BENCHMARK(BM_MergeSnapStitchRealMapPieces)->Unit(benchmark::kMillisecond);

/// 200 pairs (5 % of them wrong by metres), rigid, with --robust: every pair of pairs is
/// under the 5,000-trial cap only below 101 pairs, so these are 5,000 random trials.
void BM_AlignRobust200Pairs(benchmark::State& state) {
    std::vector<osmag::merge::PointPair> pairs;
    const osmag::merge::Similarity truth{0.3, 1.0, 40.0, -12.0};
    for (int k = 0; k < 200; ++k) {
        const osmag::model::LocalPoint b{std::fmod(k * 7.31, 100.0), std::fmod(k * 3.17, 80.0)};
        auto a = truth.apply(b);
        if (k % 20 == 0) a.x += 5.0;
        pairs.push_back({b, a, k + 2});
    }
    osmag::merge::AlignOptions options;
    options.robust = true;
    for (auto _ : state) benchmark::DoNotOptimize(osmag::merge::estimate_alignment(pairs, options).rms);
}
BENCHMARK(BM_AlignRobust200Pairs)->Unit(benchmark::kMillisecond);

}  // namespace
