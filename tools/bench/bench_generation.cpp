// generation benchmarks: rasterising a floor of the real map (target <= 50 ms for
// BM_RasterizeRealMapFloor), reading Nav2's largest demo grid, tracing its free space and
// simplifying the rings and finding its doorway cuts (and, for comparison, CGAL's segment
// Delaunay graph of the same walls); the whole of `osmag generate` on it
// and on floors of 1000 × 1000 and 4000 × 4000 px (targets <= 1 s and <= 15 s, peak
// memory <= 1 GB: run one at a time with --benchmark_filter for the peak_rss_mb counter).
#include <benchmark/benchmark.h>

#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <CGAL/Simple_cartesian.h>

#include <sys/resource.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "generator/map_generator.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"

#include "bench_support.hpp"
#include "osmag/generation/doorways.hpp"
#include "osmag/generation/free_space.hpp"
#include "osmag/generation/occupancy_grid.hpp"
#include "osmag/generation/simplify.hpp"
#include "osmag/generation/rasterize.hpp"

namespace {

using osmag::bench::load_real_map;

/// Level 1 of ShanghaiTech_merge_2.osm at the defaults (0.05 m, 0.15 m walls, doors open).
void BM_RasterizeRealMapFloor(benchmark::State& state) {
    const auto map = load_real_map(state);
    if (!map) return;
    for (auto _ : state) {
        const auto result = osmag::generation::rasterize_level(map->graph, 1.0);
        benchmark::DoNotOptimize(result.grid.cells().data());
    }
    const auto result = osmag::generation::rasterize_level(map->graph, 1.0);
    state.counters["pixels"] = static_cast<double>(result.grid.cells().size());
}
BENCHMARK(BM_RasterizeRealMapFloor)->Unit(benchmark::kMillisecond);

/// Path of Nav2's warehouse.yaml beside the real maps, or "" (the benchmark skipped).
std::string warehouse_yaml(benchmark::State& state) {
    const std::string path = std::string(OSMAG_REAL_DATA_DIR) + "/../grids/warehouse.yaml";
    if (std::filesystem::exists(path)) return path;
    state.SkipWithError(("grid not found: " + path).c_str());
    return {};
}

/// Nav2's warehouse.yaml + .pgm (1006 × 1674 px).
void BM_ReadNav2WarehouseGrid(benchmark::State& state) {
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    for (auto _ : state) benchmark::DoNotOptimize(osmag::generation::read_grid_yaml(path).cells().data());
}
BENCHMARK(BM_ReadNav2WarehouseGrid)->Unit(benchmark::kMillisecond);

/// The noise removal of the tests: specks under 1 m², obstacles under 0.05 m².
osmag::generation::FreeSpaceOptions noise_removal(const osmag::generation::OccupancyGrid& grid) {
    const double cell_m2 = grid.resolution() * grid.resolution();
    osmag::generation::FreeSpaceOptions options;
    options.min_region_cells = static_cast<std::size_t>(1.0 / cell_m2) + 1;
    options.min_obstacle_cells = static_cast<std::size_t>(0.05 / cell_m2) + 1;
    return options;
}

/// Its free space as rings on pixel corners, after the noise removal.
void BM_TraceFreeSpaceNav2Warehouse(benchmark::State& state) {
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    const auto grid = osmag::generation::read_grid_yaml(path);
    std::size_t corners = 0;
    for (auto _ : state) {
        const auto space = osmag::generation::trace_free_space(grid, noise_removal(grid));
        corners = 0;
        for (const auto& region : space.regions) {
            corners += region.outer.size();
            for (const auto& hole : region.holes) corners += hole.size();
        }
        benchmark::DoNotOptimize(corners);
    }
    state.counters["corners"] = static_cast<double>(corners);
}
BENCHMARK(BM_TraceFreeSpaceNav2Warehouse)->Unit(benchmark::kMillisecond);

/// The traced warehouse simplified at one cell.
void BM_SimplifyFreeSpaceNav2Warehouse(benchmark::State& state) {
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    const auto grid = osmag::generation::read_grid_yaml(path);
    const auto space = osmag::generation::trace_free_space(grid, noise_removal(grid));
    osmag::generation::SimplifyReport report;
    for (auto _ : state) {
        report = osmag::generation::simplify_free_space(space).report;
        benchmark::DoNotOptimize(report);
    }
    state.counters["corners_before"] = static_cast<double>(report.corners_before);
    state.counters["corners_after"] = static_cast<double>(report.corners_after);
}
BENCHMARK(BM_SimplifyFreeSpaceNav2Warehouse)->Unit(benchmark::kMillisecond);

/// The simplified warehouse's doorway cuts: up to 1.2 m, closing off at least 1 m².
void BM_DoorwayCutsNav2Warehouse(benchmark::State& state) {
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    const auto grid = osmag::generation::read_grid_yaml(path);
    const auto space = osmag::generation::simplify_free_space(osmag::generation::trace_free_space(grid, noise_removal(grid)));
    osmag::generation::DoorwayOptions options;
    options.max_width_cells = 1.2 / grid.resolution();
    options.min_side_cells = 1.0 / (grid.resolution() * grid.resolution());
    std::size_t cuts = 0;
    for (auto _ : state) {
        cuts = osmag::generation::doorway_cuts(space, options).size();
        benchmark::DoNotOptimize(cuts);
    }
    state.counters["cuts"] = static_cast<double>(cuts);
}
BENCHMARK(BM_DoorwayCutsNav2Warehouse)->Unit(benchmark::kMillisecond);

/// For comparison (docs/generate.md, "Doorway cuts"): CGAL's segment Delaunay graph of the
/// same simplified warehouse's wall segments, the diagram a medial-axis doorway finder
/// would start from (its clearance minima still to be found). The filtered traits CGAL's
/// manual recommends, exact predicates; the rings are simple and never touch, so the
/// traits without intersections do.
void BM_SegmentDelaunayGraphNav2Warehouse(benchmark::State& state) {
    using Traits = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<CGAL::Simple_cartesian<double>,
                                                                                       CGAL::Field_with_sqrt_tag>;
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    const auto grid = osmag::generation::read_grid_yaml(path);
    const auto space = osmag::generation::simplify_free_space(osmag::generation::trace_free_space(grid, noise_removal(grid)));
    std::vector<std::pair<Traits::Point_2, Traits::Point_2>> segments;
    const auto add = [&](const osmag::generation::CornerRing& ring) {
        for (std::size_t k = 0; k < ring.size(); ++k) {
            const auto a = ring[k], b = ring[(k + 1) % ring.size()];
            segments.emplace_back(Traits::Point_2(a.i, a.j), Traits::Point_2(b.i, b.j));
        }
    };
    for (const auto& region : space.regions) {
        add(region.outer);
        for (const auto& hole : region.holes) add(hole);
    }
    std::size_t vertices = 0;
    for (auto _ : state) {
        CGAL::Segment_Delaunay_graph_2<Traits> diagram;
        for (const auto& [a, b] : segments) diagram.insert(a, b);
        vertices = diagram.number_of_vertices();
        benchmark::DoNotOptimize(vertices);
    }
    state.counters["segments"] = static_cast<double>(segments.size());
    state.counters["sites"] = static_cast<double>(vertices);
}
BENCHMARK(BM_SegmentDelaunayGraphNav2Warehouse)->Unit(benchmark::kMillisecond);

/// The process's peak resident memory so far, in MB.
double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void report_generated(benchmark::State& state, const osmag::generation::GeneratedMap& map, std::size_t pixels) {
    const auto& r = map.report;
    state.counters["pixels"] = static_cast<double>(pixels);
    state.counters["areas"] = static_cast<double>(r.rooms + r.corridors);
    state.counters["doorways"] = static_cast<double>(r.doorways);
    state.counters["openings"] = static_cast<double>(r.openings);
    state.counters["peak_rss_mb"] = peak_rss_mb();
}

/// osmag generate on the warehouse at the defaults (grid read beforehand).
void BM_GenerateNav2Warehouse(benchmark::State& state) {
    const std::string path = warehouse_yaml(state);
    if (path.empty()) return;
    const auto grid = osmag::generation::read_grid_yaml(path);
    for (auto _ : state) benchmark::DoNotOptimize(osmag::generation::generate_osmag(grid).document.nodes.size());
    report_generated(state, osmag::generation::generate_osmag(grid), grid.cells().size());
}
BENCHMARK(BM_GenerateNav2Warehouse)->Unit(benchmark::kMillisecond);

/// A floor of side × side px at 0.05 m: the bundled campus's level 1 rasterised (1206 ×
/// 256 px: two buildings of 20 rooms, corridors, wells) and tiled, so that it is as dense
/// in rooms and doors as a real office floor (about 1,100 areas at 4000 px).
osmag::generation::OccupancyGrid tiled_floor(int side) {
    const auto campus = osmag::model::Map::from_string(
        osmag::io::write_string(osmag::mapgen::generate_map({}).document), "campus.osm");
    const auto tile = osmag::generation::rasterize_level(campus->graph, 1.0).grid;
    osmag::generation::OccupancyGrid grid(side, side, tile.resolution(), {});
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) grid.set(i, j, tile.at(i % tile.width(), j % tile.height()));
    return grid;
}

void BM_GenerateTiledFloor(benchmark::State& state) {
    const auto grid = tiled_floor(static_cast<int>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(osmag::generation::generate_osmag(grid).document.nodes.size());
    report_generated(state, osmag::generation::generate_osmag(grid), grid.cells().size());
}
BENCHMARK(BM_GenerateTiledFloor)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

}  // namespace
