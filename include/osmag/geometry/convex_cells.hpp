// A simple polygon cut into convex cells (a constrained Delaunay triangulation whose
// diagonals are dropped where both ends stay convex), with the dual tree of the cells: the
// portals a path crosses between two cells, and the shortest path between two points of
// the polygon by string pulling (funnel.hpp). CGAL stays in convex_cells.cpp: this header
// is plain doubles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "osmag/core/arena.hpp"
#include "osmag/geometry/funnel.hpp"
#include "osmag/geometry/site.hpp"

namespace osmag {
class BinaryWriter;
class BinaryReader;
}  // namespace osmag

namespace osmag::geometry {

/// A simple polygon cut into convex cells: a constrained Delaunay triangulation (CGAL)
/// whose diagonals are then dropped wherever both ends stay convex (Hertel–Mehlhorn; at
/// most four times the fewest convex cells), kept as flat arrays with the dual tree rooted
/// at cell 0 (the cells of a simple polygon, glued along diagonals, form a tree, so the
/// cells between two cells are unique). Fewer cells than triangles: fewer portals to pull
/// the string through (a straight corridor lined with doors is one cell).
///
/// The ring is taken as PolygonShortestPaths::ring() gives it (counter-clockwise, no
/// closing repeat). Vertices strictly inside a straight run of the ring are dropped (the
/// region stays the same) unless they are in `keep`; points of `keep` that lie inside a
/// ring edge are inserted as vertices. So a passage whose two nodes are in `keep` and lie on
/// one straight stretch of wall becomes one boundary edge. `valid()` is false for a ring
/// that is not simple or has fewer than three vertices.
/// Construction O(n log n) expected; queries as stated. Immutable after construction:
/// const member functions may be called from several threads. The arrays share one
/// block (a heap block of its own, a piece of an arena's chunk, or the bytes of a mapped
/// prepared file), not one each.
class ConvexCells {
public:
    ConvexCells(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep);
    ~ConvexCells();
    ConvexCells(ConvexCells&&) noexcept;
    ConvexCells& operator=(ConvexCells&&) noexcept;

    bool valid() const noexcept;
    std::size_t cell_count() const noexcept;
    /// The vertices after dropping and inserting (counter-clockwise).
    ArrayView<LocalPoint> vertices() const noexcept;
    /// Vertex indices of cell `c`, counter-clockwise (a convex polygon).
    std::vector<std::uint32_t> cell(std::uint32_t c) const;

    /// A cell holding the site (closed cells), or nullopt when it is outside the polygon.
    /// Exact. O(cells) box tests, exact tests in the cells whose box holds the site.
    std::optional<std::uint32_t> locate(const Site& site) const;

    /// A boundary edge with its cell.
    struct BoundaryEdge {
        std::uint32_t cell = 0;
        Portal leaving;  ///< the edge as a portal walking out of the polygon through it
        /// The same edge walking into the polygon.
        Portal entering() const noexcept { return {leaving.right, leaving.left}; }
    };
    /// The boundary edge between vertices a and b (in either order), or nullopt when a or b
    /// is not a vertex or they are not joined by one edge. O(log n).
    std::optional<BoundaryEdge> boundary_edge(LocalPoint a, LocalPoint b) const;

    /// Appends the portals (diagonals) crossed walking from cell `from` to cell `to` along
    /// the dual tree. O(depth in the tree).
    void append_portals(std::uint32_t from, std::uint32_t to, std::vector<Portal>& portals) const;

    /// The shortest path from `from` (in cell `from_cell`) to `to` (in cell `to_cell`):
    /// pull_string through the portals between the two cells, its corners rounded to
    /// doubles (both ends included). O(cells between them).
    std::optional<std::vector<LocalPoint>> shortest_path(const Site& from, std::uint32_t from_cell, const Site& to,
                                                         std::uint32_t to_cell) const;

    /// The cells as the prepared planner file holds them (planning/prepared.hpp). O(n).
    void save(BinaryWriter& out) const;
    /// Reads what save() wrote. The arrays are checked (sizes, vertex and cell indices, the
    /// dual tree's depths) so that no query on a corrupt file leaves them: ArchiveError.
    /// The file holds the arrays as one block: when `in` has a keeper (a mapped file) the
    /// cells view it in place and keep the keeper alive; else they are copied into a block
    /// of `arena` (which the cells then keep alive) when one is given, so that many areas'
    /// cells share a few chunks, or into a block of their own. O(n).
    static ConvexCells load(BinaryReader& in, const std::shared_ptr<MonotonicArena>& arena = nullptr);

    struct Layout;  ///< where queries read the arrays: views into the block (layout())

private:
    struct Impl;  ///< the arrays while they are cut
    ConvexCells();
    /// A copy of `im`'s arrays in one block (of `arena` when given); no cells unless im.valid.
    ConvexCells(const Impl& im, const std::shared_ptr<MonotonicArena>& arena);
    Layout layout() const noexcept;
    std::size_t block_bytes() const noexcept;

    /// The arrays, one after another (convex_cells.cpp); null when there are no cells.
    const std::byte* block_ = nullptr;
    std::uint32_t vertex_count_ = 0, cell_count_ = 0, cell_vertex_count_ = 0;
    std::shared_ptr<const void> storage_;  ///< what holds the block: its own, an arena, a mapped file
};

}  // namespace osmag::geometry
