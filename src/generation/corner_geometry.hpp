// Exact predicates on pixel corners (integer coordinates, 64-bit products), shared by the
// segmentation steps.
#pragma once

#include <algorithm>
#include <cstdint>

#include "osmag/generation/free_space.hpp"

namespace osmag::generation::detail {

using Int = std::int64_t;

/// A corner packed into one integer, for hash maps and sets of corners.
inline std::uint64_t corner_key(GridCorner c) noexcept {
    return (std::uint64_t(std::uint32_t(c.i)) << 32) | std::uint32_t(c.j);
}

/// Twice the signed area of triangle abc: > 0 when c is left of a → b.
inline Int orient(GridCorner a, GridCorner b, GridCorner c) noexcept {
    return (Int{b.i} - a.i) * (Int{c.j} - a.j) - (Int{b.j} - a.j) * (Int{c.i} - a.i);
}

inline int sign(Int v) noexcept { return (v > 0) - (v < 0); }

/// p on the closed segment [a, b], given orient(a, b, p) == 0.
inline bool within(GridCorner a, GridCorner b, GridCorner p) noexcept {
    return std::min(a.i, b.i) <= p.i && p.i <= std::max(a.i, b.i) && std::min(a.j, b.j) <= p.j &&
           p.j <= std::max(a.j, b.j);
}

/// Closed segments [a, b] and [c, d] share a point.
inline bool segments_meet(GridCorner a, GridCorner b, GridCorner c, GridCorner d) noexcept {
    const int o1 = sign(orient(a, b, c)), o2 = sign(orient(a, b, d));
    const int o3 = sign(orient(c, d, a)), o4 = sign(orient(c, d, b));
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
           (o4 == 0 && within(c, d, b));
}

/// Crossing-number step of a point-in-polygon test: whether edge a → b crosses the ray
/// from p towards +i (half-open in j, so a vertex on the ray counts once).
inline bool crosses_ray(GridCorner a, GridCorner b, GridCorner p) noexcept {
    if ((a.j > p.j) == (b.j > p.j)) return false;
    const Int o = orient(a, b, p);
    return b.j > a.j ? o > 0 : o < 0;
}

}  // namespace osmag::generation::detail
