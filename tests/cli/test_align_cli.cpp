// osmag align: the bundled campus, moved by a known transform, is brought back onto the
// original from four surveyed corners (lat/lon pairs); its report; its errors.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/align.hpp"
#include "osmag/model/frame.hpp"
#include "support/support.hpp"

using osmag::test::run_cli;

namespace {

std::string number(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.12f", v);
    return buffer;
}

}  // namespace

TEST_CASE("osmag align brings a moved map back, to 1 mm", "[merge][align][cli]") {
    const std::string dir = osmag::test::temp_dir();
    const auto original = osmag::io::read_file(osmag::test::data_file("campus.osm")).document;
    const auto& root = original.nodes.front();
    const osmag::model::LocalFrame frame(root.lat, root.lon);
    auto moved = original;
    const osmag::merge::Similarity shift{0.6, 1.0, -40.0, 75.0};
    osmag::merge::move_document(moved, frame, frame, shift);
    osmag::io::write_file(moved, dir + "/moved.osm");
    std::string csv = "b_lat,b_lon,a_lat,a_lon\n";
    for (const std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{9}, std::size_t{13}})
        csv += number(moved.nodes[k].lat) + "," + number(moved.nodes[k].lon) + "," + number(original.nodes[k].lat) +
               "," + number(original.nodes[k].lon) + "\n";
    csv += number(moved.nodes[20].lat) + "," + number(moved.nodes[20].lon) + "," + number(original.nodes[2].lat) + "," +
           number(original.nodes[2].lon) + "\n";  // a wrong pair
    osmag::test::write_text(dir + "/pairs.csv", csv);

    const auto result = run_cli({"align", dir + "/moved.osm", "--to", osmag::test::data_file("campus.osm"), "--pairs",
                                 dir + "/pairs.csv", "--robust", "-o", dir + "/back.osm", "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["inliers"] == 4);
    CHECK(j["pairs"].size() == 5);
    CHECK(j["pairs"][4]["inlier"] == false);
    CHECK(j["pairs"][4]["line"] == 6);
    CHECK(j["rms_m"].get<double>() < 1e-3);
    CHECK(j["transform"]["kind"] == "rigid");
    // B's frame is the tangent plane at its own (moved) root: about 0.0002° turned from A's.
    CHECK(std::abs(j["transform"]["rotation_deg"].get<double>() + 0.6 * 180 / 3.14159265358979323846) < 1e-3);
    CHECK(result.err.find("wrote") != std::string::npos);
    const auto back = osmag::io::read_file(dir + "/back.osm").document;
    REQUIRE(back.nodes.size() == original.nodes.size());
    double worst = 0;
    for (std::size_t k = 0; k < back.nodes.size(); ++k) {
        const auto p = frame.to_local(back.nodes[k].lat, back.nodes[k].lon);
        const auto q = frame.to_local(original.nodes[k].lat, original.nodes[k].lon);
        worst = std::max(worst, std::hypot(p.x - q.x, p.y - q.y));
    }
    CHECK(worst < 1e-3);

    const auto text = run_cli({"align", dir + "/moved.osm", "--to", osmag::test::data_file("campus.osm"), "--pairs",
                               dir + "/pairs.csv", "-o", dir + "/plain.osm"});
    CHECK(text.exit_code == 0);
    CHECK(text.out.find("transform: rotation ") == 0);
    CHECK(text.out.find("RMS ") != std::string::npos);
    CHECK(text.out.find("over 5 of 5 pairs") != std::string::npos);

    const auto exists = run_cli({"align", dir + "/moved.osm", "--to", osmag::test::data_file("campus.osm"), "--pairs",
                                 dir + "/pairs.csv", "-o", dir + "/back.osm"});
    CHECK(exists.exit_code == 2);
    CHECK(exists.err.find("exists; use -O/--overwrite") != std::string::npos);
    osmag::test::write_text(dir + "/one.csv", "b_x,b_y,a_x,a_y\n1,2,3,4\n");
    const auto one = run_cli({"align", dir + "/moved.osm", "--to", osmag::test::data_file("campus.osm"), "--pairs",
                              dir + "/one.csv", "-o", dir + "/x.osm"});
    CHECK(one.exit_code == 2);
    CHECK(one.err == "osmag align: need at least 2 pairs of points, not 1\n");
    const auto missing = run_cli({"align", dir + "/moved.osm", "--to", osmag::test::data_file("campus.osm"), "--pairs",
                                  dir + "/none.csv", "-o", dir + "/x.osm"});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("none.csv: cannot open the pairs file") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/x.osm"));
}
