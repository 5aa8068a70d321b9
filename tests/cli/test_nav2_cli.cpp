// osmag export --nav2-route-graph: the campus's graph in the map frame or WGS84; one format.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/support.hpp"

using osmag::test::run_cli;

TEST_CASE("osmag export --nav2-route-graph", "[interop][nav2][cli]") {
    const std::string campus = osmag::test::data_file("campus.osm");
    const auto local = run_cli({"export", campus, "--nav2-route-graph", "--compact"});
    REQUIRE(local.exit_code == 0);
    CHECK(local.err == "osmag export: Nav2 route graph of 46 nodes and 418 edges (pedestrian, local metres, frame 'map')\n");
    const auto j = nlohmann::json::parse(local.out);
    REQUIRE(j["features"].size() == 46 + 418);
    CHECK(j["features"][0]["geometry"]["coordinates"][0].get<double>() == Approx(2.0));  // metres
    const auto geo = run_cli({"export", campus, "--nav2-route-graph", "--crs", "wgs84", "--level", "1"});
    REQUIRE(geo.exit_code == 0);
    const auto g = nlohmann::json::parse(geo.out);
    CHECK(g["features"][0]["geometry"]["coordinates"][0].get<double>() == Approx(121.59).margin(0.001));  // longitude
    CHECK(g["features"].size() < j["features"].size());
    CHECK(run_cli({"export", campus, "--nav2-route-graph", "--geojson"}).exit_code == 2);
    CHECK(run_cli({"export", campus}).exit_code == 2);
    CHECK(run_cli({"export", campus, "--nav2-route-graph", "--crs", "utm"}).exit_code == 2);
    CHECK(run_cli({"export", campus, "--nav2-route-graph", "--level", "7"}).exit_code == 2);  // no such level
}
