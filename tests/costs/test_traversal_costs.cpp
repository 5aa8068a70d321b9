#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "osmag/core/binary.hpp"
#include "osmag/costs/grid_check.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/model/map.hpp"
#include "support/support.hpp"

using namespace osmag;
using costs::CostOptions;
using costs::TraversalCosts;
using model::LocalPoint;

namespace {

std::unique_ptr<model::Map> load(const std::string& path) { return model::Map::load(path); }

model::AreaIndex area_named(const model::AreaGraph& graph, const std::string& name) {
    const auto found = graph.find_areas_by_name(name);
    REQUIRE(found.size() == 1);
    return found.front();
}

std::size_t position_of(const model::AreaGraph& graph, const costs::AreaCosts& c, const std::string& passage_name) {
    for (std::size_t i = 0; i < c.size(); ++i)
        if (graph.passage(c.passages[i]).name == passage_name) return i;
    FAIL("passage " << passage_name << " not in the area's table");
    return 0;
}

double length(LocalPoint a, LocalPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::size_t count_code(const Diagnostics& diagnostics, const std::string& code) { return diagnostics.count(code); }

}  // namespace

TEST_CASE("Hand-made rooms: tables, counts and reasons", "[costs]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    const auto& s = tc.stats();
    // L, east, north, U, u-right, u-left; not the structure parent nor the structure leaf.
    CHECK(s.areas == 6);
    CHECK(s.areas_with_pairs == 4);
    CHECK(s.pairs == 6);
    CHECK(s.unreachable_pairs == 2 + 1);
    CHECK(s.unreachable_by_reason.at(costs::reason::passage_outside_area) == 3);
    CHECK(s.unreachable_by_reason.size() == 1);
    CHECK(s.recomputed == 6);
    CHECK(tc.find(area_named(graph, "floor")) == nullptr);
    CHECK(tc.find(area_named(graph, "pillar")) == nullptr);
    CHECK_THROWS_AS(tc.of(area_named(graph, "pillar")), std::out_of_range);
}

TEST_CASE("Hand-made rooms: the L-shaped room bends at its reflex corner", "[costs]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    const auto& l = tc.of(area_named(graph, "L"));
    REQUIRE(l.size() == 3);
    const std::size_t a = position_of(graph, l, "door-A"), b = position_of(graph, l, "door-B"),
                      far = position_of(graph, l, "far");
    REQUIRE(l.cost(a, b));
    CHECK(*l.cost(a, b) == Approx(2 * std::sqrt(9.25)).margin(1e-3));
    CHECK(*l.cost(b, a) == *l.cost(a, b));
    CHECK(*l.cost(a, a) == 0.0);
    const auto& path = l.path(a, b);
    REQUIRE(path.size() == 3);
    // The bend is the polygon's own vertex, not an approximation of it.
    const auto& polygon = graph.area(l.area).polygon;
    CHECK(std::find(polygon.begin(), polygon.end(), path[1]) != polygon.end());
    CHECK(length(path[1], {1, 1}) < 1e-3);
    CHECK(length(path[0], {4, 0.5}) < 1e-3);
    // The passage drawn 20 m away: reported, never a made-up cost.
    CHECK_FALSE(l.cost(a, far));
    CHECK_FALSE(l.cost(far, b));
    CHECK(l.why_unreachable(a, far) == costs::reason::passage_outside_area);
    CHECK(l.passage_status[far] == costs::reason::passage_outside_area);
    CHECK(l.path(a, far).empty());
    REQUIRE(count_code(l.problems, costs::reason::passage_outside_area) == 1);
    const auto& problem = *std::find_if(l.problems.begin(), l.problems.end(), [](const Diagnostic& d) {
        return d.code == costs::reason::passage_outside_area;
    });
    REQUIRE(problem.value("distance_m"));
    CHECK(*problem.value("distance_m") == Approx(std::hypot(16.5, 19.0)).margin(1e-3));
    CHECK(problem.elements.size() == 2);
}

TEST_CASE("Hand-made rooms: U corridor, dangling passage, single-passage rooms", "[costs]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    const auto& u = tc.of(area_named(graph, "U"));
    REQUIRE(u.size() == 2);
    REQUIRE(u.cost(0, 1));
    CHECK(*u.cost(0, 1) == Approx(1 + 2 * std::sqrt(4.25)).margin(1e-3));
    CHECK(u.path(0, 1).size() == 4);
    CHECK(u.problems.empty());
    // north has door-B and the passage to the missing area "out".
    const auto& north = tc.of(area_named(graph, "north"));
    REQUIRE(north.size() == 2);
    REQUIRE(north.cost(0, 1));
    CHECK(*north.cost(0, 1) == Approx(2.0).margin(1e-3));
    CHECK(north.path(0, 1).size() == 2);
    // u-right has one passage: a 1×1 table.
    const auto& right = tc.of(area_named(graph, "u-right"));
    REQUIRE(right.size() == 1);
    CHECK(right.cost(0, 0) == 0.0);
}

TEST_CASE("From a point inside an area to each of its passages", "[costs]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    const auto area = area_named(graph, "L");
    const auto& l = tc.of(area);
    const auto paths = tc.from_point(area, {3, 0.5});
    REQUIRE(paths.size() == 3);
    const std::size_t a = position_of(graph, l, "door-A"), b = position_of(graph, l, "door-B"),
                      far = position_of(graph, l, "far");
    REQUIRE(paths[a]);
    CHECK(paths[a]->length == Approx(1.0).margin(1e-3));
    REQUIRE(paths[b]);
    CHECK(paths[b]->length == Approx(std::sqrt(4.25) + std::sqrt(9.25)).margin(1e-3));
    CHECK(paths[b]->points.size() == 3);
    CHECK_FALSE(paths[far]);
    // A point outside the area reaches nothing.
    for (const auto& p : tc.from_point(area, {3, 3})) CHECK_FALSE(p);
    CHECK_THROWS_AS(tc.from_point(area_named(graph, "pillar"), {20.5, 0.5}), std::out_of_range);
}

TEST_CASE("The cache recomputes only areas whose content changed", "[costs]") {
    auto map = load(test::fixture("costs/rooms.osm"));
    TraversalCosts tc;
    tc.compute(map->graph);
    CHECK(tc.stats().recomputed == 6);
    CHECK(tc.update(map->graph) == 0);
    CHECK(tc.stats().reused == 6);
    const double before = *tc.of(area_named(map->graph, "U")).cost(0, 1);

    // Move the U's inner corner (11,1) down by about 0.5 m: only U changes.
    auto& document = map->document;
    bool moved = false;
    for (auto& node : document.nodes) {
        const auto p = map->graph.frame().to_local(node.lat, node.lon);
        if (length(p, {11, 1}) < 1e-3) {
            const auto geo = map->graph.frame().to_geo({p.x, p.y - 0.5});
            node.lat = geo.lat;
            node.lon = geo.lon;
            moved = true;
        }
    }
    REQUIRE(moved);
    map->diagnostics = {};
    map->graph = model::AreaGraph::build(document, map->diagnostics);
    CHECK(tc.update(map->graph) == 1);
    CHECK(tc.stats().reused == 5);
    const double after = *tc.of(area_named(map->graph, "U")).cost(0, 1);
    CHECK(after > before + 0.4);
    // Other options: everything anew.
    CHECK(tc.update(map->graph, CostOptions{0.1}) == 6);
}

TEST_CASE("A robot radius keeps paths off the walls and closes narrow passages", "[costs]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph, CostOptions{0.3});
    const auto& l = tc.of(area_named(graph, "L"));
    const std::size_t a = position_of(graph, l, "door-A"), b = position_of(graph, l, "door-B");
    REQUIRE(l.cost(a, b));
    // Around the shrunken corner (0.7, 0.7): from (4, 0.5) to (0.5, 4).
    CHECK(*l.cost(a, b) == Approx(2 * std::sqrt(3.3 * 3.3 + 0.2 * 0.2)).margin(1e-3));
    const auto& u = tc.of(area_named(graph, "U"));
    REQUIRE(u.cost(0, 1));
    CHECK(*u.cost(0, 1) > 1 + 2 * std::sqrt(4.25));

    // 1 m doors are narrower than 2 × 0.6 m.
    tc.compute(graph, CostOptions{0.6});
    const auto& narrow = tc.of(area_named(graph, "L"));
    CHECK_FALSE(narrow.cost(a, b));
    CHECK(narrow.why_unreachable(a, b) == costs::reason::passage_too_narrow);
    CHECK(tc.stats().unreachable_pairs == tc.stats().pairs);
    CHECK(tc.stats().unreachable_by_reason.at(costs::reason::passage_too_narrow) == 6);
}

TEST_CASE("Grid cross-check on the hand-made rooms", "[costs][grid]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    TraversalCosts tc;
    tc.compute(map->graph);
    const double res = 0.05;
    const auto check = costs::grid_check(map->graph, tc, res);
    CHECK(check.pairs.size() == 6);
    CHECK(check.summary.compared == 3);
    CHECK(check.summary.neither == 3);
    CHECK(check.summary.grid_only == 0);
    CHECK(check.summary.visibility_only == 0);
    CHECK(check.summary.grid_shorter == 0);
    CHECK(check.summary.grid_too_long == 0);
    for (const auto& p : check.pairs) {
        if (!p.visibility) continue;
        REQUIRE(p.grid);
        CHECK(*p.visibility <= *p.grid + 2 * res);
        CHECK(*p.grid <= 1.083 * *p.visibility + 4 * res);
    }
}

TEST_CASE("Real map: traversal costs of every leaf", "[costs][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = load(path);
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    const auto& s = tc.stats();
    CHECK(s.areas == 261);  // free-space leaves
    CHECK(s.areas_with_pairs == 79);
    CHECK(s.pairs == 1825);
    CHECK(s.unreachable_pairs == 70);
    REQUIRE(s.unreachable_by_reason.size() == 1);
    CHECK(s.unreachable_by_reason.at(costs::reason::passage_outside_area) == 70);

    std::size_t outside = 0, snapped = 0, not_simple = 0;
    for (const auto& c : tc.areas()) {
        outside += c.problems.count(costs::reason::passage_outside_area);
        snapped += c.problems.count("costs.crossing_point_snapped");
        not_simple += c.problems.count("costs.area_not_simple");
    }
    CHECK(outside == 6);
    CHECK(snapped == 7);
    CHECK(not_simple == 0);

    // Passage 237 (way -179257) is ~17.6 m from its area E1b-F1-08.
    const auto e1b = graph.find_areas_by_name("E1b-F1-08");
    REQUIRE(e1b.size() == 1);
    const auto& table = tc.of(e1b.front());
    const auto far = graph.find_passage_by_way(-179257);
    REQUIRE(far);
    const auto i = table.position(*far);
    REQUIRE(i);
    CHECK(table.passage_status[*i] == costs::reason::passage_outside_area);
    const auto& problem = *std::find_if(table.problems.begin(), table.problems.end(), [](const Diagnostic& d) {
        return d.code == costs::reason::passage_outside_area;
    });
    CHECK(*problem.value("distance_m") == Approx(17.609).margin(1e-3));
    CHECK(std::find(problem.elements.begin(), problem.elements.end(), "way/-179257") != problem.elements.end());

    // Every reachable pair: symmetric, a path from crossing point to crossing point.
    for (const auto& c : tc.areas()) {
        for (std::size_t a = 0; a < c.size(); ++a) {
            for (std::size_t b = 0; b < c.size(); ++b) {
                if (!c.cost(a, b)) continue;
                REQUIRE(c.cost(b, a));
                CHECK(*c.cost(a, b) == Approx(*c.cost(b, a)).margin(1e-9));
                REQUIRE_FALSE(c.path(a, b).empty());
                CHECK(*c.cost(a, b) >= length(c.crossing_points[a], c.crossing_points[b]) - 1e-9);
            }
        }
    }
}

TEST_CASE("Real map: grid A* at 0.1 m agrees with the exact costs", "[costs][real][grid]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = load(path);
    TraversalCosts tc;
    tc.compute(map->graph);
    const double res = 0.1;
    const auto check = costs::grid_check(map->graph, tc, res);
    CHECK(check.pairs.size() == 1825);
    CHECK(check.summary.compared == 1755);
    CHECK(check.summary.neither == 70);
    CHECK(check.summary.visibility_only == 0);
    CHECK(check.summary.grid_only == 0);
    CHECK(check.summary.grid_shorter == 0);
    CHECK(check.summary.grid_too_long == 0);
    std::size_t violations = 0;
    for (const auto& p : check.pairs) {
        if (!p.visibility || !p.grid) continue;
        if (!(*p.visibility <= *p.grid + 2 * res) || !(*p.grid <= 1.083 * *p.visibility + 4 * res)) ++violations;
    }
    CHECK(violations == 0);
    REQUIRE(check.summary.min_ratio);
    CHECK(*check.summary.min_ratio > 0.9);
    CHECK(*check.summary.max_ratio < 1.25);
}

TEST_CASE("A robot radius that closes a neck disconnects the two halves", "[costs]") {
    const auto map = load(test::fixture("costs/dumbbell.osm"));
    const auto& graph = map->graph;
    const auto bells = area_named(graph, "bells");
    TraversalCosts tc;
    tc.compute(graph);
    REQUIRE(tc.of(bells).size() == 2);
    REQUIRE(tc.of(bells).cost(0, 1));
    CHECK(*tc.of(bells).cost(0, 1) == Approx(8.0).margin(1e-3));  // straight through the neck

    tc.compute(graph, CostOptions{0.1});  // the 0.4 m neck leaves 0.2 m for the centre
    REQUIRE(tc.of(bells).cost(0, 1));
    CHECK(*tc.of(bells).cost(0, 1) == Approx(8.0).margin(1e-3));

    tc.compute(graph, CostOptions{0.3});  // 0.4 m < 2 × 0.3 m: two parts
    const auto& c = tc.of(bells);
    CHECK_FALSE(c.cost(0, 1));
    CHECK(c.why_unreachable(0, 1) == costs::reason::not_connected);
    CHECK(c.cost(0, 0) == 0.0);
    CHECK(c.problems.count(costs::reason::not_connected) == 1);
    CHECK(tc.stats().unreachable_pairs == 1);
    // A point in the left half still reaches the left door, not the right one.
    const auto from_left = tc.from_point(bells, {1.5, 1.5});
    REQUIRE(from_left.size() == 2);
    const std::size_t west = position_of(graph, c, "door-W");
    REQUIRE(from_left[west]);
    CHECK(from_left[west]->length == Approx(1.5).margin(1e-3));
    CHECK_FALSE(from_left[1 - west]);
}

TEST_CASE("Real map: areas above store_paths_max_passages keep costs only, paths on demand agree",
          "[costs][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = load(path);
    const auto& graph = map->graph;
    TraversalCosts all, lean;
    all.compute(graph);
    costs::CostOptions options;
    options.store_paths_max_passages = 4;
    lean.compute(graph, options);
    REQUIRE(all.areas().size() == lean.areas().size());
    std::size_t without = 0, pairs_checked = 0;
    for (std::size_t k = 0; k < all.areas().size(); ++k) {
        const auto& a = all.areas()[k];
        const auto& b = lean.areas()[k];
        REQUIRE(a.area == b.area);
        CHECK(a.has_paths());
        CHECK(b.has_paths() == (b.size() <= 4));
        without += !b.has_paths();
        REQUIRE(a.matrix == b.matrix);
        REQUIRE(a.crossing_sites.size() == a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            CHECK(a.crossing_sites[i].approximate() == a.crossing_points[i]);
            for (std::size_t j = 0; j < a.size(); ++j) {
                // Computed again on demand: the same polyline as the stored one.
                REQUIRE(lean.path(b.area, i, j) == a.path(i, j));
                ++pairs_checked;
            }
        }
    }
    CHECK(without == 25);  // areas with more than 4 passages
    CHECK(pairs_checked == 4218);  // Σ n² = Σ n (568) + 2 · 1825 pairs
    CHECK_THROWS_AS(lean.path(lean.areas().front().area, 99, 0), std::out_of_range);
}

TEST_CASE("Cost tables read back refuse passages that are not their area's, each once", "[costs][prepared]") {
    const auto map = load(test::fixture("costs/rooms.osm"));
    const auto& graph = map->graph;
    TraversalCosts tc;
    tc.compute(graph);
    BinaryWriter out;
    tc.save(out);
    // The first table: after radius, snap distance, stored paths (8 bytes each), the
    // table count and the tables per chunk (4 each) and the first chunk's tag (4) and
    // length (8), its area (4), then its passages' count (4) and indices (4 each).
    const std::size_t area_at = 44, count_at = 48, first_at = 52;
    REQUIRE(out.bytes().compare(32, 4, "CTAB") == 0);
    std::uint32_t area = 0, count = 0;
    std::memcpy(&area, out.bytes().data() + area_at, 4);
    std::memcpy(&count, out.bytes().data() + count_at, 4);
    const auto& expected = tc.of(area).passages;
    REQUIRE(count == expected.size());
    REQUIRE(count >= 2);
    const auto read_back = [&](const std::string& bytes) {
        TraversalCosts loaded;
        BinaryReader in(bytes.data(), bytes.size(), "costs");
        loaded.load(in, graph);
        return loaded.of(area).passages;
    };
    CHECK(read_back(out.bytes()) == expected);
    const auto patched = [&](std::vector<std::pair<std::size_t, std::uint32_t>> changes) {
        std::string bytes = out.bytes();
        for (const auto& [k, passage] : changes) std::memcpy(&bytes[first_at + 4 * k], &passage, 4);
        return bytes;
    };
    const auto refused = Catch::Matchers::Contains("cost table passages differ from the area's");
    // The same passage twice, the area's passages out of order, a passage of another area.
    CHECK_THROWS_WITH(read_back(patched({{1, expected[0]}})), refused);
    CHECK_THROWS_WITH(read_back(patched({{0, expected[1]}, {1, expected[0]}})), refused);
    std::uint32_t elsewhere = 0;
    while (std::find(graph.area(area).passages.begin(), graph.area(area).passages.end(), elsewhere) !=
           graph.area(area).passages.end())
        ++elsewhere;
    REQUIRE(elsewhere < graph.passages().size());
    CHECK_THROWS_WITH(read_back(patched({{count - 1, elsewhere}})), refused);
}
