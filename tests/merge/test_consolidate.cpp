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

TEST_CASE("a node is never inserted into a door", "[merge][snap]") {
    // A's east wall has a door from (4, 1) to (4, 2); B's west wall, 1 cm off, has a vertex
    // in front of the middle of that door.
    const auto a = piece({{0, 0}, {4, 0}, {4, 1}, {4, 2}, {4, 3}, {0, 3}}, "A", "1", {2, 3}, "B");
    const auto b = piece({{4.01, 0}, {8, 0}, {8, 3}, {4.01, 3}, {4.01, 1.5}}, "B", "1");
    const auto m = merge_and_snap(a, b);
    CHECK(m.snap.merged == 2);    // the corners
    CHECK(m.snap.inserted == 2);  // the door's nodes, into B's wall
    REQUIRE(m.snap.refused == 1);
    // B's vertex -6 collides with A's node -6 and is renumbered -16 by the merge.
    CHECK(m.snap.refusals[0] == "node/-16: it lies in the door of passage way/-11 (way/-10)");
    const auto map = load(m.result.document, "merged.osm");
    REQUIRE(map->graph.passages().size() == 1);
    CHECK(map->graph.passage(0).node_ids.size() == 2);
    CHECK(map->graph.area(0).node_ids.size() == 6);  // A as drawn
}

TEST_CASE("a snap that would make two areas overlap is refused", "[merge][snap]") {
    // B (10 cm further east than A, and longer) has a door whose nodes were drawn 2 cm
    // inside B, 4 cm from A's east wall: inserting them into that wall would push A
    // into B. A's corners, 2 cm from B's wall, go into B's wall as usual.
    const auto a = piece({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, "A", "1");
    auto b = piece({{4.02, -1}, {8, -1}, {8, 4}, {4.02, 4}}, "B", "1");
    const model::LocalFrame frame(31.0, 121.0);
    io::Way door;
    door.id = -11;
    for (const auto& [id, y] : {std::pair<io::ElementId, double>{-20, 1.0}, {-21, 2.0}}) {
        io::Node n;
        n.id = id;
        const auto geo = frame.to_geo({4.04, y});
        n.lat = geo.lat, n.lon = geo.lon;
        b.add_node(n);
        door.nodes.push_back(id);
    }
    door.set_tag("osmAG:type", "passage");
    door.set_tag("osmAG:from", "B");
    door.set_tag("osmAG:to", "A");
    door.set_tag("level", "1");
    b.add_way(door);
    b.reindex();
    const auto m = merge_and_snap(a, b);
    CHECK(m.snap.merged == 0);
    CHECK(m.snap.inserted == 2);  // A's corners into B's wall (B, way/-10 in its piece, is way/-26 now)
    REQUIRE(m.snap.refused == 1);
    CHECK(m.snap.refusals[0] == "node/-20: inserting nodes into way/-10 would make it overlap way/-26");
}
