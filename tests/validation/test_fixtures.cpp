// One fixture per diagnostic code (tests/fixtures/validation/<code>.osm, written by
// generate.py there): each yields exactly the expected codes, and the measured values.
#include <catch2/catch.hpp>

#include <algorithm>

#include "helpers.hpp"
#include "support/support.hpp"

using osmag::Severity;
using osmag::test::code_counts;
using osmag::test::validate_file;
using osmag::test::with_code;

namespace {
std::string fixture(const std::string& name) { return osmag::test::fixture("validation/" + name + ".osm"); }
}  // namespace

TEST_CASE("the valid fixture has no diagnostic", "[validation][fixtures]") {
    const auto v = validate_file(fixture("valid"));
    CHECK(v->diagnostics.size() == 0);
    CHECK(v->graph.areas().size() == 3);
    CHECK(v->graph.passages().size() == 1);
}

TEST_CASE("each fixture triggers exactly its diagnostic", "[validation][fixtures]") {
    using Counts = std::map<std::string, std::size_t>;
    const std::vector<std::pair<std::string, Counts>> cases{
        {"osm.missing_node", {{"osm.missing_node", 1}}},
        {"osm.duplicate_id", {{"osm.duplicate_id", 1}}},
        {"osm.way_too_short", {{"osm.way_too_short", 1}}},
        {"osm.bad_coordinate", {{"osm.bad_coordinate", 1}}},
        {"reference.dangling", {{"reference.dangling", 1}}},
        {"reference.ambiguous", {{"reference.ambiguous", 1}}},
        {"hierarchy.parent_cycle", {{"hierarchy.parent_cycle", 1}}},
        {"hierarchy.self_parent", {{"hierarchy.self_parent", 1}}},
        {"level.unparseable", {{"level.unparseable", 1}}},
        {"area.not_closed", {{"area.not_closed", 1}}},
        {"area.too_few_vertices", {{"area.too_few_vertices", 1}}},
        {"area.repeated_vertex", {{"area.repeated_vertex", 1}}},
        {"area.self_intersection", {{"area.self_intersection", 1}}},
        {"area.zero_area", {{"area.zero_area", 1}}},
        {"area.spike", {{"area.spike", 1}}},
        {"area.missing_type", {{"area.missing_type", 1}}},
        {"area.unknown_type", {{"area.unknown_type", 1}}},
        {"area.missing_level", {{"area.missing_level", 1}}},
        {"area.near_duplicate_node", {{"area.near_duplicate_node", 1}}},
        {"hierarchy.child_outside_parent", {{"hierarchy.child_outside_parent", 1}}},
        {"hierarchy.level_mismatch", {{"hierarchy.level_mismatch", 1}}},
        {"hierarchy.leaf_type_parent", {{"hierarchy.leaf_type_parent", 1}}},
        {"overlap.siblings", {{"overlap.siblings", 1}}},
        {"overlap.unrelated", {{"overlap.unrelated", 2}}},  // U overlaps B and C
        {"overlap.contained", {{"overlap.contained", 2}}},  // U lies in C and in B
        {"passage.too_few_nodes", {{"passage.too_few_nodes", 1}}},
        {"passage.many_nodes", {{"passage.many_nodes", 1}}},
        {"passage.missing_end", {{"passage.missing_end", 1}}},
        {"passage.same_area", {{"passage.same_area", 1}}},
        {"passage.node_off_boundary", {{"passage.node_off_boundary", 2}}},  // off R1 and off C
        {"passage.not_on_shared_boundary", {{"passage.not_on_shared_boundary", 1}}},
        {"passage.duplicate", {{"passage.duplicate", 1}}},
        {"passage.child_parent", {{"passage.child_parent", 1}}},
        // Unlinked floors are necessarily two components as well.
        {"vertical.unlinked", {{"vertical.unlinked", 1}, {"graph.disconnected", 1}}},
        {"vertical.passage_level", {{"vertical.passage_level", 1}}},
        {"level.passage_mismatch", {{"level.passage_mismatch", 1}}},
        {"graph.disconnected", {{"graph.disconnected", 1}}},
        {"graph.isolated_area", {{"graph.isolated_area", 1}}},
    };
    for (const auto& [name, expected] : cases) {
        INFO("fixture " << name);
        const auto v = validate_file(fixture(name));
        CHECK(code_counts(v->diagnostics) == expected);
    }
    // Every code of the catalogue has its fixture.
    for (const auto& check : osmag::validation::check_catalog()) {
        INFO("code " << check.code);
        CHECK(std::any_of(cases.begin(), cases.end(), [&](const auto& c) { return c.first == check.code; }));
    }
}

TEST_CASE("fixture measurements: outside distance and area, crossing point, overlap", "[validation][fixtures]") {
    {
        const auto v = validate_file(fixture("hierarchy.child_outside_parent"));
        const auto found = with_code(v->diagnostics, "hierarchy.child_outside_parent");
        REQUIRE(found.size() == 1);
        const auto& d = *found[0];
        CHECK(d.severity == Severity::error);
        CHECK(d.elements == std::vector<std::string>{"way/-11", "way/-10"});
        CHECK(d.value("distance_m").value() == Approx(1.0).epsilon(0.01));
        CHECK(d.value("area_m2").value() == Approx(10.0).epsilon(0.01));
        CHECK(d.value("vertices_outside").value() == 2.0);
        REQUIRE(d.location);
        CHECK(d.location->x == Approx(-1.0).epsilon(0.01));
        CHECK(d.location->level == "1");
        REQUIRE(d.shapes.size() == 1);
        CHECK(d.shapes[0].kind == osmag::Shape::Kind::polygon);
        CHECK(d.line > 0);
    }
    {
        // With a tolerance above the 1 m the same child is only a warning.
        osmag::validation::ValidationOptions options;
        options.outside_tolerance_m = 2.0;
        const auto v = validate_file(fixture("hierarchy.child_outside_parent"), options);
        REQUIRE(v->diagnostics.size() == 1);
        CHECK(v->diagnostics.items()[0].severity == Severity::warning);
    }
    {
        const auto v = validate_file(fixture("area.self_intersection"));
        const auto found = with_code(v->diagnostics, "area.self_intersection");
        REQUIRE(found.size() == 1);
        REQUIRE(found[0]->location);
        // The map's lat/lon square is not exactly square in the local frame: about (105, 5).
        CHECK(found[0]->location->x == Approx(105.0).margin(0.2));
        CHECK(found[0]->location->y == Approx(5.0).margin(0.2));
        CHECK(found[0]->elements.size() == 5);  // the way and the 4 nodes of the two edges
    }
    {
        const auto v = validate_file(fixture("overlap.siblings"));
        const auto found = with_code(v->diagnostics, "overlap.siblings");
        REQUIRE(found.size() == 1);
        CHECK(found[0]->severity == Severity::error);
        CHECK(found[0]->value("area_m2").value() == Approx(8.0).epsilon(0.01));
        CHECK(found[0]->elements == std::vector<std::string>{"way/-11", "way/-13"});
    }
    {
        const auto v = validate_file(fixture("overlap.unrelated"));
        for (const auto* d : with_code(v->diagnostics, "overlap.unrelated")) {
            CHECK(d->severity == Severity::warning);
            CHECK(d->value("area_m2").value() == Approx(25.0).epsilon(0.01));
        }
    }
    {
        const auto v = validate_file(fixture("passage.node_off_boundary"));
        const auto found = with_code(v->diagnostics, "passage.node_off_boundary");
        REQUIRE(found.size() == 2);
        CHECK(found[0]->value("distance_m").value() == Approx(5.0).epsilon(0.01));  // (5,5) is 5 m from every wall of R1
        CHECK(found[1]->value("distance_m").value() == Approx(5.0).epsilon(0.01));  // and 5 m from C
    }
    {
        const auto v = validate_file(fixture("graph.disconnected"));
        const auto found = with_code(v->diagnostics, "graph.disconnected");
        REQUIRE(found.size() == 1);
        CHECK(found[0]->value("component_size").value() == 2.0);
        CHECK(found[0]->value("largest_component_size").value() == 2.0);
        CHECK(found[0]->elements == std::vector<std::string>{"way/-14", "way/-15"});
    }
}

TEST_CASE("graph-only validation re-derives the loader's diagnostics", "[validation][fixtures]") {
    for (const std::string name : {"reference.dangling", "reference.ambiguous", "hierarchy.parent_cycle",
                                   "hierarchy.self_parent", "level.unparseable", "osm.missing_node"}) {
        INFO("fixture " << name);
        const auto v = validate_file(fixture(name));
        const auto alone = osmag::validation::validate(v->graph);
        CHECK(alone.count(name) == 1);
        CHECK(alone.size() == 1);
    }
}
