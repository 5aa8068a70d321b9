// The exact orientation of a site a + t·(b − a) against two points (expansion arithmetic,
// internal to the geometry module) against CGAL's exact kernel, on near-degenerate input:
// points on one line rounded to doubles, where every floating-point filter fails.
#include <catch2/catch.hpp>

#include <random>

#include "../../src/geometry/site_predicates.hpp"

using namespace osmag::geometry;
using namespace osmag::geometry::detail;

TEST_CASE("orientation of a site on a segment is exact on near-collinear input", "[geometry][predicates]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(-300.0, 300.0), parameter(0.0, 1.0);
    std::size_t counts[3] = {0, 0, 0};
    for (int k = 0; k < 20000; ++k) {
        // Four points on (nearly) one line through a random direction: rounded to doubles,
        // they are collinear only up to the last bit.
        const double x0 = coordinate(rng), y0 = coordinate(rng), dx = coordinate(rng), dy = coordinate(rng);
        const auto on_line = [&](double s) { return Point(x0 + s * dx, y0 + s * dy); };
        const Point a = on_line(parameter(rng)), b = on_line(1 + parameter(rng));
        const Point u = k % 3 == 0 ? Point(coordinate(rng), coordinate(rng)) : on_line(2 + parameter(rng));
        const Point w = on_line(-1 - parameter(rng));
        const double t = k % 5 == 0 ? 0.5 : parameter(rng);
        if (t == 0.0) continue;
        const XP site{a, b, t, {a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())}};
        const XP pu = make_point(LocalPoint{u.x(), u.y()}), pw = make_point(LocalPoint{w.x(), w.y()});
        const ExactPoint exact_site = ExactPoint(a.x(), a.y()) + (ExactPoint(b.x(), b.y()) - ExactPoint(a.x(), a.y())) * ExactKernel::FT(t);
        const auto expected = CGAL::orientation(exact_site, ExactPoint(u.x(), u.y()), ExactPoint(w.x(), w.y()));
        REQUIRE(orient_site_exactly(site, pu, pw) == expected);
        // The full predicate, with the site in each position (orientation is cyclic).
        REQUIRE(orient(site, pu, pw) == expected);
        REQUIRE(orient(pw, site, pu) == expected);
        REQUIRE(orient(pu, pw, site) == expected);
        ++counts[expected + 1];
    }
    // Both signs occur, and the input is degenerate enough to need the exact stage.
    CHECK(counts[0] > 1000);
    CHECK(counts[2] > 1000);
}
