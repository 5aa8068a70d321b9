// Exact polygon predicates on local-frame doubles (Epick), with exact constructions (Epeck)
// only for the few new points: crossing points and midpoints of boundary pieces.
#include "osmag/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>

#include "osmag/geometry/kernel.hpp"

namespace osmag::geometry {
namespace {

Point to_point(LocalPoint p) { return {p.x, p.y}; }
ExactPoint to_exact(LocalPoint p) { return {p.x, p.y}; }

// Even-odd location of p against `ring`, on any kernel's points (Epick for input points,
// Epeck for constructed midpoints). Exact for both.
template <class K>
PointLocation locate_impl(const Ring& ring, const typename K::Point_2& p) {
    using P = typename K::Point_2;
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const LocalPoint& ra = ring[i];
        const LocalPoint& rb = ring[(i + 1) % n];
        // An edge wholly above or below p neither contains p nor crosses its horizontal
        // line (exact double comparisons; for constructed p, the interval test is cheap).
        if constexpr (std::is_same_v<K, Kernel>) {
            if ((ra.y > p.y() && rb.y > p.y()) || (ra.y < p.y() && rb.y < p.y())) continue;
            if (ra.x < p.x() && rb.x < p.x()) {
                // Left of p: cannot contain p, and a crossing would be left of p.
                continue;
            }
        }
        if constexpr (std::is_same_v<K, Kernel>) {
            // Shared nodes are the common case; equality needs no (exact, slow) orientation.
            if ((ra.x == p.x() && ra.y == p.y()) || (rb.x == p.x() && rb.y == p.y())) return PointLocation::on_boundary;
        }
        const P a(ra.x, ra.y);
        const P b(rb.x, rb.y);
        const auto o = CGAL::orientation(a, b, p);
        if (o == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, p, b)) return PointLocation::on_boundary;
        const bool a_above = CGAL::compare_y(a, p) == CGAL::LARGER;
        const bool b_above = CGAL::compare_y(b, p) == CGAL::LARGER;
        if (a_above != b_above) {
            // The edge crosses the horizontal line through p; count it when the crossing is
            // right of p, i.e. p is left of the upward-directed edge.
            const bool upward = b_above;
            if (upward ? o == CGAL::LEFT_TURN : o == CGAL::RIGHT_TURN) inside = !inside;
        }
    }
    return inside ? PointLocation::inside : PointLocation::outside;
}

// Proper crossing: the segments meet at exactly one point interior to both.
// Decided as early as it can be: a shared endpoint or a collinear triple (a shared wall,
// which makes CGAL fall back to exact arithmetic) ends the test.
bool properly_cross(LocalPoint a, LocalPoint b, LocalPoint c, LocalPoint d) {
    if (a == c || a == d || b == c || b == d) return false;
    const Point pa = to_point(a), pb = to_point(b), pc = to_point(c), pd = to_point(d);
    const auto o1 = CGAL::orientation(pa, pb, pc);
    if (o1 == CGAL::COLLINEAR) return false;
    const auto o2 = CGAL::orientation(pa, pb, pd);
    if (o2 == CGAL::COLLINEAR || o1 == o2) return false;
    const auto o3 = CGAL::orientation(pc, pd, pa);
    if (o3 == CGAL::COLLINEAR) return false;
    const auto o4 = CGAL::orientation(pc, pd, pb);
    return o4 != CGAL::COLLINEAR && o3 != o4;
}

// Compares points along the (non-degenerate) direction p→q: exact, because points on
// one line are ordered by their dominant coordinate.
struct AlongLine {
    bool use_x;
    bool ascending;
    AlongLine(LocalPoint p, LocalPoint q) : use_x(p.x != q.x), ascending(use_x ? p.x < q.x : p.y < q.y) {}
    double key(LocalPoint r) const { return use_x ? r.x : r.y; }
    bool operator()(LocalPoint r, LocalPoint s) const { return ascending ? key(r) < key(s) : key(r) > key(s); }
};

// The near edges of b that lie on the line through p and q and meet its box: the only ones
// a piece of p→q can run along. Computed once per edge of a, not once per piece: an edge
// along a long wall is cut into many pieces, and b may have many near edges.
void find_collinear_edges(LocalPoint p, LocalPoint q, const Box& edge_box, const Ring& b,
                          const std::vector<std::size_t>& near_edges, std::vector<std::size_t>& out) {
    out.clear();
    const std::size_t nb = b.size();
    const Point pp = to_point(p), pq = to_point(q);
    // A shared node, or an equal coordinate on an axis-parallel line, decides it without the
    // exact arithmetic CGAL needs whenever the answer is "collinear".
    const auto on_line = [&](LocalPoint r) {
        if (r == p || r == q) return true;  // a shared node, the usual case
        if (p.y == q.y) return r.y == p.y;
        if (p.x == q.x) return r.x == p.x;
        return CGAL::collinear(pp, pq, to_point(r));
    };
    for (const std::size_t j : near_edges) {
        const LocalPoint c = b[j], d = b[(j + 1) % nb];
        if (segment_box(c, d).intersects(edge_box) && on_line(c) && on_line(d)) out.push_back(j);
    }
}

struct PieceFlags {
    bool in_interior = false;
    bool in_exterior = false;
    bool shared_same = false;      // along an edge of the other ring, same direction
    bool shared_opposite = false;
};

// Splits every edge of `a` at the vertices of `b` lying on it and classifies each piece.
// A piece with an endpoint off b's boundary shares that endpoint's side; a piece with both
// ends on the boundary either lies along one edge of b or is located by its midpoint
// (built exactly). `sides` holds the side of each vertex of a with respect to b.
// Precondition: no edge of a properly crosses an edge of b, so each open piece is inside,
// outside, or on one edge of b.
// `near_vertices` / `near_edges`: the vertices and edges of b within a's bounding box (the
// only ones that can touch a).
PieceFlags classify_pieces(const Ring& a, const Ring& b, const std::vector<PointLocation>& sides,
                           const std::vector<std::size_t>& near_vertices, const std::vector<std::size_t>& near_edges) {
    PieceFlags flags;
    const std::size_t na = a.size(), nb = b.size();
    const Box box_b = bounding_box(b);
    struct Cut {
        LocalPoint point;
        PointLocation side;
    };
    thread_local std::vector<Cut> cuts;  // reused: relate() runs for many pairs
    thread_local std::vector<std::size_t> collinear_edges;
    const auto flag = [&flags](PointLocation side) {
        (side == PointLocation::inside ? flags.in_interior : flags.in_exterior) = true;
    };
    for (std::size_t i = 0; i < na; ++i) {
        const LocalPoint p = a[i], q = a[(i + 1) % na];
        const Box edge_box = segment_box(p, q);
        cuts.clear();
        cuts.push_back({p, sides[i]});
        if (!edge_box.intersects(box_b)) {
            flags.in_exterior = true;  // the whole edge is outside b's box
            continue;
        }
        {
            for (const std::size_t vi : near_vertices) {
                const LocalPoint& v = b[vi];
                if (v.x < edge_box.min_x || v.x > edge_box.max_x || v.y < edge_box.min_y || v.y > edge_box.max_y)
                    continue;
                if (v != p && v != q && on_segment(p, q, v)) cuts.push_back({v, PointLocation::on_boundary});
            }
        }
        cuts.push_back({q, sides[(i + 1) % na]});
        bool collinear_found = false;  // collinear_edges is for this edge of a
        if (cuts.size() > 3) {
            const AlongLine along(p, q);
            std::sort(cuts.begin() + 1, cuts.end() - 1, [&](const Cut& l, const Cut& r) { return along(l.point, r.point); });
        }
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const Cut& s = cuts[k];
            const Cut& t = cuts[k + 1];
            if (s.point == t.point) continue;
            if (s.side != PointLocation::on_boundary) {
                flag(s.side);
                continue;
            }
            if (t.side != PointLocation::on_boundary) {
                flag(t.side);
                continue;
            }
            if (!collinear_found) {
                find_collinear_edges(p, q, edge_box, b, near_edges, collinear_edges);
                collinear_found = true;
            }
            bool along_edge = false;
            for (std::size_t k2 = 0; k2 < collinear_edges.size() && !along_edge; ++k2) {
                const std::size_t j = collinear_edges[k2];
                const LocalPoint c = b[j], d = b[(j + 1) % nb];
                // c, d, s and t are on one line: containment is a comparison of coordinates.
                if (CGAL::collinear_are_ordered_along_line(to_point(c), to_point(s.point), to_point(d)) &&
                    CGAL::collinear_are_ordered_along_line(to_point(c), to_point(t.point), to_point(d))) {
                    along_edge = true;
                    const bool same = AlongLine(s.point, t.point)(c, d);
                    (same ? flags.shared_same : flags.shared_opposite) = true;
                }
            }
            if (along_edge) continue;
            const ExactPoint mid = CGAL::midpoint(to_exact(s.point), to_exact(t.point));
            const PointLocation side = locate_impl<ExactKernel>(b, mid);
            // Off every edge of b (checked above), so strictly inside or outside.
            if (side != PointLocation::on_boundary) flag(side);
        }
    }
    return flags;
}

}  // namespace

Box bounding_box(const std::vector<LocalPoint>& points) noexcept {
    Box box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const auto& p : points) {
        box.min_x = std::min(box.min_x, p.x), box.max_x = std::max(box.max_x, p.x);
        box.min_y = std::min(box.min_y, p.y), box.max_y = std::max(box.max_y, p.y);
    }
    return box;
}

const char* to_string(PointLocation location) noexcept {
    switch (location) {
        case PointLocation::inside: return "inside";
        case PointLocation::on_boundary: return "on_boundary";
        case PointLocation::outside: return "outside";
    }
    return "outside";
}

PointLocation locate(const Ring& ring, LocalPoint p) { return locate_impl<Kernel>(ring, to_point(p)); }

bool on_segment(LocalPoint a, LocalPoint b, LocalPoint p) {
    if (p == a || p == b) return true;
    if (p.x < std::min(a.x, b.x) || p.x > std::max(a.x, b.x) || p.y < std::min(a.y, b.y) || p.y > std::max(a.y, b.y))
        return false;
    const Point pa = to_point(a), pb = to_point(b), pp = to_point(p);
    return CGAL::collinear(pa, pb, pp) && CGAL::collinear_are_ordered_along_line(pa, pp, pb);
}

bool collinear(LocalPoint a, LocalPoint b, LocalPoint c) { return CGAL::collinear(to_point(a), to_point(b), to_point(c)); }

double distance_to_segment(LocalPoint a, LocalPoint b, LocalPoint p) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double length2 = dx * dx + dy * dy;
    double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double distance_to_boundary(const Ring& ring, LocalPoint p) {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) best = std::min(best, distance_to_segment(ring[i], ring[(i + 1) % n], p));
    return best;
}

double signed_area(const Ring& ring) noexcept {
    double twice = 0.0;
    const std::size_t n = ring.size();
    if (n < 3) return 0.0;
    // Relative to the first vertex, so large frame offsets do not cost precision.
    const LocalPoint o = ring[0];
    for (std::size_t i = 1; i + 1 < n; ++i) {
        twice += (ring[i].x - o.x) * (ring[i + 1].y - o.y) - (ring[i + 1].x - o.x) * (ring[i].y - o.y);
    }
    return twice / 2.0;
}

int orientation(const Ring& ring) {
    const std::size_t n = ring.size();
    if (n < 3) return 0;
    // The lexicographically smallest vertex is convex for a simple ring: its turn gives the
    // orientation. Where its neighbours are collinear with it, look at the whole ring.
    std::size_t m = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (ring[i].x < ring[m].x || (ring[i].x == ring[m].x && ring[i].y < ring[m].y)) m = i;
    }
    const auto o = CGAL::orientation(to_point(ring[(m + n - 1) % n]), to_point(ring[m]), to_point(ring[(m + 1) % n]));
    if (o == CGAL::LEFT_TURN) return 1;
    if (o == CGAL::RIGHT_TURN) return -1;
    if (all_collinear(ring)) return 0;
    const double area = signed_area(ring);
    return area > 0 ? 1 : (area < 0 ? -1 : 0);
}

bool all_collinear(const Ring& ring) {
    const std::size_t n = ring.size();
    std::size_t first_other = 1;
    while (first_other < n && ring[first_other] == ring[0]) ++first_other;
    if (first_other >= n) return true;
    const Point a = to_point(ring[0]), b = to_point(ring[first_other]);
    for (std::size_t i = first_other + 1; i < n; ++i) {
        if (!CGAL::collinear(a, b, to_point(ring[i]))) return false;
    }
    return true;
}

std::vector<std::size_t> repeated_consecutive_vertices(const Ring& ring) {
    std::vector<std::size_t> repeated;
    const std::size_t n = ring.size();
    if (n < 2) return repeated;
    for (std::size_t i = 0; i < n; ++i) {
        if (ring[i] == ring[(i + 1) % n]) repeated.push_back(i);
    }
    return repeated;
}

Ring without_consecutive_repeats(const Ring& ring) {
    Ring out;
    out.reserve(ring.size());
    for (const auto& p : ring) {
        if (out.empty() || out.back() != p) out.push_back(p);
    }
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

std::vector<std::size_t> collinear_spikes(const Ring& ring) {
    std::vector<std::size_t> spikes;
    const std::size_t n = ring.size();
    if (n < 3) return spikes;
    for (std::size_t i = 0; i < n; ++i) {
        const Point a = to_point(ring[(i + n - 1) % n]), b = to_point(ring[i]), c = to_point(ring[(i + 1) % n]);
        if (CGAL::collinear(a, b, c) && !CGAL::collinear_are_strictly_ordered_along_line(a, b, c)) spikes.push_back(i);
    }
    return spikes;
}

std::vector<SelfIntersection> self_intersections(const Ring& ring) {
    std::vector<SelfIntersection> found;
    const std::size_t n = ring.size();
    if (n < 4) return found;
    std::vector<Box> boxes(n);
    for (std::size_t i = 0; i < n; ++i) boxes[i] = segment_box(ring[i], ring[(i + 1) % n]);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) { return boxes[l].min_x < boxes[r].min_x; });
    for (std::size_t oi = 0; oi < n; ++oi) {
        const std::size_t i = order[oi];
        for (std::size_t oj = oi + 1; oj < n && boxes[order[oj]].min_x <= boxes[i].max_x; ++oj) {
            const std::size_t j = order[oj];
            if (!boxes[i].intersects(boxes[j])) continue;
            const std::size_t lo = std::min(i, j), hi = std::max(i, j);
            if (hi == lo + 1 || (lo == 0 && hi == n - 1)) continue;  // adjacent: see collinear_spikes
            const LocalPoint a = ring[lo], b = ring[(lo + 1) % n], c = ring[hi], d = ring[(hi + 1) % n];
            const Segment s1(to_point(a), to_point(b)), s2(to_point(c), to_point(d));
            if (!CGAL::do_intersect(s1, s2)) continue;
            SelfIntersection hit;
            hit.edge_a = lo;
            hit.edge_b = hi;
            hit.proper = properly_cross(a, b, c, d);
            const ExactSegment e1(to_exact(a), to_exact(b)), e2(to_exact(c), to_exact(d));
            const auto result = CGAL::intersection(e1, e2);
            if (result) {
                if (const ExactPoint* p = boost::get<ExactPoint>(&*result)) {
                    hit.point = {CGAL::to_double(p->x()), CGAL::to_double(p->y())};
                } else if (const ExactSegment* s = boost::get<ExactSegment>(&*result)) {
                    hit.overlapping = true;
                    hit.point = {CGAL::to_double(s->source().x()), CGAL::to_double(s->source().y())};
                }
            }
            found.push_back(hit);
        }
    }
    std::sort(found.begin(), found.end(), [](const SelfIntersection& l, const SelfIntersection& r) {
        return l.edge_a != r.edge_a ? l.edge_a < r.edge_a : l.edge_b < r.edge_b;
    });
    return found;
}

bool is_simple(const Ring& ring) {
    return ring.size() >= 3 && repeated_consecutive_vertices(ring).empty() && !all_collinear(ring) &&
           collinear_spikes(ring).empty() && self_intersections(ring).empty();
}

Relation relate(const Ring& a, const Ring& b) {
    Relation relation;
    const std::size_t na = a.size(), nb = b.size();
    const Box box_a = bounding_box(a), box_b = bounding_box(b);
    bool a_vertex_inside_b = false, b_vertex_inside_a = false, b_vertex_outside_a = false;
    // Scratch space reused across calls (relate() runs for every candidate pair).
    thread_local std::vector<PointLocation> sides_a, sides_b;
    sides_a.assign(na, PointLocation::outside);
    sides_b.assign(nb, PointLocation::outside);
    for (std::size_t i = 0; i < na; ++i) {
        const bool in_box = box_b.intersects(segment_box(a[i], a[i]));
        sides_a[i] = in_box ? locate(b, a[i]) : PointLocation::outside;
        if (sides_a[i] == PointLocation::outside) relation.a_vertices_outside_b.push_back(i);
        a_vertex_inside_b = a_vertex_inside_b || sides_a[i] == PointLocation::inside;
    }
    if (!box_a.intersects(box_b)) return relation;
    for (std::size_t j = 0; j < nb; ++j) {
        const bool in_box = box_a.intersects(segment_box(b[j], b[j]));
        sides_b[j] = in_box ? locate(a, b[j]) : PointLocation::outside;
        b_vertex_inside_a = b_vertex_inside_a || sides_b[j] == PointLocation::inside;
        b_vertex_outside_a = b_vertex_outside_a || sides_b[j] == PointLocation::outside;
    }
    // Only edges and vertices inside the other's box can meet it.
    thread_local std::vector<std::size_t> near_edges_a, near_edges_b, near_vertices_a, near_vertices_b;
    thread_local std::vector<Box> edge_boxes_b;
    near_edges_a.clear(), near_edges_b.clear(), near_vertices_a.clear(), near_vertices_b.clear();
    edge_boxes_b.clear();
    for (std::size_t i = 0; i < na; ++i) {
        if (segment_box(a[i], a[(i + 1) % na]).intersects(box_b)) near_edges_a.push_back(i);
        if (box_b.intersects(segment_box(a[i], a[i]))) near_vertices_a.push_back(i);
    }
    for (std::size_t j = 0; j < nb; ++j) {
        const Box edge = segment_box(b[j], b[(j + 1) % nb]);
        if (edge.intersects(box_a)) near_edges_b.push_back(j), edge_boxes_b.push_back(edge);
        if (box_a.intersects(segment_box(b[j], b[j]))) near_vertices_b.push_back(j);
    }
    for (std::size_t ia = 0; ia < near_edges_a.size() && !relation.boundaries_cross; ++ia) {
        const std::size_t i = near_edges_a[ia];
        const LocalPoint p = a[i], q = a[(i + 1) % na];
        const Box edge = segment_box(p, q);
        for (std::size_t jb = 0; jb < near_edges_b.size(); ++jb) {
            const std::size_t j = near_edges_b[jb];
            const LocalPoint c = b[j], d = b[(j + 1) % nb];
            if (!edge.intersects(edge_boxes_b[jb])) continue;
            if (properly_cross(p, q, c, d)) {
                relation.boundaries_cross = true;
                break;
            }
        }
    }
    if (relation.boundaries_cross) {
        relation.interiors_overlap = true;
        return relation;
    }
    const PieceFlags pieces_a = classify_pieces(a, b, sides_a, near_vertices_b, near_edges_b);
    const PieceFlags pieces_b = classify_pieces(b, a, sides_b, near_vertices_a, near_edges_a);
    // Shared pieces compare edge directions; that means "same side" only when the two
    // rings have the same orientation.
    const bool same_orientation = orientation(a) == orientation(b);
    const bool interiors_same_side = same_orientation ? pieces_a.shared_same : pieces_a.shared_opposite;
    relation.interiors_overlap = a_vertex_inside_b || b_vertex_inside_a || pieces_a.in_interior ||
                                 pieces_b.in_interior || interiors_same_side;
    relation.a_within_b = relation.a_vertices_outside_b.empty() && !pieces_a.in_exterior;
    relation.b_within_a = !b_vertex_outside_a && !pieces_b.in_exterior;
    return relation;
}

std::optional<LocalPoint> interior_point(const std::vector<Ring>& polygon) {
    std::vector<double> ys;
    for (const auto& ring : polygon)
        for (const auto& p : ring) ys.push_back(p.y);
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    if (ys.size() < 2) return std::nullopt;
    // Scan at the middle of the widest gap between vertex heights: no vertex lies on it.
    std::size_t widest = 0;
    for (std::size_t k = 1; k + 1 < ys.size(); ++k) {
        if (ys[k + 1] - ys[k] > ys[widest + 1] - ys[widest]) widest = k;
    }
    const double y = ys[widest] + (ys[widest + 1] - ys[widest]) / 2.0;
    std::vector<double> xs;
    for (const auto& ring : polygon) {
        const std::size_t n = ring.size();
        for (std::size_t i = 0; i < n; ++i) {
            const LocalPoint a = ring[i], b = ring[(i + 1) % n];
            if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
        }
    }
    std::sort(xs.begin(), xs.end());
    double best_width = -1.0, best_x = 0.0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        if (xs[k + 1] - xs[k] > best_width) best_width = xs[k + 1] - xs[k], best_x = xs[k] + (xs[k + 1] - xs[k]) / 2.0;
    }
    if (best_width <= 0.0) return std::nullopt;
    return LocalPoint{best_x, y};
}

}  // namespace osmag::geometry
