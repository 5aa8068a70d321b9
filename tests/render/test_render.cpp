// Pictures and GeoJSON export: exact element counts in the SVG, the route polyline's
// points, PNG size read back from the file, xmllint's view of the SVG (the CLI and
// ogrinfo's view of the export: tests/cli/test_render.cpp).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "osmag/model/map.hpp"
#include "osmag/render/geojson_export.hpp"
#include "osmag/render/picture.hpp"
#include "osmag/render/route.hpp"
#include "render_checks.hpp"
#include "support/support.hpp"

namespace {

using namespace osmag;
using namespace osmag::test;

std::unique_ptr<model::Map> campus() { return model::Map::load(test::data_file("campus.osm")); }

/// The campus route of tools/example.sh: what `osmag plan data/campus.osm --from 2,2,1
/// --to 58,10,2 --json` writes (tests/cli/test_render.cpp checks that it still does).
/// Render does not depend on the planner.
render::Route campus_route() { return render::parse_route_json(test::read_text(test::fixture("render/campus_route.json"))); }

/// Occurrences of the code's data-code attribute (one per diagnostic drawn).
std::size_t drawn(const std::string& svg, const std::string& code) {
    return count_of(svg, "data-code=\"" + code + "\"");
}

}  // namespace

TEST_CASE("render: one path per area on the chosen floor of the campus", "[render]") {
    const auto map = campus();
    for (const auto& [level, areas, passages] : {std::tuple{1.0, 28u, 22u}, std::tuple{2.0, 27u, 24u}}) {
        render::PictureOptions options;
        options.levels = {level};
        options.width = 1200;
        const auto picture = render::render_svg(map->graph, options);
        CHECK(picture.stats.panels == 1);
        CHECK(picture.stats.areas == areas);
        CHECK(count_of(picture.svg, "<path class=\"area ") == areas);
        CHECK(picture.stats.passages == passages);
        CHECK(count_of(picture.svg, "<polyline class=\"passage ") == passages);
        CHECK(picture.width == 1200);
        CHECK(count_of(picture.svg, "width=\"1200\"") == 1);
        // Names stay text: the corridor's name is a <text> element.
        CHECK(picture.svg.find(">B1 corridor " + std::to_string(int(level)) + "</text>") != std::string::npos);
        CHECK(picture.stats.labels > 10);
    }
}

TEST_CASE("render: the SVG parses as XML and has the expected elements", "[render]") {
    TOOL_OR_SKIP("xmllint", "libxml2-utils");
    const auto map = campus();
    const auto route = campus_route();
    REQUIRE(route.points.size() == 10);
    render::PictureOptions options;
    options.levels = {1};
    options.title = "campus <level 1> & \"route\"";  // escaped, not broken
    const auto picture = render::render_svg(map->graph, options, &route);
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/campus.svg";
    test::write_text(path, picture.svg);
    require_well_formed(path);
    const long areas = xpath_count(path, "count(//*[local-name()='path'][starts-with(@class,'area ')])");
    CHECK(areas == 28);
    CHECK(xpath_count(path, "count(//*[local-name()='polyline'][@class='route'])") == 1);
    CHECK(xpath_count(path, "count(//*[local-name()='g'][@class='start'])") == 1);
    CHECK(xpath_count(path, "count(//*[local-name()='g'][@class='goal'])") == 0);  // goal is on level 2
    CHECK(xpath_count(path, "count(//*[local-name()='g'][@class='floor-change'])") == 1);
    CHECK(xpath_count(path, "count(//*[local-name()='text'][@class='title'])") == 1);
    // Level 1 holds the first 5 points of the route (the elevator-stairs hop goes to level 2).
    CHECK(route_polyline_points(picture.svg) == std::vector<std::size_t>{5});
    CHECK(picture.svg.find(">to level 2</text>") != std::string::npos);
}

TEST_CASE("render: the route across two floors keeps every point of the plan", "[render]") {
    const auto map = campus();
    const auto route = campus_route();
    REQUIRE(route.points.size() == 10);
    const auto picture = render::render_svg(map->graph, {}, &route);  // both floors
    CHECK(picture.stats.panels == 2);
    CHECK(picture.stats.areas == 28 + 27);
    const auto runs = route_polyline_points(picture.svg);
    CHECK(runs == std::vector<std::size_t>{5, 5});
    CHECK(picture.stats.route_points == route.points.size());
    CHECK(count_of(picture.svg, "<g class=\"floor-change\">") == 2);
    CHECK(picture.svg.find(">from level 1</text>") != std::string::npos);
}

TEST_CASE("render: bad route files are reported", "[render]") {
    CHECK_THROWS_AS(render::parse_route_json("{\"found\": false, \"reason\": \"plan.no_route\", \"path\": []}"),
                    render::RouteError);
    CHECK_THROWS_AS(render::parse_route_json("not json"), render::RouteError);
    CHECK_THROWS_AS(render::parse_route_json("{\"path\": [{\"x\": 1, \"y\": 2}]}"), render::RouteError);  // no level
    CHECK(render::parse_route_json("{\"path\": [{\"x\": 1, \"y\": 2, \"level\": 1}]}").points.size() == 1);
}

TEST_CASE("render: a level the map does not use, and sizes, are errors", "[render]") {
    const auto map = campus();
    render::PictureOptions options;
    options.levels = {3};
    CHECK_THROWS_AS(render::render_svg(map->graph, options), render::RenderError);
    options.levels = {1};
    options.width = 100;
    CHECK_THROWS_AS(render::render_svg(map->graph, options), render::RenderError);
}

TEST_CASE("render: the PNG has the requested size", "[render]") {
    const auto map = campus();
    render::PictureOptions options;
    options.levels = {2};
    options.width = 640;
    options.height = 480;
    const auto picture = render::render_svg(map->graph, options);
    CHECK(picture.width == 640);
    CHECK(picture.height == 480);
    const auto png = render::svg_to_png(picture.svg, picture.width, picture.height);
    const auto size = png_size(png);
    CHECK(size.width == 640);
    CHECK(size.height == 480);
    CHECK_THROWS_AS(render::svg_to_png("<svg", 10, 10), render::RenderError);
    CHECK_THROWS_AS(render::svg_to_png(picture.svg, 20000, 20000), render::RenderError);  // 400 Mpx
}

TEST_CASE("render: the real map, one path per area on each floor", "[render][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    // Counted from the file: 119 areas tagged level=1, 150 level=2, one without a level.
    for (const auto& [level, areas, passages] : {std::tuple{1.0, 119u, 144u}, std::tuple{2.0, 150u, 169u}}) {
        render::PictureOptions options;
        options.levels = {level};
        const auto picture = render::render_svg(map->graph, options);
        CHECK(count_of(picture.svg, "<path class=\"area ") == areas);
        CHECK(picture.stats.passages == passages);
    }
    const auto both = render::render_svg(map->graph, {});
    CHECK(count_of(both.svg, "<path class=\"area ") == 119 + 150);
    // Leaves only: the 4 structures that hold other areas are left out (4 hold none).
    render::PictureOptions leaves;
    leaves.leaves_only = true;
    const auto leaf_picture = render::render_svg(map->graph, leaves);
    CHECK(count_of(leaf_picture.svg, "<path class=\"area structure") == 4);
    CHECK(count_of(leaf_picture.svg, "<path class=\"area ") == 119 + 150 - 4);
}

TEST_CASE("render: diagnostics are drawn on their floors, from their severity up", "[render]") {
    const auto map = campus();
    const auto diagnostic = [](const char* code, Severity severity, std::optional<Location> location,
                               std::vector<Shape> shapes) {
        Diagnostic d;
        d.code = code;
        d.severity = severity;
        d.message = "made by the test";
        d.location = std::move(location);
        d.shapes = std::move(shapes);
        return d;
    };
    Diagnostics diagnostics;
    diagnostics.add(diagnostic("test.polygon", Severity::error, Location{5, 5, "1"},
                               {{Shape::Kind::polygon, {{{4, 4}, {6, 4}, {6, 6}}}}}));
    diagnostics.add(diagnostic("test.line", Severity::warning, Location{5, 5, "2"},
                               {{Shape::Kind::line, {{{4, 4}, {8, 4}}}}}));
    diagnostics.add(diagnostic("test.point", Severity::info, Location{5, 5, "1;2"},
                               {{Shape::Kind::point, {{{5, 5}}}}}));
    diagnostics.add(diagnostic("test.anchor", Severity::warning, Location{5, 5, ""}, {}));  // every floor
    diagnostics.add(diagnostic("test.nowhere", Severity::error, std::nullopt, {}));          // not drawn
    const auto picture = render::render_svg(map->graph, {}, nullptr, &diagnostics);
    CHECK(picture.stats.diagnostics == 4);
    CHECK(drawn(picture.svg, "test.polygon") == 1);
    CHECK(drawn(picture.svg, "test.line") == 1);
    CHECK(drawn(picture.svg, "test.point") == 0);
    CHECK(drawn(picture.svg, "test.anchor") == 2);
    CHECK(drawn(picture.svg, "test.nowhere") == 0);
    CHECK(count_of(picture.svg, "<path fill-rule=\"evenodd\" fill=\"#d7191c\"") == 1);  // error red
    CHECK(count_of(picture.svg, "<polyline fill=\"none\" stroke=\"#f08c00\"") == 1);    // warning orange
    CHECK(picture.svg.find(">test.anchor \xc3\x97" "2</text>") != std::string::npos);     // legend

    render::PictureOptions all;
    all.min_severity = Severity::info;
    const auto with_info = render::render_svg(map->graph, all, nullptr, &diagnostics);
    CHECK(with_info.stats.diagnostics == 6);
    CHECK(drawn(with_info.svg, "test.point") == 2);
    CHECK(count_of(with_info.svg, "<circle r=\"5\" fill=\"#ffffff\" fill-opacity=\"0.6\" stroke=\"#2c7bb6\"") == 2);
}

TEST_CASE("export: GeoJSON of areas and passages", "[render][export]") {
    const auto map = campus();
    render::GeoJsonExportStats stats;
    const auto text = render::export_geojson(map->graph, {}, &stats);
    CHECK(stats.areas == 52);
    CHECK(stats.passages == 46);
    const auto j = nlohmann::json::parse(text);
    REQUIRE(j["features"].size() == 98);
    const auto& first = j["features"][0];
    CHECK(first["geometry"]["type"] == "Polygon");
    CHECK(first["properties"]["osmAG:type"] == "area");
    CHECK(first["properties"]["kind"] == "area");
    CHECK(first["id"] == first["properties"]["element"]);
    const auto& ring = first["geometry"]["coordinates"][0];
    CHECK(ring.front() == ring.back());
    // Near the campus root (lat 31.178, lon 121.59): [lon, lat] order.
    CHECK(ring[0][0].get<double>() == Approx(121.59).margin(0.01));
    CHECK(ring[0][1].get<double>() == Approx(31.178).margin(0.01));

    render::GeoJsonExportOptions level1;
    level1.level = 1;
    render::export_geojson(map->graph, level1, &stats);
    CHECK(stats.areas == 28);
    CHECK(stats.passages == 22);
    render::GeoJsonExportOptions leaves;
    leaves.leaves_only = true;
    render::export_geojson(map->graph, leaves, &stats);
    CHECK(stats.areas == 45);
}

TEST_CASE("render: a map without levels is one panel, names are escaped", "[render]") {
    const auto map = model::Map::load(test::fixture("render/no_levels.osm"));
    REQUIRE(map->graph.levels().empty());
    const auto picture = render::render_svg(map->graph, {});
    CHECK(picture.stats.panels == 1);
    CHECK(count_of(picture.svg, "<path class=\"area ") == 3);  // the 2-node "sliver" is drawn as its line
    CHECK(count_of(picture.svg, "<polyline class=\"passage door\"") == 1);
    CHECK(picture.svg.find(">Lab &lt;A> &amp; \"B\"</text>") != std::string::npos);
    CHECK(picture.svg.find("data-name=\"Lab &lt;A&gt; &amp; &quot;B&quot;\"") != std::string::npos);
    // Its validation problems: tests/cli/test_render.cpp.
    CHECK(picture.svg.find("All areas (no levels)") != std::string::npos);
    // A level of a map without levels is an error, not an empty picture.
    render::PictureOptions level1;
    level1.levels = {1};
    CHECK_THROWS_AS(render::render_svg(map->graph, level1), render::RenderError);

    render::GeoJsonExportStats stats;
    const auto j = nlohmann::json::parse(render::export_geojson(map->graph, {}, &stats));
    CHECK(stats.areas == 3);
    CHECK(stats.passages == 1);
    CHECK(j["features"][2]["id"] == "way/-13");
    CHECK(j["features"][2]["geometry"].is_null());  // 2 vertices: no polygon
    CHECK(j["features"][3]["properties"]["from"] == "way/-10");
    CHECK(j["features"][3]["properties"]["to"] == "way/-11");
    CHECK(j["features"][0]["properties"]["name"] == "Lab <A> & \"B\"");
    CHECK(j["features"][0]["properties"]["parent"].is_null());
    // RFC 7946: the outer ring is counter-clockwise (positive shoelace in lon/lat).
    const auto& ring = j["features"][0]["geometry"]["coordinates"][0];
    double twice = 0;
    for (std::size_t k = 0; k + 1 < ring.size(); ++k)
        twice += ring[k][0].get<double>() * ring[k + 1][1].get<double>() -
                 ring[k + 1][0].get<double>() * ring[k][1].get<double>();
    CHECK(twice > 0);
}
