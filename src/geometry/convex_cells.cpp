// Convex cells of a simple polygon: CGAL's constrained Delaunay triangulation of the ring,
// then Hertel–Mehlhorn (drop every diagonal whose removal keeps both of its ends convex),
// kept as flat arrays with the dual tree of the cells.
#include "osmag/geometry/convex_cells.hpp"

#include "osmag/core/binary.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "osmag/geometry/kernel.hpp"
#include "osmag/geometry/polygon.hpp"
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

bool is_simple_counterclockwise(const std::vector<LocalPoint>& ring) {
    std::vector<Point> points;
    points.reserve(ring.size());
    for (const auto& p : ring) points.push_back(to_point(p));
    return CGAL::is_simple_2(points.begin(), points.end(), Kernel()) &&
           CGAL::orientation_2(points.begin(), points.end(), Kernel()) == CGAL::COUNTERCLOCKWISE;
}

/// The ring with the points of `keep` (sorted, no repeats) that lie strictly inside one of
/// its edges inserted as vertices, in order along the edge.
std::vector<LocalPoint> with_kept_points(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep) {
    // Points to keep that are not ring vertices already (usually none).
    std::vector<LocalPoint> ring_sorted = ring;
    std::sort(ring_sorted.begin(), ring_sorted.end(), less);
    std::vector<LocalPoint> extra;
    for (const auto& k : keep)
        if (!std::binary_search(ring_sorted.begin(), ring_sorted.end(), k, less)) extra.push_back(k);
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
    return with;
}

/// The ring without the vertices strictly inside a straight run, except those in `keep`
/// (sorted, no repeats).
std::vector<LocalPoint> without_straight_vertices(const std::vector<LocalPoint>& ring,
                                                  const std::vector<LocalPoint>& keep) {
    const auto kept = [&](LocalPoint p) { return std::binary_search(keep.begin(), keep.end(), p, less); };
    // A stack pass drops collinear vertices; the ring is simple, so the run structure is
    // plain (no spikes), and the wrap-around is handled by a second look at the start.
    std::vector<LocalPoint> cleaned;
    for (const auto& p : ring) {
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
    return cleaned;
}

/// Nesting levels from the infinite face (the inside of a simple ring is level 1); the
/// faces inside get consecutive indices. Their count, or nullopt when a face is neither
/// inside nor outside (cannot happen for a simple ring).
std::optional<std::int32_t> index_interior_faces(Cdt& cdt) {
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
        else if (f->info().nesting != 0) return std::nullopt;
    }
    return count;
}

/// Half-edges of the interior triangles: 3t + k runs from vertex k to vertex k + 1 of
/// triangle t; next and previous go around the cell (a triangle until cells are merged),
/// twin is the half-edge on the other side (−1 on the boundary).
struct HalfEdges {
    std::vector<std::uint32_t> from, to;
    std::vector<std::int64_t> twin;
    std::vector<std::uint32_t> next, previous;
    std::size_t size() const noexcept { return from.size(); }
};

/// The half-edges of `count` indexed interior triangles of a ring of n vertices, or nullopt
/// when a boundary edge is no ring edge or an inner edge has no twin.
std::optional<HalfEdges> link_half_edges(const Cdt& cdt, std::size_t n, std::int32_t count) {
    const std::size_t nh = 3 * static_cast<std::size_t>(count);
    HalfEdges h;
    h.from.resize(nh);
    h.to.resize(nh);
    h.twin.assign(nh, -1);
    h.next.resize(nh);
    h.previous.resize(nh);
    std::vector<std::array<std::int32_t, 3>> neighbour(count);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        const std::int32_t t = f->info().index;
        if (t < 0) continue;
        for (int k = 0; k < 3; ++k) {
            const std::size_t e = 3 * static_cast<std::size_t>(t) + k;
            h.from[e] = f->vertex(k)->info();
            h.to[e] = f->vertex((k + 1) % 3)->info();
            h.next[e] = static_cast<std::uint32_t>(3 * t + (k + 1) % 3);
            h.previous[e] = static_cast<std::uint32_t>(3 * t + (k + 2) % 3);
            // The edge k → k+1 is opposite vertex k + 2.
            const auto g = f->neighbor((k + 2) % 3);
            neighbour[t][k] = cdt.is_infinite(g) || g->info().index < 0 ? -1 : g->info().index;
        }
    }
    for (std::size_t e = 0; e < nh; ++e) {
        const std::int32_t u = neighbour[e / 3][e % 3];
        if (u < 0) {
            if ((h.from[e] + 1) % n != h.to[e]) return std::nullopt;  // a boundary edge that is no ring edge
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::size_t g = 3 * static_cast<std::size_t>(u) + k;
            if (h.from[g] == h.to[e] && h.to[g] == h.from[e]) h.twin[e] = static_cast<std::int64_t>(g);
        }
        if (h.twin[e] < 0) return std::nullopt;
    }
    return h;
}

/// The constrained Delaunay triangulation of a simple counter-clockwise ring, as half-edges;
/// nullopt when CGAL finds repeated positions or a constraint through another vertex.
std::optional<HalfEdges> triangulate(const std::vector<LocalPoint>& vertices) {
    const std::size_t n = vertices.size();
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> handles(n);
    try {
        for (std::size_t i = 0; i < n; ++i) {
            handles[i] = cdt.insert(to_point(vertices[i]));
            handles[i]->info() = static_cast<std::uint32_t>(i);
        }
        if (cdt.number_of_vertices() != n) return std::nullopt;  // repeated positions
        for (std::size_t i = 0; i < n; ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (cdt.number_of_vertices() != n) return std::nullopt;  // a constraint passed through another vertex
    const auto count = index_interior_faces(cdt);
    if (!count || *count != static_cast<std::int32_t>(n - 2)) return std::nullopt;
    return link_half_edges(cdt, n, *count);
}

/// Hertel–Mehlhorn: drops each diagonal whose removal keeps both of its ends convex (a
/// straight angle counts as convex), relinking next/previous around the merged cell. Fewer,
/// convex cells: fewer portals to pull through. Returns the removed half-edges.
std::vector<bool> merge_convex_cells(HalfEdges& h, const std::vector<LocalPoint>& vertices) {
    std::vector<bool> removed(h.size(), false);
    const auto convex = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return orientation_sign(vertices[a], vertices[b], vertices[c]) >= 0;
    };
    for (std::size_t e = 0; e < h.size(); ++e) {
        if (h.twin[e] < 0 || removed[e]) continue;
        const auto g = static_cast<std::size_t>(h.twin[e]);
        // e: x → y in its cell, g: y → x in the other.
        const std::uint32_t x = h.from[e], y = h.to[e];
        if (!convex(h.from[h.previous[e]], x, h.to[h.next[g]]) || !convex(h.from[h.previous[g]], y, h.to[h.next[e]]))
            continue;
        h.next[h.previous[e]] = h.next[g];
        h.previous[h.next[g]] = h.previous[e];
        h.next[h.previous[g]] = h.next[e];
        h.previous[h.next[e]] = h.previous[g];
        removed[e] = removed[g] = true;
    }
    return removed;
}

}  // namespace

// The cells while they are cut or read: growable arrays (a thread's scratch, when read).
struct ConvexCells::Impl {
    bool valid = false;
    std::vector<LocalPoint> vertices;
    // Cells (convex, counter-clockwise): vertices cell_vertices[cell_begin[c] .. cell_begin[c+1]).
    std::vector<std::uint32_t> cell_begin, cell_vertices;
    std::vector<Box> boxes;  // per cell
    // Dual tree rooted at cell 0: parent, depth, and the edge to the parent as the cell's
    // own counter-clockwise edge from → to (vertex indices).
    std::vector<std::int32_t> parent;
    std::vector<std::uint32_t> depth;
    std::vector<std::array<std::uint32_t, 2>> parent_edge;
    std::vector<std::uint32_t> edge_cell;  // ring edge i (vertex i → i+1): its cell
    std::vector<std::uint32_t> sorted;  // vertex indices by position: lookup by position

    void sort_vertices() {
        sorted.resize(vertices.size());
        for (std::uint32_t i = 0; i < sorted.size(); ++i) sorted[i] = i;
        std::sort(sorted.begin(), sorted.end(),
                  [this](std::uint32_t a, std::uint32_t b) { return less(vertices[a], vertices[b]); });
    }

    void build(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep);
    std::optional<std::vector<std::int32_t>> collect_cells(const HalfEdges& h, const std::vector<bool>& removed);
    bool build_dual_tree(const HalfEdges& h, const std::vector<bool>& removed,
                         const std::vector<std::int32_t>& cell_of);
    void read(BinaryReader& in);
};

// The same arrays where queries read them: views into one block, with this at its start
// (trivially destructible: the block is freed as raw memory).
struct ConvexCells::Layout {
    bool valid = false;
    ArrayView<LocalPoint> vertices;
    ArrayView<std::uint32_t> cell_begin, cell_vertices;
    ArrayView<Box> boxes;
    ArrayView<std::int32_t> parent;
    ArrayView<std::uint32_t> depth;
    ArrayView<std::array<std::uint32_t, 2>> parent_edge;
    ArrayView<std::uint32_t> edge_cell, sorted;

    std::optional<std::uint32_t> vertex_index(LocalPoint p) const {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), p,
                                         [this](std::uint32_t e, LocalPoint q) { return less(vertices[e], q); });
        if (it == sorted.end() || !same(vertices[*it], p)) return std::nullopt;
        return *it;
    }
};

namespace {

template <class T>
std::size_t padded_bytes(const std::vector<T>& values) {
    return MonotonicArena::round_up(values.size() * sizeof(T));
}

template <class T>
ArrayView<T> place(std::byte*& at, const std::vector<T>& values) {
    if (!values.empty()) std::memcpy(at, values.data(), values.size() * sizeof(T));
    const ArrayView<T> view(reinterpret_cast<const T*>(at), values.size());
    at += padded_bytes(values);
    return view;
}

}  // namespace

const ConvexCells::Layout* ConvexCells::no_cells() {
    static const Layout empty;
    return &empty;
}

std::size_t ConvexCells::block_bytes(const Impl& im) {
    return MonotonicArena::round_up(sizeof(Layout)) + padded_bytes(im.vertices) + padded_bytes(im.cell_begin) +
           padded_bytes(im.cell_vertices) + padded_bytes(im.boxes) + padded_bytes(im.parent) +
           padded_bytes(im.depth) + padded_bytes(im.parent_edge) + padded_bytes(im.edge_cell) +
           padded_bytes(im.sorted);
}

const ConvexCells::Layout* ConvexCells::pack(const Impl& im, void* block) {
    static_assert(std::is_trivially_destructible_v<Layout>, "the block is freed as raw memory");
    auto* layout = new (block) Layout;
    auto* at = static_cast<std::byte*>(block) + MonotonicArena::round_up(sizeof(Layout));
    layout->valid = im.valid;
    layout->vertices = place(at, im.vertices);
    layout->cell_begin = place(at, im.cell_begin);
    layout->cell_vertices = place(at, im.cell_vertices);
    layout->boxes = place(at, im.boxes);
    layout->parent = place(at, im.parent);
    layout->depth = place(at, im.depth);
    layout->parent_edge = place(at, im.parent_edge);
    layout->edge_cell = place(at, im.edge_cell);
    layout->sorted = place(at, im.sorted);
    return layout;
}

ConvexCells::ConvexCells(const Impl& im, const std::shared_ptr<MonotonicArena>& arena) : layout_(no_cells()) {
    if (!im.valid) return;
    const std::size_t bytes = block_bytes(im);
    if (arena) {
        layout_ = pack(im, arena->allocate(bytes));
        storage_ = arena;
    } else {
        std::shared_ptr<std::byte> block(new std::byte[bytes], std::default_delete<std::byte[]>());
        layout_ = pack(im, block.get());
        storage_ = std::move(block);
    }
}

void ConvexCells::Impl::build(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep_points) {
    if (ring.size() < 3 || !is_simple_counterclockwise(ring)) return;
    std::vector<LocalPoint> keep = keep_points;
    std::sort(keep.begin(), keep.end(), less);
    keep.erase(std::unique(keep.begin(), keep.end(), same), keep.end());
    // Insert kept points lying inside an edge, then drop unkept vertices inside straight runs.
    auto cleaned = without_straight_vertices(with_kept_points(ring, keep), keep);
    if (cleaned.size() < 3) return;
    vertices = std::move(cleaned);
    auto half_edges = triangulate(vertices);
    if (!half_edges) return;
    const std::vector<bool> removed = merge_convex_cells(*half_edges, vertices);
    const auto cell_of = collect_cells(*half_edges, removed);
    if (!cell_of || !build_dual_tree(*half_edges, removed, *cell_of)) return;
    sort_vertices();
    valid = true;
}

// The cells: cycles of the half-edges left, with their boxes. The cell of each half-edge
// (−1 for removed ones), or nullopt when a cycle does not close.
std::optional<std::vector<std::int32_t>> ConvexCells::Impl::collect_cells(const HalfEdges& h,
                                                                           const std::vector<bool>& removed) {
    const std::size_t nh = h.size();
    std::vector<std::int32_t> cell_of(nh, -1);
    cell_begin.push_back(0);
    for (std::size_t start = 0; start < nh; ++start) {
        if (removed[start] || cell_of[start] >= 0) continue;
        const auto c = static_cast<std::int32_t>(cell_begin.size() - 1);
        const double infinity = std::numeric_limits<double>::infinity();
        Box box{infinity, infinity, -infinity, -infinity};
        std::size_t e = start;
        do {
            cell_of[e] = c;
            cell_vertices.push_back(h.from[e]);
            const auto& p = vertices[h.from[e]];
            box.min_x = std::min(box.min_x, p.x);
            box.min_y = std::min(box.min_y, p.y);
            box.max_x = std::max(box.max_x, p.x);
            box.max_y = std::max(box.max_y, p.y);
            e = h.next[e];
        } while (e != start && cell_vertices.size() <= nh);
        if (e != start) return std::nullopt;
        cell_begin.push_back(static_cast<std::uint32_t>(cell_vertices.size()));
        boxes.push_back(box);
    }
    return cell_of;
}

// The cell of every ring edge, and the dual tree, breadth first from cell 0. False when
// the cells are not connected (cannot happen for a simple ring).
bool ConvexCells::Impl::build_dual_tree(const HalfEdges& h, const std::vector<bool>& removed,
                                        const std::vector<std::int32_t>& cell_of) {
    const std::size_t cells = boxes.size();
    edge_cell.assign(vertices.size(), 0);
    std::vector<std::vector<std::uint32_t>> diagonals(cells);  // kept half-edges with a twin, per cell
    for (std::size_t e = 0; e < h.size(); ++e) {
        if (removed[e]) continue;
        if (h.twin[e] < 0) edge_cell[h.from[e]] = static_cast<std::uint32_t>(cell_of[e]);
        else diagonals[cell_of[e]].push_back(static_cast<std::uint32_t>(e));
    }
    parent.assign(cells, -1);
    depth.assign(cells, 0);
    parent_edge.assign(cells, {0, 0});
    std::vector<bool> seen(cells, false);
    std::vector<std::uint32_t> order{0};
    seen[0] = true;
    for (std::size_t q = 0; q < order.size(); ++q) {
        const std::uint32_t c = order[q];
        for (const std::uint32_t e : diagonals[c]) {
            const auto g = static_cast<std::size_t>(h.twin[e]);
            const auto u = static_cast<std::uint32_t>(cell_of[g]);
            if (seen[u]) continue;
            seen[u] = true;
            parent[u] = static_cast<std::int32_t>(c);
            depth[u] = depth[c] + 1;
            parent_edge[u] = {h.from[g], h.to[g]};
            order.push_back(u);
        }
    }
    return order.size() == cells;
}

ConvexCells::ConvexCells(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep)
    : layout_(no_cells()) {
    Impl im;
    im.build(ring, keep);
    if (im.valid) *this = ConvexCells(im, nullptr);
}
ConvexCells::ConvexCells() : layout_(no_cells()) {}
ConvexCells::~ConvexCells() = default;
ConvexCells::ConvexCells(ConvexCells&& other) noexcept
    : layout_(std::exchange(other.layout_, no_cells())), storage_(std::move(other.storage_)) {}
ConvexCells& ConvexCells::operator=(ConvexCells&& other) noexcept {
    if (this != &other) {
        layout_ = std::exchange(other.layout_, no_cells());
        storage_ = std::move(other.storage_);
    }
    return *this;
}

bool ConvexCells::valid() const noexcept { return layout_->valid; }
std::size_t ConvexCells::cell_count() const noexcept { return layout_->boxes.size(); }
ArrayView<LocalPoint> ConvexCells::vertices() const noexcept { return layout_->vertices; }
std::vector<std::uint32_t> ConvexCells::cell(std::uint32_t c) const {
    const auto& im = *layout_;
    if (c >= im.boxes.size()) throw std::out_of_range("ConvexCells::cell: no cell " + std::to_string(c));
    return {im.cell_vertices.begin() + im.cell_begin[c], im.cell_vertices.begin() + im.cell_begin[c + 1]};
}

std::optional<std::uint32_t> ConvexCells::locate(const Site& site) const {
    const auto& im = *layout_;
    if (!im.valid) return std::nullopt;
    const EdgePoint p = make_point(site);
    const LocalPoint a = site.a, b = site.is_point() ? a : site.b;
    const double min_x = std::min(a.x, b.x), max_x = std::max(a.x, b.x);
    const double min_y = std::min(a.y, b.y), max_y = std::max(a.y, b.y);
    for (std::uint32_t c = 0; c < im.boxes.size(); ++c) {
        const auto& box = im.boxes[c];
        // The site lies in the box of its segment: a cell whose box misses that box
        // cannot hold it.
        if (max_x < box.min_x || min_x > box.max_x || max_y < box.min_y || min_y > box.max_y) continue;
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

std::optional<ConvexCells::BoundaryEdge> ConvexCells::boundary_edge(LocalPoint a, LocalPoint b) const {
    const auto& im = *layout_;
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
    const auto& im = *layout_;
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

// --- The prepared planner file --------------------------------------------------------------

void ConvexCells::save(BinaryWriter& out) const {
    const auto& im = *layout_;
    out.put_bool(im.valid);
    out.put_array(im.vertices.data(), im.vertices.size());
    out.put_array(im.cell_begin.data(), im.cell_begin.size());
    out.put_array(im.cell_vertices.data(), im.cell_vertices.size());
    out.put_array(im.boxes.data(), im.boxes.size());
    out.put_array(im.parent.data(), im.parent.size());
    out.put_array(im.depth.data(), im.depth.size());
    out.put_array(im.parent_edge.data(), im.parent_edge.size());
    out.put_array(im.edge_cell.data(), im.edge_cell.size());
}

void ConvexCells::Impl::read(BinaryReader& in) {
    valid = in.get_bool("cells valid");
    in.get_vector("cell vertices", vertices);
    in.get_vector("cell offsets", cell_begin);
    in.get_vector("cell vertex indices", cell_vertices);
    in.get_vector("cell boxes", boxes);
    in.get_vector("cell parents", parent);
    in.get_vector("cell depths", depth);
    in.get_vector("cell parent edges", parent_edge);
    in.get_vector("edge cells", edge_cell);
    const auto n = static_cast<std::uint32_t>(vertices.size());
    const std::size_t count = boxes.size();
    in.check_points(vertices, "cell vertices");
    for (const auto& box : boxes) {
        in.check_point(box.min_x, box.min_y, "cell box");
        in.check_point(box.max_x, box.max_y, "cell box");
    }
    if (vertices.size() >= 0xffffffffu || cell_begin.size() != (count ? count + 1 : 0) || parent.size() != count ||
        depth.size() != count || parent_edge.size() != count || edge_cell.size() != (count ? n : 0) ||
        (valid && count == 0))
        in.fail("convex cells of inconsistent sizes");
    for (std::size_t c = 0; c < count; ++c)
        if (cell_begin[c] > cell_begin[c + 1]) in.fail("cell offsets not ascending");
    if (count && (cell_begin.front() != 0 || cell_begin.back() != cell_vertices.size()))
        in.fail("cell offsets do not cover the cells");
    in.check_indices(cell_vertices, n, "cell vertex");
    in.check_indices(edge_cell, static_cast<std::uint32_t>(count), "edge cell");
    for (const auto& e : parent_edge)
        if (e[0] >= n || e[1] >= n) in.fail("portal vertex out of range");
    // A tree rooted at cell 0: each parent one level up, so that walks up always end.
    for (std::size_t c = 0; c < count; ++c) {
        const std::int32_t p = parent[c];
        const bool root_ok = c == 0 && p == -1 && depth[0] == 0;
        const bool child_ok = c > 0 && p >= 0 && static_cast<std::size_t>(p) < count &&
                              depth[c] == depth[static_cast<std::size_t>(p)] + 1;
        if (!root_ok && !child_ok) in.fail("cells do not form a tree");
    }
    sort_vertices();
}

ConvexCells ConvexCells::load(BinaryReader& in, const std::shared_ptr<MonotonicArena>& arena) {
    // Read into this thread's scratch arrays (no fresh memory per area), then copied into
    // one block.
    thread_local Impl scratch;
    scratch.read(in);
    return ConvexCells(scratch, arena);
}

}  // namespace osmag::geometry
