// osmag link-floors: the campus without its inter-floor passages plans no route between
// floors; linked, it does, and validates as the original does.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "merge/floor_links.hpp"
#include "support/support.hpp"

using osmag::test::run_cli;

TEST_CASE("osmag link-floors puts back the stairs and elevator links", "[merge][link][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const auto generated = osmag::mapgen::generate_map({}).document;
    const auto original = osmag::model::Map::from_string(osmag::io::write_string(generated), "campus.osm");
    REQUIRE(osmag::test::floor_links(original->graph).size() == 4);
    const auto stripped = osmag::test::without_floor_links(generated, original->graph);
    osmag::io::write_file(stripped, dir + "/floors.osm");
    const auto unlinked = run_cli({"plan", dir + "/floors.osm", "--from", "2,2,1", "--to", "58,10,2"});
    CHECK(unlinked.exit_code == 1);  // no route between the floors

    const auto result = run_cli({"link-floors", dir + "/floors.osm", "-o", dir + "/linked.osm", "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["added"].size() == 4);
    CHECK(j["existing"] == 0);
    CHECK(j["unpaired"].empty());
    CHECK(result.err.find("4 inter-floor passages added, 0 already there") != std::string::npos);
    const auto plan = run_cli({"plan", dir + "/linked.osm", "--from", "2,2,1", "--to", "58,10,2", "--json"});
    REQUIRE(plan.exit_code == 0);
    CHECK(nlohmann::json::parse(plan.out)["found"] == true);
    CHECK(run_cli({"validate", dir + "/linked.osm"}).out.find(" 0 errors") != std::string::npos);

    const auto again = run_cli({"link-floors", dir + "/linked.osm", "-o", dir + "/twice.osm"});
    CHECK(again.exit_code == 0);
    CHECK(again.err.find("0 inter-floor passages added, 4 already there") != std::string::npos);
    const auto exists = run_cli({"link-floors", dir + "/floors.osm", "-o", dir + "/linked.osm"});
    CHECK(exists.exit_code == 2);
}
