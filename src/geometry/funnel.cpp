#include "osmag/geometry/funnel.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "osmag/geometry/kernel.hpp"
#include "site_predicates.hpp"

namespace osmag::geometry {

namespace {

using namespace detail;

struct FaceInfo {
    int nesting = -1;
    std::int32_t index = -1;
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using FaceBaseInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBaseInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// A simple ring has no crossing constraints; anything else throws rather than constructing
// (inexact) intersection points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds,
                                                        CGAL::No_constraint_intersection_requiring_constructions_tag>;

Point to_point(LocalPoint p) { return {p.x, p.y}; }

bool same(LocalPoint a, LocalPoint b) { return a.x == b.x && a.y == b.y; }

bool less(LocalPoint a, LocalPoint b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

/// q strictly between p and r on their segment (exact).
bool strictly_inside_segment(LocalPoint p, LocalPoint q, LocalPoint r) {
    const Point a = to_point(p), b = to_point(q), c = to_point(r);
    if (a == b || b == c || CGAL::orientation(a, b, c) != CGAL::COLLINEAR) return false;
    return CGAL::collinear_are_strictly_ordered_along_line(a, b, c);
}

}  // namespace

struct ConvexCells::Impl {
    bool valid = false;
    std::vector<LocalPoint> vertices;
    // Cells (convex, counter-clockwise): vertices cell_vertices[cell_begin[c] .. cell_begin[c+1]).
    std::vector<std::uint32_t> cell_begin, cell_vertices;
    std::vector<std::array<double, 4>> boxes;  // per cell: min x, min y, max x, max y
    // Dual tree rooted at cell 0: parent, depth, and the edge to the parent as the cell's
    // own counter-clockwise edge from → to (vertex indices).
    std::vector<std::int32_t> parent;
    std::vector<std::uint32_t> depth;
    std::vector<std::array<std::uint32_t, 2>> parent_edge;
    std::vector<std::uint32_t> edge_cell;  // ring edge i (vertex i → i+1): its cell
    std::vector<std::pair<LocalPoint, std::uint32_t>> sorted;  // vertex lookup by position

    std::optional<std::uint32_t> vertex_index(LocalPoint p) const {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), p,
                                         [](const auto& e, LocalPoint q) { return less(e.first, q); });
        if (it == sorted.end() || !same(it->first, p)) return std::nullopt;
        return it->second;
    }

    void build(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep);
};

void ConvexCells::Impl::build(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep_points) {
    if (ring.size() < 3) return;
    {
        std::vector<Point> points;
        points.reserve(ring.size());
        for (const auto& p : ring) points.push_back(to_point(p));
        if (!CGAL::is_simple_2(points.begin(), points.end(), Kernel()) ||
            CGAL::orientation_2(points.begin(), points.end(), Kernel()) != CGAL::COUNTERCLOCKWISE)
            return;
    }
    // Points to keep that are not ring vertices already (usually none).
    std::vector<LocalPoint> ring_sorted = ring;
    std::sort(ring_sorted.begin(), ring_sorted.end(), less);
    std::vector<LocalPoint> keep = keep_points;
    std::sort(keep.begin(), keep.end(), less);
    keep.erase(std::unique(keep.begin(), keep.end(), same), keep.end());
    std::vector<LocalPoint> extra;
    for (const auto& k : keep)
        if (!std::binary_search(ring_sorted.begin(), ring_sorted.end(), k, less)) extra.push_back(k);
    const auto kept = [&](LocalPoint p) {
        return std::binary_search(keep.begin(), keep.end(), p, less);
    };
    // Insert kept points lying inside an edge, then drop unkept vertices inside straight runs.
    std::vector<LocalPoint> with;
    with.reserve(ring.size() + keep.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const LocalPoint a = ring[i], b = ring[(i + 1) % ring.size()];
        with.push_back(a);
        std::vector<LocalPoint> inside;
        for (const auto& k : extra)
            if (strictly_inside_segment(a, k, b)) inside.push_back(k);
        std::sort(inside.begin(), inside.end(), [&](LocalPoint p, LocalPoint q) {
            return std::abs(p.x - a.x) + std::abs(p.y - a.y) < std::abs(q.x - a.x) + std::abs(q.y - a.y);
        });
        inside.erase(std::unique(inside.begin(), inside.end(), same), inside.end());
        with.insert(with.end(), inside.begin(), inside.end());
    }
    // A stack pass drops collinear vertices; the ring is simple, so the run structure is
    // plain (no spikes), and the wrap-around is handled by a second look at the start.
    std::vector<LocalPoint> cleaned;
    for (const auto& p : with) {
        while (cleaned.size() >= 2 && !kept(cleaned.back()) &&
               strictly_inside_segment(cleaned[cleaned.size() - 2], cleaned.back(), p))
            cleaned.pop_back();
        cleaned.push_back(p);
    }
    bool changed = true;
    while (changed && cleaned.size() > 3) {
        changed = false;
        const std::size_t n = cleaned.size();
        if (!kept(cleaned[n - 1]) && strictly_inside_segment(cleaned[n - 2], cleaned[n - 1], cleaned[0])) {
            cleaned.pop_back();
            changed = true;
        } else if (!kept(cleaned[0]) && strictly_inside_segment(cleaned[n - 1], cleaned[0], cleaned[1])) {
            cleaned.erase(cleaned.begin());
            changed = true;
        }
    }
    if (cleaned.size() < 3) return;
    vertices = std::move(cleaned);
    const std::size_t n = vertices.size();

    Cdt cdt;
    std::vector<Cdt::Vertex_handle> handles(n);
    try {
        for (std::size_t i = 0; i < n; ++i) {
            handles[i] = cdt.insert(to_point(vertices[i]));
            handles[i]->info() = static_cast<std::uint32_t>(i);
        }
        if (cdt.number_of_vertices() != n) return;  // repeated positions
        for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
    } catch (const std::exception&) {
        return;
    }
    if (cdt.number_of_vertices() != n) return;  // a constraint passed through another vertex
    // Nesting levels from the infinite face: the inside of a simple ring is level 1.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
    std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
    std::deque<std::pair<Cdt::Face_handle, int>> next_level;
    while (!queue.empty()) {
        while (!queue.empty()) {
            auto [f, level] = queue.front();
            queue.pop_front();
            if (f->info().nesting != -1) continue;
            f->info().nesting = level;
            for (int k = 0; k < 3; ++k) {
                auto g = f->neighbor(k);
                if (g->info().nesting != -1) continue;
                if (cdt.is_constrained({f, k})) next_level.push_back({g, level + 1});
                else queue.push_back({g, level});
            }
        }
        std::swap(queue, next_level);
    }
    std::int32_t count = 0;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (f->info().nesting == 1) f->info().index = count++;
        else if (f->info().nesting != 0) return;  // cannot happen for a simple ring
    }
    if (count != static_cast<std::int32_t>(n - 2)) return;
    // Half-edges of the triangles: 3t + k runs from vertex k to vertex k + 1 of triangle t.
    const std::size_t nh = 3 * static_cast<std::size_t>(count);
    std::vector<std::uint32_t> from(nh), to(nh);
    std::vector<std::int64_t> twin(nh, -1);
    std::vector<std::uint32_t> next(nh), previous(nh);
    std::vector<std::array<std::int32_t, 3>> neighbour(count);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        const std::int32_t t = f->info().index;
        if (t < 0) continue;
        for (int k = 0; k < 3; ++k) {
            const std::size_t h = 3 * static_cast<std::size_t>(t) + k;
            from[h] = f->vertex(k)->info();
            to[h] = f->vertex((k + 1) % 3)->info();
            next[h] = static_cast<std::uint32_t>(3 * t + (k + 1) % 3);
            previous[h] = static_cast<std::uint32_t>(3 * t + (k + 2) % 3);
            // The edge k → k+1 is opposite vertex k + 2.
            const auto g = f->neighbor((k + 2) % 3);
            neighbour[t][k] = cdt.is_infinite(g) || g->info().index < 0 ? -1 : g->info().index;
        }
    }
    for (std::size_t h = 0; h < nh; ++h) {
        const std::int32_t u = neighbour[h / 3][h % 3];
        if (u < 0) {
            if ((from[h] + 1) % n != to[h]) return;  // a boundary edge that is no ring edge
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::size_t g = 3 * static_cast<std::size_t>(u) + k;
            if (from[g] == to[h] && to[g] == from[h]) twin[h] = static_cast<std::int64_t>(g);
        }
        if (twin[h] < 0) return;
    }
    // Hertel–Mehlhorn: drop each diagonal whose removal keeps both of its ends convex (a
    // straight angle counts as convex). Fewer, convex cells: fewer portals to pull through.
    std::vector<bool> removed(nh, false);
    const auto convex = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return orientation_sign(vertices[a], vertices[b], vertices[c]) >= 0;
    };
    for (std::size_t h = 0; h < nh; ++h) {
        if (twin[h] < 0 || removed[h]) continue;
        const auto g = static_cast<std::size_t>(twin[h]);
        // h: x → y in its cell, g: y → x in the other.
        const std::uint32_t x = from[h], y = to[h];
        if (!convex(from[previous[h]], x, to[next[g]]) || !convex(from[previous[g]], y, to[next[h]])) continue;
        next[previous[h]] = next[g];
        previous[next[g]] = previous[h];
        next[previous[g]] = next[h];
        previous[next[h]] = previous[g];
        removed[h] = removed[g] = true;
    }
    // The cells: cycles of the half-edges left.
    std::vector<std::int32_t> cell_of(nh, -1);
    cell_begin.push_back(0);
    for (std::size_t h = 0; h < nh; ++h) {
        if (removed[h] || cell_of[h] >= 0) continue;
        const auto c = static_cast<std::int32_t>(cell_begin.size() - 1);
        double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
        std::size_t e = h;
        do {
            cell_of[e] = c;
            cell_vertices.push_back(from[e]);
            const auto& p = vertices[from[e]];
            min_x = std::min(min_x, p.x);
            min_y = std::min(min_y, p.y);
            max_x = std::max(max_x, p.x);
            max_y = std::max(max_y, p.y);
            e = next[e];
        } while (e != h && cell_vertices.size() <= nh);
        if (e != h) return;
        cell_begin.push_back(static_cast<std::uint32_t>(cell_vertices.size()));
        boxes.push_back({min_x, min_y, max_x, max_y});
    }
    const std::size_t cells = boxes.size();
    edge_cell.assign(n, 0);
    std::vector<std::vector<std::uint32_t>> diagonals(cells);  // kept half-edges with a twin, per cell
    for (std::size_t h = 0; h < nh; ++h) {
        if (removed[h]) continue;
        if (twin[h] < 0) edge_cell[from[h]] = static_cast<std::uint32_t>(cell_of[h]);
        else diagonals[cell_of[h]].push_back(static_cast<std::uint32_t>(h));
    }
    // Dual tree, breadth first from cell 0.
    parent.assign(cells, -1);
    depth.assign(cells, 0);
    parent_edge.assign(cells, {0, 0});
    std::vector<bool> seen(cells, false);
    std::vector<std::uint32_t> order{0};
    seen[0] = true;
    for (std::size_t q = 0; q < order.size(); ++q) {
        const std::uint32_t c = order[q];
        for (const std::uint32_t h : diagonals[c]) {
            const auto g = static_cast<std::size_t>(twin[h]);
            const auto u = static_cast<std::uint32_t>(cell_of[g]);
            if (seen[u]) continue;
            seen[u] = true;
            parent[u] = static_cast<std::int32_t>(c);
            depth[u] = depth[c] + 1;
            parent_edge[u] = {from[g], to[g]};
            order.push_back(u);
        }
    }
    if (order.size() != cells) return;
    sorted.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) sorted.push_back({vertices[i], i});
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return less(a.first, b.first); });
    valid = true;
}

ConvexCells::ConvexCells(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep)
    : impl_(std::make_unique<Impl>()) {
    impl_->build(ring, keep);
    if (!impl_->valid) *impl_ = Impl{};
}
ConvexCells::~ConvexCells() = default;
ConvexCells::ConvexCells(ConvexCells&&) noexcept = default;
ConvexCells& ConvexCells::operator=(ConvexCells&&) noexcept = default;

bool ConvexCells::valid() const noexcept { return impl_->valid; }
std::size_t ConvexCells::cell_count() const noexcept { return impl_->boxes.size(); }
const std::vector<LocalPoint>& ConvexCells::vertices() const noexcept { return impl_->vertices; }
std::vector<std::uint32_t> ConvexCells::cell(std::uint32_t c) const {
    const auto& im = *impl_;
    return {im.cell_vertices.begin() + im.cell_begin.at(c), im.cell_vertices.begin() + im.cell_begin.at(c + 1)};
}

std::optional<std::uint32_t> ConvexCells::locate(const Site& site) const {
    const auto& im = *impl_;
    if (!im.valid) return std::nullopt;
    const XP p = make_point(site);
    const LocalPoint a = site.a, b = site.is_point() ? a : site.b;
    const double min_x = std::min(a.x, b.x), max_x = std::max(a.x, b.x);
    const double min_y = std::min(a.y, b.y), max_y = std::max(a.y, b.y);
    for (std::uint32_t c = 0; c < im.boxes.size(); ++c) {
        const auto& box = im.boxes[c];
        // The site lies in the box of its segment: a cell whose box misses that box
        // cannot hold it.
        if (max_x < box[0] || min_x > box[2] || max_y < box[1] || min_y > box[3]) continue;
        const std::uint32_t begin = im.cell_begin[c], end = im.cell_begin[c + 1];
        bool inside = true;
        for (std::uint32_t k = begin; k < end && inside; ++k) {
            const std::uint32_t u = im.cell_vertices[k], v = im.cell_vertices[k + 1 < end ? k + 1 : begin];
            inside = orient(make_point(im.vertices[u]), make_point(im.vertices[v]), p) != CGAL::RIGHT_TURN;
        }
        if (inside) return c;
    }
    return std::nullopt;
}

std::optional<ConvexCells::BoundaryEdge> ConvexCells::boundary_edge(LocalPoint a,
                                                                                     LocalPoint b) const {
    const auto& im = *impl_;
    if (!im.valid) return std::nullopt;
    const auto ia = im.vertex_index(a), ib = im.vertex_index(b);
    if (!ia || !ib) return std::nullopt;
    const std::size_t n = im.vertices.size();
    std::uint32_t from;
    if ((*ia + 1) % n == *ib) from = *ia;
    else if ((*ib + 1) % n == *ia) from = *ib;
    else return std::nullopt;
    // Walking out through the cell's edge from → to (counter-clockwise): `to` is on the left.
    return BoundaryEdge{im.edge_cell[from],
                        {im.vertices[(from + 1) % n], im.vertices[from]}};
}

void ConvexCells::append_portals(std::uint32_t from, std::uint32_t to, std::vector<Portal>& portals) const {
    const auto& im = *impl_;
    // Leaving cell c for its parent through c's edge u → v: v on the left.
    const auto up = [&](std::uint32_t c) {
        const auto& e = im.parent_edge[c];
        return Portal{im.vertices[e[1]], im.vertices[e[0]]};
    };
    const auto down = [&](std::uint32_t c) {  // from the parent into c: the other way round
        const auto& e = im.parent_edge[c];
        return Portal{im.vertices[e[0]], im.vertices[e[1]]};
    };
    thread_local std::vector<std::uint32_t> descent;  // from `to` up to the common ancestor (exclusive)
    descent.clear();
    std::uint32_t x = from, y = to;
    while (im.depth[x] > im.depth[y]) {
        portals.push_back(up(x));
        x = static_cast<std::uint32_t>(im.parent[x]);
    }
    while (im.depth[y] > im.depth[x]) {
        descent.push_back(y);
        y = static_cast<std::uint32_t>(im.parent[y]);
    }
    while (x != y) {
        portals.push_back(up(x));
        x = static_cast<std::uint32_t>(im.parent[x]);
        descent.push_back(y);
        y = static_cast<std::uint32_t>(im.parent[y]);
    }
    for (auto it = descent.rbegin(); it != descent.rend(); ++it) portals.push_back(down(*it));
}

std::optional<std::vector<LocalPoint>> ConvexCells::shortest_path(const Site& from, std::uint32_t from_cell,
                                                                  const Site& to, std::uint32_t to_cell) const {
    thread_local std::vector<Portal> portals;
    portals.clear();
    append_portals(from_cell, to_cell, portals);
    const auto pulled = pull_string(from, portals, to, {});
    if (!pulled) return std::nullopt;
    std::vector<LocalPoint> points;
    points.reserve(pulled->corners.size());
    for (const auto& corner : pulled->corners) points.push_back(corner.site.approximate());
    return points;
}

// --- String pulling ---------------------------------------------------------------------------

std::optional<FunnelPath> pull_string(const Site& start, const std::vector<Portal>& portals, const Site& goal,
                                      const std::vector<std::size_t>& crossings_of) {
    const std::size_t n = portals.size();
    // Extended portals: 0 the start, 1..n the portals, n + 1 the goal. Only the start and
    // the goal can be points on segments; the loop runs on doubles for the rest.
    const XP start_point = make_point(start), goal_point = make_point(goal);
    const bool start_plain = start_point.plain(), goal_plain = goal_point.plain();
    struct Ref {
        std::size_t i;
        bool is_left;
    };
    // The extended portals' end points in doubles (the start and goal rounded; a test that
    // involves them when they are not plain is decided exactly below).
    thread_local std::vector<LocalPoint> lefts, rights;
    lefts.resize(n + 2);
    rights.resize(n + 2);
    lefts[0] = rights[0] = start_point.approx;
    lefts[n + 1] = rights[n + 1] = goal_point.approx;
    for (std::size_t i = 0; i < n; ++i) {
        lefts[i + 1] = portals[i].left;
        rights[i + 1] = portals[i].right;
    }
    const LocalPoint* const left_at = lefts.data();
    const LocalPoint* const right_at = rights.data();
    const bool all_plain = start_plain && goal_plain;
    const auto at = [left_at, right_at](Ref a) -> LocalPoint { return a.is_left ? left_at[a.i] : right_at[a.i]; };
    const auto special = [&](std::size_t i) { return (i == 0 && !start_plain) || (i == n + 1 && !goal_plain); };
    const auto exact_of = [&](Ref a) { return a.i == 0 ? start_point : a.i == n + 1 ? goal_point : make_point(at(a)); };
    // Orientation sign (+1 left turn, −1 right turn, 0 collinear), exact.
    const auto turn = [&](Ref a, Ref b, Ref c) {
        if (all_plain || (!special(a.i) && !special(b.i) && !special(c.i)))
            return orientation_sign(at(a), at(b), at(c));
        const auto o = orient(exact_of(a), exact_of(b), exact_of(c));
        return o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0);
    };
    const auto coincide = [&](Ref a, Ref b) {
        if (all_plain || (!special(a.i) && !special(b.i))) {
            const LocalPoint p = at(a), q = at(b);
            return p.x == q.x && p.y == q.y;
        }
        return equal(exact_of(a), exact_of(b));
    };
    FunnelPath path;
    path.corners.reserve(16);
    path.corners.push_back({start, 0});
    Ref last_corner{0, true};
    const auto add_corner = [&](Ref c) {
        if (coincide(c, last_corner)) {
            // The same point again: it is an end point of this portal too.
            if (path.corners.size() > 1) path.corners.back().portal = c.i;
            return;
        }
        path.corners.push_back({c.i == 0 ? start : c.i == n + 1 ? goal : Site::point(at(c)), c.i});
        last_corner = c;
    };
    // The funnel as a deque (Lee and Preparata): left chain deque[lo..apex] (its tail at
    // lo), right chain deque[apex..hi) (its tail at hi − 1). Walking out from the apex the
    // left chain turns left at every point and the right chain right; each is the shortest
    // path from the apex to its tail. A new end point pops the tail of its chain while the
    // chain would not bend around it; a chain popped down to the apex is checked against
    // the other chain, whose points then become corners while the new point passes them.
    // Every point enters and leaves once: O(n) orientation tests.
    thread_local std::vector<Ref> funnel;  // written before read: no need to clear it
    if (funnel.size() < 2 * (n + 2) + 2) funnel.resize(2 * (n + 2) + 2, Ref{0, true});
    std::size_t lo = n + 2, hi = n + 3, apex = n + 2;
    funnel[apex] = Ref{0, true};
    const auto add_left = [&](Ref l) {
        if (coincide(l, funnel[lo])) return;  // the same point as the tail (a fan around it)
        while (lo < apex && turn(funnel[lo + 1], funnel[lo], l) <= 0) ++lo;
        if (lo == apex) {
            while (apex + 1 < hi && turn(funnel[apex], funnel[apex + 1], l) < 0) {
                ++apex;
                add_corner(funnel[apex]);
            }
            lo = apex;
        }
        funnel[--lo] = l;
    };
    const auto add_right = [&](Ref r) {
        if (coincide(r, funnel[hi - 1])) return;
        while (hi - 1 > apex && turn(funnel[hi - 2], funnel[hi - 1], r) >= 0) --hi;
        if (hi - 1 == apex) {
            while (apex > lo && turn(funnel[apex], funnel[apex - 1], r) > 0) {
                --apex;
                add_corner(funnel[apex]);
            }
            hi = apex + 1;
        }
        funnel[hi++] = r;
    };
    for (std::size_t i = 1; i <= n; ++i) {
        add_left({i, true});
        add_right({i, false});
    }
    // The goal joins the left chain, which is then the rest of the path.
    add_left({n + 1, true});
    for (std::size_t k = apex; k-- > lo;) add_corner(funnel[k]);
    if (path.corners.size() == 1) path.corners.push_back({goal, n + 1});  // start = goal: keep both ends
    path.corners.back().site = goal;
    path.corners.back().portal = n + 1;

    if (crossings_of.empty()) return path;

    thread_local std::vector<XP> left_points, right_points;
    auto& left_xp = left_points;
    auto& right_xp = right_points;
    left_xp.resize(n + 2);
    right_xp.resize(n + 2);
    left_xp[0] = right_xp[0] = start_point;
    left_xp[n + 1] = right_xp[n + 1] = goal_point;
    for (std::size_t i = 0; i < n; ++i) {
        left_xp[i + 1] = make_point(portals[i].left);
        right_xp[i + 1] = make_point(portals[i].right);
    }

    // A segment between corners may pass exactly through a portal's end point without
    // bending there. A crossing point on that segment is rounded, and the pieces from the
    // corners to it could then miss that end point on the wrong side: such end points
    // become corners too (a straight angle: the length is the same), on the segments that
    // hold a requested crossing.
    {
        std::vector<FunnelCorner> with;
        with.reserve(path.corners.size() + 4);
        std::size_t w = 0;
        for (std::size_t c = 0; c + 1 < path.corners.size(); ++c) {
            with.push_back(path.corners[c]);
            const std::size_t from = path.corners[c].portal, to = path.corners[c + 1].portal;
            while (w < crossings_of.size() && crossings_of[w] + 1 <= from) ++w;
            if (w == crossings_of.size() || crossings_of[w] + 1 >= to) continue;
            const XP p = make_point(path.corners[c].site), q = make_point(path.corners[c + 1].site);
            for (std::size_t j = from + 1; j < to; ++j)
                for (const XP* e : {&left_xp[j], &right_xp[j]}) {
                    if (equal(*e, p) || equal(*e, q) || equal(*e, make_point(with.back().site))) continue;
                    if (orient(p, q, *e) == CGAL::COLLINEAR && ordered(p, *e, q))
                        with.push_back({Site::point(e->approx), j});
                }
        }
        with.push_back(path.corners.back());
        path.corners = std::move(with);
    }

    // Crossings of the requested portals, each checked exactly against the sleeve.
    std::size_t k = 0;
    const auto& corners = path.corners;
    // The segment p → q passes through extended portals (from, to) exclusive, each closed.
    // The determinants in doubles settle nearly every test (bound as in orient(): every
    // point lies within 2⁻⁵⁰·M of its exact position); the exact predicate settles the rest.
    double m = std::max(magnitude(left_xp[0]), magnitude(left_xp[n + 1]));
    for (std::size_t j = 1; j <= n; ++j) m = std::max({m, magnitude(left_xp[j]), magnitude(right_xp[j])});
    const bool filter = m > 1e-100 && m < 1e100;
    const double bound = 1e-13 * m * m;
    // Sign of the orientation of (a, b, c): +1 left, −1 right, 0 collinear.
    const auto side = [&](const XP& a, const XP& b, const XP& c) {
        if (filter) {
            const double det = (b.approx.x - a.approx.x) * (c.approx.y - a.approx.y) -
                               (b.approx.y - a.approx.y) * (c.approx.x - a.approx.x);
            if (det > bound) return 1;
            if (det < -bound) return -1;
        }
        const auto o = orient(a, b, c);
        return o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0);
    };
    const auto passes = [&](const XP& p, const XP& q, std::size_t from, std::size_t to) {
        for (std::size_t j = from + 1; j < to; ++j) {
            const XP &l = left_xp[j], &r = right_xp[j];
            // A piece that ends at one of the portal's end points meets it there.
            if (equal(p, l) || equal(p, r) || equal(q, l) || equal(q, r)) continue;
            if (side(p, q, l) < 0 || side(p, q, r) > 0) return false;
            if (side(r, l, p) < 0 || side(r, l, q) > 0) return false;
        }
        return true;
    };
    // The path through the crossings is corner → x₁ → x₂ → … → corner: each piece is
    // checked against the portals it passes, so the check is O(n) in all.
    XP previous = make_point(corners[0].site);
    std::size_t previous_index = corners[0].portal;
    bool previous_rounded = false;  // a computed crossing point: not on the corners' segment exactly
    // Moves on to corner c; false when the piece to it starts at a rounded crossing point
    // that puts it outside the sleeve.
    const auto reach_corner = [&](std::size_t c) {
        const XP corner = make_point(corners[c].site);
        if (previous_rounded && !passes(previous, corner, previous_index, corners[c].portal)) return false;
        previous = corner;
        previous_index = corners[c].portal;
        previous_rounded = false;
        return true;
    };
    for (const std::size_t wanted : crossings_of) {
        const std::size_t j = wanted + 1;
        while (k + 1 < corners.size() && corners[k + 1].portal <= j)
            if (!reach_corner(++k)) return std::nullopt;
        FunnelCrossing crossing;
        crossing.corner = k;
        if (corners[k].portal == j) {
            crossing.s = equal(make_point(corners[k].site), left_xp[j]) ? 0.0 : 1.0;
            path.crossings.push_back(crossing);
            continue;
        }
        const XP p = make_point(corners[k].site), q = make_point(corners[k + 1].site);
        const XP &l = left_xp[j], &r = right_xp[j];
        bool rounded = false;
        // The point p itself, when it lies on the portal: its parameter from its
        // representation when it is a site of this segment, else projected (rounded).
        const auto at_p = [&] {
            const Site& at = corners[k].site;
            if (at.is_point()) {
                const LocalPoint x = at.approximate();
                if (same(x, l.approx)) return 0.0;
                if (same(x, r.approx)) return 1.0;
            }
            if (same(at.a, l.approx) && same(at.b, r.approx)) return at.t;
            if (same(at.a, r.approx) && same(at.b, l.approx) && at.t == 0.5) return 0.5;
            rounded = true;
            const double dx = r.approx.x - l.approx.x, dy = r.approx.y - l.approx.y, d2 = dx * dx + dy * dy;
            return d2 > 0 ? std::clamp(((p.approx.x - l.approx.x) * dx + (p.approx.y - l.approx.y) * dy) / d2, 0.0, 1.0)
                          : 0.0;
        };
        const auto on_l = equal(p, q) ? CGAL::COLLINEAR : orient(p, q, l);
        const auto on_r = equal(p, q) ? CGAL::COLLINEAR : orient(p, q, r);
        if (on_l == CGAL::COLLINEAR && on_r == CGAL::COLLINEAR) {
            // The piece runs along the portal (or is a point on it): it meets the portal
            // first at p, or at the portal's end point nearer to p.
            if (ordered(l, p, r)) crossing.s = at_p();
            else {
                const bool l_first = ordered(p, l, r);
                crossing.s = l_first ? 0.0 : 1.0;
            }
        } else if (on_l == CGAL::COLLINEAR) crossing.s = 0.0;
        else if (on_r == CGAL::COLLINEAR) crossing.s = 1.0;
        else {
            rounded = true;
            const LocalPoint pa = p.approx, qa = q.approx;
            const auto cross = [&](LocalPoint x) {
                return std::abs((qa.x - pa.x) * (x.y - pa.y) - (qa.y - pa.y) * (x.x - pa.x));
            };
            const double dl = cross(l.approx), dr = cross(r.approx);
            crossing.s = dl + dr > 0 ? std::clamp(dl / (dl + dr), 0.0, 1.0) : 0.5;
        }
        const Site at = crossing.s == 0.0   ? Site::point(l.approx)
                        : crossing.s == 1.0 ? Site::point(r.approx)
                                            : Site::on_segment(l.approx, r.approx, crossing.s);
        const XP x = make_point(at);
        // A piece between points exactly on the corners' segment lies on it (the funnel
        // decided it exactly); a piece that ends at a rounded crossing point is checked.
        if ((rounded || previous_rounded) && !passes(previous, x, previous_index, j)) return std::nullopt;
        previous = x;
        previous_index = j;
        previous_rounded = rounded;
        path.crossings.push_back(crossing);
    }
    for (++k; k < corners.size(); ++k)
        if (!reach_corner(k)) return std::nullopt;
    return path;
}

}  // namespace osmag::geometry
