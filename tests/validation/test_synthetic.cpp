// The synthetic map (synthetic_map.hpp) is valid: a map without defects gets no
// diagnostic at all, which guards against false alarms from exact predicates on shared walls.
#include <catch2/catch.hpp>

#include "osmag/model/area_graph.hpp"
#include "osmag/validation/validator.hpp"
#include "synthetic_map.hpp"

TEST_CASE("a synthetic grid of rooms and corridors has no diagnostic", "[validation][synthetic]") {
    const auto document = osmag::test::synthetic_map(6, 12);
    osmag::Diagnostics load;
    const auto graph = osmag::model::AreaGraph::build(document, load);
    CHECK(load.size() == 0);
    REQUIRE(graph.areas().size() == 2 + 6 * 13);
    REQUIRE(graph.passages().size() == 6 * 13);
    const auto diagnostics = osmag::validation::validate(graph, load);
    std::string found;
    for (const auto& d : diagnostics) found += d.code + ": " + d.message + "\n";
    CHECK(found == "");
}
