#include "osmag/geometry/shortest_path.hpp"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <queue>
#include <tuple>
#include <utility>

#include "osmag/geometry/kernel.hpp"
#include "site_predicates.hpp"

namespace osmag::geometry {

namespace {

using namespace detail;

struct Box {
    double xmin, xmax, ymin, ymax;
    bool overlaps(const Box& o) const noexcept {
        return xmin <= o.xmax && o.xmin <= xmax && ymin <= o.ymax && o.ymin <= ymax;
    }
};

/// A box that contains the point (for a point on a segment: the segment's box).
Box box_of(const XP& p) {
    if (p.plain()) return {p.a.x(), p.a.x(), p.a.y(), p.a.y()};
    return {std::min(p.a.x(), p.b.x()), std::max(p.a.x(), p.b.x()), std::min(p.a.y(), p.b.y()),
            std::max(p.a.y(), p.b.y())};
}
Box join(const Box& a, const Box& b) {
    return {std::min(a.xmin, b.xmin), std::max(a.xmax, b.xmax), std::min(a.ymin, b.ymin),
            std::max(a.ymax, b.ymax)};
}

// sqrt of the sum of squares (within two ulps; local coordinates are far from overflow)
// rather than std::hypot, which is several times slower.
double distance(LocalPoint a, LocalPoint b) {
    const double dx = a.x - b.x, dy = a.y - b.y;
    return std::sqrt(dx * dx + dy * dy);
}

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

LocalPoint Site::approximate() const noexcept {
    if (a == b || t == 0.0) return a;
    if (t == 1.0) return b;
    // a/2 + b/2 cannot overflow; one rounding.
    if (t == 0.5) return {a.x * 0.5 + b.x * 0.5, a.y * 0.5 + b.y * 0.5};
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

const char* to_string(PointLocation location) noexcept {
    switch (location) {
        case PointLocation::inside: return "inside";
        case PointLocation::on_boundary: return "on_boundary";
        case PointLocation::outside: return "outside";
    }
    return "outside";
}

struct PolygonShortestPaths::Impl {
    std::vector<LocalPoint> ring;
    std::vector<XP> R;                 // the ring's vertices (plain points)
    std::vector<Box> edge_boxes;       // edge i joins vertex i and i+1
    std::vector<int> group;            // vertices at the same location share a group id
    std::vector<bool> shared;          // the vertex's location occurs more than once
    std::vector<std::vector<std::size_t>> group_members;
    std::vector<std::size_t> by_position;  // vertex indices sorted by (x, y)
    bool valid = false;
    bool simple = false;

    // A uniform grid of the edges, so that visibility and location tests only look at the
    // edges near the segment or ray. Cells are squares whose side is a power of two: x / side
    // is then exact, so the cell of a double coordinate is exact and monotonic in it. Each
    // edge is listed in every cell its bounding box meets, so an edge touching a point lies
    // in that point's cell: a search over a set of cells that covers a segment sees every
    // edge that touches it. Only which edges are tested changes; every decision is still
    // the exact predicate on the edge.
    struct CellRange {
        int x0, x1, y0, y1;
    };
    double cell = 1.0, inv_cell = 1.0;
    double base_x = 0.0, base_y = 0.0;  // integer cell index of the grid's corner
    int nx = 1, ny = 1;
    bool narrowing = false;             // cells far above the rounding error of coordinates
    std::vector<std::uint32_t> cell_start;  // nx·ny + 1 offsets into cell_edges
    std::vector<std::uint32_t> cell_edges;
    std::vector<CellRange> edge_cells;

    int cell_index(double v, double base, int count) const noexcept {
        const double c = std::floor(v * inv_cell) - base;
        if (!(c > 0)) return 0;
        if (c >= count - 1) return count - 1;
        return static_cast<int>(c);
    }
    int cell_x(double x) const noexcept { return cell_index(x, base_x, nx); }
    int cell_y(double y) const noexcept { return cell_index(y, base_y, ny); }
    void build_grid();

    // Calls f(edge) once for each edge listed in the cells covering the segment pq (inside
    // `box`, the exact box of pq): a superset of the edges that touch pq. Row by row, the
    // covered columns are those of the segment's part in the row widened by one cell in y,
    // then by one cell in x: far more than the rounding of the doubles involved (checked by
    // `narrowing`), so no touched cell is missed. An edge is reported in the first covered
    // cell of its box (first row, then first column). Stops when f returns false.
    template <class F>
    bool each_edge_near(const LocalPoint& p, const LocalPoint& q, const Box& box, F&& f) const {
        const int row0 = cell_y(box.ymin), row1 = cell_y(box.ymax);
        const int col0 = cell_x(box.xmin), col1 = cell_x(box.xmax);
        const double dx = q.x - p.x, dy = q.y - p.y;
        const bool narrow = narrowing && row1 > row0 + 1 && col1 > col0 + 1 && dy != 0.0;
        int prev_lo = 0, prev_hi = -1;
        for (int r = row0; r <= row1; ++r) {
            int lo = col0, hi = col1;
            if (narrow) {
                const double y_lo = (base_y + r - 1) * cell, y_hi = (base_y + r + 2) * cell;
                const double t0 = std::clamp((y_lo - p.y) / dy, 0.0, 1.0);
                const double t1 = std::clamp((y_hi - p.y) / dy, 0.0, 1.0);
                const double x0 = p.x + t0 * dx, x1 = p.x + t1 * dx;
                lo = std::max(col0, cell_x(std::min(x0, x1) - cell));
                hi = std::min(col1, cell_x(std::max(x0, x1) + cell));
            }
            for (int c = lo; c <= hi; ++c) {
                const std::size_t k = static_cast<std::size_t>(r) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(c);
                for (std::uint32_t at = cell_start[k]; at < cell_start[k + 1]; ++at) {
                    const std::uint32_t e = cell_edges[at];
                    const CellRange& er = edge_cells[e];
                    if (c != std::max(er.x0, lo)) continue;  // reported in an earlier cell of this row
                    if (r > std::max(er.y0, row0) && prev_lo <= er.x1 && er.x0 <= prev_hi) continue;  // earlier row
                    if (!f(static_cast<std::size_t>(e))) return false;
                }
            }
            prev_lo = lo;
            prev_hi = hi;
        }
        return true;
    }

    // Graph nodes: one vertex per location that a shortest path may bend at.
    std::vector<std::size_t> nodes;    // vertex index of each node
    std::vector<std::vector<std::pair<std::size_t, double>>> adjacency;
    std::size_t edge_count = 0;
    std::size_t reflex = 0;

    std::size_t size() const noexcept { return ring.size(); }
    std::size_t next(std::size_t i) const noexcept { return i + 1 == ring.size() ? 0 : i + 1; }
    std::size_t prev(std::size_t i) const noexcept { return i == 0 ? ring.size() - 1 : i - 1; }

    // Is the direction from vertex i towards t inside the closed interior angle at i?
    bool cone_contains(std::size_t i, const XP& t) const {
        const XP& u = R[prev(i)];
        const XP& v = R[i];
        const XP& w = R[next(i)];
        const auto turn = CGAL::orientation(u.a, v.a, w.a);
        if (turn == CGAL::LEFT_TURN)
            return orient(u, v, t) != CGAL::RIGHT_TURN && orient(v, w, t) != CGAL::RIGHT_TURN;
        if (turn == CGAL::RIGHT_TURN)
            return orient(u, v, t) != CGAL::RIGHT_TURN || orient(v, w, t) != CGAL::RIGHT_TURN;
        if (CGAL::collinear_are_ordered_along_line(u.a, v.a, w.a)) return orient(u, v, t) != CGAL::RIGHT_TURN;
        // A spike (u and w on the same ray from v): only the direction along it is free.
        return orient(v, w, t) == CGAL::COLLINEAR && (ordered(v, w, t) || ordered(v, t, w));
    }

    // Exact angular order of directions x→a, counterclockwise from the +x axis.
    static int half(const XP& x, const XP& a) {
        const auto cy = compare_y(a, x);
        if (cy == CGAL::LARGER) return 0;
        if (cy == CGAL::SMALLER) return 1;
        return compare_x(a, x) == CGAL::LARGER ? 0 : 1;
    }
    static bool angle_less(const XP& x, const XP& a, const XP& b) {
        const int ha = half(x, a), hb = half(x, b);
        if (ha != hb) return ha < hb;
        return orient(x, a, b) == CGAL::LEFT_TURN;
    }
    static bool same_direction(const XP& x, const XP& a, const XP& b) {
        return half(x, a) == half(x, b) && orient(x, a, b) == CGAL::COLLINEAR;
    }

    // At a location where several corners meet (a pinch), the even-odd rule: going
    // counterclockwise from the first outgoing edge (interior on its left), every edge
    // passed flips inside/outside. Directions along an edge are on the boundary: free.
    bool free_at_shared(std::size_t i, const XP& t) const {
        const XP& x = R[i];
        const auto& members = group_members[group[i]];
        const XP& e0 = R[next(members.front())];
        std::vector<const XP*> rays;
        for (std::size_t m : members) {
            rays.push_back(&R[next(m)]);
            rays.push_back(&R[prev(m)]);
        }
        for (const XP* r : rays)
            if (same_direction(x, *r, t)) return true;
        const bool wraps = !angle_less(x, e0, t);
        std::size_t passed = 0;
        for (const XP* r : rays) {
            if (same_direction(x, *r, e0)) continue;
            const bool after_e0 = angle_less(x, e0, *r);
            const bool before_t = angle_less(x, *r, t);
            if (wraps ? (after_e0 || before_t) : (after_e0 && before_t)) ++passed;
        }
        return passed % 2 == 0;
    }

    bool free_at_vertex(std::size_t i, const XP& t) const {
        return shared[i] ? free_at_shared(i, t) : cone_contains(i, t);
    }

    PointLocation locate(const XP& x) const {
        if (!valid) return PointLocation::outside;
        const Box bx = box_of(x);
        bool inside = false;
        bool boundary = false;
        // The ray from x towards +x: the edges in the cells of x's rows from x's column on
        // (edges wholly left of x neither touch x nor cross the ray to its right).
        const Box ray{bx.xmin, std::numeric_limits<double>::max(), bx.ymin, bx.ymax};
        each_edge_near(x.approx, x.approx, ray, [&](std::size_t i) {
            const XP& a = R[i];
            const XP& b = R[next(i)];
            if (edge_boxes[i].overlaps(bx) && orient(a, b, x) == CGAL::COLLINEAR && ordered(a, x, b)) {
                boundary = true;
                return false;
            }
            if (edge_boxes[i].ymax < bx.ymin || edge_boxes[i].ymin > bx.ymax) return true;  // cannot straddle
            const bool a_above = compare_y(a, x) == CGAL::LARGER;
            const bool b_above = compare_y(b, x) == CGAL::LARGER;
            if (a_above == b_above) return true;
            // The edge crosses the horizontal line through x: count it when to the right.
            const auto o = orient(a, b, x);
            if (b_above ? o == CGAL::LEFT_TURN : o == CGAL::RIGHT_TURN) inside = !inside;
            return true;
        });
        if (boundary) return PointLocation::on_boundary;
        return inside ? PointLocation::inside : PointLocation::outside;
    }

    // The closed segment pq lies in the closed polygon (docs/costs.md has the argument):
    // no edge crosses pq properly, and at every boundary point on pq (vertices on it, p and
    // q themselves) the directions along pq are free; with no such contact, pq is inside
    // iff p is.
    bool visible(const XP& p, const XP& q) const {
        if (!valid) return false;
        if (equal(p, q)) return locate(p) != PointLocation::outside;
        const Box bpq = join(box_of(p), box_of(q));
        std::size_t contacts = 0;
        std::size_t p_edges[4], q_edges[4];
        std::size_t np = 0, nq = 0;
        // A side test in doubles with a safe error bound settles most edges (strictly on
        // one side of pq) before the exact predicates. Inputs and site roundings are
        // within 2⁻⁵⁰·M of the exact points (M: the largest coordinate magnitude); the
        // determinant then errs by less than 2e-14·M², so 1e-13·M² is safe.
        const double ux = q.approx.x - p.approx.x, uy = q.approx.y - p.approx.y;
        const double mpq = std::max({std::abs(p.approx.x), std::abs(p.approx.y), std::abs(q.approx.x),
                                     std::abs(q.approx.y)});
        // Each edge is seen once; the decision does not depend on the order.
        const bool clear = each_edge_near(p.approx, q.approx, bpq, [&](std::size_t i) {
            if (!edge_boxes[i].overlaps(bpq)) return true;
            const XP& a = R[i];
            const XP& b = R[next(i)];
            {
                const double m = std::max({mpq, std::abs(a.approx.x), std::abs(a.approx.y), std::abs(b.approx.x),
                                           std::abs(b.approx.y)});
                if (m > 1e-100 && m < 1e100) {
                    const double bound = 1e-13 * m * m;
                    const double sa = ux * (a.approx.y - p.approx.y) - uy * (a.approx.x - p.approx.x);
                    const double sb = ux * (b.approx.y - p.approx.y) - uy * (b.approx.x - p.approx.x);
                    if ((sa > bound && sb > bound) || (sa < -bound && sb < -bound)) return true;
                }
            }
            const auto oa = orient(p, q, a);
            const auto ob = orient(p, q, b);
            if (oa == ob && oa != CGAL::COLLINEAR) return true;  // edge strictly on one side
            const auto op = orient(a, b, p);
            const auto oq = orient(a, b, q);
            if (oa != CGAL::COLLINEAR && ob != CGAL::COLLINEAR && op != CGAL::COLLINEAR &&
                oq != CGAL::COLLINEAR && op != oq)
                return false;  // proper crossing
            if (oa == CGAL::COLLINEAR && ordered(p, a, q)) {
                ++contacts;
                if (!equal(a, p) && !free_at_vertex(i, p)) return false;
                if (!equal(a, q) && !free_at_vertex(i, q)) return false;
            }
            if (op == CGAL::COLLINEAR && ordered(a, p, b) && !equal(p, a) && !equal(p, b)) {
                if (np == 4) return false;  // more than four edges through one point: give up
                p_edges[np++] = i;
            }
            if (oq == CGAL::COLLINEAR && ordered(a, q, b) && !equal(q, a) && !equal(q, b)) {
                if (nq == 4) return false;
                q_edges[nq++] = i;
            }
            return true;
        });
        if (!clear) return false;
        const auto free_from_edges = [&](const std::size_t* edges, std::size_t count, const XP& t) {
            for (std::size_t k = 0; k < count; ++k)
                if (orient(R[edges[k]], R[next(edges[k])], t) != CGAL::RIGHT_TURN) return true;
            return false;
        };
        if (np > 0 && !free_from_edges(p_edges, np, q)) return false;
        if (nq > 0 && !free_from_edges(q_edges, nq, p)) return false;
        if (contacts == 0 && np == 0 && nq == 0) return locate(p) == PointLocation::inside;
        return true;
    }

    // The line from s through vertex v does not enter the polygon's exterior on both sides
    // of v: only such edges can be part of a shortest path bending at v.
    bool tangent_at(const XP& s, std::size_t v) const {
        if (shared[v]) return true;
        const auto o1 = orient(s, R[v], R[prev(v)]);
        const auto o2 = orient(s, R[v], R[next(v)]);
        return !((o1 == CGAL::LEFT_TURN && o2 == CGAL::RIGHT_TURN) ||
                 (o1 == CGAL::RIGHT_TURN && o2 == CGAL::LEFT_TURN));
    }

    // A path p → vertex v → q cannot be shortened near v: the wedge between the rays to p
    // and q (the side of the bend, under π) meets the open exterior at v. A vertex where
    // the ring touches itself is kept (true); a convex or straight one is not.
    bool bends_at(const XP& p, std::size_t v, const XP& q) const {
        if (shared[v]) return true;
        const XP& V = R[v];
        const XP& A = R[prev(v)];
        const XP& B = R[next(v)];
        if (orient(V, A, B) != CGAL::LEFT_TURN) return false;  // not reflex: exterior wedge ≥ π
        const auto turn = orient(V, p, q);
        if (turn == CGAL::COLLINEAR) return !ordered(p, V, q);  // straight through: removable
        const XP& s1 = turn == CGAL::LEFT_TURN ? p : q;
        const XP& s2 = turn == CGAL::LEFT_TURN ? q : p;
        const auto inside = [&](const XP& x, const XP& from, const XP& to) {
            return orient(V, from, x) == CGAL::LEFT_TURN && orient(V, x, to) == CGAL::LEFT_TURN;
        };
        if (inside(A, s1, s2) || inside(B, s1, s2) || inside(s1, A, B) || inside(s2, A, B)) return true;
        // The two wedges coincide: the path runs along both edges at v.
        return orient(V, s1, A) == CGAL::COLLINEAR && orient(V, s2, B) == CGAL::COLLINEAR && !ordered(s1, V, A) &&
               !ordered(s2, V, B);
    }

    struct Attachment {
        std::size_t node;
        double length;
    };

    struct Query {
        XP point;
        PointLocation location = PointLocation::outside;
        std::vector<Attachment> attachments;
    };

    // `beyond`: nodes farther than this (in the rounded length of the attachment) are not
    // attached; a path through them is at least that long.
    Query prepare(const Site& site, double beyond = infinity) const {
        const XP point = make_point(site);
        return prepare(point, locate(point), beyond);
    }
    Query prepare(const XP& point, PointLocation location, double beyond = infinity) const {
        Query q;
        q.point = point;
        q.location = location;
        if (q.location == PointLocation::outside) return q;
        const bool bounded = beyond < infinity;
        // distance() is within two ulps: a squared length this far above beyond² is surely longer.
        const double far = beyond * beyond * (1 + 1e-6);
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const std::size_t v = nodes[k];
            if (equal(R[v], q.point)) {
                q.attachments.push_back({k, 0.0});
                continue;
            }
            if (bounded) {
                const double dx = q.point.approx.x - ring[v].x, dy = q.point.approx.y - ring[v].y;
                if (dx * dx + dy * dy > far) continue;
                const double length = distance(q.point.approx, ring[v]);
                if (length > beyond) continue;
                if (tangent_at(q.point, v) && visible(q.point, R[v])) q.attachments.push_back({k, length});
            } else if (tangent_at(q.point, v) && visible(q.point, R[v])) {
                q.attachments.push_back({k, distance(q.point.approx, ring[v])});
            }
        }
        return q;
    }

    // Targets of one-to-many queries (passage crossing points, asked again and again) keep
    // their attachments: the same Site always gets the same Query.
    using SiteKey = std::array<std::uint64_t, 5>;
    static SiteKey key_of(const Site& site) {
        const double values[5] = {site.a.x, site.a.y, site.b.x, site.b.y, site.t};
        SiteKey key;
        for (int i = 0; i < 5; ++i) std::memcpy(&key[i], &values[i], sizeof(double));
        return key;
    }
    static constexpr std::size_t target_cache_limit = 1024;
    mutable std::mutex target_mutex;
    mutable std::map<SiteKey, Query> target_cache;  // entries are never erased or changed

    const Query& prepared_target(const Site& site, Query& storage, bool cache) const {
        if (!cache) {
            storage = prepare(site);
            return storage;
        }
        const SiteKey key = key_of(site);
        {
            std::lock_guard<std::mutex> lock(target_mutex);
            const auto found = target_cache.find(key);
            if (found != target_cache.end()) return found->second;
        }
        Query q = prepare(site);
        std::lock_guard<std::mutex> lock(target_mutex);
        if (target_cache.size() >= target_cache_limit) {
            storage = std::move(q);
            return storage;
        }
        return target_cache.emplace(key, std::move(q)).first->second;
    }

    bool visible(const Query& s, const Query& t) const {
        if (s.location == PointLocation::outside || t.location == PointLocation::outside) return false;
        return visible(s.point, t.point);
    }

    struct Tree {
        std::vector<double> dist;
        std::vector<std::size_t> pred;  // node index, or none
    };
    // Sources of shortest_path_reusing_source: the query and its full tree.
    struct SourceEntry {
        Query source;
        Tree tree;
    };
    static constexpr std::size_t source_cache_limit = 64;
    mutable std::map<SiteKey, std::shared_ptr<const SourceEntry>> source_cache;  // under target_mutex
    static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

    // Dijkstra from the source. With `targets` (and `bounds`, an upper bound of each
    // target's result, e.g. its direct distance), it stops as soon as the result of every
    // target is decided: when all nodes the targets attach to are settled, or when the
    // smallest key left exceeds every target's best length so far (any unsettled node
    // then ends at least that far, so cannot win or tie). Settled nodes get the same
    // distance and predecessor as in a full run; finish() picks the same node.
    //
    // With `lazy_source`, source.attachments is ignored: the source is attached lazily.
    // Each node gets a candidate entry keyed by its distance from the source, popped in
    // the order a full run would pop its attachment; the visibility test is made only
    // then, and only when nothing reached the node more cheaply before (then the
    // attachment cannot matter). On ties the candidate pops first and, when visible,
    // takes over the node as the attachment would have in a full run.
    Tree dijkstra(const Query& source, const std::vector<const Query*>* targets = nullptr,
                  std::vector<double> bounds = {}, const XP* lazy_source = nullptr) const {
        if (!targets || targets->empty()) return dijkstra_full(source);
        Tree tree{std::vector<double>(nodes.size(), infinity), std::vector<std::size_t>(nodes.size(), none)};
        // Per node, the (target, attachment length) pairs that end there, as linked lists.
        std::vector<std::uint32_t> head(nodes.size(), std::numeric_limits<std::uint32_t>::max());
        struct Link {
            std::uint32_t next;
            std::uint32_t target;
            double length;
        };
        std::vector<Link> links;
        std::size_t remaining = 0;
        for (std::size_t t = 0; t < targets->size(); ++t) {
            for (const auto& a : (*targets)[t]->attachments) {
                if (head[a.node] == std::numeric_limits<std::uint32_t>::max()) ++remaining;
                links.push_back({head[a.node], static_cast<std::uint32_t>(t), a.length});
                head[a.node] = static_cast<std::uint32_t>(links.size() - 1);
            }
        }
        double worst = 0;
        for (double b : bounds) worst = std::max(worst, b);
        using Entry = std::tuple<double, std::size_t, int>;  // key, node, 0: candidate attachment
        std::vector<Entry> entries;
        std::vector<char> same;
        if (lazy_source) {
            const XP& s = *lazy_source;
            same.assign(nodes.size(), 0);
            // distance() is within two ulps: a squared length this far above worst² is surely longer.
            const double far = worst < infinity ? worst * worst * (1 + 1e-6) : infinity;
            for (std::size_t k = 0; k < nodes.size(); ++k) {
                const std::size_t v = nodes[k];
                same[k] = equal(R[v], s);
                if (same[k]) {
                    entries.emplace_back(0.0, k, 0);
                    continue;
                }
                const double dx = s.approx.x - ring[v].x, dy = s.approx.y - ring[v].y;
                if (dx * dx + dy * dy > far) continue;
                const double length = distance(s.approx, ring[v]);
                if (length <= worst) entries.emplace_back(length, k, 0);
            }
        } else {
            for (const auto& a : source.attachments) {
                if (a.length < tree.dist[a.node]) {
                    tree.dist[a.node] = a.length;
                    entries.emplace_back(a.length, a.node, 1);
                }
            }
        }
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap(std::greater<Entry>(),
                                                                                  std::move(entries));
        std::vector<char> settled(nodes.size(), 0);
        while (!heap.empty() && remaining > 0) {
            const auto [d, k, kind] = heap.top();
            if (d > worst) break;
            heap.pop();
            if (settled[k]) continue;
            if (kind == 0) {
                if (tree.dist[k] < d) continue;  // reached more cheaply: the attachment cannot matter
                const std::size_t v = nodes[k];
                if (!same[k] && !(tangent_at(*lazy_source, v) && visible(*lazy_source, R[v]))) continue;
                tree.dist[k] = d;
                tree.pred[k] = none;
            } else if (d > tree.dist[k]) {
                continue;
            }
            settled[k] = 1;
            if (head[k] != std::numeric_limits<std::uint32_t>::max()) {
                --remaining;
                bool changed = false;
                for (std::uint32_t l = head[k]; l != std::numeric_limits<std::uint32_t>::max(); l = links[l].next) {
                    const double through = d + links[l].length;
                    if (through < bounds[links[l].target]) {
                        bounds[links[l].target] = through;
                        changed = true;
                    }
                }
                if (changed) {
                    worst = 0;
                    for (double b : bounds) worst = std::max(worst, b);
                }
            }
            for (const auto& [m, w] : adjacency[k]) {
                if (d + w < tree.dist[m]) {
                    tree.dist[m] = d + w;
                    tree.pred[m] = k;
                    heap.push({d + w, m, 1});
                }
            }
        }
        return tree;
    }

    // A full run, or one that stops once the smallest key left exceeds `limit` (the nodes
    // settled by then are those of a full run, with the same distances and predecessors).
    Tree dijkstra_full(const Query& source, double limit = infinity) const {
        Tree tree{std::vector<double>(nodes.size(), infinity), std::vector<std::size_t>(nodes.size(), none)};
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
        for (const auto& a : source.attachments) {
            if (a.length < tree.dist[a.node]) {
                tree.dist[a.node] = a.length;
                heap.push({a.length, a.node});
            }
        }
        while (!heap.empty()) {
            const auto [d, k] = heap.top();
            if (d > limit) break;
            heap.pop();
            if (d > tree.dist[k]) continue;
            for (const auto& [m, w] : adjacency[k]) {
                if (d + w < tree.dist[m]) {
                    tree.dist[m] = d + w;
                    tree.pred[m] = k;
                    heap.push({d + w, m});
                }
            }
        }
        return tree;
    }

    std::optional<PolygonPath> finish(const Query& s, const Query& t, const Tree& tree, bool direct) const {
        if (s.location == PointLocation::outside || t.location == PointLocation::outside) return std::nullopt;
        double best = direct ? distance(s.point.approx, t.point.approx) : infinity;
        std::size_t via = none;
        for (const auto& a : t.attachments) {
            const double d = tree.dist[a.node] + a.length;
            if (d < best) {
                best = d;
                via = a.node;
            }
        }
        if (best == infinity) return std::nullopt;
        PolygonPath path;
        path.length = best;
        std::vector<LocalPoint> reversed{t.point.approx};
        for (std::size_t k = via; k != none; k = tree.pred[k]) {
            const LocalPoint p = ring[nodes[k]];
            if (p != reversed.back()) reversed.push_back(p);
        }
        if (s.point.approx != reversed.back() || reversed.size() == 1) reversed.push_back(s.point.approx);
        path.points.assign(reversed.rbegin(), reversed.rend());
        return path;
    }

    std::vector<std::optional<PolygonPath>> one_to_many(const Site& from, const std::vector<Site>& targets,
                                                        bool cache) const;
    std::optional<PolygonPath> one_to_one(const Site& from, const Site& to, bool reuse_source = false) const;
    void build(const std::vector<LocalPoint>& input);
};

void PolygonShortestPaths::Impl::build(const std::vector<LocalPoint>& input) {
    for (const auto& p : input)
        if (ring.empty() || ring.back() != p) ring.push_back(p);
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3) {
        ring.clear();
        return;
    }
    std::vector<Point> points;
    points.reserve(ring.size());
    for (const auto& p : ring) points.emplace_back(p.x, p.y);

    // Orientation at the lexicographically smallest vertex (a convex hull vertex).
    std::size_t m = 0;
    for (std::size_t i = 1; i < ring.size(); ++i)
        if (CGAL::compare_xy(points[i], points[m]) == CGAL::SMALLER) m = i;
    auto turn = CGAL::orientation(points[prev(m)], points[m], points[next(m)]);
    if (turn == CGAL::COLLINEAR) {
        double twice_area = 0;
        for (std::size_t i = 0; i < ring.size(); ++i)
            twice_area += ring[i].x * ring[next(i)].y - ring[next(i)].x * ring[i].y;
        turn = twice_area > 0 ? CGAL::LEFT_TURN : (twice_area < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
    }
    bool all_collinear = true;
    for (std::size_t i = 2; i < ring.size() && all_collinear; ++i)
        all_collinear = CGAL::collinear(points[0], points[1], points[i]);
    if (turn == CGAL::COLLINEAR || all_collinear) {
        ring.clear();
        return;
    }
    if (turn == CGAL::RIGHT_TURN) {
        std::reverse(ring.begin(), ring.end());
        std::reverse(points.begin(), points.end());
    }
    valid = true;
    simple = CGAL::is_simple_2(points.begin(), points.end(), Kernel());
    R.reserve(ring.size());
    for (const auto& p : ring) R.push_back(make_point(p));
    for (std::size_t i = 0; i < ring.size(); ++i) edge_boxes.push_back(join(box_of(R[i]), box_of(R[next(i)])));
    build_grid();

    // Groups of vertices at the same location (pinches).
    std::vector<std::size_t> order(ring.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return ring[a].x != ring[b].x ? ring[a].x < ring[b].x : ring[a].y < ring[b].y;
    });
    by_position = order;
    group.assign(ring.size(), 0);
    shared.assign(ring.size(), false);
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k == 0 || ring[order[k]] != ring[order[k - 1]]) group_members.emplace_back();
        group[order[k]] = static_cast<int>(group_members.size() - 1);
        group_members.back().push_back(order[k]);
    }
    for (std::size_t i = 0; i < ring.size(); ++i) shared[i] = group_members[group[i]].size() > 1;

    // Nodes: reflex vertices, spikes, and one vertex of every shared location.
    std::vector<bool> group_taken(group_members.size(), false);
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (shared[i]) {
            if (!group_taken[group[i]]) nodes.push_back(i);
            group_taken[group[i]] = true;
            ++reflex;
            continue;
        }
        const Point& u = points[prev(i)];
        const Point& v = points[i];
        const Point& w = points[next(i)];
        const auto o = CGAL::orientation(u, v, w);
        if (o == CGAL::RIGHT_TURN || (o == CGAL::COLLINEAR && !CGAL::collinear_are_ordered_along_line(u, v, w))) {
            nodes.push_back(i);
            ++reflex;
        }
    }
    adjacency.resize(nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a) {
        for (std::size_t b = a + 1; b < nodes.size(); ++b) {
            const std::size_t va = nodes[a], vb = nodes[b];
            if (!tangent_at(R[va], vb) || !tangent_at(R[vb], va)) continue;
            if (!visible(R[va], R[vb])) continue;
            const double w = distance(ring[va], ring[vb]);
            adjacency[a].push_back({b, w});
            adjacency[b].push_back({a, w});
            ++edge_count;
        }
    }
}

void PolygonShortestPaths::Impl::build_grid() {
    Box all = edge_boxes.front();
    for (const auto& b : edge_boxes) all = join(all, b);
    const double n = static_cast<double>(size());
    const double width = all.xmax - all.xmin, height = all.ymax - all.ymin;
    // About one cell per edge; small rings get a single cell.
    double side = size() <= 16 ? 2 * std::max(width, height) : std::sqrt(width * height / n);
    if (!(side > 0) || !std::isfinite(side)) side = std::max(width, height);
    if (!(side > 0) || !std::isfinite(side)) side = 1.0;
    int exponent = 0;
    std::frexp(side, &exponent);
    exponent = std::clamp(exponent, -40, 900);
    // At most 4n + 16 cells, and at most 16n + 256 (edge, cell) entries: many long
    // diagonal edges would otherwise be listed in O(n) cells each.
    for (;; ++exponent) {
        cell = std::ldexp(1.0, exponent);
        inv_cell = std::ldexp(1.0, -exponent);
        base_x = std::floor(all.xmin * inv_cell);
        base_y = std::floor(all.ymin * inv_cell);
        const double cx = std::floor(all.xmax * inv_cell) - base_x + 1;
        const double cy = std::floor(all.ymax * inv_cell) - base_y + 1;
        if (cx * cy > 4 * n + 16 && exponent < 1000) continue;
        nx = static_cast<int>(cx);
        ny = static_cast<int>(cy);
        if (exponent >= 1000) break;
        double entries = 0;
        for (const auto& b : edge_boxes)
            entries += static_cast<double>(cell_x(b.xmax) - cell_x(b.xmin) + 1) * (cell_y(b.ymax) - cell_y(b.ymin) + 1);
        if (entries <= 16 * n + 256 || nx * ny == 1) break;
    }
    const double magnitude = std::max({std::abs(all.xmin), std::abs(all.xmax), std::abs(all.ymin), std::abs(all.ymax)});
    narrowing = cell > 1e-9 * magnitude;
    edge_cells.resize(size());
    cell_start.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) + 1, 0);
    for (std::size_t i = 0; i < size(); ++i) {
        const Box& b = edge_boxes[i];
        edge_cells[i] = {cell_x(b.xmin), cell_x(b.xmax), cell_y(b.ymin), cell_y(b.ymax)};
        const CellRange& r = edge_cells[i];
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x) ++cell_start[static_cast<std::size_t>(y) * nx + x + 1];
    }
    for (std::size_t k = 1; k < cell_start.size(); ++k) cell_start[k] += cell_start[k - 1];
    cell_edges.resize(cell_start.back());
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < size(); ++i) {
        const CellRange& r = edge_cells[i];
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                cell_edges[fill[static_cast<std::size_t>(y) * nx + x]++] = static_cast<std::uint32_t>(i);
    }
}

PolygonShortestPaths::PolygonShortestPaths(const std::vector<LocalPoint>& ring) : impl_(std::make_unique<Impl>()) {
    impl_->build(ring);
}
PolygonShortestPaths::~PolygonShortestPaths() = default;
PolygonShortestPaths::PolygonShortestPaths(PolygonShortestPaths&&) noexcept = default;
PolygonShortestPaths& PolygonShortestPaths::operator=(PolygonShortestPaths&&) noexcept = default;

bool PolygonShortestPaths::valid() const noexcept { return impl_->valid; }
bool PolygonShortestPaths::is_simple() const noexcept { return impl_->simple; }
const std::vector<LocalPoint>& PolygonShortestPaths::ring() const noexcept { return impl_->ring; }
std::size_t PolygonShortestPaths::reflex_vertex_count() const noexcept { return impl_->reflex; }
std::size_t PolygonShortestPaths::visibility_edge_count() const noexcept { return impl_->edge_count; }

PointLocation PolygonShortestPaths::locate(const Site& site) const { return impl_->locate(make_point(site)); }

bool PolygonShortestPaths::bends_at(const Site& previous, LocalPoint vertex, const Site& next) const {
    const auto& im = *impl_;
    if (!im.valid) return false;
    const auto less = [&](std::size_t i, LocalPoint p) {
        const LocalPoint& r = im.ring[i];
        return r.x != p.x ? r.x < p.x : r.y < p.y;
    };
    const auto first = std::lower_bound(im.by_position.begin(), im.by_position.end(), vertex, less);
    if (first == im.by_position.end() || !(im.ring[*first] == vertex)) return false;  // not a vertex
    return im.bends_at(make_point(previous), *first, make_point(next));
}

bool PolygonShortestPaths::visible(const Site& from, const Site& to) const {
    return impl_->visible(make_point(from), make_point(to));
}

std::optional<PolygonPath> PolygonShortestPaths::shortest_path(const Site& from, const Site& to) const {
    return impl_->one_to_one(from, to);
}

std::optional<PolygonPath> PolygonShortestPaths::shortest_path_reusing_source(const Site& from,
                                                                             const Site& to) const {
    return impl_->one_to_one(from, to, true);
}

std::vector<std::optional<PolygonPath>> PolygonShortestPaths::shortest_paths(
    const Site& from, const std::vector<Site>& targets) const {
    return impl_->one_to_many(from, targets, true);
}

std::vector<std::optional<PolygonPath>> PolygonShortestPaths::Impl::one_to_many(const Site& from,
                                                                               const std::vector<Site>& targets,
                                                                               bool cache) const {
    const auto& im = *this;
    std::vector<std::optional<PolygonPath>> result;
    result.reserve(targets.size());
    const auto from_point = make_point(from);
    const auto from_location = im.locate(from_point);
    if (from_location == PointLocation::outside) {
        result.resize(targets.size());
        return result;
    }
    // Targets first: their direct distances bound the results, so the source need not be
    // attached to nodes farther than the largest bound (a path through such a node is at
    // least that long: rounded sums of non-negative lengths never decrease), and Dijkstra
    // can stop early. The source is attached lazily, inside Dijkstra.
    std::vector<Query> uncached(targets.size());
    std::vector<const Query*> prepared;
    prepared.reserve(targets.size());
    for (std::size_t i = 0; i < targets.size(); ++i) prepared.push_back(&im.prepared_target(targets[i], uncached[i], cache));
    std::vector<bool> direct(targets.size(), false);
    std::vector<double> bounds(targets.size(), infinity);
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const Query& t = *prepared[i];
        if (t.location == PointLocation::outside) {  // no path: no bound needed
            bounds[i] = 0.0;
            continue;
        }
        direct[i] = im.visible(from_point, t.point);
        if (direct[i]) bounds[i] = distance(from_point.approx, t.point.approx);
    }
    Query source;
    source.point = from_point;
    source.location = from_location;
    const auto tree = im.dijkstra(source, &prepared, bounds, &from_point);
    for (std::size_t i = 0; i < targets.size(); ++i) result.push_back(im.finish(source, *prepared[i], tree, direct[i]));
    return result;
}

// One target: the source's Dijkstra runs first (bounded by the direct length when the
// target is seen directly), then the target is attached lazily. The result is the first
// attachable node in the order of (length through it, node), the order in which finish()
// would choose among all attachments, so only the nodes that could beat the best so far
// get a visibility test.
std::optional<PolygonPath> PolygonShortestPaths::Impl::one_to_one(const Site& from, const Site& to,
                                                                  bool reuse_source) const {
    std::shared_ptr<const SourceEntry> entry;
    if (reuse_source) {
        const SiteKey key = key_of(from);
        {
            std::lock_guard<std::mutex> lock(target_mutex);
            const auto found = source_cache.find(key);
            if (found != source_cache.end()) entry = found->second;
        }
        if (!entry) {
            // The full tree: the same nodes and distances as the bounded one where that
            // one settles them, so the result below is the same.
            auto fresh = std::make_shared<SourceEntry>();
            const XP point = make_point(from);
            fresh->source = prepare(point, locate(point));
            if (fresh->source.location != PointLocation::outside) fresh->tree = dijkstra_full(fresh->source);
            entry = fresh;
            std::lock_guard<std::mutex> lock(target_mutex);
            if (source_cache.size() >= source_cache_limit) source_cache.clear();
            source_cache.emplace(key, entry);
        }
    }
    const XP s = entry ? entry->source.point : make_point(from);
    const auto s_location = entry ? entry->source.location : locate(s);
    if (s_location == PointLocation::outside) return std::nullopt;
    Query t;
    t.point = make_point(to);
    t.location = locate(t.point);
    if (t.location == PointLocation::outside) return std::nullopt;
    const bool direct = visible(s, t.point);
    const double bound = direct ? distance(s.approx, t.point.approx) : infinity;
    Query bounded_source;
    Tree bounded_tree;
    if (!entry) {
        bounded_source = prepare(s, s_location, bound);
        bounded_tree = dijkstra_full(bounded_source, bound);
    }
    const Query& source = entry ? entry->source : bounded_source;
    const Tree& tree = entry ? entry->tree : bounded_tree;
    struct Candidate {
        double through;
        std::size_t node;
        double length;
        bool same;
    };
    std::vector<Candidate> candidates;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        if (!(tree.dist[k] < infinity)) continue;
        const std::size_t v = nodes[k];
        const bool same = equal(R[v], t.point);
        const double length = same ? 0.0 : distance(t.point.approx, ring[v]);
        const double through = tree.dist[k] + length;
        if (!(through < bound)) continue;  // the direct path wins (or nothing can)
        candidates.push_back({through, k, length, same});
    }
    // In (through, node) order, lazily: usually the first one or two are attachable.
    const auto later = [](const Candidate& a, const Candidate& b) {
        return a.through != b.through ? a.through > b.through : a.node > b.node;
    };
    std::make_heap(candidates.begin(), candidates.end(), later);
    while (!candidates.empty()) {
        std::pop_heap(candidates.begin(), candidates.end(), later);
        const Candidate c = candidates.back();
        candidates.pop_back();
        const std::size_t v = nodes[c.node];
        if (c.same || (tangent_at(t.point, v) && visible(t.point, R[v]))) {
            t.attachments.push_back({c.node, c.length});
            break;
        }
    }
    return finish(source, t, tree, direct);
}

std::vector<std::optional<PolygonPath>> PolygonShortestPaths::all_pairs(const std::vector<Site>& sites) const {
    const auto& im = *impl_;
    const std::size_t n = sites.size();
    std::vector<Impl::Query> queries;
    queries.reserve(n);
    for (const auto& site : sites) queries.push_back(im.prepare(site));
    {
        // The sites of a cost table are the usual targets of later one-to-many queries.
        std::lock_guard<std::mutex> lock(im.target_mutex);
        for (std::size_t i = 0; i < n && im.target_cache.size() < Impl::target_cache_limit; ++i)
            im.target_cache.emplace(Impl::key_of(sites[i]), queries[i]);
    }
    std::vector<std::optional<PolygonPath>> result(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        if (queries[i].location == PointLocation::outside) continue;
        const auto tree = im.dijkstra(queries[i]);
        for (std::size_t j = i; j < n; ++j) {
            const bool direct = i == j || im.visible(queries[i], queries[j]);
            auto path = im.finish(queries[i], queries[j], tree, direct);
            if (path && j != i) {
                PolygonPath back{path->length, {path->points.rbegin(), path->points.rend()}};
                result[j * n + i] = std::move(back);
            }
            result[i * n + j] = std::move(path);
        }
    }
    return result;
}

}  // namespace osmag::geometry
