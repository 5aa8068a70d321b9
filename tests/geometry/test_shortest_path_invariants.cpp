// Invariant tests (earcut.hpp style) of PolygonShortestPaths on random polygons: results
// must not change under exact transformations (translation by powers of two, scaling by
// two, quarter turns), which move every point to other cells of the internal edge grid;
// visibility is symmetric; shortest paths are never shorter than the straight line,
// equal to it exactly when the points see each other, and obey the triangle inequality.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "osmag/geometry/shortest_path.hpp"
#include "random_polygons.hpp"

using osmag::geometry::PointLocation;
using osmag::geometry::PolygonShortestPaths;
using osmag::geometry::Site;
using osmag::model::LocalPoint;
using osmag::test::random_star;

namespace {

/// Query sites: vertices, exact edge midpoints and quarter points (on the boundary), and
/// integer points (inside or outside).
std::vector<Site> random_sites(std::mt19937& rng, const std::vector<LocalPoint>& ring, int count) {
    std::vector<Site> sites;
    std::uniform_int_distribution<int> pick(0, static_cast<int>(ring.size()) - 1);
    std::uniform_int_distribution<int> coordinate(-60, 60);
    for (int i = 0; i < count; ++i) {
        const std::size_t k = static_cast<std::size_t>(pick(rng));
        const LocalPoint a = ring[k], b = ring[(k + 1) % ring.size()];
        switch (i % 4) {
            case 0: sites.push_back(Site::point(a)); break;
            case 1: sites.push_back(Site::midpoint(a, b)); break;
            case 2: sites.push_back(Site::on_segment(a, b, 0.25)); break;
            default: sites.push_back(Site::point({double(coordinate(rng)), double(coordinate(rng))}));
        }
    }
    return sites;
}

using Transform = std::function<LocalPoint(LocalPoint)>;

Site transformed(const Site& s, const Transform& f) { return {f(s.a), f(s.b), s.t}; }

}  // namespace

TEST_CASE("visibility and location are invariant under exact transformations", "[geometry][shortest_path][invariants]") {
    const std::vector<std::pair<const char*, Transform>> transforms{
        {"translate by (1024, -512)", [](LocalPoint p) { return LocalPoint{p.x + 1024, p.y - 512}; }},
        {"translate by (0.25, 0.5)", [](LocalPoint p) { return LocalPoint{p.x + 0.25, p.y + 0.5}; }},
        {"scale by 2", [](LocalPoint p) { return LocalPoint{2 * p.x, 2 * p.y}; }},
        {"quarter turn", [](LocalPoint p) { return LocalPoint{-p.y, p.x}; }},
    };
    std::mt19937 rng(20261213);
    std::size_t visible_pairs = 0, pairs = 0;
    for (int polygon = 0; polygon < 12; ++polygon) {
        const auto ring = random_star(rng, 12 + 4 * polygon);
        const PolygonShortestPaths base(ring);
        REQUIRE(base.valid());
        const auto sites = random_sites(rng, ring, 24);
        for (const auto& [name, f] : transforms) {
            INFO("polygon " << polygon << ", " << name);
            std::vector<LocalPoint> moved;
            for (const auto& p : ring) moved.push_back(f(p));
            const PolygonShortestPaths other(moved);
            for (std::size_t i = 0; i < sites.size(); ++i) {
                CHECK(base.locate(sites[i]) == other.locate(transformed(sites[i], f)));
                for (std::size_t j = i + 1; j < sites.size(); ++j) {
                    const bool seen = base.visible(sites[i], sites[j]);
                    CHECK(seen == other.visible(transformed(sites[i], f), transformed(sites[j], f)));
                    CHECK(seen == base.visible(sites[j], sites[i]));
                    ++pairs;
                    visible_pairs += seen ? 1 : 0;
                }
            }
        }
    }
    // The random sites see each other often, but not always: both branches are tested.
    CHECK(visible_pairs > pairs / 10);
    CHECK(visible_pairs < pairs * 9 / 10);
}

TEST_CASE("shortest paths obey the metric invariants", "[geometry][shortest_path][invariants]") {
    std::mt19937 rng(7);
    std::size_t checked = 0;
    for (int polygon = 0; polygon < 8; ++polygon) {
        const auto ring = random_star(rng, 16 + 6 * polygon);
        const PolygonShortestPaths paths(ring);
        std::vector<Site> sites;
        for (const auto& s : random_sites(rng, ring, 18))
            if (paths.locate(s) != PointLocation::outside) sites.push_back(s);
        const auto all = paths.all_pairs(sites);
        const std::size_t n = sites.size();
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < n; ++j) {
                const auto& ij = all[i * n + j];
                REQUIRE(ij);  // a star-shaped polygon is connected
                const auto a = sites[i].approximate(), b = sites[j].approximate();
                const double straight = std::hypot(b.x - a.x, b.y - a.y);
                CHECK(ij->length >= straight - 1e-9);
                if (paths.visible(sites[i], sites[j])) CHECK(ij->length == Approx(straight).margin(1e-9));
                else CHECK(ij->length > straight + 1e-12);
                CHECK(ij->length == Approx(all[j * n + i]->length).margin(1e-9));
                for (std::size_t k = 0; k < n; ++k)
                    CHECK(ij->length <= all[i * n + k]->length + all[k * n + j]->length + 1e-9);
                ++checked;
            }
        }
    }
    CHECK(checked > 1000);
}

TEST_CASE("shortest paths bend only around reflex vertices (bends_at), and a cut corner does not",
          "[geometry][shortest_path][invariants]") {
    std::mt19937 rng(13);
    std::size_t corners = 0, shortcuts = 0;
    for (int polygon = 0; polygon < 8; ++polygon) {
        const auto ring = random_star(rng, 16 + 6 * polygon);
        const PolygonShortestPaths paths(ring);
        std::vector<Site> sites;
        for (const auto& s : random_sites(rng, ring, 16))
            if (paths.locate(s) != PointLocation::outside) sites.push_back(s);
        for (std::size_t i = 0; i < sites.size(); ++i) {
            for (std::size_t j = i + 1; j < sites.size(); ++j) {
                const auto path = paths.shortest_path(sites[i], sites[j]);
                REQUIRE(path);
                const auto& p = path->points;
                // Every inner vertex of a shortest path where it turns: the path bends
                // around it (a path may also run straight through a vertex).
                for (std::size_t k = 1; k + 1 < p.size(); ++k) {
                    const Site before = k == 1 ? sites[i] : Site::point(p[k - 1]);
                    const Site after = k + 2 == p.size() ? sites[j] : Site::point(p[k + 1]);
                    const LocalPoint b = before.approximate(), c = after.approximate();
                    if ((b.x - p[k].x) * (c.y - p[k].y) == (b.y - p[k].y) * (c.x - p[k].x)) {
                        CHECK_FALSE(paths.bends_at(before, p[k], after));
                        continue;
                    }
                    INFO("polygon " << polygon << " corner (" << p[k].x << ", " << p[k].y << ") from ("
                                    << before.approximate().x << ", " << before.approximate().y << ") to ("
                                    << after.approximate().x << ", " << after.approximate().y << ")");
                    CHECK(paths.bends_at(before, p[k], after));
                    ++corners;
                }
                // A vertex whose two neighbours see each other can be cut: not a bend.
                for (std::size_t v = 0; v < ring.size(); ++v) {
                    const LocalPoint u = ring[(v + ring.size() - 1) % ring.size()], w = ring[(v + 1) % ring.size()];
                    const Site a = Site::midpoint(u, ring[v]), b = Site::midpoint(ring[v], w);
                    if (paths.visible(a, b) && paths.visible(a, Site::point(ring[v])) &&
                        paths.visible(Site::point(ring[v]), b)) {
                        CHECK_FALSE(paths.bends_at(a, ring[v], b));
                        ++shortcuts;
                    }
                }
            }
        }
    }
    CHECK(corners > 200);
    CHECK(shortcuts > 100);
}
