// The rings of one free-space region with their segments in buckets of a uniform grid, so
// that a candidate cut is tested exactly against the segments near it only. Shared by the
// doorway cuts and the openings around obstacles; cuts already chosen can be added as
// segments that block later ones.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "corner_geometry.hpp"
#include "osmag/generation/free_space.hpp"

namespace osmag::generation::detail {

/// A boundary segment: ring edge (ring, k) → (ring, k + 1).
struct EdgeRef {
    std::size_t ring = 0;
    std::size_t k = 0;
    friend bool operator==(EdgeRef a, EdgeRef b) noexcept { return a.ring == b.ring && a.k == b.k; }
};

class RegionBoundary {
public:
    /// `rings`: the outer ring (counter-clockwise) first, then the holes (clockwise), free
    /// space on each ring's left. `bucket`: the bucket size in cells (about the longest
    /// segment tested). The rings must outlive the index.
    RegionBoundary(std::vector<const CornerRing*> rings, int bucket);

    const std::vector<const CornerRing*>& rings() const noexcept { return rings_; }
    /// The width plus the height of the rings' bounding box: no two points of the region
    /// are farther apart.
    Int extent() const noexcept { return extent_; }
    GridCorner at(std::size_t ring, std::size_t k) const { return (*rings_[ring])[k % rings_[ring]->size()]; }

    /// Free space turns around an obstacle at this corner: the ring turns right there.
    bool reflex(std::size_t ring, std::size_t k) const;

    /// The segment from corner (ring, k) towards q starts into the free space: q lies in
    /// the free sector between the corner's two edges. A necessary condition of
    /// free_segment, and much cheaper. O(1).
    bool opens_into_free(std::size_t ring, std::size_t k, GridCorner q) const;

    /// The open segment pq lies in the free space and meets neither the boundary nor an
    /// added segment other than at p and q. With `q_on`, q lies inside that ring edge (not
    /// at a corner): that edge is not tested, and pq must not run along it.
    /// The same for `p_on` and p.
    bool free_segment(GridCorner p, GridCorner q, std::optional<EdgeRef> q_on = std::nullopt,
                      std::optional<EdgeRef> p_on = std::nullopt) const;

    /// A segment (a chosen cut) that later free_segment tests must not meet other than at
    /// shared ends.
    void add_blocking_segment(GridCorner a, GridCorner b);
    /// Undoes add_blocking_segment(a, b) (the same ends, in the same order).
    void remove_blocking_segment(GridCorner a, GridCorner b);

    /// The ring edges in the buckets that meet the square of half-side `radius` around p
    /// (every edge that comes within `radius` of p, and some farther), each once, in ring
    /// and edge order. O(buckets in the square + edges found · log).
    std::vector<EdgeRef> edges_near(GridCorner p, Int radius) const;

private:
    int floor_div(int v) const { return v >= 0 ? v / bucket_ : -((-v + bucket_ - 1) / bucket_); }
    void add_to_buckets(GridCorner a, GridCorner b, std::size_t ring, std::size_t k);
    bool inside_doubled(GridCorner doubled) const;

    static constexpr std::size_t added = static_cast<std::size_t>(-1);  // ring of an added segment
    int bucket_;
    Int extent_ = 0;
    std::vector<const CornerRing*> rings_;
    struct Added {
        GridCorner a, b;
        bool active = true;
    };
    std::vector<Added> added_;
    std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, std::size_t>>> buckets_;
};

/// Squared distance of two corners, exact.
inline Int distance2(GridCorner a, GridCorner b) noexcept {
    return (Int{a.i} - b.i) * (Int{a.i} - b.i) + (Int{a.j} - b.j) * (Int{a.j} - b.j);
}

}  // namespace osmag::generation::detail
