// osmag merge: the bundled campus and a copy of it 200 m to the north become one map with
// both campuses, every collision reconciled, no new validation finding.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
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

namespace {

// A piece with the root at (31°, 121°) and one room [x0, x0 + 4] × [0, 3] on level 1,
// osmAG:id `id`, its nodes numbered from `first_node` down.
std::string room_piece(double x0, const std::string& id, long first_node) {
    const osmag::model::LocalFrame frame(31.0, 121.0);
    std::string xml = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n"
                      "  <node id='-1' lat='31' lon='121'><tag k='name' v='root'/></node>\n";
    const double corners[4][2] = {{x0, 0}, {x0 + 4, 0}, {x0 + 4, 3}, {x0, 3}};
    char line[200];
    for (int k = 0; k < 4; ++k) {
        const auto geo = frame.to_geo({corners[k][0], corners[k][1]});
        std::snprintf(line, sizeof line, "  <node id='%ld' lat='%.12f' lon='%.12f'/>\n", first_node - k, geo.lat, geo.lon);
        xml += line;
    }
    xml += "  <way id='" + std::to_string(first_node - 10) + "'>";
    for (int k = 0; k <= 4; ++k) xml += "<nd ref='" + std::to_string(first_node - k % 4) + "'/>";
    xml += "<tag k='osmAG:type' v='area'/><tag k='osmAG:areaType' v='room'/><tag k='osmAG:id' v='" + id +
           "'/><tag k='name' v='" + id + "'/><tag k='level' v='1'/></way>\n</osm>\n";
    return xml;
}

}  // namespace

TEST_CASE("osmag merge --stitch: a passage where two pieces now share a wall", "[merge][stitch][cli]") {
    const std::string dir = osmag::test::temp_dir();
    osmag::test::write_text(dir + "/a.osm", room_piece(0.0, "A", -2));
    osmag::test::write_text(dir + "/b.osm", room_piece(4.02, "B", -20));  // 2 cm gap
    // Consolidated but not stitched: one wall, no way through.
    REQUIRE(run_cli({"merge", dir + "/a.osm", dir + "/b.osm", "-o", dir + "/walled.osm"}).exit_code == 0);
    CHECK(run_cli({"plan", dir + "/walled.osm", "--from", "1,1.5,1", "--to", "7,1.5,1"}).exit_code == 1);
    const auto result =
        run_cli({"merge", dir + "/a.osm", dir + "/b.osm", "--stitch", "-o", dir + "/stitched.osm", "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["snap"]["joined"] == 2);
    CHECK(j["stitched"] == 1);
    CHECK(result.err.find("stitched way/") != std::string::npos);
    CHECK(result.err.find("between way/-12 \"A\" and way/-30 \"B\", 3 m") != std::string::npos);
    CHECK(run_cli({"validate", dir + "/stitched.osm"}).out.find(" 0 errors") != std::string::npos);
    const auto route = run_cli({"plan", dir + "/stitched.osm", "--from", "1,1.5,1", "--to", "7,1.5,1", "--json"});
    REQUIRE(route.exit_code == 0);
    CHECK(nlohmann::json::parse(route.out)["length_m"].get<double>() == Approx(6.0).margin(1e-6));
    // Walls shorter than --stitch-min-width get nothing.
    const auto short_walls = run_cli({"merge", dir + "/a.osm", dir + "/b.osm", "--stitch", "--stitch-min-width", "5",
                                      "-o", dir + "/none.osm", "--json"});
    REQUIRE(short_walls.exit_code == 0);
    CHECK(nlohmann::json::parse(short_walls.out)["stitched"] == 0);
}

TEST_CASE("osmag merge: bad inputs get clear messages and no output", "[merge][cli]") {
    const std::string dir = osmag::test::temp_dir();
    osmag::test::write_text(dir + "/a.osm", room_piece(0.0, "A", -2));
    osmag::test::write_text(dir + "/over.osm", room_piece(2.0, "B", -20));  // overlaps A by 2 m
    const auto overlapping = run_cli({"merge", dir + "/a.osm", dir + "/over.osm", "-o", dir + "/o.osm"});
    CHECK(overlapping.exit_code == 1);  // written, but with a new error
    CHECK(overlapping.out.find("overlap.unrelated: inputs 0, merged 1") != std::string::npos);
    // No floor structure for --building: nothing written.
    const auto no_floor = run_cli({"merge", dir + "/a.osm", dir + "/over.osm", "--building", "B1", "-o", dir + "/b.osm"});
    CHECK(no_floor.exit_code == 2);
    CHECK(no_floor.err.find("no floor to put under building 'B1'") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/b.osm"));
    // The same file given two levels.
    const auto twice = run_cli({"merge", dir + "/a.osm", dir + "/over.osm", "--level", dir + "/a.osm=1", "--level",
                                dir + "/a.osm=2", "-o", dir + "/t.osm"});
    CHECK(twice.exit_code == 2);
    CHECK(twice.err.find("given two levels") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/t.osm"));
    // A map without a root and no --origin.
    std::string rootless = room_piece(10.0, "C", -40);
    rootless.replace(rootless.find("<tag k='name' v='root'/>"), std::string("<tag k='name' v='root'/>").size(), "");
    osmag::test::write_text(dir + "/rootless.osm", rootless);
    const auto no_root = run_cli({"merge", dir + "/rootless.osm", dir + "/a.osm", "-o", dir + "/r.osm"});
    CHECK(no_root.exit_code == 2);
    CHECK(no_root.err.find("rootless.osm") != std::string::npos);
    CHECK(no_root.err.find("root") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/r.osm"));
    // With --origin, the merged map gets a root there.
    const auto origin = run_cli({"merge", dir + "/rootless.osm", dir + "/a.osm", "--origin", "31,121", "-o", dir + "/r.osm"});
    CHECK(origin.exit_code == 0);
    CHECK(origin.err.find("added a root node") != std::string::npos);
    CHECK(run_cli({"validate", dir + "/r.osm"}).out.find("model.no_root") == std::string::npos);
}
