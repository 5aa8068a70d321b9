// Exact segment tests against a region's rings, through a bucket grid.
#include "region_boundary.hpp"

#include <algorithm>
#include <tuple>

namespace osmag::generation::detail {
namespace {

// Boundary segment ab stops the cut pq: they meet other than at a shared end, or run
// along each other from one.
bool blocks(GridCorner p, GridCorner q, GridCorner a, GridCorner b) {
    if (!segments_meet(p, q, a, b)) return false;
    const bool at_p = a == p || b == p, at_q = a == q || b == q;
    if (at_p && at_q) return true;  // pq is this segment
    if (!at_p && !at_q) return true;
    const GridCorner other = (a == p || a == q) ? b : a, end = at_p ? p : q, far = at_p ? q : p;
    return orient(p, q, other) == 0 && (within(p, q, other) || within(end, other, far));
}

}  // namespace

RegionBoundary::RegionBoundary(std::vector<const CornerRing*> rings, int bucket)
    : bucket_(std::max(bucket, 1)), rings_(std::move(rings)) {
    for (std::size_t r = 0; r < rings_.size(); ++r)
        for (std::size_t k = 0; k < rings_[r]->size(); ++k) add_to_buckets(at(r, k), at(r, k + 1), r, k);
    if (!rings_.empty() && !rings_.front()->empty()) {
        int i0 = rings_.front()->front().i, i1 = i0, j0 = rings_.front()->front().j, j1 = j0;
        for (const auto* ring : rings_)
            for (const GridCorner c : *ring) i0 = std::min(i0, c.i), i1 = std::max(i1, c.i), j0 = std::min(j0, c.j), j1 = std::max(j1, c.j);
        extent_ = (Int{i1} - i0) + (Int{j1} - j0);
    }
}

bool RegionBoundary::reflex(std::size_t ring, std::size_t k) const {
    const std::size_t n = rings_[ring]->size();
    return orient(at(ring, k + n - 1), at(ring, k), at(ring, k + 1)) < 0;
}

bool RegionBoundary::opens_into_free(std::size_t ring, std::size_t k, GridCorner q) const {
    const std::size_t n = rings_[ring]->size();
    const GridCorner p = at(ring, k + n - 1), c = at(ring, k), next = at(ring, k + 1);
    const bool after_p = orient(p, c, q) > 0, before_next = orient(c, next, q) > 0;
    return orient(p, c, next) > 0 ? after_p && before_next : after_p || before_next;
}

void RegionBoundary::add_blocking_segment(GridCorner a, GridCorner b) {
    added_.push_back({a, b, true});
    add_to_buckets(a, b, added, added_.size() - 1);
}

void RegionBoundary::remove_blocking_segment(GridCorner a, GridCorner b) {
    for (auto& segment : added_)
        if (segment.active && segment.a == a && segment.b == b) {
            segment.active = false;
            return;
        }
}

void RegionBoundary::add_to_buckets(GridCorner a, GridCorner b, std::size_t ring, std::size_t k) {
    for (int bi = floor_div(std::min(a.i, b.i)); bi <= floor_div(std::max(a.i, b.i)); ++bi)
        for (int bj = floor_div(std::min(a.j, b.j)); bj <= floor_div(std::max(a.j, b.j)); ++bj)
            buckets_[{bi, bj}].emplace_back(ring, k);
}

std::vector<EdgeRef> RegionBoundary::edges_near(GridCorner p, Int radius) const {
    std::vector<EdgeRef> out;
    const auto clamp = [](Int v) { return static_cast<int>(std::clamp<Int>(v, -(Int{1} << 30), Int{1} << 30)); };
    const int i0 = floor_div(clamp(p.i - radius)), i1 = floor_div(clamp(p.i + radius));
    const int j0 = floor_div(clamp(p.j - radius)), j1 = floor_div(clamp(p.j + radius));
    // Walk the stored buckets when the square holds more buckets than there are.
    const bool scan_all = (Int{i1} - i0 + 1) * (Int{j1} - j0 + 1) > Int(buckets_.size());
    const auto take = [&](const std::vector<std::pair<std::size_t, std::size_t>>& bucket) {
        for (const auto& [ring, k] : bucket)
            if (ring != added) out.push_back({ring, k});
    };
    if (scan_all) {
        for (const auto& [cell, bucket] : buckets_)
            if (cell.first >= i0 && cell.first <= i1 && cell.second >= j0 && cell.second <= j1) take(bucket);
    } else {
        for (int bi = i0; bi <= i1; ++bi)
            for (int bj = j0; bj <= j1; ++bj)
                if (const auto found = buckets_.find({bi, bj}); found != buckets_.end()) take(found->second);
    }
    std::sort(out.begin(), out.end(), [](EdgeRef x, EdgeRef y) { return std::tie(x.ring, x.k) < std::tie(y.ring, y.k); });
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool RegionBoundary::free_segment(GridCorner p, GridCorner q, std::optional<EdgeRef> q_on,
                                  std::optional<EdgeRef> p_on) const {
    if (q_on && orient(at(q_on->ring, q_on->k), at(q_on->ring, q_on->k + 1), p) == 0) return false;
    if (p_on && orient(at(p_on->ring, p_on->k), at(p_on->ring, p_on->k + 1), q) == 0) return false;
    const int i0 = floor_div(std::min(p.i, q.i)), i1 = floor_div(std::max(p.i, q.i));
    const int j0 = floor_div(std::min(p.j, q.j)), j1 = floor_div(std::max(p.j, q.j));
    for (int bi = i0; bi <= i1; ++bi)
        for (int bj = j0; bj <= j1; ++bj) {
            const auto found = buckets_.find({bi, bj});
            if (found == buckets_.end()) continue;
            for (const auto& [ring, k] : found->second) {
                if (ring == added) {
                    if (added_[k].active && blocks(p, q, added_[k].a, added_[k].b)) return false;
                    continue;
                }
                if ((q_on && q_on->ring == ring && q_on->k == k) || (p_on && p_on->ring == ring && p_on->k == k)) continue;
                if (blocks(p, q, at(ring, k), at(ring, k + 1))) return false;
            }
        }
    return inside_doubled({p.i + q.i, p.j + q.j});
}

// The point (x/2, y/2) lies inside the region (crossing number over all its rings).
bool RegionBoundary::inside_doubled(GridCorner doubled) const {
    bool inside = false;
    for (const auto* ring : rings_)
        for (std::size_t k = 0; k < ring->size(); ++k) {
            const GridCorner a = (*ring)[k], b = (*ring)[(k + 1) % ring->size()];
            if (crosses_ray({2 * a.i, 2 * a.j}, {2 * b.i, 2 * b.j}, doubled)) inside = !inside;
        }
    return inside;
}

}  // namespace osmag::generation::detail
