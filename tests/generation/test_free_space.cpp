// trace_free_space: free space as rings on pixel corners, on grids drawn by hand (exact
// rings) and on Nav2's maps (invariants: simple rings, areas equal to the cell counts,
// and the Euler number of the cleaned mask, counted independently by bit quads).
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "drawn_grid.hpp"
#include "grid_data.hpp"
#include "osmag/generation/free_space.hpp"

using namespace osmag::generation;
using osmag::test::grid_from;
using osmag::test::text;

namespace {

CornerRing ring(std::initializer_list<std::pair<int, int>> corners) {
    CornerRing out;
    for (const auto& [i, j] : corners) out.push_back({i, j});
    return out;
}

bool is_simple(const CornerRing& r) {
    CGAL::Polygon_2<CGAL::Exact_predicates_inexact_constructions_kernel> polygon;
    for (const auto& c : r) polygon.push_back({double(c.i), double(c.j)});
    return polygon.is_simple();
}

/// Everything a traced ring promises: inside the corner grid, axis-parallel edges turning
/// at every corner, no corner twice, simple for CGAL, starting at its lowest-leftmost corner.
void check_ring(const CornerRing& r, int width, int height) {
    INFO(text(r));
    REQUIRE(r.size() >= 4);
    std::set<std::pair<int, int>> seen;
    for (std::size_t k = 0; k < r.size(); ++k) {
        const GridCorner a = r[k], b = r[(k + 1) % r.size()], c = r[(k + 2) % r.size()];
        CHECK((a.i >= 0 && a.i <= width && a.j >= 0 && a.j <= height));
        CHECK(((a.i == b.i) != (a.j == b.j)));          // axis-parallel, not zero length
        CHECK(((a.i == b.i) != (b.i == c.i)));          // turns at b
        CHECK(seen.insert({a.i, a.j}).second);
        CHECK((r.front().j < a.j || (r.front().j == a.j && r.front().i <= a.i)));
    }
    CHECK(is_simple(r));
}

/// Regions minus holes of the mask by Gray's bit quads (4-connected free space), and the
/// number of diagonal quads, which must be 0 once pinches are cleared.
std::pair<long long, long long> euler_number(const FreeSpace& space) {
    const auto free = [&](int i, int j) {
        return i >= 0 && j >= 0 && i < space.width && j < space.height &&
               space.free[std::size_t(j) * std::size_t(space.width) + std::size_t(i)] != 0;
    };
    long long q1 = 0, q3 = 0, diagonal = 0;
    for (int j = -1; j < space.height; ++j)
        for (int i = -1; i < space.width; ++i) {
            const bool a = free(i, j), b = free(i + 1, j), c = free(i, j + 1), d = free(i + 1, j + 1);
            const int n = a + b + c + d;
            if (n == 1) ++q1;
            if (n == 3) ++q3;
            if (n == 2 && a == d) ++diagonal;
        }
    return {(q1 - q3) / 4, diagonal};
}

/// Checks every invariant of a traced free space; returns the number of holes.
std::size_t check_free_space(const FreeSpace& space) {
    std::size_t cells = 0, holes = 0;
    for (const auto& region : space.regions) {
        check_ring(region.outer, space.width, space.height);
        long long area = signed_area_cells(region.outer);
        CHECK(area > 0);
        for (const auto& hole : region.holes) {
            check_ring(hole, space.width, space.height);
            CHECK(signed_area_cells(hole) < 0);
            area += signed_area_cells(hole);
        }
        CHECK(area == static_cast<long long>(region.cells));
        cells += region.cells;
        holes += region.holes.size();
    }
    std::size_t free_cells = 0;
    for (const auto f : space.free) free_cells += f;
    CHECK(cells == free_cells);
    const auto [euler, diagonal] = euler_number(space);
    CHECK(diagonal == 0);
    CHECK(euler == static_cast<long long>(space.regions.size()) - static_cast<long long>(holes));
    return holes;
}

}  // namespace

TEST_CASE("a free rectangle is one counter-clockwise ring of its four corners", "[generation][free_space]") {
    const auto space = trace_free_space(grid_from({"#####", "#...#", "#...#", "#####"}));
    REQUIRE(space.regions.size() == 1);
    CHECK(text(space.regions[0].outer) == text(ring({{1, 1}, {4, 1}, {4, 3}, {1, 3}})));
    CHECK(space.regions[0].holes.empty());
    CHECK(space.regions[0].cells == 6);
    check_free_space(space);
}

TEST_CASE("an obstacle inside free space is a clockwise hole, below the noise size it is filled",
          "[generation][free_space]") {
    const auto grid = grid_from({".....", ".....", "..#..", ".....", "....."});
    const auto space = trace_free_space(grid);
    REQUIRE(space.regions.size() == 1);
    CHECK(text(space.regions[0].outer) == text(ring({{0, 0}, {5, 0}, {5, 5}, {0, 5}})));
    REQUIRE(space.regions[0].holes.size() == 1);
    CHECK(text(space.regions[0].holes[0]) == text(ring({{2, 2}, {2, 3}, {3, 3}, {3, 2}})));
    CHECK(space.regions[0].cells == 24);
    CHECK(check_free_space(space) == 1);

    FreeSpaceOptions options;
    options.min_obstacle_cells = 2;
    const auto filled = trace_free_space(grid, options);
    REQUIRE(filled.regions.size() == 1);
    CHECK(filled.regions[0].holes.empty());
    CHECK(filled.regions[0].cells == 25);
    CHECK(filled.report.obstacles_filled == 1);
    CHECK(filled.report.obstacle_cells_filled == 1);
    // An obstacle touching the grid's edge is not enclosed: never filled.
    const auto edge = trace_free_space(grid_from({"..#..", ".....", "....."}), options);
    CHECK(edge.report.obstacles_filled == 0);
    CHECK(edge.regions.at(0).cells == 14);
}

TEST_CASE("unknown cells are obstacles", "[generation][free_space]") {
    const auto space = trace_free_space(grid_from({"...", ".?.", "..."}));
    REQUIRE(space.regions.size() == 1);
    CHECK(space.regions[0].holes.size() == 1);
    CHECK(space.regions[0].cells == 8);
}

TEST_CASE("a pinch loses one free cell, so that rings never touch", "[generation][free_space]") {
    // Two 2 × 2 rooms touching at one corner: of the two cells at the pinch, the upper one
    // goes (both have two free neighbours), leaving a square and an L.
    const auto space = trace_free_space(grid_from({"##..", "##..", "..##", "..##"}));
    CHECK(space.report.pinch_cells_cleared == 1);
    REQUIRE(space.regions.size() == 2);
    CHECK(text(space.regions[0].outer) == text(ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}})));
    CHECK(text(space.regions[1].outer) == text(ring({{3, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 3}, {3, 3}})));
    CHECK(space.regions[1].cells == 3);
    check_free_space(space);

    // A one-cell-wide diagonal staircase is all pinches: each step loses a cell.
    const auto stairs = trace_free_space(grid_from({"...#", "#.#.", "##.#"}));
    check_free_space(stairs);
    CHECK(stairs.report.pinch_cells_cleared == 2);
}

TEST_CASE("spurs and cracks narrower than the spur width are pruned, walls are not", "[generation][free_space]") {
    // A 5 × 4 room with a one-cell ray and a two-cell crack leaving its top wall, and a
    // two-cell channel to a 3 × 3 room on the right.
    const auto grid = grid_from({"#.#..######",
                                 "#.#..######",
                                 ".....##....",
                                 ".....##....",
                                 ".........##",
                                 ".....##....",
                                 "...........",
                                 ".....##...."});
    FreeSpaceOptions options;
    const auto raw = trace_free_space(grid, options);
    REQUIRE(raw.regions.size() == 1);
    CHECK(raw.report.spur_cells_pruned == 0);
    options.min_spur_cells = 3;
    const auto pruned = trace_free_space(grid, options);
    check_free_space(pruned);
    // Pruned: the ray (2 cells), the crack (4), the two one-cell channels (2 × 2) and the
    // right room's upper part, two rows under a wall beside a notch (10): no 3 × 3 free
    // block holds them. The left room and the right room's lower 4 × 3 stay whole.
    CHECK(pruned.report.spur_cells_pruned == 20);
    REQUIRE(pruned.regions.size() == 2);
    CHECK(text(pruned.regions[0].outer) == text(ring({{0, 0}, {5, 0}, {5, 6}, {0, 6}})));
    CHECK(pruned.regions[0].cells == 30);
    CHECK(text(pruned.regions[1].outer) == text(ring({{7, 0}, {11, 0}, {11, 3}, {7, 3}})));
    CHECK(raw.regions[0].cells == 30 + 12 + 20);

    // A room with a 45° staircase wall meeting its other walls at 135°: a union of 3 × 3
    // free blocks, untouched. (A wedge narrower than 90° would lose its tip.)
    const auto stairs = grid_from({".......###", "........##", ".........#", "..........", "..........",
                                   "..........", ".........."});
    const auto kept = trace_free_space(stairs, options);
    CHECK(kept.report.spur_cells_pruned == 0);
    CHECK(kept.regions.at(0).cells == 64);
    options.min_spur_cells = 1;  // 1 × 1 blocks: nothing is ever pruned
    CHECK(trace_free_space(grid, options).report.spur_cells_pruned == 0);
    options.min_spur_cells = 100;  // blocks larger than the grid: nothing stays
    const auto none = trace_free_space(grid, options);
    CHECK(none.regions.empty());
    CHECK(none.report.spur_cells_pruned == raw.regions[0].cells);
}

TEST_CASE("free specks below the noise size are dropped", "[generation][free_space]") {
    FreeSpaceOptions options;
    options.min_region_cells = 4;
    const auto space = trace_free_space(grid_from({"....#", "....#", "#####", "..#.#"}), options);
    CHECK(space.report.regions_dropped == 2);
    CHECK(space.report.region_cells_dropped == 3);
    REQUIRE(space.regions.size() == 1);
    CHECK(space.regions[0].cells == 8);
    check_free_space(space);
}

TEST_CASE("corner_point puts corners in the map frame through the grid's pose", "[generation][free_space]") {
    const auto grid = grid_from({"..", ".."}, 0.5, GridPose{1.0, 2.0, 0.0});
    CHECK(corner_point(grid, {2, 1}).x == 2.0);
    CHECK(corner_point(grid, {2, 1}).y == 2.5);
    const auto turned = grid_from({"..", ".."}, 0.5, GridPose{1.0, 2.0, M_PI / 2});
    CHECK(corner_point(turned, {2, 0}).x == Approx(1.0).margin(1e-12));
    CHECK(corner_point(turned, {2, 0}).y == Approx(3.0).margin(1e-12));
}

TEST_CASE("a grid larger than max_cells is refused before anything is allocated", "[generation][free_space]") {
    const OccupancyGrid grid(100, 100, 0.05, {}, Cell::free);
    FreeSpaceOptions options;
    options.max_cells = 9999;
    CHECK_THROWS_WITH(trace_free_space(grid, options),
                      Catch::Contains("100 × 100 cells are more than the 9999") && Catch::Contains("coarser"));
    options.max_cells = 10000;
    CHECK(trace_free_space(grid, options).regions.size() == 1);
}

TEST_CASE("Nav2's maps trace into simple rings whose areas are the free cells", "[generation][free_space][real]") {
    struct Expected {
        const char* file;
        std::size_t regions, holes, pinches;     // raw
        std::size_t clean_regions, clean_holes;  // specks under 1 m², obstacles under 0.05 m² removed
        std::size_t dropped, filled;
    };
    // The counts are pinned; the invariants (check_free_space) prove them consistent.
    for (const Expected expected : {Expected{"depot.yaml", 98, 128, 79, 8, 22, 90, 106},
                                    Expected{"warehouse.yaml", 292, 77, 66, 1, 24, 290, 53},
                                    Expected{"tb3_sandbox.yaml", 6, 9, 0, 1, 9, 5, 0}}) {
        GRID_OR_SKIP(yaml, expected.file);
        INFO(expected.file);
        const auto grid = read_grid_yaml(yaml);
        const auto space = trace_free_space(grid);
        const std::size_t holes = check_free_space(space);
        CHECK(space.regions.size() == expected.regions);
        CHECK(holes == expected.holes);
        CHECK(space.report.pinch_cells_cleared == expected.pinches);

        const FreeSpaceOptions options = osmag::test::nav2_noise_removal(grid);
        const auto clean = trace_free_space(grid, options);
        CHECK(check_free_space(clean) == expected.clean_holes);
        CHECK(clean.regions.size() == expected.clean_regions);
        CHECK(clean.report.regions_dropped == expected.dropped);
        CHECK(clean.report.obstacles_filled == expected.filled);
        for (const auto& region : clean.regions) CHECK(region.cells >= options.min_region_cells);
    }
}
