// consolidate_nodes: two rooms drawn as separate pieces, the second's shared wall 1 cm off
// the first's, come together: corners joined, the door's nodes inserted into the first
// room's wall, so the door lies on both boundaries and the merged map validates; pieces
// on different levels never snap; a snap that would close a door is refused.
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "osmag/io/writer.hpp"
#include "osmag/merge/merge.hpp"
#include "osmag/model/map.hpp"
#include "osmag/validation/validator.hpp"
#include "support/area_way.hpp"

using namespace osmag;

namespace {

// A piece: a root at (31°, 121°) and one room through `corners` (local metres), its
// nodes numbered from -2, the room way/-10 with osmAG:id `id`, on `level`; optionally a
// door way/-11 between two of its corners (indexes), to area `to`.
io::Document piece(const std::vector<std::pair<double, double>>& corners, const std::string& id,
                   const std::string& level, std::pair<std::size_t, std::size_t> door = {0, 0},
                   const std::string& to = "") {
    const model::LocalFrame frame(31.0, 121.0);
    io::Document doc;
    io::Node root;
    root.id = -1, root.lat = 31.0, root.lon = 121.0;
    root.set_tag("name", "root");
    doc.add_node(root);
    std::vector<io::ElementId> ids;
    for (std::size_t k = 0; k < corners.size(); ++k) {
        io::Node n;
        n.id = -2 - io::ElementId(k);
        const auto geo = frame.to_geo({corners[k].first, corners[k].second});
        n.lat = geo.lat, n.lon = geo.lon;
        doc.add_node(n);
        ids.push_back(n.id);
    }
    auto room = test::area_way(-10, ids, "room", id);
    room.set_tag("osmAG:id", id);
    room.set_tag("level", level);
    doc.add_way(room);
    if (!to.empty()) {
        io::Way passage;
        passage.id = -11;
        passage.nodes = {ids[door.first], ids[door.second]};
        passage.set_tag("osmAG:type", "passage");
        passage.set_tag("osmAG:from", id);
        passage.set_tag("osmAG:to", to);
        passage.set_tag("level", level);
        doc.add_way(passage);
    }
    doc.reindex();
    return doc;
}

std::unique_ptr<model::Map> load(const io::Document& d, const char* name) {
    return model::Map::from_string(io::write_string(d), name);
}

struct Merged {
    merge::MergeResult result;
    merge::SnapReport snap;
};

Merged merge_and_snap(const io::Document& a, const io::Document& b) {
    const auto ma = load(a, "a.osm"), mb = load(b, "b.osm");
    Merged m{merge::merge_documents({{"a.osm", &ma->document, &ma->graph}, {"b.osm", &mb->document, &mb->graph}}), {}};
    m.snap = merge::consolidate_nodes(m.result);
    return m;
}

std::size_t errors(const io::Document& d) {
    const auto map = load(d, "merged.osm");
    std::size_t n = 0;
    for (const auto& diag : validation::validate(map->graph, map->diagnostics)) n += diag.severity == Severity::error;
    return n;
}

}  // namespace

TEST_CASE("two rooms drawn apart share their wall once consolidated", "[merge][snap]") {
    const auto a = piece({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, "A", "1");
    // B's west wall 1 cm east of A's east wall, a 1 m door in it.
    const auto b = piece({{4.01, 0}, {8, 0}, {8, 3}, {4.01, 3}, {4.01, 2}, {4.01, 1}}, "B", "1", {4, 5}, "A");
    auto m = merge_and_snap(a, b);
    CHECK(m.snap.merged == 2);    // the two corners
    CHECK(m.snap.inserted == 2);  // the door's nodes, into A's wall
    CHECK(m.snap.refused == 0);
    CHECK(m.result.document.nodes.size() == 1 + 4 + 4);  // the root, A's 4, B's 6 less the 2 joined
    const auto map = load(m.result.document, "merged.osm");
    REQUIRE(map->graph.areas().size() == 2);
    CHECK(map->graph.area(0).node_ids.size() == 6);  // A's wall now has the door's nodes
    CHECK(errors(m.result.document) == 0);
    // Without consolidation the door does not lie on A: validation says so.
    const auto ma = load(a, "a.osm"), mb = load(b, "b.osm");
    const auto apart = merge::merge_documents({{"a.osm", &ma->document, &ma->graph}, {"b.osm", &mb->document, &mb->graph}});
    CHECK(errors(apart.document) > 0);
}

TEST_CASE("pieces on different levels never snap", "[merge][snap]") {
    const auto a = piece({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, "A", "1");
    const auto b = piece({{4.01, 0}, {8, 0}, {8, 3}, {4.01, 3}}, "B", "2");
    const auto m = merge_and_snap(a, b);
    CHECK(m.snap.merged == 0);
    CHECK(m.snap.inserted == 0);
}

TEST_CASE("a snap that would close a door is refused", "[merge][snap]") {
    // A has a node on its east wall between B's two door nodes, 1.5 cm from each.
    const auto a = piece({{0, 0}, {4, 0}, {4, 1.015}, {4, 3}, {0, 3}}, "A", "1");
    const auto b = piece({{4.01, 0}, {8, 0}, {8, 3}, {4.01, 3}, {4.01, 1.03}, {4.01, 1.0}}, "B", "1", {4, 5}, "A");
    const auto m = merge_and_snap(a, b);
    CHECK(m.snap.refused == 1);
    REQUIRE(m.snap.refusals.size() == 1);
    CHECK(m.snap.refusals[0].find("would break way/") != std::string::npos);
}
