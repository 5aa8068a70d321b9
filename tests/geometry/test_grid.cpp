#include <catch2/catch.hpp>

#include <cmath>

#include "osmag/geometry/grid.hpp"

using osmag::geometry::GridAStar;
using osmag::geometry::GridCell;
using osmag::geometry::OccupancyGrid;
using osmag::model::LocalPoint;

namespace {
const std::vector<LocalPoint> l_room{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
}

TEST_CASE("Rasterising: a cell is free when its centre is in the closed polygon", "[grid]") {
    const OccupancyGrid square({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.25);
    CHECK(square.width() == 4);
    CHECK(square.height() == 4);
    CHECK(square.free_count() == 16);

    const OccupancyGrid l(l_room, 0.5);
    CHECK(l.width() == 8);
    CHECK(l.height() == 8);
    CHECK(l.free_count() == 16 + 12);
    CHECK(l.free({7, 1}));
    CHECK_FALSE(l.free({2, 2}));
    CHECK_FALSE(l.free({8, 0}));  // outside the grid
    CHECK(l.centre({1, 2}).x == 0.75);

    // Centres exactly on the hypotenuse x + y = 2 count as free.
    const OccupancyGrid triangle({{0, 0}, {2, 0}, {0, 2}}, 1.0);
    CHECK(triangle.free_count() == 3);
    CHECK(triangle.free({1, 0}));
    CHECK(triangle.free({0, 1}));
    CHECK_FALSE(triangle.free({1, 1}));

    const OccupancyGrid degenerate({{0, 0}, {1, 0}}, 0.1);
    CHECK(degenerate.free_count() == 0);
    CHECK_FALSE(degenerate.nearest_free({0, 0}));
}

TEST_CASE("Nearest free cell", "[grid]") {
    const OccupancyGrid l(l_room, 0.5);
    const auto inside = l.nearest_free({3.1, 0.4});
    REQUIRE(inside);
    CHECK(*inside == GridCell{6, 0});
    // A point on the boundary snaps to the cell beside it; one outside to the nearest free.
    const auto on_door = l.nearest_free({4, 0.5});
    REQUIRE(on_door);
    CHECK(on_door->x == 7);
    const auto outside = l.nearest_free({3, 3});
    REQUIRE(outside);
    CHECK(std::hypot(l.centre(*outside).x - 3, l.centre(*outside).y - 3) == Approx(std::hypot(2.25, 0.25)));
}

TEST_CASE("8-connected A*: octile costs, no corner cutting", "[grid]") {
    const OccupancyGrid open({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 1.0);
    GridAStar open_search(open);
    const auto straight = open_search.cost({0, 0}, {9, 4});
    REQUIRE(straight);
    CHECK(*straight == Approx(4 * std::sqrt(2.0) + 5).epsilon(1e-12));
    CHECK(open_search.cost({3, 3}, {3, 3}) == 0.0);

    const OccupancyGrid l(l_room, 0.5);
    GridAStar search(l);
    const auto around = search.cost({7, 0}, {0, 7});
    REQUIRE(around);
    CHECK(*around == Approx((10 + 2 * std::sqrt(2.0)) * 0.5).epsilon(1e-12));
    // Reusing the search buffers gives the same answer.
    CHECK(*search.cost({7, 0}, {0, 7}) == *around);
    CHECK_FALSE(search.cost({7, 0}, {5, 5}));  // not a free cell

    // Two squares touching at one vertex: the diagonal through the pinch cuts two corners.
    const OccupancyGrid pinch({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}, 0.5);
    CHECK(pinch.free_count() == 8);
    GridAStar pinch_search(pinch);
    CHECK(pinch_search.cost({0, 0}, {1, 1}));
    CHECK_FALSE(pinch_search.cost({0, 0}, {3, 3}));
}
