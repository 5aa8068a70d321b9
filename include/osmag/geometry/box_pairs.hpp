// Candidate pairs for pairwise checks: which bounding boxes intersect, found with
// CGAL::box_intersection_d (a streamed segment-tree sweep) in O(n log^2 n + k).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "osmag/geometry/polygon.hpp"

namespace osmag::geometry {

/// Pairs (i, j), i < j, of boxes that intersect (closed boxes: touching counts).
/// Empty boxes never pair. Sorted ascending.
std::vector<std::pair<std::size_t, std::size_t>> intersecting_pairs(const std::vector<Box>& boxes);

}  // namespace osmag::geometry
