// Check selection patterns and the JSON / GeoJSON reports.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "helpers.hpp"
#include "osmag/validation/report.hpp"
#include "support/support.hpp"

using namespace osmag::validation;

TEST_CASE("glob patterns", "[validation][options]") {
    CHECK(glob_match("hierarchy.*", "hierarchy.parent_cycle"));
    CHECK_FALSE(glob_match("hierarchy.*", "overlap.siblings"));
    CHECK(glob_match("*", "anything"));
    CHECK(glob_match("*.dangling", "reference.dangling"));
    CHECK(glob_match("a*b*c", "aXXbYYc"));
    CHECK_FALSE(glob_match("a*b*c", "aXXbYY"));
    CHECK(glob_match("passage.node_off_boundary", "passage.node_off_boundary"));
    CHECK_FALSE(glob_match("passage.node", "passage.node_off_boundary"));
}

TEST_CASE("check filters", "[validation][options]") {
    CHECK(split_patterns(" hierarchy.* , -graph.*,,") == std::vector<std::string>{"hierarchy.*", "-graph.*"});
    const CheckFilter all;
    CHECK(all.enabled("graph.disconnected"));
    const CheckFilter only({"hierarchy.*", "-graph.*"});
    CHECK(only.enabled("hierarchy.level_mismatch"));
    CHECK_FALSE(only.enabled("graph.disconnected"));
    CHECK_FALSE(only.enabled("overlap.siblings"));
    const CheckFilter except({"-graph.*"});
    CHECK(except.enabled("overlap.siblings"));
    CHECK_FALSE(except.enabled("graph.isolated_area"));
    const CheckFilter later_wins({"-overlap.*", "overlap.siblings"});
    CHECK(later_wins.enabled("overlap.siblings"));
    CHECK_FALSE(later_wins.enabled("overlap.unrelated"));
}

TEST_CASE("catalogue codes are unique and dotted", "[validation][options]") {
    std::set<std::string> codes;
    for (const auto& check : check_catalog()) {
        CHECK(std::string(check.code).find('.') != std::string::npos);
        CHECK(codes.insert(check.code).second);
    }
    CHECK(codes.size() == 38);
}

TEST_CASE("JSON report", "[validation][report]") {
    const auto v = osmag::test::validate_file(osmag::test::fixture("validation/hierarchy.child_outside_parent.osm"));
    const auto json = nlohmann::json::parse(to_json(v->diagnostics));
    CHECK(json["summary"]["errors"] == 1);
    CHECK(json["summary"]["warnings"] == 0);
    CHECK(json["summary"]["infos"] == 0);
    REQUIRE(json["diagnostics"].size() == 1);
    const auto& d = json["diagnostics"][0];
    CHECK(d["code"] == "hierarchy.child_outside_parent");
    CHECK(d["severity"] == "error");
    CHECK(d["elements"] == nlohmann::json::array({"way/-11", "way/-10"}));
    CHECK(d["line"].get<int>() > 0);
    CHECK(d["location"]["level"] == "1");
    CHECK(d["distance_m"].get<double>() == Approx(1.0).epsilon(0.01));
    CHECK(d["values"]["area_m2"].get<double>() == Approx(10.0).epsilon(0.01));
    const auto empty = nlohmann::json::parse(to_json({}));
    CHECK(empty["diagnostics"].empty());
    CHECK(empty["summary"]["errors"] == 0);
}

TEST_CASE("GeoJSON report in WGS84", "[validation][report]") {
    const auto v = osmag::test::validate_file(osmag::test::fixture("validation/hierarchy.child_outside_parent.osm"));
    const auto geojson = nlohmann::json::parse(to_geojson(v->diagnostics, v->graph.frame()));
    CHECK(geojson["type"] == "FeatureCollection");
    REQUIRE(geojson["features"].size() == 1);
    const auto& feature = geojson["features"][0];
    CHECK(feature["geometry"]["type"] == "Polygon");
    CHECK(feature["properties"]["code"] == "hierarchy.child_outside_parent");
    CHECK(feature["properties"]["severity"] == "error");
    // The 1 m strip outside reaches west of the root (lon 121, lat 31); all within 11 m.
    double west = 180;
    for (const auto& position : feature["geometry"]["coordinates"][0]) {
        CHECK(position[0].get<double>() == Approx(121.0).margin(1.2e-4));
        CHECK(position[1].get<double>() == Approx(31.0).margin(1e-4));
        west = std::min(west, position[0].get<double>());
    }
    CHECK(west == Approx(121.0 - 1.0 / (111320.0 * std::cos(31.0 * M_PI / 180))).margin(1e-7));
    // A diagnostic with a location but no shape becomes a Point.
    const auto w = osmag::test::validate_file(osmag::test::fixture("validation/area.missing_type.osm"));
    const auto points = nlohmann::json::parse(to_geojson(w->diagnostics, w->graph.frame()));
    REQUIRE(points["features"].size() == 1);
    CHECK(points["features"][0]["geometry"]["type"] == "Point");
}
