// osmag merge: the bundled campus and a copy of it 200 m to the north become one map with
// both campuses, every collision reconciled, no new validation finding.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/align.hpp"
#include "osmag/model/frame.hpp"
#include "support/support.hpp"

using osmag::test::run_cli;

TEST_CASE("osmag merge: two campuses in one map", "[merge][combine][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const std::string campus = osmag::test::data_file("campus.osm");
    auto copy = osmag::io::read_file(campus).document;
    const osmag::model::LocalFrame frame(copy.nodes.front().lat, copy.nodes.front().lon);
    osmag::merge::move_document(copy, frame, frame, {0.0, 1.0, 0.0, 200.0});
    osmag::io::write_file(copy, dir + "/north.osm");

    const auto result = run_cli({"merge", campus, dir + "/north.osm", "-o", dir + "/both.osm", "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["renumbered"]["nodes"] == 191);
    CHECK(j["renumbered"]["ways"] == 98);
    CHECK(j["roots_demoted"] == 1);
    CHECK(j["snap"]["joined"] == 0);  // 200 m apart: nothing within 5 cm
    CHECK(j["snap"]["distance_m"] == 0.05);
    CHECK(j["ways"] == 2 * 98);
    CHECK(result.err.find("osmAG:id 'CAMPUS' → 'CAMPUS-2'") != std::string::npos);
    CHECK(result.err.find("is no longer a root") != std::string::npos);
    const auto info = run_cli({"info", dir + "/both.osm", "--json"});
    REQUIRE(info.exit_code == 0);
    const auto i = nlohmann::json::parse(info.out);
    CHECK(i["references"]["dangling"] == 0);
    CHECK(run_cli({"validate", dir + "/both.osm"}).out.find(" 0 errors") != std::string::npos);
    // Routes in the copy: the same as in the original, 200 m further north.
    const auto south = run_cli({"plan", dir + "/both.osm", "--from", "2,2,1", "--to", "58,10,2", "--json"});
    const auto north = run_cli({"plan", dir + "/both.osm", "--from", "2,202,1", "--to", "58,210,2", "--json"});
    REQUIRE(south.exit_code == 0);
    REQUIRE(north.exit_code == 0);
    CHECK(std::abs(nlohmann::json::parse(south.out)["length_m"].get<double>() -
                   nlohmann::json::parse(north.out)["length_m"].get<double>()) < 0.01);

    CHECK(run_cli({"merge", campus, dir + "/north.osm", "-o", dir + "/both.osm"}).exit_code == 2);  // exists
    CHECK(run_cli({"merge", campus, "-o", dir + "/one.osm"}).exit_code == 2);                       // one map
    const auto bad_level = run_cli({"merge", campus, dir + "/north.osm", "--level", "x.osm=1", "-o", dir + "/l.osm"});
    CHECK(bad_level.exit_code == 2);
    CHECK(bad_level.err.find("'x.osm' is not one of the inputs") != std::string::npos);
}
