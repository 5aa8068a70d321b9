// Where two area boundaries run along each other: the collinear overlaps of their edges.
// A passage (door) must lie on such a shared stretch of wall. Exact: the endpoints of an
// overlap are always input vertices, so nothing is constructed. Plain structs, no CGAL.
#pragma once

#include <cstddef>
#include <vector>

#include "osmag/geometry/polygon.hpp"

namespace osmag::geometry {

/// One maximal-per-edge-pair stretch [from, to] of positive length lying on edge
/// `edge_first` of the first ring and on edge `edge_second` of the second ring.
/// `from`→`to` runs in the direction of the first ring's edge.
struct SharedSegment {
    LocalPoint from;
    LocalPoint to;
    std::size_t edge_first = 0;   ///< edge i joins vertex i and (i+1) % n
    std::size_t edge_second = 0;
    /// True when the two edges run the same way. For two rings of the same orientation
    /// this means their interiors are on the same side (overlapping areas); adjacent
    /// areas sharing a wall have opposite directions.
    bool same_direction = false;
    double length() const noexcept;
};

/// All collinear overlaps of positive length between edges of `first` and `second`,
/// ordered by edge_first then position along it. Points touching at a single point are
/// not listed. O(n m) worst case, bounding-box filtered.
std::vector<SharedSegment> shared_boundary(const Ring& first, const Ring& second);

/// Total length of the shared boundary in metres.
double shared_length(const std::vector<SharedSegment>& shared) noexcept;

/// True when segment [p, q] (p != q) is covered by the union of `shared` (each point of
/// [p, q] lies on some shared segment). Exact. O(s log s).
bool covered_by(const std::vector<SharedSegment>& shared, LocalPoint p, LocalPoint q);

/// True when the polyline `line` (>= 2 points) runs along the shared boundary: every
/// segment of it is covered_by(shared). Exact.
bool runs_along(const std::vector<SharedSegment>& shared, const std::vector<LocalPoint>& line);

}  // namespace osmag::geometry
