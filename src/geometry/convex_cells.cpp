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
};

// The same arrays where queries read them: views into one block (ConvexCells::layout).
struct ConvexCells::Layout {
    bool valid = false;
    ArrayView<LocalPoint> vertices;
    ArrayView<Box> boxes;
    ArrayView<std::array<std::uint32_t, 2>> parent_edge;
    ArrayView<std::uint32_t> cell_begin, cell_vertices;
    ArrayView<std::int32_t> parent;
    ArrayView<std::uint32_t> depth, edge_cell, sorted;

    std::optional<std::uint32_t> vertex_index(LocalPoint p) const {
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), p,
                                         [this](std::uint32_t e, LocalPoint q) { return less(vertices[e], q); });
        if (it == sorted.end() || !same(vertices[*it], p)) return std::nullopt;
        return *it;
    }
};

namespace {

// A block holds the arrays in Layout's order, each from a multiple of 8 bytes (so that the
// prepared file can hold the block as it is, and a loader view it in place).
constexpr std::size_t block_alignment = 8;

struct BlockOffsets {
    std::size_t boxes, parent_edge, cell_begin, cell_vertices, parent, depth, edge_cell, sorted, end;
};

constexpr std::size_t padded(std::size_t bytes) { return MonotonicArena::round_up(bytes, block_alignment); }

/// Where each array starts (vertices at 0) for n vertices, c cells and m cell vertices.
BlockOffsets block_offsets(std::size_t n, std::size_t c, std::size_t m) {
    BlockOffsets o{};
    o.boxes = padded(n * sizeof(LocalPoint));
    o.parent_edge = o.boxes + padded(c * sizeof(Box));
    o.cell_begin = o.parent_edge + padded(c * sizeof(std::array<std::uint32_t, 2>));
    o.cell_vertices = o.cell_begin + padded((c + 1) * sizeof(std::uint32_t));
    o.parent = o.cell_vertices + padded(m * sizeof(std::uint32_t));
    o.depth = o.parent + padded(c * sizeof(std::int32_t));
    o.edge_cell = o.depth + padded(c * sizeof(std::uint32_t));
    o.sorted = o.edge_cell + padded(n * sizeof(std::uint32_t));
    o.end = o.sorted + padded(n * sizeof(std::uint32_t));
    return o;
}

template <class T>
ArrayView<T> view_at(const std::byte* block, std::size_t offset, std::size_t count) {
    return ArrayView<T>(reinterpret_cast<const T*>(block + offset), count);
}

/// `bytes` of `arena` when given, else a block of their own; `storage` then holds them.
std::byte* allocate_block(std::size_t bytes, const std::shared_ptr<MonotonicArena>& arena,
                          std::shared_ptr<const void>& storage) {
    if (arena) {
        storage = arena;
        return static_cast<std::byte*>(arena->allocate(bytes));
    }
    std::shared_ptr<std::byte> own(new std::byte[bytes], std::default_delete<std::byte[]>());
    std::byte* block = own.get();
    storage = std::move(own);
    return block;
}

template <class T>
void copy_at(std::byte* block, std::size_t offset, const std::vector<T>& values) {
    if (!values.empty()) std::memcpy(block + offset, values.data(), values.size() * sizeof(T));
}

}  // namespace

ConvexCells::Layout ConvexCells::layout() const noexcept {
    Layout l;
    if (!block_) return l;
    const std::size_t n = vertex_count_, c = cell_count_;
    const BlockOffsets o = block_offsets(n, c, cell_vertex_count_);
    l.valid = true;
    l.vertices = view_at<LocalPoint>(block_, 0, n);
    l.boxes = view_at<Box>(block_, o.boxes, c);
    l.parent_edge = view_at<std::array<std::uint32_t, 2>>(block_, o.parent_edge, c);
    l.cell_begin = view_at<std::uint32_t>(block_, o.cell_begin, c + 1);
    l.cell_vertices = view_at<std::uint32_t>(block_, o.cell_vertices, cell_vertex_count_);
    l.parent = view_at<std::int32_t>(block_, o.parent, c);
    l.depth = view_at<std::uint32_t>(block_, o.depth, c);
    l.edge_cell = view_at<std::uint32_t>(block_, o.edge_cell, n);
    l.sorted = view_at<std::uint32_t>(block_, o.sorted, n);
    return l;
}

std::size_t ConvexCells::block_bytes() const noexcept {
    return block_ ? block_offsets(vertex_count_, cell_count_, cell_vertex_count_).end : 0;
}

ConvexCells::ConvexCells(const Impl& im, const std::shared_ptr<MonotonicArena>& arena) {
    if (!im.valid) return;
    vertex_count_ = static_cast<std::uint32_t>(im.vertices.size());
    cell_count_ = static_cast<std::uint32_t>(im.boxes.size());
    cell_vertex_count_ = static_cast<std::uint32_t>(im.cell_vertices.size());
    const BlockOffsets o = block_offsets(vertex_count_, cell_count_, cell_vertex_count_);
    std::byte* block = allocate_block(o.end, arena, storage_);
    std::memset(block, 0, o.end);  // the padding too: a prepared file's bytes are defined
    copy_at(block, 0, im.vertices);
    copy_at(block, o.boxes, im.boxes);
    copy_at(block, o.parent_edge, im.parent_edge);
    copy_at(block, o.cell_begin, im.cell_begin);
    copy_at(block, o.cell_vertices, im.cell_vertices);
    copy_at(block, o.parent, im.parent);
    copy_at(block, o.depth, im.depth);
    copy_at(block, o.edge_cell, im.edge_cell);
    copy_at(block, o.sorted, im.sorted);
    block_ = block;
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

ConvexCells::ConvexCells(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep) {
    Impl im;
    im.build(ring, keep);
    if (im.valid) *this = ConvexCells(im, nullptr);
}
ConvexCells::ConvexCells() = default;
ConvexCells::~ConvexCells() = default;
ConvexCells::ConvexCells(ConvexCells&& other) noexcept { *this = std::move(other); }
ConvexCells& ConvexCells::operator=(ConvexCells&& other) noexcept {
    if (this != &other) {
        block_ = std::exchange(other.block_, nullptr);
        vertex_count_ = std::exchange(other.vertex_count_, 0);
        cell_count_ = std::exchange(other.cell_count_, 0);
        cell_vertex_count_ = std::exchange(other.cell_vertex_count_, 0);
        storage_ = std::move(other.storage_);
    }
    return *this;
}

bool ConvexCells::valid() const noexcept { return block_ != nullptr; }
std::size_t ConvexCells::cell_count() const noexcept { return cell_count_; }
ArrayView<LocalPoint> ConvexCells::vertices() const noexcept { return layout().vertices; }
std::vector<std::uint32_t> ConvexCells::cell(std::uint32_t c) const {
    const Layout im = layout();
    if (c >= im.boxes.size()) throw std::out_of_range("ConvexCells::cell: no cell " + std::to_string(c));
    return {im.cell_vertices.begin() + im.cell_begin[c], im.cell_vertices.begin() + im.cell_begin[c + 1]};
}

std::optional<std::uint32_t> ConvexCells::locate(const Site& site) const {
    const Layout im = layout();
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
    const Layout im = layout();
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
    const Layout im = layout();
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
    out.put<std::uint32_t>(vertex_count_);
    out.put<std::uint32_t>(cell_count_);
    out.put<std::uint32_t>(cell_vertex_count_);
    if (!block_) return;
    out.align(block_alignment);
    out.bytes().append(reinterpret_cast<const char*>(block_), block_bytes());
}

namespace {

/// What ConvexCells' queries rely on (they never leave the arrays then): ArchiveError.
void check_cells(const ConvexCells::Layout& im, const BinaryReader& in);

}  // namespace

ConvexCells ConvexCells::load(BinaryReader& in, const std::shared_ptr<MonotonicArena>& arena) {
    ConvexCells cells;
    const auto n = in.get<std::uint32_t>("cell vertex count");
    const auto c = in.get<std::uint32_t>("cell count");
    const auto m = in.get<std::uint32_t>("cell vertex index count");
    if (c == 0) {
        if (n != 0 || m != 0) in.fail("convex cells of inconsistent sizes");
        return cells;
    }
    in.align(block_alignment, "convex cells");
    const std::size_t bytes = block_offsets(n, c, m).end;
    const char* at = in.get_bytes(bytes, "convex cells");
    if (in.viewable(at, block_alignment)) {
        cells.block_ = reinterpret_cast<const std::byte*>(at);
        cells.storage_ = in.keeper();
    } else {
        std::byte* block = allocate_block(bytes, arena, cells.storage_);
        std::memcpy(block, at, bytes);
        cells.block_ = block;
    }
    cells.vertex_count_ = n;
    cells.cell_count_ = c;
    cells.cell_vertex_count_ = m;
    check_cells(cells.layout(), in);
    return cells;
}

namespace {

void check_sorted(const ConvexCells::Layout& im, const BinaryReader& in) {
    const std::size_t n = im.vertices.size();
    thread_local std::vector<char> seen;
    seen.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t v = im.sorted[k];
        if (v >= n || seen[v]) in.fail("cell vertex order is not a permutation");
        seen[v] = 1;
        if (k > 0 && less(im.vertices[v], im.vertices[im.sorted[k - 1]])) in.fail("cell vertex order not sorted");
    }
}

void check_cells(const ConvexCells::Layout& im, const BinaryReader& in) {
    const auto n = static_cast<std::uint32_t>(im.vertices.size());
    const std::size_t count = im.boxes.size();
    for (const auto& p : im.vertices) in.check_point(p.x, p.y, "cell vertices");
    for (const auto& box : im.boxes) {
        in.check_point(box.min_x, box.min_y, "cell box");
        in.check_point(box.max_x, box.max_y, "cell box");
    }
    for (std::size_t c = 0; c < count; ++c)
        if (im.cell_begin[c] > im.cell_begin[c + 1]) in.fail("cell offsets not ascending");
    if (im.cell_begin.front() != 0 || im.cell_begin.back() != im.cell_vertices.size())
        in.fail("cell offsets do not cover the cells");
    for (const auto v : im.cell_vertices)
        if (v >= n) in.fail("cell vertex out of range");
    for (const auto c : im.edge_cell)
        if (c >= count) in.fail("edge cell out of range");
    for (const auto& e : im.parent_edge)
        if (e[0] >= n || e[1] >= n) in.fail("portal vertex out of range");
    // A tree rooted at cell 0: each parent one level up, so that walks up always end.
    for (std::size_t c = 0; c < count; ++c) {
        const std::int32_t p = im.parent[c];
        const bool root_ok = c == 0 && p == -1 && im.depth[0] == 0;
        const bool child_ok = c > 0 && p >= 0 && static_cast<std::size_t>(p) < count &&
                              im.depth[c] == im.depth[static_cast<std::size_t>(p)] + 1;
        if (!root_ok && !child_ok) in.fail("cells do not form a tree");
    }
    check_sorted(im, in);
}

}  // namespace

}  // namespace osmag::geometry
