// Routes on generated maps against the grids they came from: never shorter than the exact
// free-space distance of the grid minus 2 pixels, never more than 5 % longer than
// 8-connected grid search on the input image (the grid overestimates by up to 8.3 %; an
// osmAG route is any-angle). Between pseudo-random free points of a rasterised campus
// floor (one free region without holes: its traced ring gives the exact distance) and of
// Nav2's TurtleBot3 arena (pillars: the upper bound only).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "generator/map_generator.hpp"
#include "grid_data.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/generation/rasterize.hpp"
#include "osmag/geometry/shortest_path.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

using namespace osmag::generation;

namespace {

// 8-connected shortest distances (in cells, octile steps) from cell `from` over free cells.
std::vector<double> grid_distances(const OccupancyGrid& grid, std::size_t from) {
    const int w = grid.width(), h = grid.height();
    std::vector<double> dist(grid.cells().size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    dist[from] = 0;
    queue.push({0, from});
    while (!queue.empty()) {
        const auto [d, c] = queue.top();
        queue.pop();
        if (d > dist[c]) continue;
        const int i = int(c % std::size_t(w)), j = int(c / std::size_t(w));
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ni = i + di, nj = j + dj;
                if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
                if (grid.at(ni, nj) != Cell::free) continue;
                // A diagonal step needs both cells beside it free (no corner cutting).
                if (di != 0 && dj != 0 && (grid.at(i + di, j) != Cell::free || grid.at(i, j + dj) != Cell::free)) continue;
                const std::size_t n = std::size_t(nj) * std::size_t(w) + std::size_t(ni);
                const double nd = d + ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
                if (nd < dist[n]) dist[n] = nd, queue.push({nd, n});
            }
    }
    return dist;
}

struct RouteCheck {
    std::size_t routes = 0, found = 0;
    double worst_over_grid = 0;      // max planned / grid distance
    double worst_below_exact = 0;    // max (exact - planned), metres
};

// Pairs of free cells whose centres lie in some generated area, by a fixed sequence.
RouteCheck check_routes(const OccupancyGrid& grid, const GenerateOptions& options, std::size_t pairs,
                        const osmag::geometry::PolygonShortestPaths* exact) {
    const auto generated = generate_osmag(grid, options);
    const auto map = osmag::model::Map::from_string(osmag::io::write_string(generated.document), "generated.osm");
    const osmag::planning::Planner planner(
        map->graph, osmag::planning::make_cost_model(*osmag::planning::builtin_profile("pedestrian")));
    const double level = 1.0, res = grid.resolution();
    std::uint64_t state = 2026;
    const auto next_free = [&]() {
        for (;;) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            const std::size_t c = std::size_t(state >> 33) % grid.cells().size();
            const int i = int(c % std::size_t(grid.width())), j = int(c / std::size_t(grid.width()));
            if (grid.at(i, j) != Cell::free) continue;
            const auto p = grid.centre(i, j);
            if (planner.locate({p.x, p.y, level}).found) return c;
        }
    };
    RouteCheck check;
    for (std::size_t k = 0; k < pairs; ++k) {
        const std::size_t a = next_free(), b = next_free();
        const double steps = grid_distances(grid, a)[b];
        if (!std::isfinite(steps)) continue;  // not connected in the grid
        const auto pa = grid.centre(int(a % std::size_t(grid.width())), int(a / std::size_t(grid.width())));
        const auto pb = grid.centre(int(b % std::size_t(grid.width())), int(b / std::size_t(grid.width())));
        const auto route = planner.plan({pa.x, pa.y, level}, {pb.x, pb.y, level});
        ++check.routes;
        if (!route.found) continue;
        ++check.found;
        if (steps > 0) check.worst_over_grid = std::max(check.worst_over_grid, route.length_m / (steps * res));
        if (exact) {
            const auto path = exact->shortest_path(osmag::geometry::Site::point(pa), osmag::geometry::Site::point(pb));
            REQUIRE(path);
            check.worst_below_exact = std::max(check.worst_below_exact, path->length - route.length_m);
        }
    }
    return check;
}

}  // namespace

TEST_CASE("routes on a generated campus floor: within the grid's exact and 8-connected distances", "[generation][generate][routes]") {
    const auto truth = osmag::model::Map::from_string(
        osmag::io::write_string(osmag::mapgen::generate_map({}).document), "campus.osm");
    const auto grid = rasterize_level(truth->graph, 1.0).grid;
    GenerateOptions options;
    options.origin = truth->graph.frame().origin();
    // The grid's free space exactly: one region without holes, its traced ring in metres.
    FreeSpaceOptions noise;
    noise.min_region_cells = std::size_t(std::ceil(1.0 / (grid.resolution() * grid.resolution())));
    const auto traced = trace_free_space(grid, noise);
    REQUIRE(traced.regions.size() == 1);
    REQUIRE(traced.regions[0].holes.empty());
    std::vector<osmag::model::LocalPoint> ring;
    for (const auto c : traced.regions[0].outer) ring.push_back(corner_point(grid, c));
    const osmag::geometry::PolygonShortestPaths exact(ring);
    const auto check = check_routes(grid, options, 40, &exact);
    CHECK(check.routes == 40);
    CHECK(check.found == check.routes);
    CHECK(check.worst_over_grid <= 1.05);
    CHECK(check.worst_below_exact <= 2 * grid.resolution());
}

TEST_CASE("routes on Nav2's TurtleBot3 arena: at most 5 % over 8-connected grid search", "[generation][generate][routes][real]") {
    GRID_OR_SKIP(yaml, "tb3_sandbox.yaml");
    const auto grid = read_grid_yaml(yaml);
    const auto check = check_routes(grid, {}, 40, nullptr);
    CHECK(check.routes == 40);
    CHECK(check.found == check.routes);
    CHECK(check.worst_over_grid <= 1.05);
}
