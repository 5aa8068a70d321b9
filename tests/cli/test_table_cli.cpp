// osmag table: JSON matrices and CSV lines whose costs are plan's, unreachable pairs null
// with their reason, --sources/--destinations subsets, errors named.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sstream>

#include "support/support.hpp"

using osmag::test::run_cli;

namespace {

const char* points_csv =
    "id,x,y,level\n"
    "a,2,2,1\n"
    "b,58,10,2\n"
    "outside,-500,0,1\n"
    "d,5,10,2\n";

double plan_cost(const std::string& map, const std::string& from, const std::string& to) {
    const auto r = run_cli({"plan", map, "--from", from, "--to", to, "--json"});
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out)["cost"];
}

}  // namespace

TEST_CASE("osmag table: the costs of plan, in matrices", "[planning][table][cli]") {
    const std::string dir = osmag::test::temp_dir(), campus = osmag::test::data_file("campus.osm");
    osmag::test::write_text(dir + "/points.csv", points_csv);
    const auto r = run_cli({"table", campus, "--points", dir + "/points.csv", "--sources", "0,1"});
    REQUIRE(r.exit_code == 0);
    CHECK(r.err == "osmag table: 2 × 4 places, 6 of 8 pairs with a route\n");
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["costs"].size() == 2);
    REQUIRE(j["costs"][0].size() == 4);
    CHECK(j["costs"][0][0] == 0.0);
    CHECK(j["costs"][0][1].get<double>() == Approx(plan_cost(campus, "2,2,1", "58,10,2")).epsilon(1e-12));
    CHECK(j["costs"][1][3].get<double>() == Approx(plan_cost(campus, "58,10,2", "5,10,2")).epsilon(1e-12));
    CHECK(j["costs"][0][2].is_null());
    CHECK(j["lengths_m"][0][2].is_null());
    CHECK(j["reasons"][0][2] == "plan.goal_outside_map");
    CHECK(j["reasons"][0][1].is_null());
    CHECK(j["sources"][1]["id"] == "b");
    CHECK(j["destinations"][2]["area"].is_null());
}

TEST_CASE("osmag table --csv: a line per pair", "[planning][table][cli]") {
    const std::string dir = osmag::test::temp_dir(), campus = osmag::test::data_file("campus.osm");
    osmag::test::write_text(dir + "/points.csv", points_csv);
    const auto r = run_cli({"table", campus, "--points", dir + "/points.csv", "--sources", "2", "--destinations",
                            "0-1", "--csv"});
    REQUIRE(r.exit_code == 0);
    CHECK(r.out ==
          "source,destination,source_id,destination_id,found,cost,length_m,time_s,reason\n"
          "2,0,\"outside\",\"a\",false,,,,plan.start_outside_map\n"
          "2,1,\"outside\",\"b\",false,,,,plan.start_outside_map\n");
}

TEST_CASE("osmag table: bad points and subsets are named", "[planning][table][cli]") {
    const std::string dir = osmag::test::temp_dir(), campus = osmag::test::data_file("campus.osm");
    osmag::test::write_text(dir + "/points.csv", points_csv);
    const auto range = run_cli({"table", campus, "--points", dir + "/points.csv", "--sources", "3-4"});
    CHECK(range.exit_code == 2);
    CHECK(range.err.find("'3-4': the points are numbered 0 to 3") != std::string::npos);
    CHECK(run_cli({"table", campus, "--points", dir + "/points.csv", "--destinations", "x"}).exit_code == 2);
    osmag::test::write_text(dir + "/bad.csv", "id,x,level\na,1,1\n");
    const auto missing = run_cli({"table", campus, "--points", dir + "/bad.csv"});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err == "osmag table: " + dir + "/bad.csv: missing column y\n");
    CHECK(missing.out.empty());
}
