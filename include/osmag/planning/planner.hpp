// Route planning on an osmAG map: point location, the passage graph over the leaf areas
// (exact traversal costs from costs::TraversalCosts), A* with an admissible 3D heuristic,
// a hierarchical search that jumps across non-leaf areas holding neither end, run-time
// blocking of passages and areas, and the metric 3D path. See docs/planning.md.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/cost_model.hpp"

namespace osmag::planning {

using model::LocalPoint;

/// A position in the local frame and its level (the OSM `level` number).
struct PlacePoint {
    double x = 0.0;
    double y = 0.0;
    double level = 0.0;
};

/// Stable codes of PlanResult::reason.
namespace reason {
inline constexpr const char* found = "plan.found";
/// The start / goal lies in no free-space leaf area of its level.
inline constexpr const char* start_outside = "plan.start_outside_map";
inline constexpr const char* goal_outside = "plan.goal_outside_map";
/// The start / goal area is forbidden for the profile or blocked.
inline constexpr const char* start_forbidden = "plan.start_area_forbidden";
inline constexpr const char* goal_forbidden = "plan.goal_area_forbidden";
/// The point cannot reach any usable passage of its area (and the other end is elsewhere).
inline constexpr const char* start_isolated = "plan.start_isolated";
/// No route: the two areas are in different components of the usable passage graph.
inline constexpr const char* no_route = "plan.no_route";
}  // namespace reason

/// Where a point was found (Planner::locate): its free-space leaf, or why there is none.
struct LocatedPoint {
    bool found = false;
    AreaIndex area = model::no_index;     ///< the smallest free-space leaf holding the point
    bool on_boundary = false;
    /// The point the route starts / ends at: the query point, or, when it was outside every
    /// area by at most PlannerOptions::snap_distance_m, the nearest point inside (snapped).
    LocalPoint point;
    bool snapped = false;
    /// When not found: the nearest free-space leaf of that level and the distance to it.
    AreaIndex nearest = model::no_index;
    double nearest_distance_m = 0.0;
    std::string message;
};

/// The part of a route inside one leaf area.
struct Leg {
    AreaIndex area = model::no_index;
    PassageIndex enter = model::no_index;  ///< no_index for the start leg
    PassageIndex exit = model::no_index;   ///< no_index for the goal leg
    std::vector<LocalPoint> points;        ///< from the entry point to the exit point
    double z_enter = 0.0, z_exit = 0.0;    ///< elevation at the two ends
    /// The two ends exactly: the start / goal point, or the crossing point on the passage
    /// (its midpoint, or where refinement moved it: a + t·(b − a) of the passage's nodes,
    /// generally not a double). points.front() / points.back() are these rounded.
    geometry::Site enter_site, exit_site;
};

struct PathPoint {
    double x = 0.0, y = 0.0, z = 0.0;
    double level = 0.0;
};

/// How the metric path was shortened through its corridor (docs/planning.md).
enum class Refinement {
    none,     ///< not refined (off, a robot radius, or a route inside one area)
    funnel,   ///< the funnel over the corridor's convex cells
    descent,  ///< the coordinate descent (fallback)
};

struct PlanResult {
    bool found = false;
    std::string reason = reason::no_route;  ///< a code of planning::reason
    std::string message;                   ///< for people
    double length_m = 0.0;      ///< 3D length of `path` (vertical distance included)
    double unrefined_length_m = 0.0;  ///< length through the passages' crossing points
    double cost = 0.0;          ///< the search's cost (through the crossing points), model's unit
    double time_s = 0.0;        ///< of the final (refined) path
    double climbed_m = 0.0;     ///< total vertical distance (up and down)
    std::vector<AreaIndex> areas;        ///< the leaf areas crossed, in order
    std::vector<PassageIndex> passages;  ///< the passages crossed, in order
    std::vector<PathPoint> path;
    std::vector<Leg> legs;
    LocatedPoint start, goal;
    std::size_t expanded = 0;   ///< search nodes settled (for benchmarks)
    bool hierarchical = false;  ///< whether the hierarchical search answered
    Refinement refinement = Refinement::none;
};

enum class SearchMode { hierarchical, flat };

/// One entry of a cost table (Planner::table): what plan() between the two points finds,
/// without the path.
struct TableCell {
    bool found = false;
    std::string reason = reason::no_route;  ///< a code of planning::reason
    double cost = 0.0;      ///< equals PlanResult::cost
    /// Through the passages' crossing points (PlanResult::unrefined_length_m; the refined
    /// route plan() returns is at most this long), vertical distance included.
    double length_m = 0.0;
    double time_s = 0.0;    ///< of that path: the model's segment and passage times
};

/// The passage graph as the search uses it (Planner::route_graph): a directed edge per
/// pair of open passages of a usable leaf that the robot can travel between, and a node,
/// at its crossing point, per passage an edge starts or ends at.
struct RouteGraph {
    struct Node {
        PassageIndex passage = model::no_index;
        LocalPoint crossing;  ///< the passage's crossing point (its midpoint, rounded)
        double level = 0.0, z = 0.0;
    };
    struct Edge {
        PassageIndex from = model::no_index, to = model::no_index;
        AreaIndex area = model::no_index;
        double cost = 0.0;      ///< the segment's cost in `area` plus the penalty of `to`
        double length_m = 0.0;  ///< of the shortest path inside the area (horizontal)
        /// Positions of the two passages in the area's cost table (TraversalCosts::path).
        std::size_t from_position = 0, to_position = 0;
    };
    std::vector<Node> nodes;  ///< in passage order
    std::vector<Edge> edges;  ///< grouped by `from`, in node order
};

/// Costs from every source to every destination (Planner::table).
struct CostTable {
    std::vector<LocatedPoint> sources, destinations;  ///< where each point was found
    std::vector<TableCell> cells;                      ///< row-major: source × destination
    const TableCell& at(std::size_t source, std::size_t destination) const {
        return cells.at(source * destinations.size() + destination);
    }
};

struct PlannerOptions {
    /// Precompute the hierarchy (costs between the boundary passages of every non-leaf).
    bool hierarchy = true;
    /// Shorten the path through the corridor after the search (docs/planning.md).
    bool refine = true;
    /// A point outside every area but at most this far from a free-space leaf is moved just
    /// inside it: coordinates converted from WGS84 (or rounded midpoints of passages on an
    /// outer wall) miss the boundary by nanometres. 0 disables snapping.
    double snap_distance_m = 1e-4;
    /// Passed to costs::CostOptions for robots with a radius: areas with more passages keep
    /// costs only, and the polyline of a hop through them is computed when a route uses it
    /// (memory on big maps). A point robot's legs come from the convex cells, so its
    /// planner keeps no polylines at all.
    std::size_t store_paths_max_passages = 64;
    /// Landmarks of the ALT heuristic (costs from each to every passage, precomputed: one
    /// Dijkstra each; 8 × 8 bytes per passage). 0: the Euclidean bound only. Either way the
    /// search returns the same costs.
    std::size_t landmarks = 8;
    /// Skip doors into leaves with no other usable passage unless the route ends there
    /// (CostModel::segment_cost's triangle inequality makes that exact). false: search
    /// every door (a reference for tests, or a CostModel without that property).
    bool skip_dead_ends = true;
    /// Join the start and the goal to their areas' passages lazily: each join enters the
    /// search with its straight-line cost (a lower bound: CostModel::segment_cost grows
    /// with the length) and is measured exactly, by string pulling through the area's
    /// convex cells, only when the search pops it. false: measure every join first
    /// (TraversalCosts::from_point). Either way the search returns the same costs.
    bool lazy_joins = true;
    /// Refine by the funnel over the corridor's convex cells; false: by the coordinate
    /// descent that is otherwise only the fallback (a reference for tests).
    bool funnel = true;
    /// Threads for the per-area precomputation (traversal costs, convex cells), which is
    /// independent area by area; 0: every core. The planner is the same bit for bit.
    unsigned threads = 0;
};

/// Counts and build times (Planner::stats), for the benchmarks and tests.
struct PlannerStats {
    std::size_t leaf_areas = 0;          ///< free-space leaves with a cost table
    std::size_t usable_passages = 0;
    std::size_t edges = 0;               ///< directed passage-graph edges
    std::size_t hierarchy_areas = 0;     ///< non-leaf areas with a boundary table
    std::size_t boundary_pairs = 0;      ///< entries of those tables
    std::size_t cell_areas = 0;  ///< leaves cut into convex cells (joins and refinement)
    /// The build's times; 0 in a planner loaded from a prepared file, which computed none
    /// of it (the file does not record them, so that preparing a map twice gives the
    /// same file).
    double costs_ms = 0.0, graph_ms = 0.0, hierarchy_ms = 0.0, cells_ms = 0.0;
    /// Of the last Planner::update: areas whose costs / cells were computed anew, the
    /// total time.
    std::size_t updated_cost_areas = 0, updated_cell_areas = 0;
    double update_ms = 0.0;
};

struct PreparedPlanner;
struct LoadPreparedOptions;

/// Thread safety: the const member functions (locate, plan, passage_to_passage and the
/// accessors) may be called from several threads at once on one planner, and run in
/// parallel; the CostModel's const member functions are then called concurrently too (the
/// built-in ProfileCostModel is immutable). The non-const ones (block*, unblock*,
/// refresh_costs, assignment) need the planner to themselves, as with a standard
/// container: no query may run meanwhile.
class Planner {
public:
    /// Computes traversal costs (with the model's radius) and builds the passage graph and,
    /// by default, the hierarchy. The graph must outlive the planner.
    Planner(const model::AreaGraph& graph, std::shared_ptr<const CostModel> cost_model,
            PlannerOptions options = {});
    /// Uses costs computed already (their radius should match the model's).
    Planner(const model::AreaGraph& graph, costs::TraversalCosts costs,
            std::shared_ptr<const CostModel> cost_model, PlannerOptions options = {});
    ~Planner();
    Planner(Planner&&) noexcept;
    Planner& operator=(Planner&&) noexcept;

    const model::AreaGraph& graph() const noexcept;
    const costs::TraversalCosts& costs() const noexcept;
    const CostModel& cost_model() const noexcept;
    const PlannerStats& stats() const noexcept;
    /// Problems met while building (unusable passages, overlapping leaves, …).
    const Diagnostics& diagnostics() const noexcept;

    /// The free-space leaf holding (x, y) on `level`; ties between overlapping leaves go
    /// to the smallest area (then the lowest way id). O(log n + k·m) with a grid per level.
    LocatedPoint locate(const PlacePoint& point) const;

    /// Plans from `start` to `goal`. Reentrant: each call searches on scratch state of
    /// its own (a per-thread cache), so calls on one planner from several threads run in
    /// parallel, without a lock (see "Thread safety" above).
    PlanResult plan(const PlacePoint& start, const PlacePoint& goal,
                    SearchMode mode = SearchMode::hierarchical) const;

    /// Many-to-many: one Dijkstra over the passage graph per source, the destinations'
    /// joins measured once (not sources × destinations queries). Each cell's cost equals
    /// plan()'s between the two points (to rounding: sums in another order). `threads`
    /// sources are searched at once (0: std::thread::hardware_concurrency()); the result
    /// does not depend on it. O(S · (P log P + E) + (S + D) · join).
    CostTable table(const std::vector<PlacePoint>& sources, const std::vector<PlacePoint>& destinations,
                    unsigned threads = 1) const;

    /// The passage graph now (blocked areas and passages left out): a shortest path over
    /// its edges from passage a's node to b's costs passage_to_passage(a, b). O(P + E).
    RouteGraph route_graph() const;

    /// The cost from the crossing point of passage `from` to that of `to` (the penalties of
    /// every passage after `from` included), or nullopt when `to` cannot be reached.
    std::optional<double> passage_to_passage(PassageIndex from, PassageIndex to,
                                             SearchMode mode = SearchMode::hierarchical) const;

    /// Run-time closures (a closed door, an elevator out of service). Take effect at the
    /// next plan(); the hierarchy tables of the enclosing areas are bypassed until the
    /// element is unblocked. O(depth). Not concurrent with queries or with each other.
    void block_passage(PassageIndex passage);
    void unblock_passage(PassageIndex passage);
    void block_area(AreaIndex area);
    void unblock_area(AreaIndex area);
    /// Blocks every area and passage a reference names ("way/-179125", an osmAG:id, a way
    /// id or a name), resolved by model::AreaGraph::resolve_element (the order every module
    /// shares). Returns false when nothing matches. O(matches · depth).
    bool block(const std::string& reference);
    bool unblock(const std::string& reference);
    void unblock_all();
    /// The map changed (an area's polygon or tags, a passage added, removed or moved, an
    /// area added or removed): the planner moves to `graph`, built from the edited
    /// document (it must outlive the planner; the old graph may go once this returns).
    /// Only areas whose content changed get new traversal costs and convex cells (the
    /// others' are reused: same way, same polygon, passages and options); the passage
    /// graph, landmarks, hierarchy and point index are rebuilt, which needs no geometry.
    /// Blocked areas and passages stay blocked when their ways still exist. Every result
    /// afterwards equals that of a planner built on `graph`. Returns the number of areas
    /// re-costed. Runs on one thread (an edit changes a few areas: starting threads costs
    /// more than it saves). Not concurrent with queries.
    std::size_t update(const model::AreaGraph& graph);
    /// Re-evaluates the cost model for every area and passage (after the robot code
    /// changed its mind) and rebuilds the hierarchy. O(precompute). Not concurrent with
    /// queries.
    void refresh_costs();

    /// Writes the precomputation to `path` (planning/prepared.hpp), atomically and a section
    /// at a time (beside the planner, memory for its largest section only); an existing
    /// file is replaced only with `overwrite` (else io::WriteError). `source_map` is the
    /// file the graph was read from (its checksum goes in), `build` the options it was
    /// built with. The cost model must be a ProfileCostModel (any radius):
    /// PreparedError::unsupported otherwise. Blocked elements are not saved. O(size).
    void save_prepared(const std::string& path, const std::string& source_map,
                       const model::BuildOptions& build, bool overwrite = false) const;
    /// Loads a prepared file in one pass (memory-mapped): the planner equals the one that
    /// was saved, query for query. Refuses, with PreparedError, a file that is not one,
    /// from another format version, truncated, corrupt (checksum, or any index out of its
    /// table), stale (LoadPreparedOptions::source_map changed) or prepared for another
    /// profile or options than asked for. O(size).
    /// With LoadPreparedOptions::in_place the largest tables stay in the mapping instead
    /// of being copied (and the file must then not be rewritten in place while they live).
    static PreparedPlanner load_prepared(const std::string& path, const LoadPreparedOptions& options);
    static PreparedPlanner load_prepared(const std::string& path);
    /// The same from a prepared file's bytes in memory (they need not outlive the call);
    /// `name` names it in messages.
    static PreparedPlanner load_prepared_bytes(std::string_view bytes, const std::string& name,
                                               const LoadPreparedOptions& options);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    Planner();
    friend struct PreparedLoader;  // prepared_load.cpp
};

/// An element reference as "way/<id>".
std::string area_ref(const model::AreaGraph& graph, AreaIndex area);
std::string passage_ref(const model::AreaGraph& graph, PassageIndex passage);

}  // namespace osmag::planning
