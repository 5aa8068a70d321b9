// Doorway cuts from a reflex corner to a wall (doorways.cpp's second source): where the
// free space narrows between a wall end and a flat wall opposite it, the medial axis has a
// clearance minimum at the midpoint of the perpendicular from the corner to the wall, and
// no second reflex corner marks the opening.
#pragma once

#include <cstddef>
#include <vector>

#include "osmag/generation/doorways.hpp"
#include "region_boundary.hpp"

namespace osmag::generation::detail {

/// The corner–wall cuts of one region: from each reflex corner that no cut in `kept` ends
/// at, to the lattice point of a wall edge nearest the foot of its perpendicular (within
/// half a cell of it), when that segment is at most options.max_width_cells, lies in the
/// free space, is a clearance minimum (the disc on it as diameter holds no boundary point,
/// and no edge at the corner runs along the wall for the cut's width) and closes off at least options.min_side_cells on each side it closes (one ring). Then,
/// shortest first, a cut stays when it crosses no kept cut and is not the twin of one
/// (the other face of the same wall). O(k · e) for k reflex corners and e edges within
/// reach of each.
std::vector<DoorwayCut> corner_wall_cuts(std::size_t region, const RegionBoundary& boundary,
                                         const std::vector<DoorwayCut>& kept, const DoorwayOptions& options);

}  // namespace osmag::generation::detail
