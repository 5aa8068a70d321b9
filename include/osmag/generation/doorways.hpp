// Where free space narrows: candidate doorway cuts between the reflex corners of the
// simplified free space. The third step of segmenting a robot map (docs/generate.md);
// splitting the free space along them comes next.
//
// A cut joins two reflex corners p, q of one region (corners where the free space turns
// around an obstacle: a door jamb, a wall end, a pillar's corner) when the open segment
// pq lies inside the free space, touching its boundary only at p and q, and is at most
// max_width_cells long. Of those, a cut is kept when each end is the other's nearest
// (mutual nearest, ties broken by ring and corner order); of two kept cuts whose ends are
// joined by one boundary edge each (the two faces of a wall's opening), the shorter (then
// the first) stays; a kept cut that crosses a shorter one goes. A cut between two corners
// of one ring closes off the free space between it and the ring's chain on either side: it
// is kept only when each such side has at least min_side_cells (a notch in a wall is not a
// doorway); a cut between two rings (an obstacle and a wall, two obstacles) closes nothing
// off and always stays. Then corner–wall cuts (src/generation/wall_cuts.hpp): from a
// reflex corner no cut uses to the foot of its perpendicular on the wall opposite, where
// the medial axis has a clearance minimum that no second reflex corner marks (a door
// beside a room's corner). Every test is exact on the integer corners.
#pragma once

#include <cstddef>
#include <vector>

#include "osmag/generation/simplify.hpp"

namespace osmag::generation {

struct DoorwayOptions {
    /// The widest opening that is a cut, in cells (the caller converts from metres).
    double max_width_cells = 24.0;
    /// The least free area a cut may close off on a side, in cells (holes in that side not
    /// subtracted). 0 keeps every cut.
    double min_side_cells = 0.0;
    /// The widest gap in a wall line that is a cut, in cells; at most max_width_cells
    /// turns it off.
    double max_wall_gap_cells = 0.0;
    /// How long a wall must run beyond one end (at least) of such a gap, in cells.
    double min_wall_run_cells = 10.0;
    /// How far (in cells) the corners of such a run may lie from the gap's line (a
    /// rounded wall end, a wall a pixel off).
    double wall_line_tolerance_cells = 2.0;
};

struct DoorwayCut {
    std::size_t region = 0;  ///< index into SimplifiedFreeSpace::regions
    GridCorner a;            ///< a reflex corner; of two corners, the one first in ring order
    GridCorner b;            ///< a reflex corner, or (b_inside_edge) a point inside a wall edge
    double width_cells = 0.0;
    /// A corner–wall cut: b lies inside edge b_edge of ring b_ring of the region (0 the
    /// outer ring, 1 … its holes), not at a corner.
    bool b_inside_edge = false;
    std::size_t b_ring = 0;
    std::size_t b_edge = 0;
};

/// The cuts of every region, by region; in a region the corner–corner cuts by first end,
/// then the corner–wall cuts by length. O(n log n + n · k + r · e) for n corners, k
/// reflex corners within max_width_cells of one another, r reflex corners and e edges
/// within reach of one.
std::vector<DoorwayCut> doorway_cuts(const SimplifiedFreeSpace& space, const DoorwayOptions& options = {});

}  // namespace osmag::generation
