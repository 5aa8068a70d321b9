// Validation on two threads gives what one thread gives, in the same order, to the last
// measured value and problem shape (the JSON and GeoJSON reports compared as text).
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/validation/report.hpp"
#include "osmag/validation/validator.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

void check_same_on_threads(const model::Map& map, std::size_t expected) {
    validation::ValidationOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const auto serial = validation::validate(map.graph, map.diagnostics, one);
    const auto parallel = validation::validate(map.graph, map.diagnostics, two);
    CHECK(serial.size() == expected);
    CHECK(validation::to_json(parallel) == validation::to_json(serial));
    CHECK(validation::to_geojson(parallel, map.graph.frame()) == validation::to_geojson(serial, map.graph.frame()));
}

}  // namespace

TEST_CASE("validation on two threads: the real map's findings, in order", "[validation][threads][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    check_same_on_threads(*map, 418);
}

TEST_CASE("validation on two threads: a generated campus with defects", "[validation][threads]") {
    auto document = mapgen::generate_map({}).document;
    // Defects: every fifth node 2 m north.
    for (auto& node : document.nodes) node.lat += (node.id % 5 == 0) ? 2e-5 : 0.0;
    const auto map = model::Map::from_string(io::write_string(document), "campus.osm");
    const auto serial = validation::validate(map->graph, map->diagnostics);
    REQUIRE(serial.size() > 10);
    std::set<std::string> groups;
    for (const auto& d : serial) groups.insert(d.code.substr(0, d.code.find('.')));
    CHECK(groups.size() >= 2);  // findings of more than one group of checks
    check_same_on_threads(*map, serial.size());
}
