// The prepared planner file (osmag prepare): writing it and loading it, on the real map and
// on the generated map of $OSMAG_BENCH_GRID (the 100k campus: `osmag-generate grid
// --buildings 20 --floors 10 --rooms 228`), against building the planner from the XML
// (BM_PlannerPrecomputeRealMap, BM_PlanGeneratedGrid's load_precompute_s).
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "bench_support.hpp"
#include "osmag/core/binary.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"

namespace {

namespace fs = std::filesystem;
using osmag::planning::Planner;

std::shared_ptr<const osmag::planning::CostModel> pedestrian() {
    return osmag::planning::make_cost_model(*osmag::planning::builtin_profile("pedestrian"));
}

std::string prepared_path(const std::string& name) {
    return (fs::temp_directory_path() / ("osmag-bench-" + name + ".osmagp")).string();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// Runs `work` in a forked child (so that its memory is not this process's to reuse) and
/// returns the child's exit status, -1 when it could not run or did not exit.
int exit_status_of_child(const std::function<int()>& work) {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(work());
    int status = 0;
    return child > 0 && ::waitpid(child, &status, 0) == child && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Planner::save_prepared on the real map (the planner built once, outside the loop).
void BM_PrepareRealMap(benchmark::State& state) {
    const auto map = osmag::bench::load_real_map(state);
    if (!map) return;
    const Planner planner(map->graph, pedestrian());
    const std::string path = prepared_path("real");
    for (auto _ : state) planner.save_prepared(path, map->path, {}, true);
    state.counters["file_mb"] = static_cast<double>(fs::file_size(path)) / 1e6;
}
BENCHMARK(BM_PrepareRealMap)->Unit(benchmark::kMillisecond);

/// Planner::load_prepared on the real map; check=1 also checksums the source map, in_place=1
/// leaves the largest tables in the mapping (LoadPreparedOptions::in_place).
void BM_LoadPreparedRealMap(benchmark::State& state) {
    const auto map = osmag::bench::load_real_map(state);
    if (!map) return;
    const std::string path = prepared_path("real");
    Planner(map->graph, pedestrian()).save_prepared(path, map->path, {}, true);
    osmag::planning::LoadPreparedOptions options;
    if (state.range(0)) options.source_map = map->path;
    options.in_place = state.range(1) != 0;
    for (auto _ : state) benchmark::DoNotOptimize(Planner::load_prepared(path, options).planner.get());
}
BENCHMARK(BM_LoadPreparedRealMap)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->ArgNames({"check", "in_place"})
    ->Unit(benchmark::kMillisecond);

/// Planner::load_prepared of the real map as a program that starts, loads once and plans
/// does it: each load in a child process forked from this one before it allocated
/// anything large (the loop above reuses the memory its previous load freed). Counters:
/// the children's fastest, median and slowest load, in ms (the time per iteration is the
/// fork's and the child's exit's too).
void BM_LoadPreparedRealMapFresh(benchmark::State& state) {
    const std::string source = osmag::bench::real_map_path();
    if (source.empty() || !fs::exists(source)) return state.SkipWithError("the real map is not there");
    const std::string path = prepared_path("real-fresh");
    if (exit_status_of_child([&] {
            const auto map = osmag::model::Map::load(source);
            Planner(map->graph, pedestrian()).save_prepared(path, source, {}, true);
            return 0;
        }) != 0)
        return state.SkipWithError("preparing the real map failed");
    std::vector<double> loads;
    for (auto _ : state) {
        int pipe_ends[2];
        if (::pipe(pipe_ends) != 0) return state.SkipWithError("no pipe");
        const int status = exit_status_of_child([&] {
            const auto t0 = std::chrono::steady_clock::now();
            const auto prepared = Planner::load_prepared(path);
            const double ms = ms_since(t0);
            return ::write(pipe_ends[1], &ms, sizeof ms) == sizeof ms ? 0 : 1;
        });
        ::close(pipe_ends[1]);  // so that a child that wrote nothing reads as the end
        double ms = -1;
        const bool read = ::read(pipe_ends[0], &ms, sizeof ms) == sizeof ms;
        ::close(pipe_ends[0]);
        if (status != 0 || !read) return state.SkipWithError("a loading child failed");
        loads.push_back(ms);
    }
    std::sort(loads.begin(), loads.end());
    state.counters["load_min_ms"] = loads.front();
    state.counters["load_median_ms"] = loads[loads.size() / 2];
    state.counters["load_max_ms"] = loads.back();
}
BENCHMARK(BM_LoadPreparedRealMapFresh)->Unit(benchmark::kMillisecond)->Iterations(30);

/// The map of $OSMAG_BENCH_GRID prepared (once, untimed), then loaded: load_ms without the
/// source check, check_ms the source map's checksum (which load_prepared runs beside the
/// rest when asked), first_route_ms one route after it, peak_rss_mib of this process.
void BM_LoadPreparedGeneratedGrid(benchmark::State& state) {
    const char* grid = std::getenv("OSMAG_BENCH_GRID");
    if (!grid || !fs::exists(grid)) return state.SkipWithError("set OSMAG_BENCH_GRID to a map from osmag-generate grid");
    const std::string path = prepared_path("grid");
    // Prepared in a child process, so that this one loads with a fresh heap, as
    // `osmag plan MAP.osmagp` does (memory the prepare freed would be reused here).
    if (exit_status_of_child([&] {
            const auto map = osmag::model::Map::load(grid);
            Planner(map->graph, pedestrian()).save_prepared(path, grid, {}, true);
            return 0;
        }) != 0)
        return state.SkipWithError("preparing the grid failed");
    // OSMAG_BENCH_HUGE_PAGES=1: LoadPreparedOptions::huge_pages (one run per process, as
    // for the default: the second load would reuse the first one's freed memory).
    // OSMAG_BENCH_IN_PLACE=1: LoadPreparedOptions::in_place, likewise.
    osmag::planning::LoadPreparedOptions load_options;
    const char* huge = std::getenv("OSMAG_BENCH_HUGE_PAGES");
    load_options.huge_pages = huge && std::string(huge) == "1";
    const char* in_place = std::getenv("OSMAG_BENCH_IN_PLACE");
    load_options.in_place = in_place && std::string(in_place) == "1";
    state.counters["huge_pages"] = load_options.huge_pages ? 1 : 0;
    state.counters["in_place"] = load_options.in_place ? 1 : 0;
    double load_ms = 0, check_ms = 0, route_ms = 0;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        const auto prepared = Planner::load_prepared(path, load_options);
        load_ms = ms_since(t0);
        t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(osmag::file_checksum(grid));
        check_ms = ms_since(t0);
        const auto& leaves = prepared.map->graph.leaves();
        const auto& a = prepared.map->graph.area(leaves[leaves.size() / 7]);
        const auto& b = prepared.map->graph.area(leaves[leaves.size() * 5 / 7]);
        const auto centre = [](const osmag::model::Area& area) {
            double x = 0, y = 0;
            for (const auto& p : area.polygon) x += p.x, y += p.y;
            const double n = static_cast<double>(area.polygon.size());
            return osmag::planning::PlacePoint{x / n, y / n, area.levels.empty() ? 0.0 : area.levels.lowest()};
        };
        t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(prepared.planner->plan(centre(a), centre(b)).found);
        route_ms = ms_since(t0);
    }
    state.counters["load_ms"] = load_ms;
    state.counters["check_ms"] = check_ms;
    state.counters["first_route_ms"] = route_ms;
    state.counters["file_mb"] = static_cast<double>(fs::file_size(path)) / 1e6;
    state.counters["peak_rss_mib"] = static_cast<double>(osmag::bench::peak_rss_kib()) / 1024.0;
}
BENCHMARK(BM_LoadPreparedGeneratedGrid)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
