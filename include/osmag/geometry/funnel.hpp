// String pulling through a corridor of convex cells: the exact shortest path through a
// sleeve (a chain of convex cells glued along their shared edges, the portals), by the
// funnel algorithm. A polygon is cut into convex cells once (ConvexCells); a corridor
// through several polygons glued along passages is the concatenation of each polygon's
// portals and the passages between them. Every decision uses exact predicates on the
// doubles given (and on the exact points a + t·(b − a) of Site), so the result is the
// geodesic of the sleeve, corner for corner, with no tolerance.
// CGAL stays in the .cpp files: this header is plain doubles.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "osmag/geometry/shortest_path.hpp"

namespace osmag::geometry {

/// A segment the path crosses, its end points named as seen walking through it.
struct Portal {
    LocalPoint left;
    LocalPoint right;
};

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
/// const member functions may be called from several threads.
class ConvexCells {
public:
    ConvexCells(const std::vector<LocalPoint>& ring, const std::vector<LocalPoint>& keep);
    ~ConvexCells();
    ConvexCells(ConvexCells&&) noexcept;
    ConvexCells& operator=(ConvexCells&&) noexcept;

    bool valid() const noexcept;
    std::size_t cell_count() const noexcept;
    /// The vertices after dropping and inserting (counter-clockwise).
    const std::vector<LocalPoint>& vertices() const noexcept;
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

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// A corner of a pulled string: a site and the index of the portal it is an end point of,
/// counting the start as portal 0, the given portals as 1..n and the goal as n + 1.
struct FunnelCorner {
    Site site;
    std::size_t portal = 0;
};

/// Where the pulled string crosses one portal: the exact point left + s·(right − left).
struct FunnelCrossing {
    double s = 0.0;
    std::size_t corner = 0;  ///< the corner before the crossing (or at it)
};

struct FunnelPath {
    std::vector<FunnelCorner> corners;     ///< start, the bends, goal; portal indices increase
    std::vector<FunnelCrossing> crossings;  ///< one per requested portal, in request order
};

/// The shortest path from `start` to `goal` through the portals (the sleeve they bound),
/// and where it crosses the portals listed in `crossings_of` (0-based indices into
/// `portals`, ascending). Preconditions: the region between two consecutive portals is
/// convex (a cell of ConvexCells; a passage segment is the portal between the cells on its
/// two sides), the start lies in the region before the first portal and the goal in the
/// region after the last. A portal end point that a corner-to-corner segment passes
/// through exactly becomes a corner too (a straight angle) on segments that hold a
/// requested crossing. Each crossing point is rounded once to its parameter s; the pieces
/// from the corners to it are checked exactly against every portal they pass (each must
/// meet the closed portal): nullopt when a rounded crossing point fails that check (the
/// caller falls back to an exact method). O(n) orientation tests per corner found
/// (restarts at each corner: O(n²) in the worst case, near O(n) on corridors).
std::optional<FunnelPath> pull_string(const Site& start, const std::vector<Portal>& portals, const Site& goal,
                                      const std::vector<std::size_t>& crossings_of);

}  // namespace osmag::geometry
