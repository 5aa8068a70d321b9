// link_floors: the generated campus with its inter-floor passages removed gets the same
// links back (the same area pairs, on the same back walls), and routes across floors are
// as long as before; on the campus as generated it adds nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <utility>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/link_floors.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "floor_links.hpp"

using namespace osmag;

namespace {

std::unique_ptr<model::Map> load(const io::Document& document) {
    return model::Map::from_string(io::write_string(document), "campus.osm");
}

// The inter-floor passages: their two areas' way ids and their two nodes.
std::set<std::pair<std::pair<io::ElementId, io::ElementId>, std::set<io::ElementId>>> links(const model::AreaGraph& g) {
    std::set<std::pair<std::pair<io::ElementId, io::ElementId>, std::set<io::ElementId>>> out;
    for (const auto& p : g.passages())
        if (p.from.resolved() && p.to.resolved() && !g.area(p.from.target).levels.intersects(g.area(p.to.target).levels))
            out.insert({std::minmax(g.area(p.from.target).way_id, g.area(p.to.target).way_id),
                        std::set<io::ElementId>(p.node_ids.begin(), p.node_ids.end())});
    return out;
}

double route_length(const model::AreaGraph& g) {
    const planning::Planner planner(g, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto route = planner.plan({2, 2, 1}, {58, 10, 2});
    REQUIRE(route.found);
    return route.length_m;
}

}  // namespace

TEST_CASE("removed inter-floor passages come back", "[merge][link]") {
    const auto generated = mapgen::generate_map({}).document;
    const auto original = load(generated);
    const auto expected = links(original->graph);
    REQUIRE(expected.size() == 4);  // two buildings, an elevator and stairs each, floors 1-2

    // The campus without them.
    const auto stripped = test::without_floor_links(generated, original->graph);
    const auto bare = load(stripped);
    REQUIRE(links(bare->graph).empty());

    auto relinked_doc = bare->document;
    const auto report = merge::link_floors(relinked_doc, bare->graph);
    CHECK(report.added.size() == 4);
    CHECK(report.existing == 0);
    CHECK(report.no_shared_wall.empty());
    CHECK(report.unpaired.empty());
    const auto relinked = load(relinked_doc);
    CHECK(links(relinked->graph) == expected);
    CHECK(std::abs(route_length(relinked->graph) - route_length(original->graph)) < 1e-3);

    // On the campus as generated: nothing to add.
    auto again = original->document;
    const auto none = merge::link_floors(again, original->graph);
    CHECK(none.added.empty());
    CHECK(none.existing == 4);
    CHECK(none.unpaired.empty());
}

TEST_CASE("a shaft that overlaps too little is not one", "[merge][link]") {
    const auto generated = mapgen::generate_map({}).document;
    const auto original = load(generated);
    auto doc = original->document;
    merge::LinkOptions strict;
    strict.min_overlap = 1.0;  // the wells' footprints are the same: still linked
    CHECK(merge::link_floors(doc, original->graph, strict).existing == 4);
}
