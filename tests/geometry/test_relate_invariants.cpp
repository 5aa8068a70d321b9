// relate() against CGAL's exact Boolean operations on random pairs of lattice polygons that
// share walls, overlap, nest and touch: interiors overlap exactly when the intersection
// has area, and a lies within b exactly when a \ b has none. Sheared copies put the walls
// off the axes (no equal coordinates along them), where collinearity needs the exact
// predicates; extra vertices along the edges cut them into many boundary pieces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "osmag/geometry/boolean.hpp"
#include "osmag/geometry/polygon.hpp"
#include "osmag/geometry/shared_boundary.hpp"

using namespace osmag::geometry;

namespace {

// A rectangle or an L (the rectangle without its top-right corner) on the lattice 0..6.
Ring random_shape(std::mt19937& random) {
    std::uniform_int_distribution<int> coordinate(0, 5), extent(1, 4), coin(0, 1);
    const int x0 = coordinate(random), y0 = coordinate(random);
    const int x1 = std::min(6, x0 + extent(random)), y1 = std::min(6, y0 + extent(random));
    const double a = x0, b = y0, c = x1, d = y1;
    if (coin(random) == 0 || x1 - x0 < 2 || y1 - y0 < 2) return {{a, b}, {c, b}, {c, d}, {a, d}};
    const double mx = x0 + 1, my = y0 + 1;
    return {{a, b}, {c, b}, {c, my}, {mx, my}, {mx, d}, {a, d}};
}

// Adds the lattice points inside each (axis-parallel) edge as vertices, each with
// probability 1/2: the edge is cut there.
Ring with_points_on_edges(const Ring& ring, std::mt19937& random) {
    std::uniform_int_distribution<int> coin(0, 1);
    Ring out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const LocalPoint p = ring[i], q = ring[(i + 1) % ring.size()];
        out.push_back(p);
        const int steps = static_cast<int>(std::max(std::abs(q.x - p.x), std::abs(q.y - p.y)));
        for (int k = 1; k < steps; ++k) {
            if (coin(random) == 1) out.push_back({p.x + (q.x - p.x) * k / steps, p.y + (q.y - p.y) * k / steps});
        }
    }
    return out;
}

// Integer linear maps keep the lattice, collinearity and every relation between the rings.
Ring transformed(const Ring& ring, int a, int b, int c, int d) {
    Ring out;
    for (const auto& p : ring) out.push_back({a * p.x + b * p.y, c * p.x + d * p.y});
    return out;
}

Ring shuffled(Ring ring, std::mt19937& random) {
    if (std::uniform_int_distribution<int>(0, 1)(random) == 1) std::reverse(ring.begin(), ring.end());
    std::rotate(ring.begin(), ring.begin() + std::uniform_int_distribution<std::size_t>(0, ring.size() - 1)(random),
                ring.end());
    return ring;
}

}  // namespace

TEST_CASE("relate agrees with exact Boolean areas on lattice polygons, on and off the axes",
          "[geometry][polygon][invariants]") {
    std::mt19937 random(20261222);
    const int maps[3][4] = {{1, 0, 0, 1}, {1, 2, 0, 1}, {2, 1, 1, 3}};  // identity, shear, skew
    int sharing_walls = 0, overlapping = 0, nested = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const auto& m = maps[trial % 3];
        const auto draw = [&] {
            return shuffled(transformed(with_points_on_edges(random_shape(random), random), m[0], m[1], m[2], m[3]), random);
        };
        const Ring a = draw();
        const Ring b = draw();
        REQUIRE(is_simple(a));
        REQUIRE(is_simple(b));
        const Relation ab = relate(a, b), ba = relate(b, a);
        const BooleanResult common = intersection(a, b), a_out = difference(a, b), b_out = difference(b, a);
        REQUIRE(common.computed);
        INFO("trial " << trial);
        CHECK(ab.interiors_overlap == (common.area > 0));
        CHECK(ba.interiors_overlap == ab.interiors_overlap);
        CHECK(ab.a_within_b == (a_out.area == 0));
        CHECK(ab.b_within_a == (b_out.area == 0));
        CHECK(ba.a_within_b == ab.b_within_a);
        overlapping += ab.interiors_overlap;
        nested += ab.a_within_b || ab.b_within_a;
        sharing_walls += !ab.interiors_overlap && !shared_boundary(a, b).empty();
    }
    // The draw exercises every case, not only the easy one.
    CHECK(overlapping > 300);
    CHECK(nested > 100);
    CHECK(sharing_walls > 50);
}
