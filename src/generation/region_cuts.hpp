// The cuts of one region while it is being split (segment.cpp): doorway cuts and the
// openings added around holes, with the rings they join, and the graph on the rings
// whose edges are the cuts between two different rings. Every face of the rings and cuts
// is a simple polygon exactly when that graph is connected and has no bridge, and no
// corner ends two cuts (each vertex then has at most three edges, and a face that visited
// a vertex twice would lie on both sides of one of them: a bridge).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "osmag/generation/segment.hpp"
#include "region_boundary.hpp"

namespace osmag::generation::detail {

struct RegionCut {
    GridCorner a;  ///< a corner of ring_a, or a lattice point inside its edge a_on
    GridCorner b;  ///< a corner of ring_b, or a lattice point inside the ring edge b_on
    std::size_t ring_a = 0;
    std::size_t ring_b = 0;
    std::optional<EdgeRef> b_on;
    CutKind kind = CutKind::doorway;
    std::optional<EdgeRef> a_on;
};

struct RingGraphState {
    bool connected = false;
    std::vector<std::size_t> bridges;    ///< indexes into the cuts
    std::vector<std::size_t> component;  ///< per ring: its 2-edge-connected component
};

/// Bridges and 2-edge-connected components of the graph on `rings` rings whose edges are
/// the cuts between two different rings (a cut within one ring is a loop: it neither
/// connects nor is a bridge). O(rings + cuts).
RingGraphState ring_graph_state(std::size_t rings, const std::vector<RegionCut>& cuts);

struct OpeningsAdded {
    std::size_t added = 0;
    std::size_t doorways_dropped = 0;
};

/// Adds openings to `cuts` until the ring graph is connected and bridgeless: each from an
/// unused corner of a leaf component to the nearest free point (a corner or an edge's
/// lattice point) of another ring, preferring one that points away from the leaf's bridge.
/// Each is added to `boundary` as a blocking segment. When no free segment leaves the
/// leaf (its free corners all lie in pockets its doorway cuts close off), a doorway cut
/// touching it is dropped (one within one ring first) and the search repeats; when none
/// is left, the opening may leave from the middle of one of the leaf's edges (every edge
/// has lattice points inside: the sub-pixel scale). Throws std::logic_error when even that
/// finds no free segment (the rings violate the preconditions of segment_free_space).
/// `start_radius`: the half-side of the first square searched; `min_pair_side`: the
/// shortest side of an obstacle that two openings may leave from (see openings.cpp).
OpeningsAdded add_openings(RegionBoundary& boundary, std::vector<RegionCut>& cuts, Int start_radius,
                           Int min_pair_side);

}  // namespace osmag::generation::detail
