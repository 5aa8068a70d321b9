// The faces of one region's rings and cuts (segment.cpp): each cycle of the plane graph
// with free space on its left, traced by exact angular order at every vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "region_cuts.hpp"

namespace osmag::generation::detail {

struct TracedFace {
    CornerRing ring;               ///< counter-clockwise, from its lowest, then leftmost corner
    std::int64_t twice_area = 0;   ///< > 0
    double perimeter = 0.0;        ///< in cells
    std::vector<std::size_t> cuts; ///< the cuts on its boundary (each once)
};

struct TracedFaces {
    std::vector<TracedFace> faces;       ///< ordered by first corner (lowest, then leftmost)
    std::vector<std::size_t> cut_left;   ///< per cut: the face on a → b's left
    std::vector<std::size_t> cut_right;
};

/// Traces the faces of `rings` (outer first; free space on each ring's left) split by
/// `cuts`, whose b ends inside a ring edge become vertices of that ring. Preconditions:
/// the ring graph of the cuts is connected and bridgeless and no corner ends two cuts.
/// Throws std::logic_error when a face is not a simple counter-clockwise cycle (a broken
/// precondition). O((n + c) log n) for n corners and c cuts.
TracedFaces trace_faces(const std::vector<const CornerRing*>& rings, const std::vector<RegionCut>& cuts);

}  // namespace osmag::generation::detail
