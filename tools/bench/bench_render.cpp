// render benchmarks: one floor of the real map ShanghaiTech_merge_2.osm as SVG (target:
// <= 100 ms median for BM_RenderRealMapFloor), with the validation problems on top, both
// floors, the PNG rasterisation, and the GeoJSON export.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "osmag/model/map.hpp"
#include "osmag/render/geojson_export.hpp"
#include "osmag/render/picture.hpp"
#include "osmag/validation/validator.hpp"

namespace {

using osmag::bench::load_real_map;

osmag::render::PictureOptions floor_options(double level) {
    osmag::render::PictureOptions options;
    options.levels = {level};
    options.title = "ShanghaiTech_merge_2.osm";
    return options;
}

/// Level 2 (150 areas, 169 passages) as a 1600 px wide SVG.
void BM_RenderRealMapFloor(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    const auto options = floor_options(2);
    for (auto _ : state) {
        auto picture = osmag::render::render_svg(map->graph, options);
        benchmark::DoNotOptimize(picture.svg.data());
    }
}
BENCHMARK(BM_RenderRealMapFloor)->Unit(benchmark::kMillisecond);

/// The same with the validator's errors and warnings highlighted (validation not timed).
void BM_RenderRealMapFloorDiagnostics(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    const auto diagnostics = osmag::validation::validate(map->graph, map->diagnostics);
    const auto options = floor_options(2);
    for (auto _ : state) {
        auto picture = osmag::render::render_svg(map->graph, options, nullptr, &diagnostics);
        benchmark::DoNotOptimize(picture.svg.data());
    }
}
BENCHMARK(BM_RenderRealMapFloorDiagnostics)->Unit(benchmark::kMillisecond);

/// Both floors side by side.
void BM_RenderRealMapAllFloors(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    for (auto _ : state) {
        auto picture = osmag::render::render_svg(map->graph, {});
        benchmark::DoNotOptimize(picture.svg.data());
    }
}
BENCHMARK(BM_RenderRealMapAllFloors)->Unit(benchmark::kMillisecond);

/// SVG of level 2 rasterised to PNG by librsvg + cairo (SVG making included).
void BM_RenderRealMapFloorPng(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    const auto options = floor_options(2);
    for (auto _ : state) {
        const auto picture = osmag::render::render_svg(map->graph, options);
        auto png = osmag::render::svg_to_png(picture.svg, picture.width, picture.height);
        benchmark::DoNotOptimize(png.data());
    }
}
BENCHMARK(BM_RenderRealMapFloorPng)->Unit(benchmark::kMillisecond);

/// Every area and passage as GeoJSON.
void BM_ExportGeoJsonRealMap(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    for (auto _ : state) {
        auto text = osmag::render::export_geojson(map->graph);
        benchmark::DoNotOptimize(text.data());
    }
}
BENCHMARK(BM_ExportGeoJsonRealMap)->Unit(benchmark::kMillisecond);

}  // namespace
