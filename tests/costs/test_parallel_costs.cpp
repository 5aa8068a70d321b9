// Traversal costs computed on several threads are those of one thread, bit for bit: every
// matrix entry, reason, crossing point and stored path, on the campus and the real map.
#include <catch2/catch.hpp>

#include "generator/map_generator.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

void check_same_on_threads(const model::AreaGraph& graph) {
    costs::TraversalCosts serial, parallel;
    costs::CostOptions options;
    serial.compute(graph, options);
    options.threads = 2;
    parallel.compute(graph, options);
    REQUIRE(serial.areas().size() == parallel.areas().size());
    CHECK(parallel.stats().recomputed == serial.stats().recomputed);
    for (std::size_t k = 0; k < serial.areas().size(); ++k) {
        const auto& a = serial.areas()[k];
        const auto& b = parallel.areas()[k];
        INFO("area " << a.area);
        REQUIRE(a.area == b.area);
        CHECK(a.passages == b.passages);
        CHECK(a.crossing_points == b.crossing_points);
        CHECK(a.matrix == b.matrix);
        CHECK(a.reasons == b.reasons);
        REQUIRE(a.has_paths() == b.has_paths());
        if (a.has_paths()) CHECK(*a.paths == *b.paths);
    }
}

}  // namespace

TEST_CASE("costs on two threads equal one thread's, on the campus", "[costs][threads]") {
    const auto map = model::Map::from_string(io::write_string(mapgen::generate_map({}).document), "campus.osm");
    check_same_on_threads(map->graph);
}

TEST_CASE("costs on two threads equal one thread's, on the real map", "[costs][threads][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    check_same_on_threads(map->graph);
}
