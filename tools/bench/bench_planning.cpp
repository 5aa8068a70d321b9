// planning benchmarks. On the real map: precompute (traversal costs + passage graph +
// hierarchy) and point-to-point queries (the 22 reference queries and 1,000 random point
// pairs; median and p99 reported as counters). On a generated map named by the environment
// variable OSMAG_BENCH_GRID (e.g. `osmag-generate grid --buildings 10 --floors 10 --rooms 500
// -o grid.osm`, ~100,000 areas): load + precompute, and hierarchical vs flat queries.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace {

using osmag::planning::PlacePoint;

struct LoadedMap {
    osmag::io::Document document;
    osmag::Diagnostics diagnostics;
    osmag::model::AreaGraph graph;
};

std::unique_ptr<LoadedMap> load(const std::string& path) {
    auto read = osmag::io::read_file(path);
    auto map = std::unique_ptr<LoadedMap>(new LoadedMap{std::move(read.document), std::move(read.diagnostics), {}});
    map->graph = osmag::model::AreaGraph::build(map->document, map->diagnostics);
    return map;
}

std::string real_map_path() { return std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.osm"; }

std::shared_ptr<const osmag::planning::CostModel> pedestrian() {
    return osmag::planning::make_cost_model(*osmag::planning::builtin_profile("pedestrian"));
}

/// Random points inside free-space leaves (a vertex pulled towards another one), kept when
/// the planner locates them.
std::vector<PlacePoint> random_points(const osmag::planning::Planner& planner, std::size_t count, unsigned seed) {
    const auto& graph = planner.graph();
    std::mt19937 random(seed);
    std::vector<PlacePoint> points;
    std::size_t attempts = 0;
    while (points.size() < count && attempts++ < count * 100) {
        const auto& area = graph.area(graph.leaves()[random() % graph.leaves().size()]);
        if (area.polygon.size() < 3 || area.levels.empty()) continue;
        const auto a = area.polygon[random() % area.polygon.size()];
        const auto b = area.polygon[random() % area.polygon.size()];
        const double t = std::uniform_real_distribution<double>(0.05, 0.5)(random);
        const PlacePoint p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), area.levels.lowest()};
        if (planner.locate(p).found) points.push_back(p);
    }
    return points;
}

std::vector<std::pair<PlacePoint, PlacePoint>> reference_queries(const osmag::model::AreaGraph& graph) {
    std::vector<std::pair<PlacePoint, PlacePoint>> queries;
    std::ifstream in(std::string(OSMAG_REAL_DATA_DIR) + "/ShanghaiTech_merge_2.queries.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream s(line);
        std::string item;
        while (std::getline(s, item, ',')) f.push_back(item);
        if (f.size() < 7) continue;
        const auto a = graph.frame().to_local(std::stod(f[1]), std::stod(f[2]));
        const auto b = graph.frame().to_local(std::stod(f[4]), std::stod(f[5]));
        queries.push_back({{a.x, a.y, std::stod(f[3])}, {b.x, b.y, std::stod(f[6])}});
    }
    return queries;
}

/// Times every query once per iteration; reports median and p99 in microseconds.
void time_queries(benchmark::State& state, const osmag::planning::Planner& planner,
                  const std::vector<std::pair<PlacePoint, PlacePoint>>& queries, osmag::planning::SearchMode mode) {
    std::vector<double> micros, found_micros;
    std::size_t found = 0, expanded = 0, funnel = 0, descent = 0;
    for (auto _ : state) {
        for (const auto& [s, g] : queries) {
            const auto t0 = std::chrono::steady_clock::now();
            const auto r = planner.plan(s, g, mode);
            micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
            found += r.found;
            if (r.found) found_micros.push_back(micros.back());
            expanded += r.expanded;
            funnel += r.refinement == osmag::planning::Refinement::funnel;
            descent += r.refinement == osmag::planning::Refinement::descent;
            benchmark::DoNotOptimize(r.cost);
        }
    }
    if (micros.empty()) return;
    std::sort(micros.begin(), micros.end());
    state.counters["median_us"] = micros[micros.size() / 2];
    state.counters["p99_us"] = micros[std::min(micros.size() - 1, micros.size() * 99 / 100)];
    // The same over the queries that found a route (the others end at the component test).
    if (!found_micros.empty()) {
        std::sort(found_micros.begin(), found_micros.end());
        state.counters["found_median_us"] = found_micros[found_micros.size() / 2];
        state.counters["found_p99_us"] = found_micros[std::min(found_micros.size() - 1, found_micros.size() * 99 / 100)];
    }
    state.counters["found_share"] = static_cast<double>(found) / static_cast<double>(micros.size());
    state.counters["queries"] = static_cast<double>(queries.size());
    state.counters["expanded_mean"] = static_cast<double>(expanded) / static_cast<double>(micros.size());
    if (funnel + descent > 0) {
        state.counters["funnel"] = static_cast<double>(funnel);
        state.counters["descent"] = static_cast<double>(descent);
    }
}

/// Planner construction on the real map: traversal costs, passage graph, hierarchy.
void BM_PlannerPrecomputeRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) return state.SkipWithError("real map not found");
    const auto map = load(real_map_path());
    double graph_ms = 0, hierarchy_ms = 0, costs_ms = 0, cells_ms = 0;
    for (auto _ : state) {
        osmag::planning::Planner planner(map->graph, pedestrian());
        graph_ms = planner.stats().graph_ms;
        hierarchy_ms = planner.stats().hierarchy_ms;
        costs_ms = planner.stats().costs_ms;
        cells_ms = planner.stats().cells_ms;
        benchmark::DoNotOptimize(planner.stats().edges);
    }
    state.counters["costs_ms"] = costs_ms;
    state.counters["graph_ms"] = graph_ms;
    state.counters["hierarchy_ms"] = hierarchy_ms;
    state.counters["cells_ms"] = cells_ms;
}
BENCHMARK(BM_PlannerPrecomputeRealMap)->Unit(benchmark::kMillisecond);

/// The 22 reference queries and 1,000 random point pairs, with refinement (the default).
void BM_PlanRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) return state.SkipWithError("real map not found");
    const auto map = load(real_map_path());
    osmag::planning::PlannerOptions options;
    options.refine = state.range(0) != 0;
    osmag::planning::Planner planner(map->graph, pedestrian(), options);
    auto queries = reference_queries(map->graph);
    const auto points = random_points(planner, 2000, 11);
    for (std::size_t k = 0; k + 1 < points.size(); k += 2) queries.push_back({points[k], points[k + 1]});
    time_queries(state, planner, queries, osmag::planning::SearchMode::hierarchical);
}
BENCHMARK(BM_PlanRealMap)->Arg(1)->Arg(0)->ArgName("refine")->Unit(benchmark::kMillisecond)->Iterations(1);

/// A 100 × 100 cost table on the real map (target ≤ 30 ms, issue #17), on 1 and 2
/// threads; `one_by_one_ms`: the same 10,000 cells as plan() queries, once.
void BM_Table100x100RealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) return state.SkipWithError("real map not found");
    const auto map = load(real_map_path());
    osmag::planning::Planner planner(map->graph, pedestrian());
    const auto sources = random_points(planner, 100, 21), destinations = random_points(planner, 100, 22);
    const auto threads = static_cast<unsigned>(state.range(0));
    std::size_t found = 0;
    for (auto _ : state) {
        const auto table = planner.table(sources, destinations, threads);
        found = 0;
        for (const auto& cell : table.cells) found += cell.found;
    }
    state.counters["found"] = static_cast<double>(found);
    if (threads != 1) return;
    const auto started = std::chrono::steady_clock::now();
    for (const auto& s : sources)
        for (const auto& d : destinations) benchmark::DoNotOptimize(planner.plan(s, d).cost);
    state.counters["one_by_one_ms"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
}
BENCHMARK(BM_Table100x100RealMap)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond);

/// A live edit on the real map (target ≤ 2 ms, issue #17): one vertex of one room moved
/// by a millimetre, the area graph rebuilt from the edited document (`graph_ms`), then
/// Planner::update (the time measured); `recosted`: areas whose costs were computed anew.
void BM_PlannerUpdateOneAreaRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) return state.SkipWithError("real map not found");
    const auto map = load(real_map_path());
    osmag::planning::Planner planner(map->graph, pedestrian());
    // Two versions of the document that differ in one vertex of the first leaf with a
    // vertex no passage uses; the planner moves between them.
    std::array<osmag::io::Document, 2> documents{map->document, map->document};
    const auto& leaf = map->graph.area(map->graph.leaves().front());
    for (auto& node : documents[1].nodes)
        if (node.id == leaf.node_ids[1]) node.lat += 1e-8;
    std::array<osmag::Diagnostics, 2> diagnostics;
    std::vector<osmag::model::AreaGraph> graphs;
    double graph_ms = 0;
    for (std::size_t k = 0; k < 2; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        graphs.push_back(osmag::model::AreaGraph::build(documents[k], diagnostics[k]));
        graph_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    std::size_t turn = 1, recosted = 0;
    for (auto _ : state) {
        recosted = planner.update(graphs[turn]);
        turn = 1 - turn;
    }
    state.counters["graph_ms"] = graph_ms;
    state.counters["recosted"] = static_cast<double>(recosted);
}
BENCHMARK(BM_PlannerUpdateOneAreaRealMap)->Unit(benchmark::kMillisecond);

/// Passage to passage on the real map (the search alone, no point location or joining).
void BM_PassageToPassageRealMap(benchmark::State& state) {
    if (!std::filesystem::exists(real_map_path())) return state.SkipWithError("real map not found");
    const auto map = load(real_map_path());
    osmag::planning::Planner planner(map->graph, pedestrian());
    const auto n = static_cast<osmag::model::PassageIndex>(map->graph.passages().size());
    std::mt19937 random(3);
    for (auto _ : state) {
        const auto a = static_cast<osmag::model::PassageIndex>(random() % n);
        const auto b = static_cast<osmag::model::PassageIndex>(random() % n);
        benchmark::DoNotOptimize(planner.passage_to_passage(a, b));
    }
}
BENCHMARK(BM_PassageToPassageRealMap)->Unit(benchmark::kMicrosecond);

/// Load + precompute on the generated map of $OSMAG_BENCH_GRID, then 200 queries between
/// random points and 200 passage-to-passage searches. flat: 0 hierarchical, 1 flat search.
/// plain: 0 the default options (ALT landmarks, dead-end doors skipped), 1 without them
/// (A* with the Euclidean 3D bound alone, as the issue specifies the search). Compare
/// hierarchical and flat at the same `plain`: the hierarchy is then the only difference.
void BM_PlanGeneratedGrid(benchmark::State& state) {
    const char* path = std::getenv("OSMAG_BENCH_GRID");
    if (!path || !std::filesystem::exists(path))
        return state.SkipWithError("set OSMAG_BENCH_GRID to a map from osmag-generate grid");
    const auto t0 = std::chrono::steady_clock::now();
    const auto map = load(path);
    osmag::planning::PlannerOptions options;
    options.refine = false;
    const auto mode =
        state.range(0) == 0 ? osmag::planning::SearchMode::hierarchical : osmag::planning::SearchMode::flat;
    if (state.range(1) == 1) {  // no landmarks, every door searched
        options.landmarks = 0;
        options.skip_dead_ends = false;
    }
    osmag::planning::Planner planner(map->graph, pedestrian(), options);
    const double precompute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto points = random_points(planner, 400, 5);
    std::vector<std::pair<PlacePoint, PlacePoint>> queries;
    for (std::size_t k = 0; k + 1 < points.size(); k += 2) queries.push_back({points[k], points[k + 1]});
    time_queries(state, planner, queries, mode);
    // The search alone (no joins, no path): passage to passage between random passages.
    {
        const auto n = static_cast<osmag::model::PassageIndex>(map->graph.passages().size());
        std::mt19937 random(9);
        std::vector<double> micros;
        for (int k = 0; k < 200; ++k) {
            const auto a = static_cast<osmag::model::PassageIndex>(random() % n);
            const auto b = static_cast<osmag::model::PassageIndex>(random() % n);
            const auto t0 = std::chrono::steady_clock::now();
            benchmark::DoNotOptimize(planner.passage_to_passage(a, b, mode));
            micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(micros.begin(), micros.end());
        state.counters["search_median_us"] = micros[micros.size() / 2];
    }
    state.counters["areas"] = static_cast<double>(map->graph.areas().size());
    state.counters["load_precompute_s"] = precompute_s;
    state.counters["peak_rss_mib"] = static_cast<double>(osmag::bench::peak_rss_kib()) / 1024.0;
}
BENCHMARK(BM_PlanGeneratedGrid)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"flat", "plain"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
