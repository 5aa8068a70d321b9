#include <catch2/catch.hpp>

#include "model/doc_builder.hpp"
#include "osmag/model/convert.hpp"

using namespace osmag;
using namespace osmag::model;
using osmag::test::DocBuilder;

namespace {

std::string tag_of(const io::Document& document, io::ElementId way_id, const std::string& key) {
    for (const auto& way : document.ways) {
        if (way.id != way_id) continue;
        for (const auto& tag : way.tags) {
            if (tag.key == key) return std::string(tag.value);
        }
        return "<absent>";
    }
    return "<no way>";
}

/// A small map with every kind of reference: osmAG:id, way id, name, a name repeated on two
/// levels, a dangling one.
DocBuilder mixed_map() {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 20, 10, {{"name", "F"}, {"level", "1;2"}, {"osmAG:areaType", "structure"}, {"osmAG:id", "floor"}});
    b.area(-2, 0, 0, 10, 10, {{"name", "ST"}, {"level", "1"}, {"osmAG:parent", "floor"}});
    b.area(-3, 0, 0, 10, 10, {{"name", "ST"}, {"level", "2"}, {"osmAG:parent", "-1"}});
    b.area(-4, 10, 0, 20, 10, {{"name", "cor"}, {"level", "1"}, {"osmAG:parent", "F"}});
    b.passage(-10, 10, 2, 10, 4, {{"level", "1"}, {"osmAG:from", "ST"}, {"osmAG:to", "-4"}});
    b.passage(-11, 10, 2, 10, 4, {{"level", "1"}, {"osmAG:from", "cor"}, {"osmAG:to", "nowhere"}});
    // Level 1 passage pointing at the level-2 ST by way id: a name would not single it out.
    b.passage(-12, 10, 2, 10, 4, {{"level", "1"}, {"osmAG:from", "-3"}, {"osmAG:to", "cor"}});
    return b;
}

/// Resolved target way id of every reference, in a fixed order (0 when unresolved).
std::vector<io::ElementId> targets(const AreaGraph& graph) {
    std::vector<io::ElementId> out;
    const auto target = [&](const Reference& r) { return r.resolved() ? graph.area(r.target).way_id : 0; };
    for (const auto& area : graph.areas()) out.push_back(target(area.parent_ref));
    for (const auto& passage : graph.passages()) {
        out.push_back(target(passage.from));
        out.push_back(target(passage.to));
    }
    return out;
}

}  // namespace

TEST_CASE("convert_references to way ids", "[model][convert]") {
    DocBuilder b = mixed_map();
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    REQUIRE(diagnostics.size() == 1);  // the dangling "nowhere"
    const auto before = targets(graph);
    CHECK(before == std::vector<io::ElementId>{0, -1, -1, -1, -2, -4, -4, 0, -3, -4});

    const ConvertReport report = convert_references(b.document, graph, {RefStyle::way_id, false});
    CHECK(report.rewritten == 5);  // floor, F, ST, cor, cor
    CHECK(report.ids_assigned == 0);
    REQUIRE(report.diagnostics.size() == 1);
    CHECK(report.diagnostics.items()[0].code == "convert.unresolved");
    CHECK(report.diagnostics.items()[0].elements == std::vector<std::string>{"way/-11"});
    CHECK(tag_of(b.document, -2, "osmAG:parent") == "-1");
    CHECK(tag_of(b.document, -4, "osmAG:parent") == "-1");
    CHECK(tag_of(b.document, -10, "osmAG:from") == "-2");
    CHECK(tag_of(b.document, -11, "osmAG:to") == "nowhere");

    Diagnostics again;
    const AreaGraph rebuilt = AreaGraph::build(b.document, again);
    CHECK(targets(rebuilt) == before);
    CHECK(rebuilt.reference_stats().way_id == 8);
    CHECK(rebuilt.reference_stats().dangling == 1);
}

TEST_CASE("convert_references to names keeps names that are not unique", "[model][convert]") {
    DocBuilder b = mixed_map();
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    const auto before = targets(graph);
    const ConvertReport report = convert_references(b.document, graph, {RefStyle::name, false});
    // floor→F, -1→F, -4→cor; "ST" of -3 from level 1 would pick the level-1 ST: kept.
    CHECK(report.rewritten == 3);
    CHECK(report.diagnostics.size() == 2);
    CHECK(report.diagnostics.count("convert.unresolved") == 1);
    REQUIRE(report.diagnostics.count("convert.name_not_unique") == 1);
    for (const auto& d : report.diagnostics) {
        if (d.code == "convert.name_not_unique") CHECK(d.elements == std::vector<std::string>{"way/-12"});
    }
    CHECK(tag_of(b.document, -2, "osmAG:parent") == "F");
    CHECK(tag_of(b.document, -3, "osmAG:parent") == "F");
    CHECK(tag_of(b.document, -10, "osmAG:to") == "cor");
    CHECK(tag_of(b.document, -12, "osmAG:from") == "-3");
    Diagnostics again;
    const AreaGraph rebuilt = AreaGraph::build(b.document, again);
    CHECK(targets(rebuilt) == before);
}

TEST_CASE("convert_references to osmAG:id without and with assign_ids", "[model][convert]") {
    SECTION("without ids only the area that has one is written") {
        DocBuilder b = mixed_map();
        Diagnostics diagnostics;
        const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
        const ConvertReport report = convert_references(b.document, graph, {RefStyle::osmag_id, false});
        CHECK(report.rewritten == 2);  // -1 and F → floor
        CHECK(report.ids_assigned == 0);
        CHECK(report.diagnostics.count("convert.no_osmag_id") == 5);
        CHECK(report.diagnostics.count("convert.unresolved") == 1);
        CHECK(report.diagnostics.size() == 6);
        CHECK(tag_of(b.document, -3, "osmAG:parent") == "floor");
    }
    SECTION("assign_ids gives every area and passage an id and references use them") {
        DocBuilder b = mixed_map();
        Diagnostics diagnostics;
        const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
        const auto before = targets(graph);
        const ConvertReport report = convert_references(b.document, graph, {RefStyle::osmag_id, true});
        CHECK(report.ids_assigned == 6);  // 3 areas + 3 passages
        CHECK(report.rewritten == 7);
        CHECK(report.diagnostics.size() == 1);
        CHECK(tag_of(b.document, -1, "osmAG:id") == "floor");
        CHECK(tag_of(b.document, -2, "osmAG:id") == "a-2");
        CHECK(tag_of(b.document, -10, "osmAG:id") == "p-10");
        CHECK(tag_of(b.document, -10, "osmAG:from") == "a-2");
        CHECK(tag_of(b.document, -12, "osmAG:from") == "a-3");
        Diagnostics again;
        const AreaGraph rebuilt = AreaGraph::build(b.document, again);
        CHECK(again.size() == 1);
        CHECK(again.count("reference.dangling") == 1);
        CHECK(targets(rebuilt) == before);
        CHECK(rebuilt.reference_stats().osmag_id == 8);
        CHECK(rebuilt.reference_stats().dangling == 1);
        CHECK(rebuilt.passage(0).osmag_id == "p-10");
        // Converting again changes nothing.
        const ConvertReport second = convert_references(b.document, rebuilt, {RefStyle::osmag_id, true});
        CHECK(second.rewritten == 0);
        CHECK(second.ids_assigned == 0);
    }
}

TEST_CASE("Assigned ids never collide with existing ids, names or reference texts", "[model][convert]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"osmAG:id", "a-2"}});        // takes the id area -2 would get
    b.area(-2, 0, 0, 1, 1, {{"name", "a-3"}});            // a name equal to -3's candidate
    b.area(-3, 0, 0, 1, 1, {{"osmAG:parent", "p-4_2"}});  // a (dangling) reference text
    b.passage(-4, 0, 0, 1, 0, {{"osmAG:id", "p-4"}});     // has one: keeps it
    b.passage(-5, 0, 0, 1, 0, {{"osmAG:from", "a-3"}});
    b.document.nodes.front().tags.push_back({"osmAG:id", "p-5"});  // even a node's id is avoided
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    const ConvertReport report = convert_references(b.document, graph, {RefStyle::osmag_id, true});
    CHECK(report.ids_assigned == 3);
    CHECK(tag_of(b.document, -1, "osmAG:id") == "a-2");
    CHECK(tag_of(b.document, -2, "osmAG:id") == "a-2_2");
    CHECK(tag_of(b.document, -3, "osmAG:id") == "a-3_2");
    CHECK(tag_of(b.document, -4, "osmAG:id") == "p-4");
    CHECK(tag_of(b.document, -5, "osmAG:id") == "p-5_2");
    CHECK(tag_of(b.document, -5, "osmAG:from") == "a-2_2");
    CHECK(tag_of(b.document, -3, "osmAG:parent") == "p-4_2");
    CHECK(report.rewritten == 1);
    Diagnostics again;
    const AreaGraph rebuilt = AreaGraph::build(b.document, again);
    CHECK(rebuilt.passage(1).from.method == RefMethod::osmag_id);
    CHECK(rebuilt.passage(1).from.target == 1);
    CHECK(rebuilt.area(2).parent_ref.method == RefMethod::dangling);
}

TEST_CASE("A way id shadowed by an osmAG:id is not written", "[model][convert]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"osmAG:id", "-2"}});  // an id that reads like area -2's way id
    b.area(-2, 0, 0, 1, 1, {{"name", "two"}});
    b.area(-3, 0, 0, 1, 1, {{"osmAG:parent", "two"}});
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    REQUIRE(graph.area(2).parent_ref.target == 1);
    const ConvertReport report = convert_references(b.document, graph, {RefStyle::way_id, false});
    CHECK(report.rewritten == 0);
    REQUIRE(report.diagnostics.size() == 1);
    CHECK(report.diagnostics.items()[0].code == "convert.not_resolvable");
    CHECK(tag_of(b.document, -3, "osmAG:parent") == "two");
}

TEST_CASE("Name style for a target without a name", "[model][convert]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {});
    b.area(-2, 0, 0, 1, 1, {{"osmAG:parent", "-1"}});
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    const ConvertReport report = convert_references(b.document, graph, {RefStyle::name, false});
    CHECK(report.rewritten == 0);
    REQUIRE(report.diagnostics.size() == 1);
    CHECK(report.diagnostics.items()[0].code == "convert.no_name");
}
