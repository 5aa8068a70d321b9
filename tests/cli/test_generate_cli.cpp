// osmag generate: from the bundled campus's floor, rasterised, back to an osmAG map that
// validates, plans and compares; its report; its errors.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "osmag/model/map.hpp"
#include "support/support.hpp"

using osmag::test::run_cli;

namespace {

// The bundled campus's level 1 as map_server files in a new folder; returns the YAML.
std::string campus_floor(const std::string& dir) {
    const auto raster = run_cli({"rasterize", osmag::test::data_file("campus.osm"), "--level", "1", "-o",
                                 dir + "/floor.yaml"});
    REQUIRE(raster.exit_code == 0);
    return dir + "/floor.yaml";
}

// The campus root: generated maps put the grid's (0, 0) there, so they share its frame.
constexpr const char* campus_origin = "31.178,121.59";

}  // namespace

TEST_CASE("osmag generate: a rasterised floor back as areas and doors", "[generation][generate][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const std::string yaml = campus_floor(dir);
    const auto result = run_cli({"generate", yaml, "-o", dir + "/out.osm", "--origin", campus_origin, "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["map"]["rooms"] == 20);
    CHECK(j["map"]["corridors"] == 3);
    CHECK(j["map"]["doorways"] == 22);
    CHECK(j["map"]["openings"] == 0);
    CHECK(j["georeferenced"] == true);
    CHECK(j["free_space"]["regions"] == 1);
    // One nub of two pixels, a cell wide, beside a wall's round end (near the floor's
    // south-west corner), no 3 × 3 free block holds: pruned as a spur.
    CHECK(j["noise"]["spur_cells_pruned"] == 2);
    CHECK(j["grid"]["width"] == 1206);
    CHECK(result.err.find("1206 × 256 px at 0.05 m: 1 free regions") != std::string::npos);
    CHECK(result.err.find("20 rooms, 3 corridors, 22 doorways, 0 openings") != std::string::npos);
    CHECK(result.err.find("warning") == std::string::npos);

    const auto validate = run_cli({"validate", dir + "/out.osm"});
    CHECK(validate.exit_code == 0);
    CHECK(validate.out.find("0 errors, 0 warnings") != std::string::npos);
    const auto compare = run_cli({"compare", osmag::test::data_file("campus.osm"), dir + "/out.osm", "--level", "1",
                                  "--json"});
    REQUIRE(compare.exit_code == 0);
    const auto c = nlohmann::json::parse(compare.out);
    CHECK(c["areas"]["precision"] == 1.0);
    CHECK(c["areas"]["recall"] == 1.0);
    CHECK(c["doorways"]["recall"] == 1.0);
    // Routable at once: across the floor, about as long as on the drawn map (61.634 m; the
    // walls narrow every door by their thickness).
    const auto plan = run_cli({"plan", dir + "/out.osm", "--from", "2,2,1", "--to", "58,11,1", "--json"});
    REQUIRE(plan.exit_code == 0);
    const auto route = nlohmann::json::parse(plan.out);
    CHECK(route["found"] == true);
    CHECK(route["length_m"].get<double>() > 61.6);
    CHECK(route["length_m"].get<double>() < 61.634 * 1.05);
    // The same input gives the same file.
    REQUIRE(run_cli({"generate", yaml, "-o", dir + "/again.osm", "--origin", campus_origin}).exit_code == 0);
    CHECK(osmag::test::read_text(dir + "/out.osm") == osmag::test::read_text(dir + "/again.osm"));
}

TEST_CASE("osmag generate: options, placeholder origin, errors", "[generation][generate][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const std::string yaml = campus_floor(dir);
    const auto plain = run_cli({"generate", yaml, "-o", dir + "/plain.osm", "--level", "2", "--name", "B7"});
    REQUIRE(plain.exit_code == 0);
    CHECK(plain.err.find("warning: no --origin") != std::string::npos);
    const auto map = osmag::model::Map::load(dir + "/plain.osm");
    CHECK(map->graph.find_areas_by_osmag_id("B7").size() == 1);
    CHECK(map->graph.find_areas_by_osmag_id("B7-R01").size() == 1);
    CHECK(map->graph.find_areas_by_osmag_id("B7-COR-01").size() == 1);
    CHECK(map->graph.levels() == std::vector<double>{2.0});
    // Without a YAML: the image, its resolution and its origin.
    const auto image = run_cli({"generate", "--image", dir + "/floor.pgm", "--resolution", "0.05", "--origin-xy",
                                "-0.15,-0.15", "-o", dir + "/image.osm"});
    CHECK(image.exit_code == 0);
    CHECK(image.err.find("20 rooms, 3 corridors, 22 doorways") != std::string::npos);

    const auto exists = run_cli({"generate", yaml, "-o", dir + "/plain.osm"});
    CHECK(exists.exit_code == 2);
    CHECK(exists.err.find("exists; use -O/--overwrite to replace it") != std::string::npos);
    const auto missing = run_cli({"generate", dir + "/none.yaml", "-o", dir + "/x.osm"});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("none.yaml") != std::string::npos);
    const auto both = run_cli({"generate", yaml, "--image", dir + "/floor.pgm", "-o", dir + "/x.osm"});
    CHECK(both.exit_code == 2);
    const auto door = run_cli({"generate", yaml, "--door-width", "0", "-o", dir + "/x.osm"});
    CHECK(door.exit_code == 2);
    CHECK(door.err.find("door width") != std::string::npos);
    const auto spur = run_cli({"generate", yaml, "--spur-width", "-1", "-o", dir + "/x.osm"});
    CHECK(spur.exit_code == 2);
    CHECK(spur.err.find("the spur width must be finite and >= 0") != std::string::npos);
    const auto origin = run_cli({"generate", yaml, "--origin", "95,0", "-o", dir + "/x.osm"});
    CHECK(origin.exit_code == 2);
    const auto level = run_cli({"generate", yaml, "--level", "one", "-o", dir + "/x.osm"});
    CHECK(level.exit_code == 2);
    CHECK(!std::filesystem::exists(dir + "/x.osm"));
}
