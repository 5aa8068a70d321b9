// The free space of an occupancy grid as polygons with holes on pixel corners: the first
// step of segmenting a robot map (docs/generate.md). Coordinates are integers, so every
// later predicate on them is exact.
//
// Free cells form regions by 4-connectivity; occupied and unknown cells are obstacles
// (8-connected, and so are cells outside the grid). Before tracing, the mask is cleaned:
// enclosed obstacles smaller than min_obstacle_cells become free, free spurs narrower than
// min_spur_cells become obstacle (an opening by a square), every pinch (a 2 × 2 block whose
// two free cells touch only at a corner) loses one free cell, and regions smaller than
// min_region_cells become obstacles. Without pinches each pixel corner has
// at most one boundary edge leaving it, so every ring is simple and no two rings touch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "osmag/generation/occupancy_grid.hpp"
#include "osmag/model/frame.hpp"

namespace osmag::generation {

/// Pixel corner (i, j): the lower-left corner of cell (i, j); 0 <= i <= width, 0 <= j <= height.
struct GridCorner {
    int i = 0;
    int j = 0;
    friend bool operator==(GridCorner a, GridCorner b) noexcept { return a.i == b.i && a.j == b.j; }
    friend bool operator!=(GridCorner a, GridCorner b) noexcept { return !(a == b); }
};

/// A closed ring without the closing repeat, only its turning corners (no two consecutive
/// edges collinear). Starts at its lowest, then leftmost corner.
using CornerRing = std::vector<GridCorner>;

/// The area the ring encloses, in cells, counter-clockwise positive (exact: a rectilinear
/// ring on integer corners encloses a whole number of cells).
std::int64_t signed_area_cells(const CornerRing& ring) noexcept;

/// Twice the signed area (shoelace), exact for any ring on integer points: a simplified
/// or segmented ring may enclose half cells.
std::int64_t twice_signed_area(const CornerRing& ring) noexcept;

struct FreeRegion {
    CornerRing outer;                ///< counter-clockwise, free space on its left
    std::vector<CornerRing> holes;   ///< clockwise (free space on their left), by start corner
    std::size_t cells = 0;           ///< free cells in the region (area of outer minus holes)
};

struct FreeSpaceOptions {
    std::size_t min_region_cells = 0;    ///< free regions with fewer cells are dropped (specks)
    std::size_t min_obstacle_cells = 0;  ///< enclosed obstacles with fewer cells become free
    /// Free cells that no min_spur_cells × min_spur_cells block of free cells holds become
    /// obstacle (thin spurs, cracks); 0 or 1: none.
    int min_spur_cells = 0;
    /// Larger grids are refused (GridError): tracing takes about 7 bytes a cell.
    std::uint64_t max_cells = std::uint64_t{1} << 27;
};

struct FreeSpaceReport {
    std::size_t obstacles_filled = 0;  ///< enclosed obstacles made free (noise)
    std::size_t obstacle_cells_filled = 0;
    std::size_t spur_cells_pruned = 0;   ///< free cells of spurs made obstacle
    std::size_t pinch_cells_cleared = 0;  ///< free cells made obstacle to undo a pinch
    std::size_t regions_dropped = 0;      ///< free specks made obstacle
    std::size_t region_cells_dropped = 0;
};

struct FreeSpace {
    int width = 0;
    int height = 0;
    /// The cleaned mask, row-major with row 0 at the bottom as OccupancyGrid: 1 free, 0 not.
    std::vector<std::uint8_t> free;
    /// Ordered by their lowest, then leftmost cell.
    std::vector<FreeRegion> regions;
    FreeSpaceReport report;
};

/// Cleans the mask and traces every region's boundary. O(cells) time and memory (one byte
/// per cell and per corner, four bytes per cell for labels). Throws GridError (file
/// "grid") when the grid has more than options.max_cells cells.
FreeSpace trace_free_space(const OccupancyGrid& grid, const FreeSpaceOptions& options = {});

/// Where corner (i, j) lies in the map frame: origin + R(yaw) · (i, j) · resolution.
model::LocalPoint corner_point(const OccupancyGrid& grid, GridCorner corner) noexcept;

}  // namespace osmag::generation
