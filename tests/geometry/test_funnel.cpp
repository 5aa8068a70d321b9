// Invariant tests of the convex cells and the string pulling (geometry/convex_cells.hpp,
// geometry/funnel.hpp): on random polygons the pulled string must be the exact shortest
// path of PolygonShortestPaths, through one polygon and through two polygons glued along a
// chord (a passage).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <random>

#include "osmag/core/binary.hpp"
#include "osmag/geometry/convex_cells.hpp"
#include "osmag/geometry/funnel.hpp"
#include "osmag/geometry/polygon.hpp"
#include "osmag/geometry/shortest_path.hpp"
#include "random_polygons.hpp"

using osmag::geometry::FunnelPath;
using osmag::geometry::PointLocation;
using osmag::geometry::PolygonShortestPaths;
using osmag::geometry::ConvexCells;
using osmag::geometry::Portal;
using osmag::geometry::Site;
using osmag::model::LocalPoint;
using osmag::test::random_star;

namespace {

double distance(LocalPoint a, LocalPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

double length_of(const FunnelPath& path) {
    double length = 0;
    for (std::size_t i = 1; i < path.corners.size(); ++i)
        length += distance(path.corners[i - 1].site.approximate(), path.corners[i].site.approximate());
    return length;
}

/// Sites inside or on the polygon: vertices, edge midpoints, integer points.
std::vector<Site> sites_in(std::mt19937& rng, const PolygonShortestPaths& polygon, int count) {
    const auto& ring = polygon.ring();
    std::vector<Site> sites;
    std::uniform_int_distribution<int> pick(0, static_cast<int>(ring.size()) - 1);
    std::uniform_int_distribution<int> coordinate(-60, 60);
    while (static_cast<int>(sites.size()) < count) {
        const std::size_t k = static_cast<std::size_t>(pick(rng));
        Site site;
        switch (sites.size() % 3) {
            case 0: site = Site::point(ring[k]); break;
            case 1: site = Site::midpoint(ring[k], ring[(k + 1) % ring.size()]); break;
            default: site = Site::point({double(coordinate(rng)), double(coordinate(rng))});
        }
        if (polygon.locate(site) != PointLocation::outside) sites.push_back(site);
    }
    return sites;
}

}  // namespace

TEST_CASE("convex cells partition the polygon", "[geometry][funnel][invariants]") {
    std::mt19937 rng(41);
    for (int polygon = 0; polygon < 40; ++polygon) {
        const PolygonShortestPaths shortest(random_star(rng, 8 + 3 * polygon));
        const ConvexCells cells(shortest.ring(), {});
        REQUIRE(cells.valid());
        REQUIRE(cells.cell_count() >= 1);
        REQUIRE(cells.cell_count() <= cells.vertices().size() - 2);
        double area = 0;
        for (std::uint32_t c = 0; c < cells.cell_count(); ++c) {
            std::vector<LocalPoint> cell;
            for (const auto v : cells.cell(c)) cell.push_back(cells.vertices()[v]);
            REQUIRE(cell.size() >= 3);
            // Convex, counter-clockwise: no right turn anywhere.
            for (std::size_t i = 0; i < cell.size(); ++i) {
                const LocalPoint a = cell[i], b = cell[(i + 1) % cell.size()], d = cell[(i + 2) % cell.size()];
                REQUIRE((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x) >= 0);  // integer input: exact
            }
            area += osmag::geometry::signed_area(cell);
        }
        REQUIRE(area == Approx(osmag::geometry::signed_area(shortest.ring())).epsilon(1e-12));
    }
}

TEST_CASE("a string pulled through one polygon is its exact shortest path", "[geometry][funnel][invariants]") {
    std::mt19937 rng(2026);
    std::size_t compared = 0;
    for (int polygon = 0; polygon < 30; ++polygon) {
        const PolygonShortestPaths shortest(random_star(rng, 10 + 4 * polygon));
        const ConvexCells cells(shortest.ring(), {});
        REQUIRE(cells.valid());
        const auto sites = sites_in(rng, shortest, 24);
        for (std::size_t i = 0; i < sites.size(); ++i)
            for (std::size_t j = 0; j < sites.size(); j += 3) {
                const auto from = cells.locate(sites[i]), to = cells.locate(sites[j]);
                REQUIRE(from);
                REQUIRE(to);
                std::vector<Portal> portals;
                cells.append_portals(*from, *to, portals);
                const auto path = osmag::geometry::pull_string(sites[i], portals, sites[j], {});
                REQUIRE(path);
                const auto exact = shortest.shortest_path(sites[i], sites[j]);
                REQUIRE(exact);
                INFO("polygon " << polygon << " sites " << i << " " << j);
                REQUIRE(length_of(*path) == Approx(exact->length).margin(1e-9));
                // Every corner-to-corner segment lies in the polygon (exactly).
                for (std::size_t k = 1; k < path->corners.size(); ++k)
                    REQUIRE(shortest.visible(path->corners[k - 1].site, path->corners[k].site));
                for (std::size_t k = 1; k < path->corners.size(); ++k)
                    REQUIRE(path->corners[k - 1].portal <= path->corners[k].portal);
                // ConvexCells::shortest_path is the same string, as points.
                const auto points = cells.shortest_path(sites[i], *from, sites[j], *to);
                REQUIRE(points);
                REQUIRE(points->size() == path->corners.size());
                ++compared;
            }
    }
    CHECK(compared == 30 * 24 * 8);
}

TEST_CASE("a string pulled through two polygons glued along a chord is the shortest path of their union",
          "[geometry][funnel][invariants]") {
    std::mt19937 rng(99);
    std::size_t compared = 0, crossings_checked = 0;
    for (int polygon = 0; polygon < 60; ++polygon) {
        const PolygonShortestPaths whole(random_star(rng, 12 + 2 * polygon));
        const auto& ring = whole.ring();
        const std::size_t n = ring.size();
        // A chord between two vertices that see each other through the inside.
        std::uniform_int_distribution<std::size_t> pick(0, n - 1);
        std::optional<std::pair<std::size_t, std::size_t>> chord;
        for (int attempt = 0; attempt < 200 && !chord; ++attempt) {
            std::size_t i = pick(rng), j = pick(rng);
            if (i > j) std::swap(i, j);
            if (j - i < 2 || j - i > n - 2) continue;
            const Site mid = Site::midpoint(ring[i], ring[j]);
            if (whole.locate(mid) != PointLocation::inside || !whole.visible(Site::point(ring[i]), Site::point(ring[j])))
                continue;
            chord = {i, j};
        }
        if (!chord) continue;
        const auto [i, j] = *chord;
        std::vector<LocalPoint> first(ring.begin() + static_cast<std::ptrdiff_t>(i), ring.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        std::vector<LocalPoint> second(ring.begin() + static_cast<std::ptrdiff_t>(j), ring.end());
        second.insert(second.end(), ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        const PolygonShortestPaths a(first), b(second);
        if (!a.is_simple() || !b.is_simple()) continue;  // the chord touched another vertex
        const ConvexCells cells_a(a.ring(), {ring[i], ring[j]}), cells_b(b.ring(), {ring[i], ring[j]});
        REQUIRE(cells_a.valid());
        REQUIRE(cells_b.valid());
        const auto out = cells_a.boundary_edge(ring[i], ring[j]);
        const auto in = cells_b.boundary_edge(ring[i], ring[j]);
        REQUIRE(out);
        REQUIRE(in);
        // The two polygons lie on either side of the chord: the portals agree.
        REQUIRE(out->leaving.left == in->entering().left);
        REQUIRE(out->leaving.right == in->entering().right);
        const auto starts = sites_in(rng, a, 8);
        const auto goals = sites_in(rng, b, 8);
        for (const auto& s : starts)
            for (const auto& g : goals) {
                const auto from = cells_a.locate(s), to = cells_b.locate(g);
                REQUIRE(from);
                REQUIRE(to);
                std::vector<Portal> portals;
                cells_a.append_portals(*from, out->cell, portals);
                const std::size_t passage = portals.size();
                portals.push_back(out->leaving);
                cells_b.append_portals(in->cell, *to, portals);
                const auto path = osmag::geometry::pull_string(s, portals, g, {passage});
                if (!path) {
                    auto pr = [](const Site& x) { auto p = x.approximate(); return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; };
                    std::string text = "s " + pr(s) + " t=" + std::to_string(s.t) + " g " + pr(g) + " t=" + std::to_string(g.t) + "\nportals:";
                    for (auto& p : portals) text += " [L" + pr(Site::point(p.left)) + " R" + pr(Site::point(p.right)) + "]";
                    text += "\npassage " + std::to_string(passage);
                    FAIL(text);
                }
                const auto exact = whole.shortest_path(s, g);
                REQUIRE(exact);
                if (std::abs(length_of(*path) - exact->length) > 1e-9) {
                    auto pr = [](const Site& x) { auto p = x.approximate(); return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; };
                    std::string text = "s " + pr(s) + " g " + pr(g) + "\nportals:";
                    for (auto& p : portals) text += " [L" + pr(Site::point(p.left)) + " R" + pr(Site::point(p.right)) + "]";
                    text += "\ncorners:";
                    for (auto& c : path->corners) text += " " + pr(c.site) + "@" + std::to_string(c.portal);
                    text += "\nexact:";
                    for (auto& p : exact->points) text += " " + pr(Site::point(p));
                    text += "\npassage " + std::to_string(passage);
                    FAIL(text);
                }
                // The crossing lies on the chord, on the path: the path through it is no longer.
                REQUIRE(path->crossings.size() == 1);
                const auto& crossing = path->crossings[0];
                REQUIRE(crossing.s >= 0.0);
                REQUIRE(crossing.s <= 1.0);
                const Portal& p = portals[passage];
                const LocalPoint x{p.left.x + crossing.s * (p.right.x - p.left.x),
                                   p.left.y + crossing.s * (p.right.y - p.left.y)};
                const auto& corners = path->corners;
                double through = 0;
                for (std::size_t k = 1; k <= crossing.corner; ++k)
                    through += distance(corners[k - 1].site.approximate(), corners[k].site.approximate());
                through += distance(corners[crossing.corner].site.approximate(), x);
                through += distance(x, corners[crossing.corner + 1].site.approximate());
                for (std::size_t k = crossing.corner + 2; k < corners.size(); ++k)
                    through += distance(corners[k - 1].site.approximate(), corners[k].site.approximate());
                if (std::abs(through - length_of(*path)) > 1e-9) {
                    auto pr = [](const Site& x) { auto p = x.approximate(); return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; };
                    std::string text = "s " + pr(s) + " g " + pr(g) + "\nportals:";
                    for (auto& p : portals) text += " [L" + pr(Site::point(p.left)) + " R" + pr(Site::point(p.right)) + "]";
                    text += "\ncorners:";
                    for (auto& c : path->corners) text += " " + pr(c.site) + "@" + std::to_string(c.portal);
                    text += "\npassage " + std::to_string(passage) + " s=" + std::to_string(crossing.s) + " corner " + std::to_string(crossing.corner);
                    FAIL(text);
                }
                ++compared;
                ++crossings_checked;
            }
    }
    CHECK(compared > 2000);
    CHECK(crossings_checked == compared);
}

TEST_CASE("convex cells read back into an arena answer as the ones cut", "[geometry][funnel]") {
    std::mt19937 rng(77);
    const auto arena = std::make_shared<osmag::MonotonicArena>();
    std::vector<PolygonShortestPaths> polygons;
    std::vector<ConvexCells> cut, loaded;
    osmag::BinaryWriter out;
    for (int polygon = 0; polygon < 12; ++polygon) {
        polygons.emplace_back(random_star(rng, 9 + 5 * polygon));
        cut.emplace_back(polygons.back().ring(), std::vector<LocalPoint>{});
        REQUIRE(cut.back().valid());
        cut.back().save(out);
    }
    ConvexCells({LocalPoint{0, 0}, LocalPoint{1, 1}}, {}).save(out);  // no cells: two points
    osmag::BinaryReader in(out.bytes().data(), out.bytes().size(), "cells");
    for (std::size_t k = 0; k < cut.size(); ++k) loaded.push_back(ConvexCells::load(in, arena));
    const ConvexCells none = ConvexCells::load(in);
    in.expect_end();
    CHECK_FALSE(none.valid());
    CHECK(none.cell_count() == 0);
    const std::size_t used = arena->bytes_used();
    CHECK(used > 0);
    CHECK(arena->chunk_count() == 1);  // twelve areas' arrays in one chunk
    // Saved again, the same bytes; the same cells, paths and boundary edges.
    osmag::BinaryWriter again;
    for (const auto& cells : loaded) cells.save(again);
    none.save(again);
    CHECK(again.bytes() == out.bytes());
    for (std::size_t k = 0; k < cut.size(); ++k) {
        INFO("polygon " << k);
        const auto &a = cut[k], &b = loaded[k];
        REQUIRE(b.cell_count() == a.cell_count());
        for (std::uint32_t c = 0; c < a.cell_count(); ++c) CHECK(b.cell(c) == a.cell(c));
        const auto sites = sites_in(rng, polygons[k], 8);
        for (std::size_t i = 0; i + 1 < sites.size(); ++i) {
            const auto from = a.locate(sites[i]), to = a.locate(sites[i + 1]);
            REQUIRE(from);
            REQUIRE(to);
            CHECK(b.locate(sites[i]) == from);
            const auto path = a.shortest_path(sites[i], *from, sites[i + 1], *to);
            REQUIRE(path);
            CHECK(b.shortest_path(sites[i], *from, sites[i + 1], *to) == path);
        }
        const auto v = a.vertices();
        CHECK(b.boundary_edge(v[0], v[1]).has_value());
        CHECK(b.boundary_edge(v[0], v[1])->cell == a.boundary_edge(v[0], v[1])->cell);
    }
    CHECK_THROWS_AS(loaded.front().cell(static_cast<std::uint32_t>(loaded.front().cell_count())), std::out_of_range);
    // Moved, the cells go with their arena's block; what is left has none.
    ConvexCells moved = std::move(loaded.front());
    CHECK(moved.valid());
    CHECK_FALSE(loaded.front().valid());
    CHECK(loaded.front().cell_count() == 0);
    CHECK(loaded.front().vertices().empty());
    CHECK(arena->bytes_used() == used);
}

TEST_CASE("convex cells are viewed in bytes a keeper keeps, and checked there", "[geometry][funnel]") {
    std::mt19937 rng(78);
    // A polygon of an even vertex count: its vertex order is then the block's last 4n bytes.
    std::optional<PolygonShortestPaths> polygon;
    std::optional<ConvexCells> cut;
    for (int n = 10; !cut || cut->vertices().size() % 2 != 0; ++n) {
        polygon.emplace(random_star(rng, n));
        cut.emplace(polygon->ring(), std::vector<LocalPoint>{});
    }
    REQUIRE(cut->valid());
    osmag::BinaryWriter out;
    cut->save(out);
    const std::string& bytes = out.bytes();
    const auto kept = std::make_shared<std::vector<std::uint64_t>>(bytes.size() / 8 + 1);
    const auto load_kept = [&](const std::string& from) {
        std::memcpy(kept->data(), from.data(), from.size());
        osmag::BinaryReader in(reinterpret_cast<const char*>(kept->data()), from.size(), "cells", 0, kept);
        auto cells = ConvexCells::load(in, std::make_shared<osmag::MonotonicArena>());
        in.expect_end();
        return cells;
    };
    const ConvexCells viewed = load_kept(bytes);
    const auto* begin = reinterpret_cast<const char*>(kept->data());
    const auto* first = reinterpret_cast<const char*>(viewed.vertices().data());
    CHECK(first >= begin);
    CHECK(first < begin + bytes.size());  // in the kept bytes, not copied
    CHECK(kept.use_count() == 2);         // the cells keep them alive
    REQUIRE(viewed.cell_count() == cut->cell_count());
    for (std::uint32_t c = 0; c < cut->cell_count(); ++c) CHECK(viewed.cell(c) == cut->cell(c));
    const auto v = cut->vertices();
    for (std::size_t k = 0; k < v.size(); ++k)
        CHECK(viewed.boundary_edge(v[k], v[(k + 1) % v.size()])->cell ==
              cut->boundary_edge(v[k], v[(k + 1) % v.size()])->cell);
    const auto sites = sites_in(rng, *polygon, 6);
    for (std::size_t i = 0; i + 1 < sites.size(); ++i) {
        const auto from = cut->locate(sites[i]), to = cut->locate(sites[i + 1]);
        REQUIRE(from);
        REQUIRE(to);
        CHECK(viewed.locate(sites[i]) == from);
        CHECK(viewed.shortest_path(sites[i], *from, sites[i + 1], *to) ==
              cut->shortest_path(sites[i], *from, sites[i + 1], *to));
    }
    // A damaged vertex order, or padding that is not zeros, is refused where it lies.
    const std::size_t order = bytes.size() - 4 * v.size();
    std::string swapped = bytes;
    std::swap_ranges(swapped.begin() + static_cast<std::ptrdiff_t>(order),
                     swapped.begin() + static_cast<std::ptrdiff_t>(order + 4),
                     swapped.begin() + static_cast<std::ptrdiff_t>(order + 4));
    CHECK_THROWS_WITH(load_kept(swapped), Catch::Contains("cell vertex order not sorted"));
    std::string repeated = bytes;
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(order), 4,
                repeated.begin() + static_cast<std::ptrdiff_t>(order + 4));
    CHECK_THROWS_WITH(load_kept(repeated), Catch::Contains("cell vertex order is not a permutation"));
    std::string padded = bytes;
    padded[12] = 1;  // three counts, then zeros up to byte 16
    CHECK_THROWS_WITH(load_kept(padded), Catch::Contains("padding before convex cells is not zeros"));
}
