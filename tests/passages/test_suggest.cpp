#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>
#include <tuple>

#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/passages/shared_boundaries.hpp"
#include "osmag/passages/suggest.hpp"
#include "osmag/validation/validator.hpp"
#include "support/support.hpp"

namespace {

// Errors whose code starts with passage. or area., as (code, elements) keys.
std::multiset<std::string> structural_errors(const osmag::Diagnostics& diagnostics) {
    std::multiset<std::string> keys;
    for (const auto& d : diagnostics) {
        if (d.severity != osmag::Severity::error) continue;
        if (d.code.rfind("passage.", 0) != 0 && d.code.rfind("area.", 0) != 0) continue;
        std::string key = d.code;
        for (const auto& e : d.elements) key += " " + e;
        keys.insert(key);
    }
    return keys;
}

struct Outcome {
    osmag::passages::SuggestReport report;
    std::string written;
    osmag::Diagnostics before, after;
    osmag::passages::SharedBoundaries analysis_after;
};

// Suggests on the map at `path`, writes and re-reads the result (so WGS84 rounding is
// what the validator sees), and validates both.
Outcome suggest_and_validate(const std::string& path, const osmag::passages::SuggestOptions& options) {
    auto read = osmag::io::read_file(path);
    osmag::Diagnostics load;
    const auto graph = osmag::model::AreaGraph::build(read.document, load);
    Outcome outcome;
    outcome.before = osmag::validation::validate(graph);
    const auto analysis = osmag::passages::analyse(graph);
    outcome.report = osmag::passages::suggest_passages(read.document, graph, analysis, options);
    outcome.written = osmag::io::write_string(read.document);
    auto reread = osmag::io::read_string(outcome.written, "suggested.osm");
    osmag::Diagnostics load_after;
    const auto graph_after = osmag::model::AreaGraph::build(reread.document, load_after);
    outcome.after = osmag::validation::validate(graph_after);
    outcome.analysis_after = osmag::passages::analyse(graph_after);
    return outcome;
}

}  // namespace

TEST_CASE("parse_between", "[passages]") {
    CHECK(osmag::passages::parse_between("corridor,room") == std::vector<std::string>{"corridor", "room"});
    CHECK(osmag::passages::parse_between(" room ") == std::vector<std::string>{"room", "*"});
    CHECK_FALSE(osmag::passages::parse_between("a,b,c"));
    CHECK_FALSE(osmag::passages::parse_between("room,"));
    CHECK_FALSE(osmag::passages::parse_between(""));
}

TEST_CASE("suggest: one passage per room-corridor wall, and the result validates clean", "[passages]") {
    osmag::passages::SuggestOptions options;
    options.between = {"corridor", "room"};
    const auto outcome = suggest_and_validate(osmag::test::fixture("passages/corridor_rooms.osm"), options);
    CHECK(outcome.report.passages.size() == 5);
    CHECK(outcome.report.nodes_created == 0);
    // The room corners (10,0) and (20,0) become corridor nodes; the rest were shared.
    CHECK(outcome.report.nodes_inserted == 2);
    CHECK(outcome.report.skipped_filter == 3);  // the room-room walls
    CHECK(outcome.report.skipped_short == 0);

    CHECK(outcome.after.count(osmag::Severity::error) == 0);
    CHECK(outcome.before.count("graph.isolated_area") == 7);
    CHECK(outcome.after.count("graph.isolated_area") == 1);  // R6 touches R3 at a corner only
    const auto& after = outcome.analysis_after;
    CHECK(after.placements.size() == 5);
    CHECK(after.placements_with(osmag::passages::PassagePlacement::Status::on_shared_boundary) == 5);
    CHECK(after.walls_without_passage() == 3);
    for (const auto& pair : after.pairs)
        for (const auto& segment : pair.segments) CHECK(segment.passages.size() <= 1);

    // Tags: osmAG:id references (the fixture has them), the common level, the marker.
    CHECK(outcome.written.find("<tag k='osmAG:suggested' v='yes' />") != std::string::npos);
    CHECK(outcome.written.find("<tag k='osmAG:from' v='C' />") != std::string::npos);
    const auto& first = outcome.report.passages.front();
    CHECK(first.level == "1");
    CHECK(first.width == Approx(10.0).margin(1e-6));
    CHECK(first.nodes.size() == 2);
}

TEST_CASE("suggest --door-width: centred openings with new nodes shared by both polygons", "[passages]") {
    osmag::passages::SuggestOptions options;
    options.between = {"corridor", "room"};
    options.door_width = 1.0;
    const auto outcome = suggest_and_validate(osmag::test::fixture("passages/corridor_rooms.osm"), options);
    REQUIRE(outcome.report.passages.size() == 5);
    CHECK(outcome.report.nodes_created == 10);
    for (const auto& p : outcome.report.passages) CHECK(p.width == Approx(1.0).margin(1e-6));
    CHECK(outcome.after.count(osmag::Severity::error) == 0);
    CHECK(outcome.after.count(osmag::Severity::warning) == 1);  // the isolated R6
    CHECK(outcome.analysis_after.placements_with(osmag::passages::PassagePlacement::Status::on_shared_boundary) == 5);
    // The openings split walls into segments, but each wall stays one connected run.
    CHECK(outcome.analysis_after.run_count() == 8);
    CHECK(outcome.analysis_after.walls_without_passage() == 3);
}

TEST_CASE("suggest --min-width skips short walls", "[passages]") {
    osmag::passages::SuggestOptions options;
    options.min_width = 12.0;
    const auto outcome = suggest_and_validate(osmag::test::fixture("passages/corridor_rooms.osm"), options);
    CHECK(outcome.report.passages.size() == 2);  // C-R4 and C-R5, 15 m each
    CHECK(outcome.report.skipped_short == 6);
    CHECK(outcome.after.count(osmag::Severity::error) == 0);
}

TEST_CASE("suggest on the bundled campus: every wall gets a passage, no new errors", "[passages]") {
    const auto outcome = suggest_and_validate(osmag::test::data_file("campus.osm"), {});
    CHECK(outcome.report.passages.size() > 0);
    CHECK(structural_errors(outcome.after) == structural_errors(outcome.before));
    CHECK(outcome.after.count(osmag::Severity::error) == outcome.before.count(osmag::Severity::error));
    CHECK(outcome.analysis_after.walls_without_passage() == 0);
}

TEST_CASE("suggest on the real map: no new passage or area errors", "[passages][real]") {
    REAL_MAP_OR_SKIP(map, "ShanghaiTech_merge_2.osm");
    osmag::passages::SuggestOptions options;
    options.door_width = 0.9;
    const auto outcome = suggest_and_validate(map, options);
    CHECK(outcome.report.passages.size() > 0);
    const auto before = structural_errors(outcome.before), after = structural_errors(outcome.after);
    for (const auto& key : after) {
        INFO(key);
        CHECK(before.count(key) >= after.count(key));
    }
    CHECK(outcome.after.count(osmag::Severity::error) <= outcome.before.count(osmag::Severity::error));
}
