// Splitting the simplified free space into areas: the fourth step of segmenting a robot
// map (docs/generate.md). osmAG areas are simple polygons, so every obstacle inside a
// region (a hole) is joined to the rest of the boundary by openings, cuts from its corners
// to the nearest points of other rings, until the rings and cuts form a connected graph
// without bridges; then every face of that plane graph is a simple polygon. The doorway
// cuts and the openings split each region into faces; a face smaller than min_area_cells
// is merged into a neighbour (the cut between them removed) where that keeps every face
// simple; a sliver that cannot merge and is below drop_area_cells is dropped; each face is
// classified room or corridor.
//
// Everything is exact on integers: the rings' pixel corners are scaled by `subpixel`
// (256), so that every ring edge has lattice points at most 1/256 of its length apart and
// an opening can end at the foot of the perpendicular from an obstacle's corner to a
// slanted wall, within that. Openings end at a ring's corner or at such a lattice point
// inside a ring edge (which becomes a vertex of that ring); faces are traced by exact
// angular order; areas are exact shoelace sums.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "osmag/generation/doorways.hpp"

namespace osmag::generation {

/// Segmentation coordinates are pixel corners times this: corner (i, j) of the grid is
/// (i · subpixel, j · subpixel).
inline constexpr int subpixel = 256;

struct SegmentOptions {
    /// Faces with fewer cells are merged into a neighbour (where that keeps faces simple).
    double min_area_cells = 0.0;
    /// A face that could not be merged, with fewer cells and at most one neighbour, is
    /// dropped (generate_osmag: the --min-region speck size).
    double drop_area_cells = 0.0;
    /// A face whose equivalent rectangle (same area and perimeter) is at least this many
    /// times longer than wide, and that has at least corridor_min_passages passages, is a
    /// corridor; other faces are rooms (a room with a table against its wall has a long
    /// perimeter, but one door).
    double corridor_min_aspect = 3.0;
    std::size_t corridor_min_passages = 2;
    /// An obstacle's two openings leave from the ends of one of its sides at least this
    /// long (in cells), or nearly its longest side when all are shorter.
    double min_pair_side_cells = 10.0;
};

enum class FaceKind { room, corridor };
enum class CutKind {
    doorway,  ///< from doorway_cuts: where the free space narrows
    opening   ///< added to split the free space around an obstacle
};

/// One area: a simple polygon, counter-clockwise, starting at its lowest, then leftmost
/// corner, in pixel corners times `subpixel`.
struct SegmentFace {
    std::size_t region = 0;  ///< index into SimplifiedFreeSpace::regions
    CornerRing ring;
    std::int64_t twice_area = 0;  ///< twice the area in (1 / subpixel)² cells, > 0
    double aspect = 1.0;          ///< length / width of the equivalent rectangle
    FaceKind kind = FaceKind::room;
};

/// A cut that separates two faces: the passage between them.
struct SegmentCut {
    std::size_t face_left = 0;   ///< index into Segmentation::faces: the face on a → b's left
    std::size_t face_right = 0;
    GridCorner a;  ///< both ends are vertices of both faces (times subpixel)
    GridCorner b;
    CutKind kind = CutKind::doorway;
};

struct SegmentReport {
    std::size_t doorway_cuts = 0;       ///< the candidate cuts given
    std::size_t openings_added = 0;     ///< cuts added around obstacles
    std::size_t doorways_dropped = 0;   ///< doorway cuts given up because an obstacle needed their corners
    std::size_t faces_merged = 0;       ///< cuts removed to merge a small face
    /// Faces that no merge could remove, below drop_area_cells with one neighbour at most
    /// (slivers between an obstacle and a wall): dropped with their cuts, as specks.
    std::size_t small_faces_dropped = 0;
    double small_face_cells_dropped = 0.0;  ///< in cells
    std::size_t small_faces_kept = 0;  ///< below min_area_cells but kept (larger, or joining two areas)
};

struct Segmentation {
    std::vector<SegmentFace> faces;  ///< by region, then by first corner
    std::vector<SegmentCut> cuts;    ///< by the lower face, then the higher face, then a
    SegmentReport report;
};

/// Splits every region of `space` along `cuts` (as doorway_cuts gives them: reflex
/// corners, not crossing, at most one cut per corner) and openings around its holes.
/// Preconditions: `space` from simplify_free_space. Complexity: per region with n corners,
/// h holes and c cuts, O(h · k · n) for the openings (k corners of a hole) plus
/// O((c + 1) · (n + c) log n) for tracing faces once per merge.
Segmentation segment_free_space(const SimplifiedFreeSpace& space, const std::vector<DoorwayCut>& cuts,
                                const SegmentOptions& options = {});

}  // namespace osmag::generation
