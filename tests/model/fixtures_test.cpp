// The model on the small fixture maps in tests/fixtures/model/, read with the real reader.
#include <catch2/catch.hpp>

#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/model/convert.hpp"
#include "osmag/model/map.hpp"
#include "support/support.hpp"

using namespace osmag;
using namespace osmag::model;

namespace {

std::unique_ptr<Map> load_fixture(const std::string& name) { return Map::load(test::fixture("model/" + name)); }

std::vector<std::vector<std::string>> elements_of(const Diagnostics& diagnostics, const std::string& code) {
    std::vector<std::vector<std::string>> out;
    for (const auto& d : diagnostics) {
        if (d.code == code) out.push_back(d.elements);
    }
    return out;
}

}  // namespace

TEST_CASE("Fixture mixed_variants.osm: osmAG:id, way id and name references in one file", "[model][fixtures]") {
    const auto map = load_fixture("mixed_variants.osm");
    const AreaGraph& g = map->graph;
    CHECK(map->diagnostics.empty());
    CHECK(map->document.ways.size() == 9);
    CHECK_FALSE(g.find_area_by_way(-99));  // commented out
    REQUIRE(g.areas().size() == 5);
    REQUIRE(g.passages().size() == 3);
    CHECK(g.root_node() == io::ElementId{-1001});
    CHECK(g.area(1).parent_ref.method == RefMethod::osmag_id);
    CHECK(g.area(2).parent_ref.method == RefMethod::way_id);
    CHECK(g.area(3).parent_ref.method == RefMethod::name);
    CHECK(g.area(4).parent_ref.method == RefMethod::osmag_id);
    CHECK(g.area(4).type == AreaType::elevator);
    CHECK(g.passage(0).from.method == RefMethod::name);
    CHECK(g.passage(0).to.method == RefMethod::osmag_id);
    CHECK(g.passage(0).to.target == 2);
    CHECK(g.passage(1).from.method == RefMethod::way_id);
    CHECK(g.passage(1).to.target == 4);
    CHECK(g.passage(2).from.target == 3);
    CHECK(g.passage(2).to.target == 4);
    CHECK(g.reference_stats().osmag_id == 3);
    CHECK(g.reference_stats().way_id == 4);
    CHECK(g.reference_stats().name == 3);
    CHECK(g.roots() == std::vector<AreaIndex>{0});
    CHECK(g.area(0).children == std::vector<AreaIndex>{1, 2, 3, 4});
    CHECK(g.leaves() == std::vector<AreaIndex>{1, 2, 3, 4});
    CHECK(g.hierarchy_depth() == 2);
    CHECK(g.levels() == std::vector<double>{1, 2});
    CHECK(g.areas_on_level(1) == std::vector<AreaIndex>{0, 1, 2, 4});
    CHECK(g.areas_on_level(2) == std::vector<AreaIndex>{0, 3, 4});
    CHECK(g.area(4).passages == std::vector<PassageIndex>{1, 2});
    CHECK(g.area(0).line == 39);
    CHECK(g.floor_height(1) == 3.5);
    CHECK(g.floor_height(2) == 3.5);
    CHECK(g.elevation(2) == 6.5);
    // The first corner of R1 is the root's position; the second is 0.0001° east.
    CHECK(g.area(1).polygon[0] == LocalPoint{0, 0});
    CHECK(g.area(1).polygon[1].x == Approx(9.5504).margin(0.001));
    CHECK(g.area(1).polygon[1].y == Approx(0.0).margin(0.001));

    const auto report = convert_references(map->document, g, {RefStyle::osmag_id, true});
    CHECK(report.ids_assigned == 6);
    CHECK(report.rewritten == 7);  // 10 references, 3 already osmAG:id
    CHECK(report.diagnostics.empty());
    Diagnostics again;
    const AreaGraph rebuilt = AreaGraph::build(map->document, again);
    CHECK(again.empty());
    CHECK(rebuilt.reference_stats().osmag_id == 10);
    CHECK(rebuilt.area(1).parent == 0);
    CHECK(rebuilt.passage(1).to.target == 4);
}

TEST_CASE("Fixture dangling.osm", "[model][fixtures]") {
    const auto map = load_fixture("dangling.osm");
    const AreaGraph& g = map->graph;
    CHECK(map->diagnostics.size() == 4);
    CHECK(elements_of(map->diagnostics, "reference.dangling") ==
          std::vector<std::vector<std::string>>{{"way/-1"}, {"way/-10"}, {"way/-11"}, {"way/-12"}});
    for (const auto& d : map->diagnostics) {
        CHECK(d.line > 0);
        CHECK(d.file == map->document.source_name);
    }
    CHECK(g.area(0).parent_ref.method == RefMethod::dangling);
    CHECK(g.area(0).parent_ref.text == "-125797");
    CHECK(g.area(1).parent == 0);
    CHECK(g.roots() == std::vector<AreaIndex>{0});
    CHECK(g.passage(0).from.text == "out1");
    CHECK(g.passage(0).to.target == 1);
    CHECK(g.passage(1).to.method == RefMethod::dangling);
    CHECK(g.passage(2).to.method == RefMethod::dangling);  // "-10" is a passage, not an area
    CHECK(g.reference_stats().name == 4);
    CHECK(g.reference_stats().dangling == 4);
    CHECK(g.area(0).passages == std::vector<PassageIndex>{1, 2});
}

TEST_CASE("Fixture ambiguous.osm: one name on two levels", "[model][fixtures]") {
    const auto map = load_fixture("ambiguous.osm");
    const AreaGraph& g = map->graph;
    CHECK(g.passage(0).from.method == RefMethod::name);
    CHECK(g.passage(0).from.target == 0);  // level 1 → the level-1 ST
    CHECK(g.passage(1).to.method == RefMethod::name);
    CHECK(g.passage(1).to.target == 1);    // level 2 → the level-2 ST
    CHECK(g.passage(2).from.method == RefMethod::ambiguous);  // level 3: neither
    CHECK(g.passage(2).from.candidates == std::vector<AreaIndex>{0, 1});
    CHECK(g.passage(2).to.target == 4);
    CHECK(g.area(4).parent_ref.method == RefMethod::ambiguous);
    CHECK(g.area(4).parent == no_index);
    CHECK(map->diagnostics.size() == 2);
    CHECK(elements_of(map->diagnostics, "reference.ambiguous") ==
          std::vector<std::vector<std::string>>{{"way/-5", "way/-1", "way/-2"}, {"way/-12", "way/-1", "way/-2"}});
    CHECK(g.reference_stats().name == 5);
    CHECK(g.reference_stats().ambiguous == 2);
    CHECK(g.area(0).type == AreaType::stairs);
    CHECK(g.levels() == std::vector<double>{1, 2, 3});
}

TEST_CASE("Fixture cycles.osm: two cycles and a self parent", "[model][fixtures]") {
    const auto map = load_fixture("cycles.osm");
    const AreaGraph& g = map->graph;
    CHECK(map->diagnostics.size() == 3);
    CHECK(elements_of(map->diagnostics, "hierarchy.parent_cycle") ==
          std::vector<std::vector<std::string>>{{"way/-1", "way/-2"}, {"way/-3", "way/-4", "way/-5"}});
    CHECK(elements_of(map->diagnostics, "hierarchy.self_parent") == std::vector<std::vector<std::string>>{{"way/-6"}});
    CHECK(g.roots() == std::vector<AreaIndex>{0, 2, 5});
    CHECK(g.leaves() == std::vector<AreaIndex>{3, 5, 6});
    CHECK(g.area(0).children == std::vector<AreaIndex>{1});
    CHECK(g.area(1).children == std::vector<AreaIndex>{6});
    CHECK(g.area(2).children == std::vector<AreaIndex>{4});
    CHECK(g.area(4).children == std::vector<AreaIndex>{3});
    CHECK(g.hierarchy_depth() == 3);
    CHECK(g.reference_stats().name == 5);  // B, A, C, F, B
    CHECK(g.reference_stats().way_id == 2);
}
