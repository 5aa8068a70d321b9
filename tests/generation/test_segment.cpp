// segment_free_space: the free space split into simple faces along doorway cuts and
// openings around obstacles. Exact faces on drawn grids; on Nav2's maps the invariants
// (every face simple and counter-clockwise for CGAL, the faces tile each region exactly,
// both ends of every cut are vertices of both its faces).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "drawn_grid.hpp"
#include "corner_polygon.hpp"
#include "grid_data.hpp"
#include "osmag/generation/segment.hpp"

using namespace osmag::generation;
using osmag::test::grid_from;
using osmag::test::text;

namespace {

using Polygon = osmag::test::CornerPolygon;

Polygon polygon(const CornerRing& ring) { return osmag::test::corner_polygon(ring); }

// A face's ring in pixels: "(i,j)" for whole corners, "(i+k/256,j)" otherwise.
std::string pixels(const CornerRing& ring) {
    const auto coordinate = [](int v) {
        const int whole = v >= 0 ? v / subpixel : -((-v + subpixel - 1) / subpixel);
        const int rest = v - whole * subpixel;
        return std::to_string(whole) + (rest ? "+" + std::to_string(rest) + "/256" : "");
    };
    std::string out;
    for (const auto c : ring) out += "(" + coordinate(c.i) + "," + coordinate(c.j) + ")";
    return out;
}

bool has_vertex(const SegmentFace& face, GridCorner c) {
    return std::find(face.ring.begin(), face.ring.end(), c) != face.ring.end();
}

void check_segmentation(const SimplifiedFreeSpace& space, const Segmentation& seg) {
    std::vector<std::int64_t> region_twice(space.regions.size(), 0);
    for (const auto& face : seg.faces) {
        INFO(pixels(face.ring));
        const Polygon p = polygon(face.ring);
        REQUIRE(p.is_simple());
        CHECK(p.orientation() == CGAL::COUNTERCLOCKWISE);
        CHECK(face.twice_area == twice_signed_area(face.ring));
        CHECK(face.aspect >= 1.0);
        REQUIRE(face.region < space.regions.size());
        region_twice[face.region] += face.twice_area;
    }
    // The faces and the slivers dropped tile the regions exactly.
    std::int64_t all = 0, expected_all = 0;
    constexpr std::int64_t scale2 = std::int64_t{subpixel} * subpixel;
    for (std::size_t r = 0; r < space.regions.size(); ++r) {
        std::int64_t expected = twice_signed_area(space.regions[r].outer) * scale2;
        for (const auto& hole : space.regions[r].holes) expected += twice_signed_area(hole) * scale2;  // holes are clockwise
        CHECK(region_twice[r] <= expected);
        all += region_twice[r];
        expected_all += expected;
    }
    CHECK(double(all) + 2 * seg.report.small_face_cells_dropped * double(scale2) == Approx(double(expected_all)));
    for (const auto& cut : seg.cuts) {
        REQUIRE(cut.face_left < seg.faces.size());
        REQUIRE(cut.face_right < seg.faces.size());
        CHECK(cut.face_left != cut.face_right);
        for (const auto end : {cut.a, cut.b}) {
            CHECK(has_vertex(seg.faces[cut.face_left], end));
            CHECK(has_vertex(seg.faces[cut.face_right], end));
        }
    }
}

SimplifiedFreeSpace exact_rings(const OccupancyGrid& grid) {
    SimplifyOptions keep_all;
    keep_all.tolerance_cells = 0.0;
    return simplify_free_space(trace_free_space(grid), keep_all);
}

Segmentation segment(const SimplifiedFreeSpace& space, double width, double min_area = 0.0) {
    DoorwayOptions doors;
    doors.max_width_cells = width;
    SegmentOptions options;
    options.min_area_cells = min_area;
    return segment_free_space(space, doorway_cuts(space, doors), options);
}

}  // namespace

TEST_CASE("two rooms joined by a door are two faces and one doorway", "[generation][segment]") {
    const auto space = exact_rings(grid_from({"######################", "#.........#..........#", "#.........#..........#",
                                              "#....................#", "#....................#", "#.........#..........#",
                                              "######################"}));
    const auto seg = segment(space, 3.0);
    check_segmentation(space, seg);
    REQUIRE(seg.faces.size() == 2);
    CHECK(pixels(seg.faces[0].ring) == "(1,1)(10,1)(10,2)(10,4)(10,6)(1,6)");
    CHECK(pixels(seg.faces[1].ring) == "(11,1)(21,1)(21,6)(11,6)(11,4)(10,4)(10,2)(11,2)");
    REQUIRE(seg.cuts.size() == 1);
    CHECK(seg.cuts[0].kind == CutKind::doorway);
    CHECK(seg.report.openings_added == 0);
    CHECK(seg.faces[0].kind == FaceKind::room);
}

TEST_CASE("a pillar inside a room splits it into two faces joined by two openings", "[generation][segment]") {
    const auto space = exact_rings(grid_from({"############", "#..........#", "#..........#", "#....##....#",
                                              "#....##....#", "#..........#", "#..........#", "############"}));
    REQUIRE(space.regions.at(0).holes.size() == 1);
    const auto seg = segment(space, 2.0);
    check_segmentation(space, seg);
    CHECK(seg.report.openings_added == 2);
    REQUIRE(seg.faces.size() == 2);
    REQUIRE(seg.cuts.size() == 2);
    for (const auto& cut : seg.cuts) CHECK(cut.kind == CutKind::opening);
    // Both from the ends of one side of the pillar, each straight to the nearest wall, on
    // the side that closes off least: the 2 × 2 gap north of it (its north side's pair ends
    // inside the north wall's edge: new vertices of that ring). The rest of the room stays
    // one face around the pillar.
    CHECK(pixels(seg.faces[0].ring) == "(1,1)(11,1)(11,7)(7,7)(7,5)(7,3)(5,3)(5,5)(5,7)(1,7)");
    CHECK(pixels(seg.faces[1].ring) == "(5,5)(7,5)(7,7)(5,7)");
}

TEST_CASE("obstacles simplified to slivers, with notches closed by doorway cuts", "[generation][segment]") {
    // Found by fuzz_grid: simplified at 2 cells, the largest obstacle's free corners lie in
    // two notches that doorway cuts close off (openings once found none and threw).
    const auto grid = grid_from({
        "..##############################################",
        "############..................##################",
        "######################################..........",
        "......###..................#####################",
        "################################################",
        "#####################################....#######",
        "####################............................",
        "................................................",
        "................................................",
        "................................................",
        "............##############..###.................",
        ".....#................#.........................",
        ".........#####.#.#####.#####....................",
        ".........####################...................",
        "..........##########............................",
        ".##.......###..#...#............................",
        "....#...#.............................##########",
        "#...........#.###..##..#.....#########..........",
        "...................##.......###..#...#..........",
        "......................#...#.....................",
        "........###########...........#.###..##..#......",
        "..............................##.#..##.#...#....",
        ".#..............................################",
        "################################################"
});
    FreeSpaceOptions noise;
    noise.min_region_cells = noise.min_obstacle_cells = 4;
    SimplifyOptions simplify;
    simplify.tolerance_cells = 2.0;
    const auto space = simplify_free_space(trace_free_space(grid, noise), simplify);
    REQUIRE(space.regions.at(0).holes.size() == 3);
    DoorwayOptions doors;
    doors.max_width_cells = 5.0;
    doors.min_side_cells = 4.0;
    doors.max_wall_gap_cells = 7.0;
    doors.min_wall_run_cells = 4.0;
    const auto cuts = doorway_cuts(space, doors);
    CHECK(cuts.size() == 5);
    SegmentOptions options;
    options.min_area_cells = 12.0;
    const auto seg = segment_free_space(space, cuts, options);
    check_segmentation(space, seg);
    CHECK(seg.report.doorways_dropped == 0);
    CHECK(seg.report.openings_added == 3);
}

TEST_CASE("an obstacle whose corners are all taken gets an opening from the middle of an edge", "[generation][segment]") {
    // Found by fuzz_grid: simplified at 1.5 cells, tiny triangular obstacles whose corners
    // all end doorway cuts; the last resort leaves from a lattice point inside an edge.
    const auto grid = grid_from({
        "...............................................#",
        "#######.........................................",
        ".....................#.###..##...#........####.#",
        "##...................................#..########",
        "#......#...............................###.#....",
        ".....................................#....#.#...",
        "...........................................#....",
        "##.....#.................#...........##########.",
        ".########............................###########",
        "#########............................#####..#..#",
        ".##.#..#.............................##.....#..#",
        "##....................##.......###..#...#.......",
        ".........................#...#..................",
        "......................#.###..##..#..............",
        ".......########.......##.#..##.#...#.....#......",
        "........................#..........#............",
        "....................#.###..##...#........####.##",
        "#...................................#..#########",
        "......###.............................########..",
        "................................................",
        "...........#.###..##...#........####.###........",
        "...........................#..#########......#..",
        ".............................###.#..............",
        "...........................#....#.#.............",
        ".#...............................#....##.....#..",
        "...............#...........##.#######..########.",
        "...........................####################.",
        "...........................#####..#..#.##.#..#..",
        "...........................##.....#..###........",
        "............##.......###..#....#................",
        "...............#...##...........................",
        ".............#.###..##..#.......................",
        ".............##.#..##.#...#.....#...........####",
        "####...........#................................",
        "..............#.#..##.#.........................",
        "..................#....####.###.................",
        "..................#..#.###...#......#...........",
        "....................###.#.......................",
        "..................#....#..#....####.###.........",
        "..........................#..#.###...#......#...",
        "............................###.#....####.......",
        "..............................#....#.#..........",
        "....................................#....##.....",
        "#...............................#..#.###...#.###",
        "##......#################..................#####",
        "#######....#####################################",
        "#########################.......................",
        "..........#....#.##.#..#..........#............."});
    FreeSpaceOptions noise;
    noise.min_region_cells = noise.min_obstacle_cells = 3;
    SimplifyOptions simplify;
    simplify.tolerance_cells = 1.5;
    const auto space = simplify_free_space(trace_free_space(grid, noise), simplify);
    DoorwayOptions doors;
    doors.max_width_cells = 4.0;
    doors.min_side_cells = 3.0;
    doors.max_wall_gap_cells = 6.0;
    doors.min_wall_run_cells = 3.0;
    SegmentOptions options;
    options.min_area_cells = 9.0;
    const auto seg = segment_free_space(space, doorway_cuts(space, doors), options);
    check_segmentation(space, seg);
}

TEST_CASE("Nav2's maps: simple faces that tile the free space", "[generation][segment][real]") {
    struct Expected {
        const char* file;
        std::size_t faces, cuts, openings, merged, small_dropped, small_kept;
    };
    for (const Expected e : {Expected{"depot.yaml", 17, 17, 26, 6, 14, 12}, Expected{"warehouse.yaml", 8, 14, 29, 10, 17, 0},
                             Expected{"tb3_sandbox.yaml", 4, 12, 0, 2, 0, 0}}) {
        const char* file = e.file;
        GRID_OR_SKIP(yaml, file);
        INFO(file);
        const auto grid = read_grid_yaml(yaml);
        const auto space = simplify_free_space(trace_free_space(grid, osmag::test::nav2_noise_removal(grid)));
        const double cell_m2 = grid.resolution() * grid.resolution();
        DoorwayOptions doors;
        doors.max_width_cells = 1.2 / grid.resolution();
        doors.min_side_cells = 1.0 / cell_m2;
        SegmentOptions options;
        options.min_area_cells = 2.0 / cell_m2;
        options.drop_area_cells = 1.0 / cell_m2;
        options.min_pair_side_cells = 0.5 / grid.resolution();
        const auto seg = segment_free_space(space, doorway_cuts(space, doors), options);
        check_segmentation(space, seg);
        CHECK(seg.faces.size() == e.faces);
        CHECK(seg.cuts.size() == e.cuts);
        CHECK(seg.report.openings_added == e.openings);
        CHECK(seg.report.faces_merged == e.merged);
        CHECK(seg.report.small_faces_dropped == e.small_dropped);
        CHECK(seg.report.small_faces_kept == e.small_kept);
    }
}
