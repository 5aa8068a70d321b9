// doorway_cuts: where the free space narrows between two reflex corners. Exact cuts on
// drawn grids; on Nav2's maps the invariants, checked with CGAL (each cut at most the
// width, between reflex corners of its region, inside the free space touching the
// boundary only at its ends, no two cuts meeting).
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <cmath>
#include <string>
#include <vector>

#include "drawn_grid.hpp"
#include "grid_data.hpp"
#include "osmag/generation/doorways.hpp"

using namespace osmag::generation;
using osmag::test::grid_from;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

SimplifiedFreeSpace exact_rings(const OccupancyGrid& grid) {
    SimplifyOptions keep_all;
    keep_all.tolerance_cells = 0.0;
    return simplify_free_space(trace_free_space(grid), keep_all);
}

std::string text(const DoorwayCut& cut) {
    return "(" + std::to_string(cut.a.i) + "," + std::to_string(cut.a.j) + ")-(" + std::to_string(cut.b.i) + "," +
           std::to_string(cut.b.j) + ")";
}

Point point(GridCorner c) { return {double(c.i), double(c.j)}; }

bool reflex_corner_of(const SimplifiedRegion& region, GridCorner c) {
    std::vector<const CornerRing*> rings{&region.outer};
    for (const auto& hole : region.holes) rings.push_back(&hole);
    for (const auto* ring : rings)
        for (std::size_t k = 0; k < ring->size(); ++k)
            if ((*ring)[k] == c) {
                const auto& p = (*ring)[(k + ring->size() - 1) % ring->size()];
                const auto& n = (*ring)[(k + 1) % ring->size()];
                return CGAL::orientation(point(p), point(c), point(n)) == CGAL::RIGHT_TURN;
            }
    return false;
}

void check_cuts(const SimplifiedFreeSpace& space, const std::vector<DoorwayCut>& cuts, double max_width) {
    for (std::size_t x = 0; x < cuts.size(); ++x) {
        const auto& cut = cuts[x];
        INFO(text(cut));
        REQUIRE(cut.region < space.regions.size());
        const auto& region = space.regions[cut.region];
        CHECK(cut.width_cells <= max_width);
        CHECK(cut.width_cells == Approx(std::hypot(cut.a.i - cut.b.i, cut.a.j - cut.b.j)));
        CHECK(reflex_corner_of(region, cut.a));
        std::vector<const CornerRing*> all{&region.outer};
        for (const auto& hole : region.holes) all.push_back(&hole);
        if (cut.b_inside_edge) {
            // A corner–wall cut: b strictly inside that edge, the cut square to it within
            // half a cell of the foot.
            REQUIRE(cut.b_ring < all.size());
            const auto& ring = *all[cut.b_ring];
            REQUIRE(cut.b_edge < ring.size());
            const Segment wall(point(ring[cut.b_edge]), point(ring[(cut.b_edge + 1) % ring.size()]));
            CHECK(wall.has_on(point(cut.b)));
            CHECK(point(cut.b) != wall.source());
            CHECK(point(cut.b) != wall.target());
            const auto foot = wall.supporting_line().projection(point(cut.a));
            CHECK(CGAL::to_double(CGAL::squared_distance(foot, point(cut.b))) <= 0.25);
        } else {
            CHECK(reflex_corner_of(region, cut.b));
        }
        const Segment s(point(cut.a), point(cut.b));
        std::vector<const CornerRing*> rings{&region.outer};
        for (const auto& hole : region.holes) rings.push_back(&hole);
        for (const auto* ring : rings) {
            for (std::size_t k = 0; k < ring->size(); ++k) {
                const Segment e(point((*ring)[k]), point((*ring)[(k + 1) % ring->size()]));
                const auto meet = CGAL::intersection(s, e);
                if (!meet) continue;
                const Point* at = boost::get<Point>(&*meet);
                REQUIRE(at != nullptr);  // never along a wall
                CHECK((*at == s.source() || *at == s.target()));  // b of a corner–wall cut too
            }
        }
        const Point middle = CGAL::midpoint(s.source(), s.target());
        CGAL::Polygon_2<Kernel> outer;
        for (const auto& c : region.outer) outer.push_back(point(c));
        CHECK(outer.bounded_side(middle) == CGAL::ON_BOUNDED_SIDE);
        for (const auto& hole : region.holes) {
            CGAL::Polygon_2<Kernel> h;
            for (const auto& c : hole) h.push_back(point(c));
            CHECK(h.bounded_side(middle) == CGAL::ON_UNBOUNDED_SIDE);
        }
        for (std::size_t y = x + 1; y < cuts.size(); ++y)
            CHECK_FALSE(CGAL::do_intersect(s, Segment(point(cuts[y].a), point(cuts[y].b))));
    }
}

// Two rooms, one wall between them (column 10) with a 2-cell opening.
const std::vector<std::string> two_rooms{
    "#####################", "#.........#.........#", "#.........#.........#", "#...................#",
    "#...................#", "#.........#.........#", "#####################"};

}  // namespace

TEST_CASE("an opening in a wall is one cut across it", "[generation][doorways]") {
    const auto space = exact_rings(grid_from(two_rooms));
    DoorwayOptions options;
    options.max_width_cells = 3.0;
    const auto cuts = doorway_cuts(space, options);
    // The wall's two faces give two equal cuts, (10,2)-(10,4) and (11,2)-(11,4): the first stays.
    REQUIRE(cuts.size() == 1);
    CHECK(text(cuts[0]) == "(10,2)-(10,4)");
    CHECK(cuts[0].width_cells == 2.0);
    CHECK(cuts[0].region == 0);
    check_cuts(space, cuts, 3.0);

    options.min_side_cells = 45.0;  // the west room's 9 × 5 cells (the east side has the opening's 2 more)
    CHECK(doorway_cuts(space, options).size() == 1);
    options.min_side_cells = 46.0;
    CHECK(doorway_cuts(space, options).empty());

    options.min_side_cells = 0.0;
    options.max_width_cells = 1.9;  // narrower than the opening: no cut
    CHECK(doorway_cuts(space, options).empty());
}

namespace {

/// A 5-cell gap's cuts: none at a narrowing width of 4 cells, then those at a wall-gap
/// width of 6 (left in `options`).
std::vector<DoorwayCut> wall_gap_cuts(const SimplifiedFreeSpace& space, DoorwayOptions& options) {
    options.max_width_cells = 4.0;
    CHECK(doorway_cuts(space, options).empty());
    options.max_wall_gap_cells = 6.0;
    return doorway_cuts(space, options);
}

}  // namespace

TEST_CASE("a gap in a straight wall is a cut up to the wall-gap width", "[generation][doorways]") {
    // A corridor 5 cells wide leaves the room's north wall: no narrowing, but a gap between
    // the wall's two runs (12 and 11 cells long).
    const auto space = exact_rings(grid_from({"#############.....############", "#############.....############",
                                              "#############.....############", "#............................#",
                                              "#............................#", "#............................#",
                                              "##############################"}));
    DoorwayOptions options;
    const auto cuts = wall_gap_cuts(space, options);
    REQUIRE(cuts.size() == 1);
    CHECK(text(cuts[0]) == "(18,4)-(13,4)");  // ring order: the east end comes first
    CHECK(cuts[0].width_cells == 5.0);
    check_cuts(space, cuts, 6.0);
    options.min_wall_run_cells = 11.0;  // both runs long enough
    CHECK(doorway_cuts(space, options).size() == 1);
    options.min_wall_run_cells = 11.5;  // the east run is 11 cells: the west run alone still counts
    CHECK(doorway_cuts(space, options).size() == 1);
    options.min_wall_run_cells = 12.5;  // neither run is long enough
    CHECK(doorway_cuts(space, options).empty());
    options.min_wall_run_cells = 10.0;
    options.max_wall_gap_cells = 4.9;
    CHECK(doorway_cuts(space, options).empty());
}

TEST_CASE("a wall ending at a pillar across a gap is a cut up to the wall-gap width", "[generation][doorways]") {
    // A room (south) and a corridor (north) split by a wall that runs 12 cells from the
    // west wall and stops 5 cells short of a 3 × 4 pillar set into the wall's line: the
    // pillar's faces do not continue the line, so only the west end ends a wall run (a
    // door between a wall's end and a pillar, as in SIST_1's west wing).
    const auto space = exact_rings(grid_from({"##############################", "#............................#",
                                              "#................###.........#", "#................###.........#",
                                              "############.....#############", "#................###.........#",
                                              "#............................#", "##############################"}));
    DoorwayOptions options;
    const auto cuts = wall_gap_cuts(space, options);
    REQUIRE(cuts.size() == 1);
    // From the wall's end to the pillar's nearest corner (its face has none opposite):
    // √26 cells, a tenth of a cell longer than the perpendicular across the gap.
    CHECK(text(cuts[0]) == "(17,2)-(12,3)");
    CHECK(cuts[0].width_cells == Approx(std::sqrt(26.0)));
    check_cuts(space, cuts, 6.0);
    options.min_wall_run_cells = 12.5;  // the west run is 12 cells
    CHECK(doorway_cuts(space, options).empty());
}

TEST_CASE("a notch in a wall is a cut only when what it closes off is large enough", "[generation][doorways]") {
    // A room with a 2-wide, 3-deep niche in its north wall.
    const auto space = exact_rings(grid_from({"##########", "####..####", "####..####", "####..####",
                                              "#........#", "#........#", "##########"}));
    DoorwayOptions options;
    options.max_width_cells = 2.0;
    const auto cuts = doorway_cuts(space, options);
    REQUIRE(cuts.size() == 1);
    CHECK(text(cuts[0]) == "(6,3)-(4,3)");
    options.min_side_cells = 6.0;  // the niche is 2 × 3
    CHECK(doorway_cuts(space, options).size() == 1);
    options.min_side_cells = 7.0;
    CHECK(doorway_cuts(space, options).empty());
}

TEST_CASE("a room without reflex corners has no cut, a pillar near a wall has one", "[generation][doorways]") {
    const auto plain = exact_rings(grid_from({"#######", "#.....#", "#.....#", "#######"}));
    CHECK(doorway_cuts(plain).empty());
    // A 2 × 2 pillar in a room: its corners are reflex, but two of them are joined only
    // along its edges or through it, and the room's corners are convex.
    const auto pillar = exact_rings(grid_from({"##########", "#........#", "#........#", "#...##...#",
                                               "#...##...#", "#........#", "#........#", "##########"}));
    REQUIRE(pillar.regions.at(0).holes.size() == 1);
    CHECK(doorway_cuts(pillar).empty());
    // Two pillars side by side, 2 cells apart: one cut between them.
    const auto pair = exact_rings(grid_from({"############", "#..........#", "#..##..##..#", "#..##..##..#",
                                             "#..........#", "############"}));
    DoorwayOptions options;
    options.max_width_cells = 2.5;
    const auto cuts = doorway_cuts(pair, options);
    REQUIRE(cuts.size() == 1);
    CHECK(cuts[0].width_cells == 2.0);
    check_cuts(pair, cuts, 2.5);
}

TEST_CASE("a door beside a wall: a cut from the wall's end square to the wall opposite", "[generation][doorways]") {
    // The wall between the rooms (columns 6-7) ends 3 cells above the south wall: no second
    // reflex corner marks the opening, but the medial axis narrows to 3 cells there.
    const auto space = exact_rings(grid_from({"##############", "#.....##.....#", "#.....##.....#", "#.....##.....#",
                                              "#............#", "#............#", "#............#", "##############"}));
    DoorwayOptions options;
    options.max_width_cells = 3.5;
    const auto cuts = doorway_cuts(space, options);
    REQUIRE(cuts.size() == 1);  // the wall's other face gives the twin, dropped
    CHECK(cuts[0].b_inside_edge);
    CHECK(cuts[0].width_cells == 3.0);
    CHECK(text(cuts[0]) == "(8,4)-(8,1)");
    check_cuts(space, cuts, 3.5);
    options.max_width_cells = 2.9;  // narrower than the opening
    CHECK(doorway_cuts(space, options).empty());
    // A long narrow room is no doorway: its walls run parallel to each other for more than
    // its width, so the clearance does not grow beyond the corner.
    const auto strip = exact_rings(grid_from({"############", "#......#####", "#..........#", "#..........#",
                                              "############"}));
    options.max_width_cells = 3.0;
    CHECK(doorway_cuts(strip).size() == doorway_cuts(strip, options).size());
    CHECK(doorway_cuts(strip, options).empty());
}

TEST_CASE("Nav2's maps: cuts up to 1.2 m between reflex corners, closing off at least 1 m²", "[generation][doorways][real]") {
    struct Expected {
        const char* file;
        std::size_t cuts;
    };
    for (const Expected expected : {Expected{"depot.yaml", 25}, Expected{"warehouse.yaml", 29},
                                    Expected{"tb3_sandbox.yaml", 14}}) {
        GRID_OR_SKIP(yaml, expected.file);
        INFO(expected.file);
        const auto grid = read_grid_yaml(yaml);
        const FreeSpaceOptions noise = osmag::test::nav2_noise_removal(grid);
        const auto space = simplify_free_space(trace_free_space(grid, noise));
        DoorwayOptions options;
        options.max_width_cells = 1.2 / grid.resolution();
        options.min_side_cells = 1.0 / (grid.resolution() * grid.resolution());
        const auto cuts = doorway_cuts(space, options);
        check_cuts(space, cuts, options.max_width_cells);
        CHECK(cuts.size() == expected.cuts);
    }
}
