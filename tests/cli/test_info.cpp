#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/support.hpp"

using osmag::test::run_cli;

TEST_CASE("osmag info --json reports the real map's counts", "[cli][real]") {
    REAL_MAP_OR_SKIP(map, "ShanghaiTech_merge_2.osm");
    const auto result = run_cli({"info", map, "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["nodes"] == 4739);
    CHECK(j["ways"] == 635);
    CHECK(j["relations"] == 0);
    CHECK(j["areas"] == 270);
    CHECK(j["passages"] == 313);
    CHECK(j["other_ways"] == 52);
    CHECK(j["leaves"] == 266);
    CHECK(j["levels"] == nlohmann::json::array({1.0, 2.0}));
    CHECK(j["area_types"]["room"] == 262);
    CHECK(j["area_types"]["structure"] == 8);
    CHECK(j["root"]["node"] == "node/-286717");
    CHECK(j["root"]["lat"].get<double>() == Approx(31.17947960453).margin(1e-12));
    CHECK(j["root"]["lon"].get<double>() == Approx(121.59139728492).margin(1e-12));
    // 666 references by way id; 56 passages name out/out1 and two areas name parent -125797.
    CHECK(j["references"]["way_id"] == 666);
    CHECK(j["references"]["dangling"] == 58);
    CHECK(j["references"]["name"] == 0);
    CHECK(j["references"]["osmag_id"] == 0);
    CHECK(j["references"]["ambiguous"] == 0);
    CHECK(j["bbox_local"]["min_x"].get<double>() < 0);
    CHECK(j["bbox_local"]["max_x"].get<double>() > 0);
    // Problems go to stderr, results to stdout.
    CHECK(result.err.find("run 'osmag validate'") != std::string::npos);
}

TEST_CASE("osmag info prints a readable summary", "[cli][real]") {
    REAL_MAP_OR_SKIP(map, "ShanghaiTech_merge_2.osm");
    const auto result = run_cli({"info", map});
    REQUIRE(result.exit_code == 0);
    CHECK(result.out.find("nodes: 4739\n") != std::string::npos);
    CHECK(result.out.find("ways: 635 (270 areas, 313 passages, 52 other)\n") != std::string::npos);
    CHECK(result.out.find("root: node/-286717 lat 31.17947960453 lon 121.59139728492\n") != std::string::npos);
    CHECK(result.out.find("levels: 1, 2\n") != std::string::npos);
}

TEST_CASE("osmag info on the bundled example campus", "[cli]") {
    const auto result = run_cli({"info", osmag::test::data_file("campus.osm"), "--json"});
    REQUIRE(result.exit_code == 0);
    const auto j = nlohmann::json::parse(result.out);
    CHECK(j["areas"].get<int>() > 20);
    CHECK(j["references"]["osmag_id"].get<int>() > 0);
    CHECK(j["references"]["dangling"] == 0);
    CHECK(j["references"]["ambiguous"] == 0);
    CHECK(j["references"]["way_id"] == 0);
    CHECK(j["levels"] == nlohmann::json::array({1.0, 2.0}));
    CHECK(j["hierarchy_depth"] == 4);
    CHECK(j["diagnostics"]["errors"] == 0);
    CHECK(result.err.empty());
}

TEST_CASE("osmag exit codes and help follow osmium-tool's conventions", "[cli]") {
    SECTION("no subcommand is a usage error") {
        const auto r = run_cli({});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK_FALSE(r.err.empty());
    }
    SECTION("-h on the tool and on every subcommand") {
        const auto top = run_cli({"-h"});
        CHECK(top.exit_code == 0);
        CHECK(top.out.find("info") != std::string::npos);
        CHECK(top.out.find("convert") != std::string::npos);
        for (const char* command : {"info", "convert"}) {
            const auto r = run_cli({command, "-h"});
            CHECK(r.exit_code == 0);
            CHECK(r.out.find("MAP") != std::string::npos);
        }
    }
    SECTION("unknown option") {
        const auto r = run_cli({"info", "--frobnicate", "x.osm"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("frobnicate") != std::string::npos);
    }
    SECTION("missing file is fatal, named on stderr") {
        const auto r = run_cli({"info", "/nonexistent/map.osm"});
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find("/nonexistent/map.osm") != std::string::npos);
    }
    SECTION("malformed XML is fatal with file and line") {
        const std::string dir = osmag::test::temp_dir();
        const std::string path = dir + "/bad.osm";
        osmag::test::write_text(path, "<?xml version='1.0'?>\n<osm version='0.6'>\n  <node id='1' lat='1' lon='2'>\n</osm>\n");
        const auto r = run_cli({"info", path});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find(path + ":") != std::string::npos);
    }
    SECTION("malformed --origin") {
        const auto r = run_cli({"info", osmag::test::data_file("campus.osm"), "--origin", "north"});
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--origin") != std::string::npos);
    }
}

TEST_CASE("a map without root node needs --origin or falls back with a warning", "[cli]") {
    const std::string dir = osmag::test::temp_dir();
    const std::string path = dir + "/noroot.osm";
    osmag::test::write_text(path,
                            "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n"
                            "  <node id='-1' lat='31.0' lon='121.0' />\n"
                            "  <node id='-2' lat='31.0001' lon='121.0' />\n"
                            "</osm>\n");
    const auto fallback = run_cli({"info", path, "--json"});
    REQUIRE(fallback.exit_code == 0);
    auto j = nlohmann::json::parse(fallback.out);
    CHECK(j["root"]["node"].is_null());
    CHECK(j["root"]["lat"] == 31.0);
    CHECK(j["diagnostics"]["warnings"].get<int>() >= 1);

    const auto given = run_cli({"info", path, "--json", "--origin", "31.00005,121.0"});
    REQUIRE(given.exit_code == 0);
    j = nlohmann::json::parse(given.out);
    CHECK(j["root"]["lat"] == 31.00005);
    CHECK(j["bbox_local"]["min_y"].get<double>() == Approx(-5.54).margin(0.01));
    CHECK(j["bbox_local"]["max_y"].get<double>() == Approx(5.54).margin(0.01));
}
