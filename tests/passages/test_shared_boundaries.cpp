#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/passages/shared_boundaries.hpp"
#include "osmag/model/map.hpp"
#include "support/support.hpp"

using osmag::passages::PassagePlacement;
using Status = PassagePlacement::Status;

namespace {

std::unique_ptr<osmag::model::Map> load(const std::string& path) { return osmag::model::Map::load(path); }

osmag::model::AreaIndex area(const osmag::model::AreaGraph& graph, const std::string& name) {
    const auto found = graph.find_areas_by_name(name);
    REQUIRE(found.size() == 1);
    return found.front();
}

const osmag::passages::AreaPair& pair_of(const osmag::passages::SharedBoundaries& result,
                                         const osmag::model::AreaGraph& graph, const std::string& a,
                                         const std::string& b) {
    const auto index = result.find_pair(area(graph, a), area(graph, b));
    REQUIRE(index);
    return result.pairs[*index];
}

}  // namespace

TEST_CASE("shared boundaries of a corridor with rooms, with and without shared nodes", "[passages]") {
    const auto map = load(osmag::test::fixture("passages/corridor_rooms.osm"));
    const auto& graph = map->graph;
    const auto result = osmag::passages::analyse(graph);

    CHECK(result.pairs.size() == 9);
    CHECK(result.pairs_with_shared_boundary() == 8);
    CHECK(result.segment_count() == 8);
    CHECK(result.run_count() == 8);
    CHECK(result.walls_without_passage() == 8);
    CHECK(result.point_contacts() == 1);
    CHECK(result.diagnostics.empty());

    // The room corners (10,0) and (20,0) are not corridor nodes: the walls still coincide.
    const auto& c_r2 = pair_of(result, graph, "C", "R2");
    REQUIRE(c_r2.segments.size() == 1);
    CHECK(c_r2.segments[0].length == Approx(10.0).margin(1e-6));
    CHECK(c_r2.segments[0].from.y == 0.0);
    CHECK(c_r2.segments[0].to.y == 0.0);
    CHECK(std::min(c_r2.segments[0].from.x, c_r2.segments[0].to.x) == Approx(10.0).margin(1e-6));
    CHECK_FALSE(c_r2.segments[0].same_direction);
    CHECK_FALSE(c_r2.overlapping);
    CHECK(c_r2.levels.str() == "1");

    // Shared nodes along the top: the corridor's two edges next to R4 and R5.
    CHECK(pair_of(result, graph, "C", "R4").shared_length() == Approx(15.0).margin(1e-6));
    CHECK(pair_of(result, graph, "R1", "R2").shared_length() == Approx(5.0).margin(1e-6));

    // R3 and R6 touch at one corner only.
    const auto& r3_r6 = pair_of(result, graph, "R3", "R6");
    CHECK(r3_r6.point_contact_only());
    REQUIRE(r3_r6.contact_points.size() == 1);
    CHECK(r3_r6.contact_points[0].x == Approx(30.0).margin(1e-6));
    CHECK(r3_r6.contact_points[0].y == Approx(-5.0).margin(1e-6));

    // The floor outline is every room's ancestor: never a neighbour.
    const auto floor = area(graph, "F1");
    for (const auto& pair : result.pairs) {
        CHECK(pair.first != floor);
        CHECK(pair.second != floor);
    }
    double total = 0.0;
    for (const auto& pair : result.pairs) total += pair.shared_length();
    CHECK(total == Approx(75.0).margin(1e-6));
}

TEST_CASE("all areas: the floor outline pairs with the room outside it", "[passages]") {
    const auto map = load(osmag::test::fixture("passages/corridor_rooms.osm"));
    osmag::passages::AnalysisOptions options;
    options.leaves_only = false;
    const auto result = osmag::passages::analyse(map->graph, options);
    // F1 is every other area's ancestor except R6, which it touches at (30,-5).
    const auto pair = result.find_pair(area(map->graph, "F1"), area(map->graph, "R6"));
    REQUIRE(pair);
    CHECK(result.pairs[*pair].point_contact_only());
    CHECK(result.pairs.size() == 10);
}

TEST_CASE("declared passages are placed on their shared boundary or reported", "[passages]") {
    const auto map = load(osmag::test::fixture("passages/corridor_rooms_doors.osm"));
    const auto& graph = map->graph;
    const auto result = osmag::passages::analyse(graph);
    REQUIRE(result.placements.size() == 3);

    const auto placement = [&](osmag::io::ElementId way) -> const PassagePlacement& {
        const auto index = graph.find_passage_by_way(way);
        REQUIRE(index);
        return result.placements[*index];
    };
    const auto& door = placement(-20);
    CHECK(door.status == Status::on_shared_boundary);
    REQUIRE(door.pair);
    CHECK(door.segments == std::vector<std::size_t>{0});
    CHECK(door.shared_length_m == Approx(15.0).margin(1e-6));
    CHECK(door.geometry.size() == 2);
    const auto& c_r4 = result.pairs[*door.pair];
    CHECK(c_r4.segments[0].passages == std::vector<osmag::model::PassageIndex>{*graph.find_passage_by_way(-20)});
    CHECK_FALSE(c_r4.runs[0].is_wall());

    const auto& off = placement(-21);
    CHECK(off.status == Status::node_off_boundary);
    CHECK(off.distance_m == Approx(2.0).margin(1e-6));
    CHECK(off.segments.empty());
    CHECK(off.geometry.empty());
    // Still one of the pair's passages, but not on its wall: the wall counts as without passage.
    const auto& c_r1 = pair_of(result, graph, "C", "R1");
    CHECK(c_r1.passages.size() == 1);
    CHECK(c_r1.segments[0].passages.empty());
    REQUIRE(c_r1.runs.size() == 1);
    CHECK(c_r1.runs[0].is_wall());

    CHECK(placement(-22).status == Status::on_shared_boundary);
    CHECK(result.walls_without_passage() == 6);
    CHECK(result.placements_with(Status::on_shared_boundary) == 2);

    // The validator's code, once per end whose boundary misses the off node.
    CHECK(result.diagnostics.count("passage.node_off_boundary") == 2);
    CHECK(result.diagnostics.count("passage.not_on_shared_boundary") == 0);
    CHECK(result.diagnostics.has_errors());
    for (const auto& d : result.diagnostics) CHECK(d.elements.front() == "way/-21");
}

TEST_CASE("a passage whose nodes are on both boundaries but not along a shared stretch", "[passages]") {
    // A is a square; B wraps around its west side (a shared wall) and touches its north-east
    // corner from above. A passage from the wall's top to that corner has both nodes on both
    // boundaries, yet runs along A's north edge, which B does not share.
    const std::string xml = R"(<?xml version='1.0' encoding='UTF-8'?>
<osm version='0.6'>
  <node id='-1' lat='0.0' lon='0.0' root='true' />
  <node id='-2' lat='0.0' lon='0.0' />
  <node id='-3' lat='0.0001' lon='0.0' />
  <node id='-4' lat='0.0001' lon='0.0001' />
  <node id='-5' lat='0.0' lon='0.0001' />
  <node id='-6' lat='0.00015' lon='0.00005' />
  <node id='-7' lat='0.00015' lon='0.00015' />
  <node id='-8' lat='0.0002' lon='0.00015' />
  <node id='-9' lat='0.0002' lon='-0.0001' />
  <node id='-10' lat='0.0' lon='-0.0001' />
  <way id='-20'>
    <nd ref='-2' /><nd ref='-5' /><nd ref='-4' /><nd ref='-3' /><nd ref='-2' />
    <tag k='osmAG:type' v='area' /><tag k='osmAG:areaType' v='room' /><tag k='name' v='A' /><tag k='level' v='1' />
  </way>
  <way id='-21'>
    <nd ref='-2' /><nd ref='-3' /><nd ref='-6' /><nd ref='-4' /><nd ref='-7' /><nd ref='-8' /><nd ref='-9' /><nd ref='-10' /><nd ref='-2' />
    <tag k='osmAG:type' v='area' /><tag k='osmAG:areaType' v='corridor' /><tag k='name' v='B' /><tag k='level' v='1' />
  </way>
  <way id='-30'>
    <nd ref='-3' /><nd ref='-4' />
    <tag k='osmAG:type' v='passage' /><tag k='osmAG:from' v='-20' /><tag k='osmAG:to' v='-21' /><tag k='level' v='1' />
  </way>
  <way id='-31'>
    <nd ref='-2' /><nd ref='-3' />
    <tag k='osmAG:type' v='passage' /><tag k='osmAG:from' v='-21' /><tag k='osmAG:to' v='-20' /><tag k='level' v='1' />
  </way>
</osm>
)";
    auto read = osmag::io::read_string(xml);
    osmag::Diagnostics diagnostics;
    const auto graph = osmag::model::AreaGraph::build(read.document, diagnostics);
    const auto result = osmag::passages::analyse(graph);
    REQUIRE(result.pairs.size() == 1);
    const auto& pair = result.pairs[0];
    REQUIRE(pair.segments.size() == 1);
    CHECK(pair.segments[0].length == Approx(11.06).margin(0.01));
    CHECK_FALSE(pair.point_contact_only());
    CHECK_FALSE(pair.overlapping);
    REQUIRE(pair.contact_points.size() == 1);  // the north-east corner of A
    CHECK(pair.contact_points[0] == *graph.node_point(-4));
    CHECK(pair.passages.size() == 2);

    CHECK(result.placements[0].status == Status::not_on_shared_boundary);
    CHECK(result.placements[0].shared_length_m == Approx(11.06).margin(0.01));
    CHECK(result.placements[1].status == Status::on_shared_boundary);
    CHECK(pair.segments[0].passages == std::vector<osmag::model::PassageIndex>{1});
    CHECK(result.walls_without_passage() == 0);
    CHECK(result.diagnostics.count("passage.not_on_shared_boundary") == 1);
    CHECK(result.diagnostics.count("passage.node_off_boundary") == 0);
}

TEST_CASE("shared boundaries of the real map", "[passages][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = load(path);
    const auto& graph = map->graph;
    const auto result = osmag::passages::analyse(graph);
    // Counted independently by a script of exact rational predicates on its own ENU
    // projection (leaf pairs on a common level, not ancestor and descendant).
    CHECK(result.pairs.size() == 254);
    CHECK(result.pairs_with_shared_boundary() == 248);
    CHECK(result.segment_count() == 430);
    CHECK(result.run_count() == 280);
    CHECK(result.walls_without_passage() == 23);
    CHECK(result.point_contacts() == 5);
    CHECK(result.placements.size() == 313);
    CHECK(result.placements_with(Status::on_shared_boundary) == 245);
    CHECK(result.placements_with(Status::node_off_boundary) == 8);
    CHECK(result.placements_with(Status::not_on_shared_boundary) == 6);
    CHECK(result.placements_with(Status::not_checked) == 54);  // out / out1 and the like

    // The known defect: passage 237 (way/-179257) is ~20 m from area E1b-F1-08.
    const auto& known = result.placements[*graph.find_passage_by_way(-179257)];
    CHECK(known.status == Status::node_off_boundary);
    CHECK(known.distance_m == Approx(20.46).margin(0.01));

    // The same passages as the validator reports, with its codes (once per end for nodes).
    CHECK(result.diagnostics.count("passage.node_off_boundary") == 10);
    CHECK(result.diagnostics.count("passage.not_on_shared_boundary") == 6);
    std::set<std::string> mine, validator;
    for (const auto& p : result.placements)
        if (p.status == Status::node_off_boundary || p.status == Status::not_on_shared_boundary)
            mine.insert(graph.passage(p.passage).ref().str());
    for (const auto& d : result.diagnostics) validator.insert(d.elements.front());
    CHECK(mine == validator);
    CHECK(mine.count("way/-179329") == 1);
}
