// The passage graph (internal): a vertex per passage, an edge per pair of usable passages
// of a leaf the robot may enter (a CSR array), the per-area and per-passage facts the
// search reads, and the run-time closures (blocked areas and passages).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/core/shared_array.hpp"
#include "osmag/costs/traversal_costs.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/cost_model.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::planning {

inline constexpr double infinity = std::numeric_limits<double>::infinity();
inline constexpr std::uint32_t none = model::no_index;

/// "way/-12 (name)": an area as messages name it.
std::string describe_area(const model::AreaGraph& graph, AreaIndex area);

/// An edge from passage u to `to` through the leaf of its run (EdgeRun), from u's
/// position in that leaf's cost table to position j. Sixteen bytes: a campus has millions.
struct PassageEdge {
    PassageIndex to;
    std::uint32_t j;
    double cost;  ///< the segment's cost plus the penalty of `to`
};

/// The edges from passage u through one leaf: PassageGraph::edges[begin, end), u at
/// position i of the leaf's cost table. A passage is in the tables of at most two
/// leaves (its two sides), so it has two runs, the lower area first; an empty run has
/// area `none` and i 0.
struct EdgeRun {
    AreaIndex area;
    std::uint32_t i;
    std::uint32_t begin, end;
};

/// Built once with the planner (refresh_costs() re-evaluates the model); the queries only
/// read it. The closures change through block*/unblock*, never during a query.
struct PassageGraph {
    const model::AreaGraph* graph = nullptr;
    const costs::TraversalCosts* costs = nullptr;
    const CostModel* model = nullptr;

    // Per area.
    std::vector<const costs::AreaCosts*> table;  // free-space leaves only
    std::vector<bool> allowed;
    std::vector<char> stairs;                    // the area is stairs (a leg's 3D length is its slope)
    std::vector<std::uint32_t> component;        // of the usable passage graph, per leaf
    std::vector<std::size_t> component_size_of;  // leaves per component (indexed by component)

    // Per passage.
    std::vector<double> z, level;
    std::vector<LocalPoint> crossing;
    std::vector<bool> usable;
    std::vector<double> penalty;
    std::vector<double> passage_seconds;  // CostModel::passage_time, asked once (routes cross hundreds)
    // Doors into a leaf with no other usable passage (most rooms): a route through one
    // must come back out through the area it came from, which is never cheaper than going
    // on directly (costs inside an area obey the triangle inequality: CostModel), so the
    // search only enters them to reach the goal.
    std::vector<char> dead_end;

    // The graph (CSR): the edges from passage u are its two runs, runs[2u] and runs[2u + 1],
    // edges[runs[2u].begin .. runs[2u + 1].end), each run's edges through one leaf. A
    // loaded planner views both in the prepared file (SharedArray).
    SharedArray<EdgeRun> runs;
    SharedArray<PassageEdge> edges;
    double lower_bound = 0.0;  // CostModel::lower_bound_per_metre, at least 0

    // Run-time closures.
    std::vector<int> blocked;          // per area: 1 when blocked itself
    std::vector<int> dirty;            // per area: blocked elements inside (hierarchy bypass)
    std::vector<int> passage_blocked;  // per passage

    /// Tables, levels, elevations and crossing points of every area and passage; clears
    /// the closures. `passage_levels` false: the passages' levels and elevations are left
    /// to load() (the prepared file holds them: finding them takes a campus 11 ms).
    void prepare(const model::AreaGraph& area_graph, const costs::TraversalCosts& traversal_costs,
                 const CostModel& cost_model, bool passage_levels = true);
    /// Passages the planner cannot use both ways, as diagnostics (the map still plans).
    Diagnostics report_passages() const;
    std::optional<Diagnostic> passage_problem(const model::Passage& passage) const;
    /// Asks the cost model about every area and passage.
    void evaluate_model();
    /// The edges, their counts into `stats`.
    void build_edges(PlannerStats& stats);
    void build_components();
    /// dead_end; all 0 unless `skip_dead_ends`.
    void build_dead_ends(bool skip_dead_ends);
    /// What evaluate_model, build_edges, build_components and build_dead_ends made, and
    /// the passages' levels and elevations, for the prepared planner file; load() reads
    /// it back after prepare(…, false), checking every
    /// index against the tables (ArchiveError).
    void save(BinaryWriter& out) const;
    void load(BinaryReader& in);
    /// Adds `delta` to the dirty count of `area` and its ancestors.
    void mark_dirty(AreaIndex area, int delta);

    std::uint32_t edges_begin(PassageIndex p) const { return runs[2 * std::size_t{p}].begin; }
    std::uint32_t edges_end(PassageIndex p) const { return runs[2 * std::size_t{p} + 1].end; }
    bool has_edges(PassageIndex p) const { return edges_end(p) > edges_begin(p); }
    /// The two runs of passage p.
    const EdgeRun* runs_of(PassageIndex p) const { return &runs[2 * std::size_t{p}]; }
    /// The run of passage p that holds edge e. Precondition: e is one of p's edges.
    const EdgeRun& run_of(PassageIndex p, std::uint32_t e) const {
        const EdgeRun* r = runs_of(p);
        return e < r[0].end ? r[0] : r[1];
    }
    bool area_usable(AreaIndex a) const { return table[a] && allowed[a] && !blocked[a]; }
    bool passage_open(PassageIndex p) const { return usable[p] && !passage_blocked[p]; }
    double segment_cost(AreaIndex area, double horizontal, double rise) const {
        return model->segment_cost(*graph, area, {horizontal, rise}).value_or(infinity);
    }
};

}  // namespace osmag::planning
