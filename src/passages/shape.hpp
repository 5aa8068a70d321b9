// Internal: an area's boundary as the passages module uses it, with the node behind each
// vertex and its position in the way, so that edits land in the right place.
#pragma once

#include <cstddef>
#include <vector>

#include "osmag/geometry/polygon.hpp"
#include "osmag/passages/shared_boundaries.hpp"

namespace osmag::passages::detail {

struct AreaShape {
    geometry::Ring ring;                 ///< consecutive repeats and nodes without coordinates left out
    std::vector<io::ElementId> nodes;    ///< node of each ring vertex
    std::vector<std::size_t> positions;  ///< index of that node in the way's nd list
    geometry::Box box;
    bool usable = false;  ///< >= 3 distinct vertices, not all collinear
};

/// O(n) in the area's nodes.
AreaShape make_shape(const model::AreaGraph& graph, AreaIndex index);

/// Maximal straight shared stretches of two boundaries. O(na · nb).
std::vector<SharedSegment> shared_segments(const AreaShape& a, const AreaShape& b);

}  // namespace osmag::passages::detail
