// Where neighbouring areas share a wall, and whether the declared passages lie on it.
// For every pair of areas on a common level (neither an ancestor of the other), the
// shared boundary is found exactly: collinear overlaps of their edges (shared nodes, or
// vertices of one lying exactly on an edge of the other), merged into maximal straight
// segments, which are grouped into connected runs. Declared passages are placed on the
// segments; runs without a passage are walls; pairs whose boundaries meet only at points
// are point contacts (docs/passages.md).
// Plain structs in the API (no CGAL); all decisions use exact predicates on the
// local-frame doubles (geometry/polygon.hpp, geometry/shared_boundary.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::passages {

using model::AreaIndex;
using model::LocalPoint;
using model::PassageIndex;

/// A maximal straight stretch of boundary shared by two areas.
struct SharedSegment {
    LocalPoint from;  ///< ends, in the direction of the first area's boundary
    LocalPoint to;
    double length = 0.0;  ///< metres (report only)
    /// Both areas lie on the same side of it: they overlap there (not a wall between
    /// neighbours). Adjacent areas have opposite directions.
    bool same_direction = false;
    /// Declared passages joining exactly these two areas with an edge on this segment.
    std::vector<PassageIndex> passages;
    std::size_t run = 0;  ///< index into AreaPair::runs
};

/// A maximal connected stretch of shared boundary: consecutive segments, each ending where
/// the next starts (a wall with a corner, or a wall whose door nodes are not exactly on
/// the line of its ends, which then is several segments).
struct SharedRun {
    std::size_t first_segment = 0;  ///< segments first_segment … first_segment + segment_count - 1
    std::size_t segment_count = 0;
    LocalPoint from, to;
    double length = 0.0;
    bool same_direction = false;
    std::vector<PassageIndex> passages;  ///< union of its segments' passages
    /// A wall between neighbours without passage.
    bool is_wall() const noexcept { return !same_direction && passages.empty(); }
};

/// Two areas whose boundaries meet.
struct AreaPair {
    AreaIndex first = model::no_index;   ///< first < second
    AreaIndex second = model::no_index;
    model::LevelSet levels;              ///< the levels they share
    std::vector<SharedSegment> segments; ///< in the first area's boundary order
    std::vector<SharedRun> runs;         ///< the segments grouped into connected stretches
    /// Points where the boundaries meet outside every shared segment (touching corners).
    std::vector<LocalPoint> contact_points;
    /// Edges of the two boundaries cross transversally, or the interiors overlap.
    bool overlapping = false;
    /// Declared passages whose two ends are these areas (on a segment or not).
    std::vector<PassageIndex> passages;

    double shared_length() const noexcept;
    /// No shared segment, but the boundaries meet at points and the areas do not overlap.
    bool point_contact_only() const noexcept {
        return segments.empty() && !contact_points.empty() && !overlapping;
    }
};

/// Where a declared passage lies, with the validator's codes for the failures.
struct PassagePlacement {
    enum class Status {
        on_shared_boundary,      ///< every edge of it runs along the shared boundary
        node_off_boundary,       ///< a node is not on one of the two boundaries (validator code)
        not_on_shared_boundary,  ///< nodes on both boundaries, but not along a shared stretch
        not_checked,             ///< an end missing, dangling, the same area, or unusable
    };
    PassageIndex passage = model::no_index;
    Status status = Status::not_checked;
    /// Index into SharedBoundaries::pairs of its two areas, when they are a listed pair.
    std::optional<std::size_t> pair;
    /// Segments (indices into that pair's segments) it lies on.
    std::vector<std::size_t> segments;
    /// The real geometry: the passage's points when it is on the shared boundary.
    std::vector<LocalPoint> geometry;
    /// Largest distance of a node from the boundary it should be on (node_off_boundary).
    double distance_m = 0.0;
    /// Length of the boundary its two areas share (whatever the status).
    double shared_length_m = 0.0;
};

const char* to_string(PassagePlacement::Status status) noexcept;

struct AnalysisOptions {
    /// Pair only leaf areas (the areas robots move through and passages join). Off: every
    /// area, including structure outlines next to areas of another building.
    bool leaves_only = true;
    /// A passage node off its area's boundary by at most this much is a warning (as in
    /// validation::ValidationOptions::boundary_tolerance_m).
    double boundary_tolerance_m = 0.01;
};

struct SharedBoundaries {
    /// Pairs with a shared segment or a contact point, sorted by (first, second).
    std::vector<AreaPair> pairs;
    /// One per declared passage, in passage order.
    std::vector<PassagePlacement> placements;
    /// passage.node_off_boundary / passage.not_on_shared_boundary, exactly as
    /// `osmag validate` reports them (the validator's own checks are run for these codes).
    Diagnostics diagnostics;

    std::size_t pairs_with_shared_boundary() const noexcept;
    std::size_t segment_count() const noexcept;
    std::size_t run_count() const noexcept;
    std::size_t walls_without_passage() const noexcept;  ///< runs with is_wall()
    std::size_t point_contacts() const noexcept;         ///< pairs with point_contact_only()
    std::size_t placements_with(PassagePlacement::Status status) const noexcept;
    /// Index of the pair (a, b) in either order, if listed. O(log pairs).
    std::optional<std::size_t> find_pair(AreaIndex a, AreaIndex b) const noexcept;
};

/// Analyses the whole map. Candidate pairs come from bounding boxes
/// (geometry::intersecting_pairs, O(n log² n + k)); each candidate costs O(na · nb) exact
/// predicate work. Areas that are not closed or have fewer than 3 distinct, non-collinear
/// vertices are left out (the validator reports them). Never throws on bad map content.
SharedBoundaries analyse(const model::AreaGraph& graph, const AnalysisOptions& options = {});

/// Shared segments of two areas' boundaries, merged into maximal straight stretches
/// (without passages attached), in the first area's boundary order starting at the start
/// of a run. Empty when either area is unusable. O(na · nb).
std::vector<SharedSegment> shared_segments(const model::AreaGraph& graph, AreaIndex a, AreaIndex b);

/// True when `ancestor` is a proper ancestor of `area` (cycle-safe). O(depth).
bool is_ancestor(const model::AreaGraph& graph, AreaIndex ancestor, AreaIndex area);

}  // namespace osmag::passages
