// Collinear overlaps of two boundaries, by orientation predicates only: the ends of an
// overlap are input vertices, so no point is constructed.
#include "osmag/geometry/shared_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "osmag/geometry/kernel.hpp"

namespace osmag::geometry {
namespace {

Point to_point(LocalPoint p) { return {p.x, p.y}; }

// Position along the line of a non-degenerate segment: its dominant coordinate, exact.
struct LineKey {
    bool use_x;
    explicit LineKey(LocalPoint p, LocalPoint q) : use_x(p.x != q.x) {}
    double operator()(LocalPoint r) const { return use_x ? r.x : r.y; }
};

}  // namespace

double SharedSegment::length() const noexcept { return std::hypot(to.x - from.x, to.y - from.y); }

std::vector<SharedSegment> shared_boundary(const Ring& first, const Ring& second) {
    std::vector<SharedSegment> shared;
    const std::size_t n = first.size(), m = second.size();
    if (n < 2 || m < 2) return shared;
    const Box box_second = bounding_box(second);
    for (std::size_t i = 0; i < n; ++i) {
        const LocalPoint a = first[i], b = first[(i + 1) % n];
        if (a == b) continue;
        const Box edge{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
        if (!edge.intersects(box_second)) continue;
        const Point pa = to_point(a), pb = to_point(b);
        const LineKey key(a, b);
        const bool ascending = key(a) < key(b);
        for (std::size_t j = 0; j < m; ++j) {
            const LocalPoint c = second[j], d = second[(j + 1) % m];
            if (c == d) continue;
            if (std::max(c.x, d.x) < edge.min_x || std::min(c.x, d.x) > edge.max_x ||
                std::max(c.y, d.y) < edge.min_y || std::min(c.y, d.y) > edge.max_y)
                continue;
            if (!CGAL::collinear(pa, pb, to_point(c)) || !CGAL::collinear(pa, pb, to_point(d))) continue;
            // Overlap of the two intervals along the common line, in the first edge's direction.
            const double lo_first = std::min(key(a), key(b)), hi_first = std::max(key(a), key(b));
            const double lo_second = std::min(key(c), key(d)), hi_second = std::max(key(c), key(d));
            const double lo = std::max(lo_first, lo_second), hi = std::min(hi_first, hi_second);
            if (!(lo < hi)) continue;
            auto point_at = [&](double k) {
                for (const LocalPoint p : {a, b, c, d})
                    if (key(p) == k) return p;
                return a;  // unreachable: lo and hi are keys of input vertices
            };
            SharedSegment segment;
            segment.from = point_at(ascending ? lo : hi);
            segment.to = point_at(ascending ? hi : lo);
            segment.edge_first = i;
            segment.edge_second = j;
            segment.same_direction = ascending == (key(c) < key(d));
            shared.push_back(segment);
        }
    }
    return shared;
}

double shared_length(const std::vector<SharedSegment>& shared) noexcept {
    double total = 0.0;
    for (const auto& s : shared) total += s.length();
    return total;
}

bool covered_by(const std::vector<SharedSegment>& shared, LocalPoint p, LocalPoint q) {
    if (p == q) return false;
    const Point pp = to_point(p), pq = to_point(q);
    const LineKey key(p, q);
    std::vector<std::pair<double, double>> intervals;
    for (const auto& s : shared) {
        if (!CGAL::collinear(pp, pq, to_point(s.from)) || !CGAL::collinear(pp, pq, to_point(s.to))) continue;
        intervals.emplace_back(std::min(key(s.from), key(s.to)), std::max(key(s.from), key(s.to)));
    }
    std::sort(intervals.begin(), intervals.end());
    double reach = std::min(key(p), key(q));
    const double goal = std::max(key(p), key(q));
    for (const auto& [lo, hi] : intervals) {
        if (lo > reach) break;
        reach = std::max(reach, hi);
        if (reach >= goal) return true;
    }
    return false;
}

bool runs_along(const std::vector<SharedSegment>& shared, const std::vector<LocalPoint>& line) {
    if (line.size() < 2) return false;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        if (line[i] == line[i + 1]) continue;
        if (!covered_by(shared, line[i], line[i + 1])) return false;
    }
    return true;
}

}  // namespace osmag::geometry
