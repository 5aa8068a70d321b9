// osmag link-floors: the campus without its inter-floor passages plans no route between
// floors; linked, it does, and validates as the original does. Two floors generated from
// the campus's grids, merged under one building, their stairs marked and linked: a route
// from a room on floor 1 to a room on floor 2.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "generator/map_generator.hpp"
#include "osmag/geometry/polygon.hpp"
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

TEST_CASE("two generated floors merged and linked: a route from floor 1 to floor 2", "[merge][link][generate][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const std::string campus = osmag::test::data_file("campus.osm");
    for (const std::string level : {"1", "2"}) {
        REQUIRE(run_cli({"rasterize", campus, "--level", level, "-o", dir + "/f" + level + ".yaml"}).exit_code == 0);
        REQUIRE(run_cli({"generate", dir + "/f" + level + ".yaml", "--origin", "31.178,121.59", "--level", level, "--name",
                         "F" + level, "--height", "3.2", "-o", dir + "/g" + level + ".osm"})
                    .exit_code == 0);
    }
    const auto merged = run_cli({"merge", dir + "/g1.osm", dir + "/g2.osm", "--building", "B", "-o", dir + "/m.osm"});
    REQUIRE(merged.exit_code == 0);
    CHECK(merged.err.find("building way/") != std::string::npos);
    CHECK(merged.err.find("over 2 floors") != std::string::npos);
    // What a map author does in JOSM: the generated rooms where the campus has its stairs
    // become stairs.
    const auto original = osmag::model::Map::load(campus);
    auto map = osmag::model::Map::load(dir + "/m.osm");
    std::size_t marked = 0;
    for (const auto& stairs : original->graph.areas()) {
        if (stairs.type != osmag::model::AreaType::stairs) continue;
        osmag::model::LocalPoint centre{0, 0};
        for (const auto& p : stairs.polygon) centre.x += p.x / stairs.polygon.size(), centre.y += p.y / stairs.polygon.size();
        for (const auto& area : map->graph.areas())
            if (area.is_leaf() && area.levels == stairs.levels &&
                osmag::geometry::locate(area.polygon, centre) == osmag::geometry::PointLocation::inside)
                map->document.ways[area.way].set_tag("osmAG:areaType", "stairs"), ++marked;
    }
    REQUIRE(marked == 4);  // B1's and B2's stairs, on both floors
    osmag::io::write_file(map->document, dir + "/marked.osm");
    CHECK(run_cli({"plan", dir + "/marked.osm", "--from", "2,2,1", "--to", "5,10,2"}).exit_code == 1);

    const auto linked = run_cli({"link-floors", dir + "/marked.osm", "-o", dir + "/linked.osm", "--json"});
    REQUIRE(linked.exit_code == 0);
    const auto j = nlohmann::json::parse(linked.out);
    REQUIRE(j["added"].size() == 2);
    // The two floors' stairs have walls at the same places but their own nodes (renumbered
    // by the merge): each pair's wall is joined within --snap.
    CHECK(j["added"][0]["snapped"] == true);
    CHECK(j["added"][1]["snapped"] == true);
    CHECK(j["no_shared_wall"].empty());
    CHECK(run_cli({"validate", dir + "/linked.osm"}).out.find(" 0 errors") != std::string::npos);
    const auto route = run_cli({"plan", dir + "/linked.osm", "--from", "2,2,1", "--to", "5,10,2", "--json"});
    REQUIRE(route.exit_code == 0);
    const auto expected = run_cli({"plan", campus, "--from", "2,2,1", "--to", "5,10,2", "--json"});
    REQUIRE(expected.exit_code == 0);
    const auto r = nlohmann::json::parse(route.out);
    CHECK(r["climbed_m"].get<double>() == Approx(3.2));
    // The link is on the longest wall of the stairs that nothing else uses, near their
    // door; the campus drew its links on the back wall, 5 m further on: the route is
    // shorter than the campus's, and never shorter than the straight line with the climb.
    const double length = r["length_m"], truth = nlohmann::json::parse(expected.out)["length_m"];
    CHECK(length <= truth);
    CHECK(length >= std::hypot(std::hypot(5.0 - 2.0, 10.0 - 2.0), 3.2));
}
