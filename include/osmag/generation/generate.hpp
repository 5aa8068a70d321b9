// From an occupancy grid to an osmAG map (`osmag generate`, docs/generate.md): the free
// space traced on pixel corners, walls simplified, doorway cuts where it narrows and in
// gaps of straight walls, openings around obstacles, faces merged and classified, then one
// floor written as an osmAG document: a `structure` area holding the rooms and corridors,
// a passage at every cut with both nodes shared by the two areas it joins.
//
// Complexity: O(cells) for the trace (about 7 bytes a cell), then the work grows with the
// walls' length, not with the pixels: simplification O(n log² n) a round, cuts
// O(n log n + n · k), openings O(h · k · n_near), faces O((m + 1) · (n + c) log n) for n
// wall corners, k reflex corners in reach of one another, h holes, c cuts, m merges.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "osmag/generation/segment.hpp"
#include "osmag/io/document.hpp"
#include "osmag/model/frame.hpp"

namespace osmag::generation {

/// Lengths in metres, areas in square metres (converted to cells with the grid's
/// resolution).
struct GenerateOptions {
    double door_width = 1.2;       ///< the widest narrowing that is a doorway
    double max_door_width = 2.0;   ///< the widest gap in a straight wall line that is a doorway
    double min_wall_run = 0.5;     ///< how long a wall must run beyond one end (at least) of such a gap
    double min_region_area = 1.0;  ///< free components smaller than this are noise (dropped)
    double min_obstacle = 0.05;    ///< enclosed obstacles smaller than this are noise (filled)
    /// Free spurs and cracks narrower than this are pruned (made obstacle); 0: none.
    double spur_width = 0.15;
    double min_area = 2.0;         ///< faces smaller than this are merged into a neighbour
    double wall_tolerance_px = 1.0;  ///< how far (in pixels) a simplified wall may leave the traced one
    double corridor_aspect = 3.0;    ///< see SegmentOptions::corridor_min_aspect
    std::string level = "1";
    double height = 3.0;           ///< the floor's height, on its structure area
    std::string name_prefix;       ///< names and osmAG:ids start with it; empty: "F" + level
    /// Where the map frame's (0, 0) lies; without it, the placeholder (0, 0) (not
    /// georeferenced: GenerateReport::georeferenced is false).
    std::optional<model::GeoPoint> origin;
    double yaw_deg = 0.0;          ///< the map frame's x axis, counter-clockwise from east
};

struct GenerateReport {
    FreeSpaceReport noise;
    SimplifyReport walls;
    std::size_t regions = 0;         ///< free components kept
    std::size_t obstacles = 0;       ///< holes kept (split around)
    std::size_t free_cells = 0;      ///< in the kept components
    SegmentReport segment;
    std::size_t rooms = 0, corridors = 0, doorways = 0, openings = 0;
    std::size_t nodes = 0;
    bool georeferenced = false;
};

struct GeneratedMap {
    io::Document document;
    Segmentation segmentation;  ///< in pixel corners of the grid
    GenerateReport report;
};

/// Segments `grid` and writes the floor. The same grid and options give the same document
/// (byte for byte once written). Throws GridError for a grid over the trace's size limit
/// and std::invalid_argument for options out of range (a non-positive width, a level that
/// is not a number, a non-finite yaw or origin).
GeneratedMap generate_osmag(const OccupancyGrid& grid, const GenerateOptions& options = {});

/// The segmentation as an osmAG floor (the last step of generate_osmag).
io::Document floor_document(const OccupancyGrid& grid, const Segmentation& segmentation,
                            const GenerateOptions& options);

/// Where the point c (pixel corners times `subpixel`, as in a Segmentation) lies in the
/// written map's local frame: the grid's pose, then the yaw. In metres.
model::LocalPoint local_subpixel_corner(const OccupancyGrid& grid, GridCorner c, double yaw_deg) noexcept;

}  // namespace osmag::generation
