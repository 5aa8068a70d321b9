// Planner::table: every cell equals plan() between the two points (found, reason, cost,
// the length through the crossing points); on the campus and the real map; the same with
// 1 and 2 threads; blocked passages and unlocatable points.
#include <catch2/catch.hpp>

#include <random>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "planning_support.hpp"
#include "support/support.hpp"

using namespace osmag;
using planning::PlacePoint;

namespace {

std::vector<PlacePoint> places(const model::AreaGraph& graph, const planning::Planner& planner, std::size_t n,
                               unsigned seed) {
    std::mt19937 random(seed);
    std::vector<PlacePoint> out;
    while (out.size() < n) out.push_back(test::random_place(graph, planner, random));
    return out;
}

// Every cell against plan(); returns the number of cells with a route.
std::size_t check_against_plan(const planning::Planner& planner, const std::vector<PlacePoint>& sources,
                               const std::vector<PlacePoint>& destinations, const planning::CostTable& table) {
    std::size_t found = 0;
    for (std::size_t s = 0; s < sources.size(); ++s)
        for (std::size_t d = 0; d < destinations.size(); ++d) {
            INFO("source " << s << ", destination " << d);
            const auto route = planner.plan(sources[s], destinations[d]);
            const auto& cell = table.at(s, d);
            REQUIRE(cell.found == route.found);
            CHECK(cell.reason == route.reason);
            if (!route.found) continue;
            ++found;
            CHECK(cell.cost == Approx(route.cost).epsilon(1e-9).margin(1e-9));
            CHECK(cell.length_m == Approx(route.unrefined_length_m).epsilon(1e-9).margin(1e-9));
            CHECK(cell.length_m >= route.length_m - 1e-9);  // plan() refines; the table does not
        }
    return found;
}

}  // namespace

TEST_CASE("table: every cell is plan()'s cost, on the campus", "[planning][table]") {
    const auto map = test::load_map_string(io::write_string(mapgen::generate_map({}).document));
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto sources = places(map->graph, planner, 12, 1), destinations = places(map->graph, planner, 15, 2);
    const auto table = planner.table(sources, destinations);
    REQUIRE(table.cells.size() == 12 * 15);
    CHECK(check_against_plan(planner, sources, destinations, table) == 12 * 15);  // the campus is connected
    // Two threads: the same table, bit for bit.
    const auto parallel = planner.table(sources, destinations, 2);
    for (std::size_t k = 0; k < table.cells.size(); ++k) {
        CHECK(parallel.cells[k].cost == table.cells[k].cost);
        CHECK(parallel.cells[k].time_s == table.cells[k].time_s);
    }
}

TEST_CASE("table: blocked passages and points off the map", "[planning][table]") {
    const auto map = test::load_map_string(io::write_string(mapgen::generate_map({}).document));
    planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    auto sources = places(map->graph, planner, 5, 3), destinations = places(map->graph, planner, 6, 4);
    sources.push_back({-500.0, -500.0, 1.0});      // far outside
    destinations.push_back({-500.0, -500.0, 1.0});
    // Close every inter-floor passage: no route between the floors.
    for (const auto& p : map->graph.passages())
        if (p.from.resolved() && p.to.resolved() &&
            !map->graph.area(p.from.target).levels.intersects(map->graph.area(p.to.target).levels))
            planner.block_passage(p.index);
    const auto table = planner.table(sources, destinations);
    const std::size_t found = check_against_plan(planner, sources, destinations, table);
    CHECK(found < 5 * 6);
    CHECK(found > 0);
    CHECK(table.at(5, 0).reason == planning::reason::start_outside);
    CHECK(table.at(0, 6).reason == planning::reason::goal_outside);
    CHECK_FALSE(table.sources[5].found);
}

TEST_CASE("table: every cell is plan()'s cost, on the real map", "[planning][table][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto sources = places(map->graph, planner, 20, 5), destinations = places(map->graph, planner, 20, 6);
    const auto table = planner.table(sources, destinations, 2);
    const std::size_t found = check_against_plan(planner, sources, destinations, table);
    CHECK(found == 255);  // of 400: the real map has several components (docs/planning.md)
}
