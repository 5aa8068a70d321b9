// osmag plan on the command line (runs build/bin/osmag).
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/building_map.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {
std::string write_building() {
    const std::string path = test::temp_dir() + "/building.osm";
    test::write_text(path, test::building_map().xml);
    return path;
}
}  // namespace

TEST_CASE("osmag plan --json: a route across floors", "[planning][cli]") {
    const auto map = write_building();
    const auto r = test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--json", "--no-refine"});
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["found"] == true);
    CHECK(j["reason"] == "plan.found");
    CHECK(j["areas"].size() == 6);
    CHECK(j["passages"].size() == 5);
    CHECK(j["area_names"][2] == "S1");
    CHECK(j["length_m"].get<double>() == Approx(2 * std::sqrt(11.25) + 2 * std::sqrt(10.25) + 9).epsilon(1e-9));
    CHECK(j["path"].front()["level"] == 1.0);
    CHECK(j["path"].back()["level"] == 2.0);
    CHECK(j["path"].back()["z"].get<double>() - j["path"].front()["z"].get<double>() == Approx(3.0));
    CHECK(j["refinement"] == "none");
    CHECK(j["unrefined_length_m"].get<double>() == j["length_m"].get<double>());

    // Refined (the default): through the same corridor, never longer; no fallback to the descent.
    const auto refined = test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--json"});
    REQUIRE(refined.exit_code == 0);
    const auto k = nlohmann::json::parse(refined.out);
    CHECK(k["refinement"] == "funnel");
    CHECK(k["areas"] == j["areas"]);
    CHECK(k["unrefined_length_m"].get<double>() == Approx(j["length_m"].get<double>()).epsilon(1e-12));
    CHECK(k["length_m"].get<double>() <= k["unrefined_length_m"].get<double>());

    // --avoid the flight: the elevator instead (its ref is way/<id>).
    const auto ids = test::building_map().ids;
    const auto avoided = test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--json", "--avoid",
                                        "way/" + std::to_string(ids.at("flight"))});
    REQUIRE(avoided.exit_code == 0);
    CHECK(nlohmann::json::parse(avoided.out)["area_names"][2] == "E1");
}

TEST_CASE("osmag plan: profiles, GeoJSON, errors and exit codes", "[planning][cli]") {
    const auto map = write_building();
    const auto mower = test::run_cli({"plan", map, "--from", "2.5,-1,1", "--to", "17.5,-1,1", "--json", "--profile",
                                      test::fixture("planning/no_grass_penalty.json")});
    REQUIRE(mower.exit_code == 0);
    CHECK(nlohmann::json::parse(mower.out)["areas"].size() == 1);
    const auto wheels = test::run_cli({"plan", map, "--from", "2.5,-1,1", "--to", "17.5,-1,1", "--json", "--profile",
                                       "wheeled"});
    REQUIRE(wheels.exit_code == 0);
    CHECK(nlohmann::json::parse(wheels.out)["areas"].size() == 3);

    const auto geo = test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--geojson"});
    REQUIRE(geo.exit_code == 0);
    const auto g = nlohmann::json::parse(geo.out);
    CHECK(g["type"] == "FeatureCollection");
    REQUIRE(g["features"].size() == 3);
    CHECK(g["features"][0]["geometry"]["type"] == "LineString");
    CHECK(g["features"][0]["geometry"]["coordinates"][0][1].get<double>() == Approx(31.0).margin(0.001));

    const auto outside = test::run_cli({"plan", map, "--from", "100,100,1", "--to", "4,7,1", "--json"});
    CHECK(outside.exit_code == 1);
    const auto o = nlohmann::json::parse(outside.out);
    CHECK(o["found"] == false);
    CHECK(o["reason"] == "plan.start_outside_map");
    CHECK(o["start"]["nearest_area"].is_string());
    CHECK(outside.err.find("nearest") != std::string::npos);

    CHECK(test::run_cli({"plan", map, "--from", "4,7", "--to", "4,7,1"}).exit_code == 2);
    CHECK(test::run_cli({"plan", map, "--from", "4,7,1"}).exit_code == 2);
    CHECK(test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--profile", "flying"}).exit_code == 2);
    const auto bad = test::run_cli(
        {"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--profile", test::fixture("planning/bad_profile.json")});
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("speed_mps") != std::string::npos);
    CHECK(test::run_cli({"plan", map, "--from", "4,7,1", "--to", "4,7,2", "--avoid", "nothing"}).exit_code == 2);
    CHECK(test::run_cli({"plan", "/nonexistent.osm", "--from", "4,7,1", "--to", "4,7,2"}).exit_code == 2);
}

TEST_CASE("osmag plan --queries: one JSON object per line, ids echoed", "[planning][cli]") {
    const auto map = write_building();
    const auto r = test::run_cli({"plan", map, "--queries", test::fixture("planning/queries_local.csv")});
    CHECK(r.exit_code == 1);  // query c starts outside the map
    std::istringstream lines(r.out);
    std::string line;
    std::vector<nlohmann::json> rows;
    while (std::getline(lines, line)) rows.push_back(nlohmann::json::parse(line));
    REQUIRE(rows.size() == 3);
    CHECK(rows[0]["id"] == "a");
    CHECK(rows[0]["found"] == true);
    CHECK(rows[1]["id"] == "b");
    CHECK(rows[1]["areas"].size() == 3);
    CHECK(rows[2]["reason"] == "plan.goal_outside_map");
}

TEST_CASE("osmag plan --queries on the real map's reference queries", "[planning][cli][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const std::string queries = path.substr(0, path.size() - 4) + ".queries.csv";
    const auto r = test::run_cli({"plan", path, "--queries", queries});
    CHECK(r.exit_code == 1);  // 19 and 20 have no route
    std::istringstream lines(r.out);
    std::string line;
    std::size_t found = 0, rows = 0;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        ++rows;
        found += j["found"].get<bool>();
        if (j["id"] == "19" || j["id"] == "20") CHECK(j["reason"] == "plan.no_route");
    }
    CHECK(rows == 22);
    CHECK(found == 20);
}

TEST_CASE("osmag plan --queries on 1 or 2 threads: the same lines in input order, --no-path", "[planning][cli][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const std::string queries = path.substr(0, path.size() - 4) + ".queries.csv";
    const auto one = test::run_cli({"plan", path, "--queries", queries, "--threads", "1"});
    const auto two = test::run_cli({"plan", path, "--queries", queries, "--threads", "2"});
    CHECK(one.out == two.out);
    const auto bare = test::run_cli({"plan", path, "--queries", queries, "--threads", "2", "--no-path"});
    std::istringstream full_lines(one.out), bare_lines(bare.out);
    std::string full, short_line;
    std::size_t rows = 0;
    while (std::getline(full_lines, full) && std::getline(bare_lines, short_line)) {
        auto a = nlohmann::json::parse(full);
        const auto b = nlohmann::json::parse(short_line);
        ++rows;
        CHECK(a["id"] == std::to_string(rows));  // input order
        CHECK_FALSE(b.contains("path"));
        a.erase("path");
        CHECK(a == b);
    }
    CHECK(rows == 22);
}

TEST_CASE("osmag plan --queries reads places as --from does, naming the line and column of a bad one",
          "[planning][cli]") {
    const auto map = write_building();
    const std::string dir = test::temp_dir();
    struct Case {
        std::string header, row, error;
    };
    const std::string local = "id,start_x,start_y,start_level,goal_x,goal_y,goal_level";
    const std::string geo = "id,start_lat,start_lon,start_level,goal_lat,goal_lon,goal_level";
    const std::vector<Case> cases{
        {local, "a,12abc,7,1,4,7,2", ":2: column start_x: not a number: '12abc'"},
        {local, "a,4,nan,1,4,7,2", ":2: column start_y: not a number: 'nan'"},
        {local, "a,4,7,1,4,7,inf", ":2: column goal_level: not a number: 'inf'"},
        {local, "a,4,7,1,4,,2", ":2: column goal_y: not a number: ''"},
        {local, "a,4,7,1,4", ":2: column goal_y: missing"},
        {geo, "a,91,121,1,31,121,1", ":2: column start_lat: latitude out of range: 91"},
        {geo, "a,31,121,1,31,-180.5,1", ":2: column goal_lon: longitude out of range: -180.5"},
        {geo, "a,31,121,1,31,121,1x", ":2: column goal_level: not a number: '1x'"},
    };
    for (const auto& c : cases) {
        INFO(c.row);
        const std::string csv = dir + "/queries.csv";
        test::write_text(csv, c.header + "\n" + c.row + "\n");
        const auto r = test::run_cli({"plan", map, "--queries", csv});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err == "osmag plan: " + csv + c.error + "\n");
    }
    // The same values in --from / --from-latlon are refused too.
    CHECK(test::run_cli({"plan", map, "--from", "12abc,7,1", "--to", "4,7,2"}).exit_code == 2);
    CHECK(test::run_cli({"plan", map, "--from", "4,nan,1", "--to", "4,7,2"}).exit_code == 2);
    const auto latitude = test::run_cli({"plan", map, "--from-latlon", "91,121,1", "--to", "4,7,2"});
    CHECK(latitude.exit_code == 2);
    CHECK(latitude.err.find("latitude out of range: 91") != std::string::npos);
}
