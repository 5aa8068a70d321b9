// merge_documents: the real map split by level and merged back is the same map (the same
// elements, references resolving to the same areas, the same validation findings); the
// campus merged with a moved copy of itself keeps both, every id, osmAG:id and name
// collision resolved and every reference still inside its own copy; one root.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/align.hpp"
#include "osmag/merge/link_floors.hpp"
#include "osmag/merge/merge.hpp"
#include "osmag/model/levels.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "osmag/validation/validator.hpp"
#include "floor_links.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

std::unique_ptr<model::Map> load(const io::Document& document, const std::string& name) {
    return model::Map::from_string(io::write_string(document), name);
}

std::map<std::string, std::size_t> findings(const model::Map& map) {
    std::map<std::string, std::size_t> counts;
    for (const auto& d : validation::validate(map.graph, map.diagnostics)) ++counts[d.code];
    return counts;
}

// Every reference of the graph: (element way id, key) → the target's way id (0 when
// unresolved).
std::map<std::pair<io::ElementId, std::string>, io::ElementId> references(const model::AreaGraph& g) {
    std::map<std::pair<io::ElementId, std::string>, io::ElementId> out;
    const auto target = [&](const model::Reference& r) { return r.resolved() ? g.area(r.target).way_id : 0; };
    for (const auto& a : g.areas())
        if (!a.parent_ref.text.empty()) out[{a.way_id, "parent"}] = target(a.parent_ref);
    for (const auto& p : g.passages()) out[{p.way_id, "from"}] = target(p.from), out[{p.way_id, "to"}] = target(p.to);
    return out;
}

}  // namespace

TEST_CASE("the real map split by level and merged back is the same map", "[merge][combine][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto original = model::Map::load(path);
    const auto one = load(merge::extract_level(original->document, 1.0), "level1.osm");
    const auto two = load(merge::extract_level(original->document, 2.0), "level2.osm");
    REQUIRE(one->graph.areas().size() < original->graph.areas().size());
    const auto merged_result = merge::merge_documents({{"level1.osm", &one->document, &one->graph},
                                                       {"level2.osm", &two->document, &two->graph}});
    const auto& r = merged_result.report;
    CHECK(r.renumbered_nodes == 0);
    CHECK(r.renumbered_ways == 0);
    CHECK(r.roots_demoted == 0);  // the root is shared
    CHECK(r.shared_ways > 0);     // the structure areas are in both pieces
    const auto merged = load(merged_result.document, "merged.osm");
    CHECK(merged->document.nodes.size() == original->document.nodes.size());
    CHECK(merged->document.ways.size() == original->document.ways.size());
    CHECK(merged->graph.areas().size() == original->graph.areas().size());
    CHECK(merged->graph.passages().size() == original->graph.passages().size());
    CHECK(references(merged->graph) == references(original->graph));
    CHECK(findings(*merged) == findings(*original));
    // Consolidated at 5 cm: the level-2 piece's nodes within 5 cm of the level-1 piece's
    // (both used by areas of a common level, the unlevelled outlines) are joined or put into
    // its walls.
    auto snapped_result = merged_result;
    const auto snap = merge::consolidate_nodes(snapped_result);
    CHECK(snap.merged == 14);
    CHECK(snap.inserted == 44);
    // Refused: 4 insertions into doors (level-2 nodes in front of three level-1 doors,
    // one of them between two areas, so twice) and one that would push the level-2
    // outline E1c-F2 into an area.
    CHECK(snap.refused == 5);
    std::size_t into_doors = 0, overlaps = 0;
    for (const auto& line : snap.refusals) {
        into_doors += line.find("lies in the door of passage") != std::string::npos;
        overlaps += line.find("would make it overlap") != std::string::npos;
    }
    CHECK(into_doors == 4);
    CHECK(overlaps == 1);
    const auto snapped = load(snapped_result.document, "snapped.osm");
    const auto errors = [](const model::Map& map) {
        std::size_t n = 0;
        for (const auto& d : validation::validate(map.graph, map.diagnostics)) n += d.severity == Severity::error;
        return n;
    };
    // No new error: the snaps that would have split a door or made an overlap were refused.
    CHECK(errors(*snapped) == errors(*original));
}

TEST_CASE("the campus merged with a moved copy of itself: every collision resolved", "[merge][combine]") {
    const auto a = load(mapgen::generate_map({}).document, "a.osm");
    auto moved = a->document;
    merge::move_document(moved, a->graph.frame(), a->graph.frame(), {0.0, 1.0, 0.0, 200.0});  // 200 m north
    const auto b = load(moved, "b.osm");
    const auto result = merge::merge_documents({{"a.osm", &a->document, &a->graph}, {"b.osm", &b->document, &b->graph}});
    const auto& r = result.report;
    CHECK(r.renumbered_nodes == a->document.nodes.size());  // every position differs
    CHECK(r.renumbered_ways == a->document.ways.size());
    CHECK(r.roots_demoted == 1);
    CHECK(r.shared_nodes == 0);
    const auto merged = load(result.document, "merged.osm");
    CHECK(merged->graph.areas().size() == 2 * a->graph.areas().size());
    CHECK(merged->graph.passages().size() == 2 * a->graph.passages().size());
    const auto stats = merged->graph.reference_stats();
    CHECK(stats.dangling == 0);
    CHECK(stats.ambiguous == 0);
    // Each reference stays within its copy: the copy's ways are the renumbered ones.
    const io::ElementId lowest_original = [&] {
        io::ElementId low = 0;
        for (const auto& w : a->document.ways) low = std::min(low, w.id);
        for (const auto& n : a->document.nodes) low = std::min(low, n.id);
        return low;
    }();
    for (const auto& [element, target] : references(merged->graph)) {
        REQUIRE(target != 0);
        CHECK((element.first < lowest_original) == (target < lowest_original));
    }
    // One root; the copy's osmAG:ids made unique and reported.
    std::size_t roots = 0;
    for (const auto& n : merged->document.nodes)
        if (n.attribute("root") || (n.tag("name") && *n.tag("name") == "root")) ++roots;
    CHECK(roots == 1);
    CHECK(merged->graph.find_areas_by_osmag_id("B1-F1-ELEV").size() == 1);
    CHECK(merged->graph.find_areas_by_osmag_id("B1-F1-ELEV-2").size() == 1);
    CHECK(findings(*merged).count("model.duplicate_osmag_id") == 0);
    CHECK(findings(*merged).count("model.multiple_roots") == 0);
}

TEST_CASE("the real map split by building and merged back is the same map", "[merge][combine][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto original = model::Map::load(path);
    // Building E1d: its two floors name their building (way/-125797), which the map does
    // not have; the floors with their rooms and doors are one piece, the rest the other.
    std::vector<model::AreaIndex> floors;
    for (const auto& area : original->graph.areas())
        if (area.parent_ref.text == "-125797") floors.push_back(area.index);
    REQUIRE(floors.size() == 2);
    const auto [inside, outside] = merge::split_subtrees(original->document, original->graph, floors);
    const auto building = load(inside, "building.osm"), rest = load(outside, "rest.osm");
    CHECK(building->graph.areas().size() == 26 + 25);
    CHECK(rest->graph.areas().size() == original->graph.areas().size() - 51);
    const auto merged_result = merge::merge_documents({{"building.osm", &building->document, &building->graph},
                                                       {"rest.osm", &rest->document, &rest->graph}});
    CHECK(merged_result.report.renumbered_nodes == 0);
    CHECK(merged_result.report.renumbered_ways == 0);
    const auto merged = load(merged_result.document, "merged.osm");
    CHECK(merged->document.nodes.size() == original->document.nodes.size());
    CHECK(merged->document.ways.size() == original->document.ways.size());
    CHECK(merged->graph.passages().size() == original->graph.passages().size());
    CHECK(references(merged->graph) == references(original->graph));
    CHECK(findings(*merged) == findings(*original));
}

TEST_CASE("the campus's floors as separate files, merged and linked: the same routes", "[merge][combine][link]") {
    const auto campus = load(mapgen::generate_map({}).document, "campus.osm");
    // Each floor as its author would draw it: its areas and doors, no link to another floor.
    const auto unlinked = test::without_floor_links(campus->document, campus->graph);
    const auto one = load(merge::extract_level(unlinked, 1.0), "floor1.osm");
    const auto two = load(merge::extract_level(unlinked, 2.0), "floor2.osm");
    auto merged_result =
        merge::merge_documents({{"floor1.osm", &one->document, &one->graph}, {"floor2.osm", &two->document, &two->graph}});
    // 34 nodes of floor 2 lie where a node of a way on both levels (the building's
    // outline, in both pieces) is, with ids of their own: joined. Nothing else moves.
    const auto snap = merge::consolidate_nodes(merged_result);
    CHECK(snap.merged == 34);
    CHECK(snap.inserted == 0);
    CHECK(snap.refused == 0);
    const auto merged = load(merged_result.document, "merged.osm");
    auto linked_doc = merged->document;
    const auto links = merge::link_floors(linked_doc, merged->graph);
    CHECK(links.added.size() == 4);
    const auto linked = load(linked_doc, "linked.osm");
    const planning::Planner before(campus->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const planning::Planner after(linked->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const std::vector<std::pair<model::LocalPoint, model::LocalPoint>> queries{
        {{2, 2}, {58, 10}}, {{5, 10}, {40, 2}}, {{30, 5}, {8, 3}}};
    for (const auto& [from, to] : queries) {
        const auto a = before.plan({from.x, from.y, 1}, {to.x, to.y, 2});
        const auto b = after.plan({from.x, from.y, 1}, {to.x, to.y, 2});
        REQUIRE(a.found);
        REQUIRE(b.found);
        CHECK(std::abs(a.length_m - b.length_m) < 1e-3);
    }
}

TEST_CASE("an ordinary OSM extract merged into an osmAG map keeps every element", "[merge][combine]") {
    const auto campus = load(mapgen::generate_map({}).document, "campus.osm");
    // A footpath, a bench and a route relation, as an OSM extract has them, with ids the
    // campus uses for other things.
    const auto outdoor = model::Map::from_string(R"(<?xml version='1.0' encoding='UTF-8'?>
<osm version='0.6' generator='JOSM'>
  <!-- outdoor extract -->
  <node id='-1' lat='31.1775' lon='121.5895'/>
  <node id='-2' lat='31.1776' lon='121.5897'/>
  <node id='-3' lat='31.17755' lon='121.5896'><tag k='amenity' v='bench'/><tag k='x:unknown' v='kept'/></node>
  <way id='-5'><nd ref='-1'/><nd ref='-2'/><tag k='highway' v='footway'/></way>
  <relation id='-7'><member type='way' ref='-5' role=''/><member type='node' ref='-3' role='stop'/><tag k='type' v='route'/></relation>
</osm>
)", "outdoor.osm");
    const auto result = merge::merge_documents({{"campus.osm", &campus->document, &campus->graph},
                                                {"outdoor.osm", &outdoor->document, &outdoor->graph}});
    const auto& doc = result.document;
    CHECK(doc.nodes.size() == campus->document.nodes.size() + 3);
    CHECK(doc.ways.size() == campus->document.ways.size() + 1);
    CHECK(doc.relations.size() == campus->document.relations.size() + 1);
    CHECK(result.report.renumbered_nodes == 3);
    CHECK(result.report.renumbered_ways == 1);
    const io::Way& path = doc.ways.back();
    REQUIRE(path.tag("highway"));
    REQUIRE(path.nodes.size() == 2);
    CHECK(path.id != -5);
    CHECK(doc.find_node(path.nodes[0])->lat == 31.1775);
    CHECK(doc.find_node(path.nodes[1])->lon == 121.5897);
    const io::Relation& route = doc.relations.back();
    REQUIRE(route.members.size() == 2);
    CHECK(route.members[0].ref == path.id);
    const io::Node* bench = doc.find_node(route.members[1].ref);
    REQUIRE(bench);
    CHECK(route.members[1].role == "stop");
    REQUIRE(bench->tag("x:unknown"));
    CHECK(*bench->tag("x:unknown") == "kept");
    CHECK(bench->lat == 31.17755);
    // The merged map is the campus with the extract beside it: its areas unchanged.
    const auto merged = load(doc, "merged.osm");
    CHECK(merged->graph.areas().size() == campus->graph.areas().size());
    CHECK(findings(*merged) == findings(*campus));
}
