#include <catch2/catch.hpp>

#include <algorithm>

#include "model/doc_builder.hpp"
#include "osmag/model/area_graph.hpp"

using namespace osmag;
using namespace osmag::model;
using osmag::test::DocBuilder;

namespace {

const Diagnostic* find_code(const Diagnostics& diagnostics, const std::string& code) {
    for (const auto& d : diagnostics) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

}  // namespace

TEST_CASE("AreaGraph::build fills every member of areas and passages", "[model][graph]") {
    DocBuilder b;
    const auto root = b.root();
    b.area(-10, 0, 0, 20, 10,
           {{"osmAG:areaType", "structure"}, {"name", "floor"}, {"level", "1"}, {"height", "3.5"},
            {"osmAG:id", "F1"}});
    b.area(-11, 0, 0, 10, 10,
           {{"osmAG:areaType", "room"}, {"name", "room-a"}, {"level", "1"}, {"osmAG:parent", "F1"}});
    b.area(-12, 10, 0, 20, 10,
           {{"osmAG:areaType", "corridor"}, {"name", "cor"}, {"level", "1"}, {"osmAG:parent", "-10"}});
    b.passage(-20, 10, 2, 10, 4,
              {{"name", "door"}, {"level", "1"}, {"osmAG:from", "room-a"}, {"osmAG:to", "-12"}, {"osmAG:id", "d1"}});
    b.way(-30, {root, root}, {{"highway", "footway"}});  // not osmAG: ignored

    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(b.document, diagnostics);
    CHECK(diagnostics.empty());
    REQUIRE(graph.root_node() == root);
    CHECK(graph.frame().origin().lat == DocBuilder::base_lat);
    CHECK(&graph.document() == &b.document);
    REQUIRE(graph.areas().size() == 3);
    REQUIRE(graph.passages().size() == 1);

    const Area& floor = graph.area(0);
    CHECK(floor.index == 0);
    CHECK(floor.way == 0);
    CHECK(floor.way_id == -10);
    CHECK(floor.osmag_id == "F1");
    CHECK(floor.name == "floor");
    CHECK(floor.type == AreaType::structure);
    CHECK(floor.type_text == "structure");
    CHECK(floor.levels.values() == std::vector<double>{1});
    CHECK(floor.level_text == "1");
    CHECK(floor.height == 3.5);
    CHECK(floor.parent_ref.method == RefMethod::none);
    CHECK(floor.parent == no_index);
    CHECK(floor.children == std::vector<AreaIndex>{1, 2});
    CHECK(floor.closed);
    REQUIRE(floor.node_ids.size() == 4);
    CHECK(floor.node_ids.front() == b.document.ways[0].nodes.front());
    REQUIRE(floor.polygon.size() == 4);
    const auto& first_node = *std::find_if(b.document.nodes.begin(), b.document.nodes.end(),
                                           [&](const io::Node& n) { return n.id == floor.node_ids[1]; });
    CHECK(floor.polygon[1] == graph.frame().to_local(first_node.lat, first_node.lon));
    CHECK(floor.polygon[1].x == Approx(20 * 1e-5 * 111320 * std::cos(31.0 * M_PI / 180)).epsilon(0.01));
    CHECK(floor.passages.empty());
    CHECK_FALSE(floor.is_leaf());
    CHECK(floor.ref().str() == "way/-10");

    const Area& room = graph.area(1);
    CHECK(room.type == AreaType::room);
    CHECK_FALSE(room.height);
    CHECK(room.parent_ref.text == "F1");
    CHECK(room.parent_ref.method == RefMethod::osmag_id);
    CHECK(room.parent_ref.target == 0);
    CHECK(room.parent == 0);
    CHECK(room.is_leaf());
    CHECK(room.passages == std::vector<PassageIndex>{0});

    const Area& corridor = graph.area(2);
    CHECK(corridor.type == AreaType::corridor);
    CHECK(corridor.parent_ref.method == RefMethod::way_id);
    CHECK(corridor.parent == 0);
    CHECK(corridor.passages == std::vector<PassageIndex>{0});

    const Passage& door = graph.passage(0);
    CHECK(door.index == 0);
    CHECK(door.way == 3);
    CHECK(door.way_id == -20);
    CHECK(door.osmag_id == "d1");
    CHECK(door.name == "door");
    CHECK(door.node_ids.size() == 2);
    CHECK(door.points.size() == 2);
    CHECK(door.from.method == RefMethod::name);
    CHECK(door.from.target == 1);
    CHECK(door.to.method == RefMethod::way_id);
    CHECK(door.to.target == 2);
    CHECK(door.levels.values() == std::vector<double>{1});
    CHECK(door.other(1) == 2);
    CHECK(door.other(2) == 1);
    CHECK(door.other(0) == no_index);

    CHECK(graph.roots() == std::vector<AreaIndex>{0});
    CHECK(graph.leaves() == std::vector<AreaIndex>{1, 2});
    CHECK(graph.hierarchy_depth() == 2);
    CHECK(graph.levels() == std::vector<double>{1});
    CHECK(graph.areas_on_level(1).size() == 3);
    CHECK(graph.areas_on_level(2).empty());
    CHECK(graph.find_area_by_way(-12) == AreaIndex{2});
    CHECK_FALSE(graph.find_area_by_way(-20));
    CHECK(graph.find_passage_by_way(-20) == PassageIndex{0});
    CHECK_FALSE(graph.find_passage_by_way(-30));
    CHECK(graph.find_areas_by_osmag_id("F1") == std::vector<AreaIndex>{0});
    CHECK(graph.find_areas_by_name("cor") == std::vector<AreaIndex>{2});
    CHECK(graph.find_areas_by_name("nothing").empty());
    const auto& stats = graph.reference_stats();
    CHECK(stats.osmag_id == 1);
    CHECK(stats.way_id == 2);
    CHECK(stats.name == 1);
    CHECK(stats.dangling == 0);
    CHECK(stats.ambiguous == 0);
    CHECK(graph.node_point(root) == LocalPoint{0, 0});
    CHECK_FALSE(graph.node_point(12345));
}

TEST_CASE("AreaGraph::build of an empty document", "[model][graph]") {
    io::Document document;
    Diagnostics diagnostics;
    const AreaGraph graph = AreaGraph::build(document, diagnostics);
    CHECK(graph.areas().empty());
    CHECK(graph.hierarchy_depth() == 0);
    CHECK(graph.levels().empty());
    CHECK(diagnostics.size() == 1);
    CHECK(diagnostics.count("model.no_root") == 1);
    CHECK(graph.elevation(2) == 6.0);
}

TEST_CASE("Root node detection", "[model][graph][root]") {
    SECTION("name=root alone") {
        DocBuilder b;
        b.node(5, 5);
        const auto root = b.node(1, 2, {{"name", "root"}});
        Diagnostics diagnostics;
        const auto graph = AreaGraph::build(b.document, diagnostics);
        CHECK(graph.root_node() == root);
        CHECK(diagnostics.empty());
        CHECK(graph.node_point(root) == LocalPoint{0, 0});
    }
    SECTION("root='true' is preferred over an earlier name=root; several roots warn") {
        DocBuilder b;
        const auto by_name = b.node(1, 2, {{"name", "root"}});
        const auto by_attribute = b.node(3, 4, {}, {{"root", "true"}});
        const auto second_attribute = b.node(5, 6, {}, {{"root", "true"}});
        Diagnostics diagnostics;
        const auto graph = AreaGraph::build(b.document, diagnostics);
        CHECK(graph.root_node() == by_attribute);
        REQUIRE(diagnostics.size() == 1);
        const Diagnostic& d = diagnostics.items().front();
        CHECK(d.code == "model.multiple_roots");
        CHECK(d.severity == Severity::warning);
        CHECK(d.elements == std::vector<std::string>{"node/" + std::to_string(by_name),
                                                     "node/" + std::to_string(by_attribute),
                                                     "node/" + std::to_string(second_attribute)});
    }
    SECTION("a duplicate node of the root's id is not a second root") {
        DocBuilder b;
        const auto root = b.root();
        b.document.nodes.push_back(b.document.nodes.front());
        Diagnostics diagnostics;
        const auto graph = AreaGraph::build(b.document, diagnostics);
        CHECK(graph.root_node() == root);
        CHECK(diagnostics.empty());
    }
    SECTION("no root: the given origin") {
        DocBuilder b;
        b.node(5, 5);
        Diagnostics diagnostics;
        BuildOptions options;
        options.origin = GeoPoint{30.5, 120.5};
        const auto graph = AreaGraph::build(b.document, diagnostics, options);
        CHECK_FALSE(graph.root_node());
        CHECK(graph.frame().origin().lat == 30.5);
        CHECK(graph.frame().origin().lon == 120.5);
        REQUIRE(diagnostics.size() == 1);
        CHECK(diagnostics.items()[0].code == "model.root_missing");
        CHECK(diagnostics.items()[0].severity == Severity::warning);
    }
    SECTION("no root and no origin: the first node with valid coordinates") {
        DocBuilder b;
        const auto bad = b.node(1, 1);
        b.document.nodes.back().valid_coordinates = false;
        const auto good = b.node(7, 8);
        Diagnostics diagnostics;
        const auto graph = AreaGraph::build(b.document, diagnostics);
        CHECK_FALSE(graph.root_node());
        CHECK(graph.frame().origin().lat == DocBuilder::base_lat + 8 * DocBuilder::step);
        CHECK(graph.node_point(good) == LocalPoint{0, 0});
        CHECK_FALSE(graph.node_point(bad));
        REQUIRE(diagnostics.size() == 1);
        CHECK(diagnostics.items()[0].code == "model.no_root");
        CHECK(diagnostics.items()[0].elements == std::vector<std::string>{"node/" + std::to_string(good)});
    }
    SECTION("a root without valid coordinates is not used") {
        DocBuilder b;
        const auto root = b.root();
        b.document.nodes.back().valid_coordinates = false;
        const auto other = b.node(3, 3);
        Diagnostics diagnostics;
        const auto graph = AreaGraph::build(b.document, diagnostics);
        CHECK_FALSE(graph.root_node());
        CHECK(graph.node_point(other) == LocalPoint{0, 0});
        CHECK(diagnostics.size() == 2);
        CHECK(diagnostics.count("model.root_invalid") == 1);
        CHECK(find_code(diagnostics, "model.root_invalid")->elements[0] == "node/" + std::to_string(root));
        CHECK(diagnostics.count("model.no_root") == 1);
    }
}

TEST_CASE("Reference resolution order: osmAG:id, then way id, then name", "[model][graph][references]") {
    DocBuilder b;
    b.root();
    // Area -1 has osmAG:id "X"; area -2 is named "X": the id wins.
    b.area(-1, 0, 0, 1, 1, {{"osmAG:id", "X"}, {"name", "first"}, {"level", "1"}});
    b.area(-2, 2, 0, 3, 1, {{"name", "X"}, {"level", "1"}});
    // Area -3 is named "-1" (a way id of area -1): the way id wins.
    b.area(-3, 4, 0, 5, 1, {{"name", "-1"}, {"level", "1"}});
    // Area -4 is named "-99" (no such way) and "777": an integer that is no area's way id is a name.
    b.area(-4, 6, 0, 7, 1, {{"name", "-99"}, {"level", "1"}});
    b.passage(-50, 0, 0, 1, 0, {{"level", "1"}, {"osmAG:from", "X"}, {"osmAG:to", "-1"}});
    b.passage(-51, 0, 0, 1, 0, {{"level", "1"}, {"osmAG:from", "-99"}, {"osmAG:to", "-50"}});
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    const auto& p0 = graph.passage(0);
    CHECK(p0.from.method == RefMethod::osmag_id);
    CHECK(p0.from.target == 0);
    CHECK(p0.to.method == RefMethod::way_id);
    CHECK(p0.to.target == 0);
    const auto& p1 = graph.passage(1);
    CHECK(p1.from.method == RefMethod::name);
    CHECK(p1.from.target == 3);
    // -50 is a passage's way id, not an area's: dangling.
    CHECK(p1.to.method == RefMethod::dangling);
    CHECK_FALSE(p1.to.resolved());
    REQUIRE(diagnostics.size() == 1);
    const Diagnostic& d = diagnostics.items()[0];
    CHECK(d.code == "reference.dangling");
    CHECK(d.severity == Severity::error);
    CHECK(d.elements == std::vector<std::string>{"way/-51"});
    CHECK(d.message.find("'-50'") != std::string::npos);
    CHECK(d.message.find("osmAG:to") != std::string::npos);
    REQUIRE(d.location);
    CHECK(d.location->level == "1");
    // A passage whose ends are one area counts once in the area's list.
    CHECK(graph.area(0).passages == std::vector<PassageIndex>{0});
    CHECK(graph.area(3).passages == std::vector<PassageIndex>{1});
    const auto& stats = graph.reference_stats();
    CHECK(stats.osmag_id == 1);
    CHECK(stats.way_id == 1);
    CHECK(stats.name == 1);
    CHECK(stats.dangling == 1);
    CHECK(stats.ambiguous == 0);
}

TEST_CASE("Names repeated on two levels: same level resolves, a third level is ambiguous",
          "[model][graph][references]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"name", "ST"}, {"level", "1"}});
    b.area(-2, 0, 0, 1, 1, {{"name", "ST"}, {"level", "2"}});
    b.area(-3, 2, 0, 3, 1, {{"name", "hall"}, {"level", "1;2;3"}});
    b.area(-4, 4, 0, 5, 1, {{"name", "cor3"}, {"level", "3"}});
    b.passage(-10, 0, 0, 1, 0, {{"level", "2"}, {"osmAG:from", "ST"}, {"osmAG:to", "hall"}});
    b.passage(-11, 0, 0, 1, 0, {{"level", "3"}, {"osmAG:from", "ST"}, {"osmAG:to", "cor3"}});
    b.passage(-12, 0, 0, 1, 0, {{"osmAG:from", "ST"}, {"osmAG:to", "cor3"}});  // no level
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    CHECK(graph.passage(0).from.method == RefMethod::name);
    CHECK(graph.passage(0).from.target == 1);
    CHECK(graph.passage(0).to.target == 2);
    const Reference& third = graph.passage(1).from;
    CHECK(third.method == RefMethod::ambiguous);
    CHECK_FALSE(third.resolved());
    CHECK(third.candidates == std::vector<AreaIndex>{0, 1});
    CHECK(graph.passage(2).from.method == RefMethod::ambiguous);
    CHECK(graph.passage(2).to.method == RefMethod::name);
    REQUIRE(diagnostics.count("reference.ambiguous") == 2);
    const Diagnostic& d = *find_code(diagnostics, "reference.ambiguous");
    CHECK(d.elements == std::vector<std::string>{"way/-11", "way/-1", "way/-2"});
    CHECK(d.message.find("'ST'") != std::string::npos);
    CHECK(diagnostics.size() == 2);
    CHECK(graph.reference_stats().ambiguous == 2);
    CHECK(graph.reference_stats().name == 4);
    // "hall" (levels 1;2;3) is in three per-level lists.
    CHECK(graph.areas_on_level(1) == std::vector<AreaIndex>{0, 2});
    CHECK(graph.areas_on_level(2) == std::vector<AreaIndex>{1, 2});
    CHECK(graph.areas_on_level(3) == std::vector<AreaIndex>{2, 3});
    CHECK(graph.levels() == std::vector<double>{1, 2, 3});
    // Direct use of resolve().
    CHECK(graph.resolve("ST", *LevelSet::parse("1")).target == 0);
    CHECK(graph.resolve("ST", LevelSet{}).method == RefMethod::ambiguous);
    CHECK(graph.resolve("", LevelSet{}).method == RefMethod::none);
}

TEST_CASE("Duplicate osmAG:id makes references to it ambiguous", "[model][graph][references]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"osmAG:id", "dup"}, {"level", "1"}});
    b.area(-2, 2, 0, 3, 1, {{"osmAG:id", "dup"}, {"level", "1"}});
    b.area(-3, 4, 0, 5, 1, {{"osmAG:parent", "dup"}, {"level", "1"}});
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    CHECK(graph.area(2).parent_ref.method == RefMethod::ambiguous);
    CHECK(graph.area(2).parent_ref.candidates == std::vector<AreaIndex>{0, 1});
    CHECK(graph.area(2).parent == no_index);
    CHECK(diagnostics.size() == 2);
    REQUIRE(find_code(diagnostics, "model.duplicate_osmag_id"));
    CHECK(find_code(diagnostics, "model.duplicate_osmag_id")->elements ==
          std::vector<std::string>{"way/-1", "way/-2"});
    CHECK(diagnostics.count("reference.ambiguous") == 1);
    CHECK(find_code(diagnostics, "reference.ambiguous")->message.find("is the osmAG:id of 2 areas") !=
          std::string::npos);
    CHECK(graph.roots() == std::vector<AreaIndex>{0, 1, 2});
}

TEST_CASE("Parent cycles and self parents are cut", "[model][graph][hierarchy]") {
    DocBuilder b;
    b.root();
    // -1 → -2 → -3 → -1 is a cycle; -4 hangs below -3; -5 is its own parent.
    b.area(-1, 0, 0, 1, 1, {{"osmAG:parent", "-2"}});
    b.area(-2, 0, 0, 1, 1, {{"osmAG:parent", "-3"}});
    b.area(-3, 0, 0, 1, 1, {{"osmAG:parent", "-1"}});
    b.area(-4, 0, 0, 1, 1, {{"osmAG:parent", "-3"}});
    b.area(-5, 0, 0, 1, 1, {{"name", "self"}, {"osmAG:parent", "self"}});
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    REQUIRE(diagnostics.size() == 2);
    const Diagnostic& cycle = *find_code(diagnostics, "hierarchy.parent_cycle");
    CHECK(cycle.severity == Severity::error);
    CHECK(cycle.elements == std::vector<std::string>{"way/-1", "way/-2", "way/-3"});
    CHECK(cycle.message.find("way/-1 -> way/-2 -> way/-3 -> way/-1") != std::string::npos);
    const Diagnostic& self = *find_code(diagnostics, "hierarchy.self_parent");
    CHECK(self.elements == std::vector<std::string>{"way/-5"});
    // The first area of the cycle in file order loses its parent.
    CHECK(graph.area(0).parent == no_index);
    CHECK(graph.area(0).parent_ref.target == 1);  // the reference itself still resolved
    CHECK(graph.area(1).parent == 2);
    CHECK(graph.area(2).parent == 0);
    CHECK(graph.area(3).parent == 2);
    CHECK(graph.area(4).parent == no_index);
    CHECK(graph.area(4).parent_ref.target == 4);
    CHECK(graph.roots() == std::vector<AreaIndex>{0, 4});
    CHECK(graph.area(2).children == std::vector<AreaIndex>{1, 3});
    CHECK(graph.leaves() == std::vector<AreaIndex>{1, 3, 4});
    // After the cut: -1 is a root, -3 its child, -2 and -4 children of -3.
    CHECK(graph.hierarchy_depth() == 3);
}

TEST_CASE("A cycle reached from outside is cut once, at its first area", "[model][graph][hierarchy]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"osmAG:parent", "-3"}});  // leads into the cycle
    b.area(-2, 0, 0, 1, 1, {{"osmAG:parent", "-3"}});
    b.area(-3, 0, 0, 1, 1, {{"osmAG:parent", "-2"}});
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    REQUIRE(diagnostics.count("hierarchy.parent_cycle") == 1);
    CHECK(diagnostics.size() == 1);
    CHECK(find_code(diagnostics, "hierarchy.parent_cycle")->elements == std::vector<std::string>{"way/-2", "way/-3"});
    CHECK(graph.area(1).parent == no_index);
    CHECK(graph.area(2).parent == 1);
    CHECK(graph.area(0).parent == 2);
    CHECK(graph.roots() == std::vector<AreaIndex>{1});
    CHECK(graph.leaves() == std::vector<AreaIndex>{0});
    CHECK(graph.hierarchy_depth() == 3);
}

TEST_CASE("Bad level and height values become diagnostics", "[model][graph][levels]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 1, 1, {{"level", "abc"}, {"height", "tall"}});
    b.area(-2, 0, 0, 1, 1, {{"level", "-1;0.5"}, {"height", "2.5 m"}});
    b.passage(-3, 0, 0, 1, 0, {{"level", "1;;2"}});
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    CHECK(diagnostics.size() == 3);
    CHECK(diagnostics.count("level.unparseable") == 2);
    CHECK(diagnostics.count("height.unparseable") == 1);
    const Diagnostic& level = *find_code(diagnostics, "level.unparseable");
    CHECK(level.severity == Severity::error);
    CHECK(level.elements == std::vector<std::string>{"way/-1"});
    CHECK(level.message.find("'abc'") != std::string::npos);
    CHECK(find_code(diagnostics, "height.unparseable")->severity == Severity::warning);
    CHECK(graph.area(0).levels.empty());
    CHECK(graph.area(0).level_text == "abc");
    CHECK_FALSE(graph.area(0).height);
    CHECK(graph.area(1).levels.values() == std::vector<double>{-1, 0.5});
    CHECK(graph.area(1).height == 2.5);
    CHECK(graph.passage(0).levels.empty());
    CHECK(graph.passage(0).level_text == "1;;2");
    CHECK(graph.levels() == std::vector<double>{-1, 0.5});
    CHECK(graph.areas_on_level(0.5) == std::vector<AreaIndex>{1});
}

TEST_CASE("Vertices without coordinates are left out of polygons", "[model][graph]") {
    DocBuilder b;
    b.root();
    b.area(-1, 0, 0, 10, 10, {});
    b.document.ways.back().nodes.insert(b.document.ways.back().nodes.begin() + 1, 999999);  // missing node
    b.document.nodes[2].valid_coordinates = false;  // second corner
    b.way(-2, {b.document.nodes[1].id, b.document.nodes[3].id}, {{"osmAG:type", "area"}});  // open way
    Diagnostics diagnostics;
    const auto graph = AreaGraph::build(b.document, diagnostics);
    CHECK(diagnostics.empty());
    const Area& area = graph.area(0);
    CHECK(area.closed);
    CHECK(area.node_ids.size() == 5);
    CHECK(area.polygon.size() == 3);
    const Area& open = graph.area(1);
    CHECK_FALSE(open.closed);
    CHECK(open.node_ids.size() == 2);
    CHECK(open.polygon.size() == 2);
}

TEST_CASE("Area types", "[model][graph]") {
    CHECK(parse_area_type("room") == AreaType::room);
    CHECK(parse_area_type("corridor") == AreaType::corridor);
    CHECK(parse_area_type("stairs") == AreaType::stairs);
    CHECK(parse_area_type("elevator") == AreaType::elevator);
    CHECK(parse_area_type("structure") == AreaType::structure);
    CHECK(parse_area_type("inner") == AreaType::inner);
    CHECK(parse_area_type("Room") == AreaType::unknown);
    CHECK(parse_area_type("") == AreaType::unknown);
    CHECK(std::string(to_string(AreaType::elevator)) == "elevator");
    CHECK(std::string(to_string(AreaType::unknown)) == "unknown");
    CHECK(is_free_space(AreaType::room));
    CHECK(is_free_space(AreaType::unknown));
    CHECK_FALSE(is_free_space(AreaType::structure));
    CHECK(std::string(to_string(RefMethod::osmag_id)) == "osmag_id");
    CHECK(std::string(to_string(RefMethod::ambiguous)) == "ambiguous");
}

TEST_CASE("Elevation model", "[model][graph][elevation]") {
    DocBuilder b;
    b.root();
    // Floor 0: heights 4, 4, 5 → 4. Floor 1: 3.5 and 2.5 once each → tie, the smaller 2.5.
    // Floor 2: no height → default. Floor -1: 6 (an area on -1;0 also counts for floor 0).
    b.area(-1, 0, 0, 1, 1, {{"level", "0"}, {"height", "4"}});
    b.area(-2, 0, 0, 1, 1, {{"level", "0"}, {"height", "5"}});
    b.area(-3, 0, 0, 1, 1, {{"level", "-1;0"}, {"height", "4"}});
    b.area(-4, 0, 0, 1, 1, {{"level", "-1"}, {"height", "6"}});
    b.area(-5, 0, 0, 1, 1, {{"level", "1"}, {"height", "3.5"}});
    b.area(-6, 0, 0, 1, 1, {{"level", "1"}, {"height", "2.5"}});
    b.area(-7, 0, 0, 1, 1, {{"level", "2"}});
    b.area(-8, 0, 0, 1, 1, {{"level", "1.5"}, {"height", "100"}});  // fractional: no floor of its own
    Diagnostics diagnostics;
    BuildOptions options;
    options.default_floor_height = 3.0;
    const auto graph = AreaGraph::build(b.document, diagnostics, options);
    CHECK(diagnostics.empty());
    CHECK(graph.floor_height(0) == 4.0);
    CHECK(graph.floor_height(1) == 2.5);
    CHECK(graph.floor_height(2) == 3.0);
    CHECK(graph.floor_height(-1) == 4.0);  // heights 4 and 6 once each: the smaller
    CHECK(graph.floor_height(-2) == 3.0);
    CHECK(graph.elevation(0) == 0.0);
    CHECK(graph.elevation(1) == 4.0);
    CHECK(graph.elevation(2) == 6.5);
    CHECK(graph.elevation(3) == 9.5);
    CHECK(graph.elevation(5) == 15.5);
    CHECK(graph.elevation(-1) == -4.0);
    CHECK(graph.elevation(-2) == -7.0);
    CHECK(graph.elevation(0.5) == 2.0);
    CHECK(graph.elevation(1.5) == 5.25);
    CHECK(graph.elevation(-0.5) == -2.0);
    CHECK(graph.elevation(-1.5) == -5.5);
}
