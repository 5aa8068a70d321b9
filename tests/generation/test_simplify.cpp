// simplify_free_space: straight walls from pixel staircases without changing the
// topology. Exact rings on drawn grids; on Nav2's maps the invariants (every ring simple,
// no two rings meeting, each ring inside the same rings as its traced self, every traced
// corner within the tolerance of its simplified ring).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "drawn_grid.hpp"
#include "corner_polygon.hpp"
#include "grid_data.hpp"
#include "osmag/generation/simplify.hpp"

using namespace osmag::generation;
using osmag::test::grid_from;
using osmag::test::text;

namespace {

using Polygon = osmag::test::CornerPolygon;

Polygon polygon(const CornerRing& ring) { return osmag::test::corner_polygon(ring); }

double distance_to(const Polygon& p, GridCorner c) {
    double best = INFINITY;
    for (auto e = p.edges_begin(); e != p.edges_end(); ++e)
        best = std::min(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(*e, osmag::test::CornerKernel::Point_2(c.i, c.j)))));
    return best;
}

/// Every invariant simplify_free_space promises, against the traced rings.
void check_simplified(const FreeSpace& traced, const SimplifiedFreeSpace& simple, double tolerance) {
    std::vector<const CornerRing*> before, after;
    REQUIRE(simple.regions.size() == traced.regions.size());
    for (std::size_t r = 0; r < traced.regions.size(); ++r) {
        REQUIRE(simple.regions[r].holes.size() == traced.regions[r].holes.size());
        CHECK(simple.regions[r].cells == traced.regions[r].cells);
        before.push_back(&traced.regions[r].outer);
        after.push_back(&simple.regions[r].outer);
        for (std::size_t h = 0; h < traced.regions[r].holes.size(); ++h) {
            before.push_back(&traced.regions[r].holes[h]);
            after.push_back(&simple.regions[r].holes[h]);
        }
    }
    std::size_t corners = 0;
    std::vector<Polygon> polygons;
    for (std::size_t k = 0; k < after.size(); ++k) {
        INFO(text(*after[k]));
        polygons.push_back(polygon(*after[k]));
        REQUIRE(after[k]->size() >= 3);
        CHECK(polygons[k].is_simple());
        CHECK((signed_area_cells(*after[k]) > 0) == (signed_area_cells(*before[k]) > 0));
        for (const auto& c : *before[k]) CHECK(distance_to(polygons[k], c) <= tolerance + 1e-9);
        corners += after[k]->size();
    }
    CHECK(corners == simple.report.corners_after);
    // No two rings meet, and each lies inside the same rings as before.
    for (std::size_t a = 0; a < after.size(); ++a) {
        for (std::size_t b = 0; b < after.size(); ++b) {
            if (a == b) continue;
            const auto& p = after[a]->front();
            const auto& q = before[a]->front();
            CHECK(polygons[b].bounded_side({double(p.i), double(p.j)}) ==
                  polygon(*before[b]).bounded_side({double(q.i), double(q.j)}));
            if (a < b) {
                for (auto e = polygons[a].edges_begin(); e != polygons[a].edges_end(); ++e)
                    for (auto f = polygons[b].edges_begin(); f != polygons[b].edges_end(); ++f)
                        CHECK_FALSE(CGAL::do_intersect(*e, *f));
            }
        }
    }
}

}  // namespace

TEST_CASE("a pixel staircase becomes one straight wall within the tolerance", "[generation][simplify]") {
    std::vector<std::string> rows;
    for (int r = 0; r < 10; ++r) rows.push_back(std::string(std::size_t(r + 1), '.') + std::string(std::size_t(9 - r), '#'));
    const auto traced = trace_free_space(grid_from(rows));  // cells with i + j <= 9
    REQUIRE(traced.regions.size() == 1);
    CHECK(traced.regions[0].outer.size() == 22);
    const auto simple = simplify_free_space(traced);
    // The corner farthest from (0, 0) is (10, 1); then (0, 10), 9.95 cells off that chord;
    // every other corner is within one cell of the three walls.
    CHECK(text(simple.regions[0].outer) == "(0,0)(10,1)(0,10)");
    CHECK(simple.report.corners_before == 22);
    CHECK(simple.report.corners_after == 3);
    CHECK(simple.report.rounds == 1);
    check_simplified(traced, simple, 1.0);
    // Tolerance 0 keeps the traced ring.
    SimplifyOptions exact;
    exact.tolerance_cells = 0.0;
    CHECK(text(simplify_free_space(traced, exact).regions[0].outer) == text(traced.regions[0].outer));
}

TEST_CASE("a shortcut that would swallow a neighbour gets its corners back", "[generation][simplify]") {
    // A one-cell region B sits in a notch of region A; at tolerance 2.5 A's bottom wall
    // would run straight through B. The shortcut gets back the notch's farthest corner
    // (and B, whose shortcut met A's, its fourth corner).
    const auto traced = trace_free_space(grid_from({"..........", "...###....", "...#.#...."}));
    REQUIRE(traced.regions.size() == 2);
    CHECK(text(traced.regions[0].outer) == "(0,0)(3,0)(3,2)(6,2)(6,0)(10,0)(10,3)(0,3)");
    SimplifyOptions options;
    options.tolerance_cells = 2.5;
    const auto simple = simplify_free_space(traced, options);
    CHECK(text(simple.regions[0].outer) == "(0,0)(3,2)(10,0)(10,3)(0,3)");
    CHECK(text(simple.regions[1].outer) == "(4,0)(5,0)(5,1)(4,1)");
    CHECK(simple.report.rounds == 2);
    CHECK(simple.report.corners_restored == 2);
    check_simplified(traced, simple, 2.5);
}

TEST_CASE("holes keep their place inside their region", "[generation][simplify]") {
    const auto traced = trace_free_space(grid_from({"............", "..##........", "..##....#...",
                                                    "........##..", "............"}));
    REQUIRE(traced.regions.size() == 1);
    REQUIRE(traced.regions[0].holes.size() == 2);
    SimplifyOptions options;
    options.tolerance_cells = 3.0;
    const auto simple = simplify_free_space(traced, options);
    CHECK(text(simple.regions[0].outer) == "(0,0)(12,0)(12,5)(0,5)");
    check_simplified(traced, simple, 3.0);
}

TEST_CASE("Nav2's maps simplify with the traced topology", "[generation][simplify][real]") {
    struct Expected {
        const char* file;
        std::size_t before, after, rounds;
    };
    for (const Expected expected : {Expected{"depot.yaml", 2848, 536, 1}, Expected{"warehouse.yaml", 3662, 863, 1},
                                    Expected{"tb3_sandbox.yaml", 390, 88, 1}}) {
        GRID_OR_SKIP(yaml, expected.file);
        INFO(expected.file);
        const auto grid = read_grid_yaml(yaml);
        const FreeSpaceOptions noise = osmag::test::nav2_noise_removal(grid);
        const auto traced = trace_free_space(grid, noise);
        const auto simple = simplify_free_space(traced);
        check_simplified(traced, simple, 1.0);
        CHECK(simple.report.corners_before == expected.before);
        CHECK(simple.report.corners_after == expected.after);
        CHECK(simple.report.rounds == expected.rounds);
    }
}
