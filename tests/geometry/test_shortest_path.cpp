#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "osmag/geometry/shortest_path.hpp"

using osmag::geometry::PointLocation;
using osmag::geometry::PolygonShortestPaths;
using osmag::geometry::Site;
using osmag::model::LocalPoint;

namespace {

// An L-shaped room: a 4×4 square without its upper-right 3×3; reflex vertex (1,1).
const std::vector<LocalPoint> l_room{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
// A U-shaped corridor: two 1 m wide legs joined at the bottom; reflex (2,1) and (1,1).
const std::vector<LocalPoint> u_corridor{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
// A comb: a 7×1 spine with four 1 m teeth up to y = 3; reflex (1,1) … (6,1), all on y = 1.
const std::vector<LocalPoint> comb{{0, 0}, {7, 0}, {7, 3}, {6, 3}, {6, 1}, {5, 1}, {5, 3}, {4, 3},
                                   {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

Site pt(double x, double y) { return Site::point({x, y}); }

}  // namespace

TEST_CASE("L-shaped room: the path bends at the reflex corner", "[shortest_path]") {
    const PolygonShortestPaths room(l_room);
    REQUIRE(room.valid());
    CHECK(room.is_simple());
    CHECK(room.reflex_vertex_count() == 1);
    CHECK_FALSE(room.visible(pt(3, 0.5), pt(0.5, 3)));
    const auto path = room.shortest_path(pt(3, 0.5), pt(0.5, 3));
    REQUIRE(path);
    CHECK(path->length == Approx(2 * std::sqrt(4.25)).epsilon(1e-12));
    REQUIRE(path->points.size() == 3);
    CHECK(path->points[1] == LocalPoint{1, 1});
    // Passage midpoints on the two end walls.
    const auto doors = room.shortest_path(Site::midpoint({4, 0}, {4, 1}), Site::midpoint({0, 4}, {1, 4}));
    REQUIRE(doors);
    CHECK(doors->length == Approx(2 * std::sqrt(9.25)).epsilon(1e-12));
    CHECK(doors->points.front() == LocalPoint{4, 0.5});
    CHECK(doors->points.back() == LocalPoint{0.5, 4});
}

TEST_CASE("Orientation of the input ring does not matter", "[shortest_path]") {
    auto reversed = l_room;
    std::reverse(reversed.begin(), reversed.end());
    reversed.push_back(reversed.front());  // with the closing repeat
    const PolygonShortestPaths room(reversed);
    REQUIRE(room.valid());
    CHECK(room.ring().size() == 6);
    const auto path = room.shortest_path(pt(3, 0.5), pt(0.5, 3));
    REQUIRE(path);
    CHECK(path->length == Approx(2 * std::sqrt(4.25)).epsilon(1e-12));
}

TEST_CASE("U-shaped corridor: around both inner corners", "[shortest_path]") {
    const PolygonShortestPaths corridor(u_corridor);
    REQUIRE(corridor.valid());
    CHECK(corridor.reflex_vertex_count() == 2);
    const auto path = corridor.shortest_path(Site::midpoint({3, 3}, {2, 3}), Site::midpoint({1, 3}, {0, 3}));
    REQUIRE(path);
    CHECK(path->length == Approx(1 + 2 * std::sqrt(4.25)).epsilon(1e-12));
    REQUIRE(path->points.size() == 4);
    CHECK(path->points[1] == LocalPoint{2, 1});
    CHECK(path->points[2] == LocalPoint{1, 1});
    // A point inside the wall between the legs is outside: no path.
    CHECK(corridor.locate(pt(1.5, 2)) == PointLocation::outside);
    CHECK_FALSE(corridor.shortest_path(pt(1.5, 2), pt(0.5, 0.5)));
}

TEST_CASE("Comb: the path runs along the tooth bottoms through collinear reflex vertices",
          "[shortest_path]") {
    const PolygonShortestPaths teeth(comb);
    REQUIRE(teeth.valid());
    CHECK(teeth.reflex_vertex_count() == 6);
    const std::vector<Site> doors{Site::midpoint({1, 3}, {0, 3}), Site::midpoint({3, 3}, {2, 3}),
                                  Site::midpoint({5, 3}, {4, 3}), Site::midpoint({7, 3}, {6, 3})};
    const auto all = teeth.all_pairs(doors);
    REQUIRE(all.size() == 16);
    for (std::size_t i = 0; i < 4; ++i) {
        REQUIRE(all[i * 4 + i]);
        CHECK(all[i * 4 + i]->length == 0.0);
    }
    // Tooth k to tooth l (k < l): down to (2k+1, 1), along y = 1 to (2l, 1), up.
    for (std::size_t k = 0; k < 4; ++k) {
        for (std::size_t l = k + 1; l < 4; ++l) {
            const double expected = 2 * std::sqrt(4.25) + (2.0 * l - (2.0 * k + 1));
            REQUIRE(all[k * 4 + l]);
            REQUIRE(all[l * 4 + k]);
            CHECK(all[k * 4 + l]->length == Approx(expected).epsilon(1e-12));
            CHECK(all[l * 4 + k]->length == Approx(expected).epsilon(1e-12));
            CHECK(all[l * 4 + k]->points.front() == all[k * 4 + l]->points.back());
        }
    }
    // The segment along the tooth bottoms touches the boundary all the way and is free.
    CHECK(teeth.visible(pt(1, 1), pt(6, 1)));
    // From the first tooth's top, the spine's far end is hidden behind (1,1).
    CHECK_FALSE(teeth.visible(pt(0.5, 3), pt(6.5, 0.5)));
    // one_to_many equals all_pairs.
    const auto from_first = teeth.shortest_paths(doors[0], doors);
    for (std::size_t l = 0; l < 4; ++l) {
        REQUIRE(from_first[l]);
        CHECK(from_first[l]->length == Approx(all[l]->length).margin(1e-12));
    }
}

TEST_CASE("Points on the boundary and segments along a wall", "[shortest_path]") {
    // A rectangle with collinear vertices on its bottom wall (door nodes).
    const PolygonShortestPaths hall({{0, 0}, {1, 0}, {2, 0}, {5, 0}, {6, 0}, {6, 2}, {0, 2}});
    REQUIRE(hall.valid());
    CHECK(hall.reflex_vertex_count() == 0);
    CHECK(hall.locate(pt(3, 0)) == PointLocation::on_boundary);
    CHECK(hall.locate(pt(1, 0)) == PointLocation::on_boundary);
    CHECK(hall.locate(pt(3, 1)) == PointLocation::inside);
    CHECK(hall.locate(pt(3, -0.5)) == PointLocation::outside);
    // Along the wall through the collinear vertices (1,0), (2,0), (5,0).
    CHECK(hall.visible(Site::midpoint({0, 0}, {1, 0}), Site::midpoint({5, 0}, {6, 0})));
    const auto path = hall.shortest_path(Site::midpoint({0, 0}, {1, 0}), Site::midpoint({5, 0}, {6, 0}));
    REQUIRE(path);
    CHECK(path->length == 5.0);
    CHECK(path->points.size() == 2);
    // A segment that leaves through the wall and comes back is not free.
    CHECK_FALSE(hall.visible(pt(3, 1), pt(3, -1)));
    // A segment from a boundary point straight out is not free.
    CHECK_FALSE(hall.visible(pt(3, 0), pt(3, -0.25)));
    // Along the left wall, exactly on the boundary, and through a corner: free.
    CHECK(hall.visible(pt(0, 0.5), pt(0, 2)));
    CHECK(hall.visible(pt(0, 2), pt(6, 2)));
}

TEST_CASE("The exact midpoint of a slanted wall lies on it", "[shortest_path]") {
    // A quadrilateral with a slanted door edge whose midpoint is not representable.
    const LocalPoint a{0.1, 0.3}, b{0.7, 0.2};
    const PolygonShortestPaths room({a, b, {0.9, 1.3}, {0.2, 1.1}});
    REQUIRE(room.valid());
    CHECK(room.locate(Site::midpoint(a, b)) == PointLocation::on_boundary);
    // Rounded to doubles, the same midpoint is just off the wall, outside the room.
    CHECK(room.locate(Site::point(Site::midpoint(a, b).approximate())) == PointLocation::outside);
    // Any point of the wall given by its parameter is exactly on it.
    CHECK(room.locate(Site::on_segment(a, b, 0.3)) == PointLocation::on_boundary);
    CHECK(room.visible(Site::on_segment(a, b, 0.3), Site::midpoint({0.9, 1.3}, {0.2, 1.1})));
    CHECK(room.locate(Site::midpoint({0.9, 1.3}, {0.2, 1.1})) == PointLocation::on_boundary);
    CHECK(room.visible(Site::midpoint(a, b), Site::midpoint({0.9, 1.3}, {0.2, 1.1})));
    // From the door midpoint along the wall to its own end points: on the boundary.
    CHECK(room.visible(Site::midpoint(a, b), Site::point(a)));
    CHECK(room.visible(Site::midpoint(a, b), Site::point(b)));
    const auto path = room.shortest_path(Site::midpoint(a, b), Site::point({0.5, 0.8}));
    REQUIRE(path);
    CHECK(path->points.size() == 2);
}

TEST_CASE("A pinched ring: two squares sharing one vertex", "[shortest_path]") {
    // The vertex (1,1) appears twice; the path between the squares goes through it.
    const PolygonShortestPaths pinch({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}});
    REQUIRE(pinch.valid());
    CHECK_FALSE(pinch.is_simple());
    CHECK(pinch.locate(pt(0.5, 0.5)) == PointLocation::inside);
    CHECK(pinch.locate(pt(1.5, 0.5)) == PointLocation::outside);
    CHECK(pinch.visible(pt(0.5, 0.5), pt(1.5, 1.5)));
    CHECK_FALSE(pinch.visible(pt(0.5, 0.75), pt(1.5, 1.5)));
    const auto path = pinch.shortest_path(pt(0.5, 0.75), pt(1.5, 1.5));
    REQUIRE(path);
    CHECK(path->length == Approx(std::hypot(0.5, 0.25) + std::hypot(0.5, 0.5)).epsilon(1e-12));
    REQUIRE(path->points.size() == 3);
    CHECK(path->points[1] == LocalPoint{1, 1});
}

TEST_CASE("Degenerate rings and outside points give no path", "[shortest_path]") {
    const PolygonShortestPaths line({{0, 0}, {1, 0}, {2, 0}});
    CHECK_FALSE(line.valid());
    CHECK(line.locate(pt(1, 0)) == PointLocation::outside);
    CHECK_FALSE(line.shortest_path(pt(0, 0), pt(2, 0)));
    const PolygonShortestPaths empty(std::vector<LocalPoint>{});
    CHECK_FALSE(empty.valid());
    const PolygonShortestPaths room(l_room);
    CHECK_FALSE(room.shortest_path(pt(3, 3), pt(0.5, 0.5)));  // (3,3) is in the cut-out
    const auto many = room.shortest_paths(pt(0.5, 0.5), {pt(3, 3), pt(0.5, 3.5)});
    REQUIRE(many.size() == 2);
    CHECK_FALSE(many[0]);
    REQUIRE(many[1]);
    CHECK(many[1]->length == 3.0);
}

TEST_CASE("bends_at: a path is taut only where it wraps around a reflex vertex", "[shortest_path]") {
    // l_room: reflex vertex (1,1); the notch x > 1, y > 1 is outside.
    const PolygonShortestPaths polygon(l_room);
    const auto P = [](double x, double y) { return Site::point({x, y}); };
    // Around the corner from the lower arm to the upper arm: the straight line would leave.
    CHECK(polygon.bends_at(P(3, 0.5), {1, 1}, P(0.5, 3)));
    CHECK(polygon.bends_at(P(0.5, 3), {1, 1}, P(3, 0.5)));
    // The same corner touched by a path whose shortcut stays inside: not taut.
    CHECK_FALSE(polygon.bends_at(P(1.5, 0.2), {1, 1}, P(0.2, 1.5)));
    // Straight through the vertex.
    CHECK_FALSE(polygon.bends_at(P(1.5, 0.5), {1, 1}, P(0.5, 1.5)));
    // Not a vertex; a convex vertex.
    CHECK_FALSE(polygon.bends_at(P(3, 0.5), {0.5, 0.5}, P(0.5, 3)));
    CHECK_FALSE(polygon.bends_at(P(1, 0.5), {0, 0}, P(0.5, 1)));
    // Along both walls at the corner (the wedges coincide): taut.
    CHECK(polygon.bends_at(P(4, 1), {1, 1}, P(1, 4)));
    // A point on an edge as an exact site (the midpoint of the arm's end wall).
    CHECK(polygon.bends_at(Site::midpoint({4, 0}, {4, 1}), {1, 1}, Site::midpoint({0, 4}, {1, 4})));
    // Agrees with the shortest paths: every interior vertex of a path bends.
    const auto path = polygon.shortest_path(P(3.5, 0.5), P(0.5, 3.5));
    REQUIRE(path);
    REQUIRE(path->points.size() == 3);
    CHECK(polygon.bends_at(P(3.5, 0.5), path->points[1], P(0.5, 3.5)));
}
