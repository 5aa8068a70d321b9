// What a Planner holds (internal): the inputs and the structures built from them. Built
// by the constructor and refresh_costs(); queries read it only (const).
#pragma once

#include <functional>
#include <memory>

#include "area_cells.hpp"
#include "osmag/core/binary.hpp"
#include "hierarchy.hpp"
#include "landmarks.hpp"
#include "osmag/planning/planner.hpp"
#include "passage_graph.hpp"
#include "point_locator.hpp"

namespace osmag::planning {

/// A prepared file's sections after the graph, each a reader over its own bytes.
struct PreparedSections {
    BinaryReader costs, passages, landmarks, hierarchy, cells, stats;
};

struct PlannerCore {
    const model::AreaGraph* graph = nullptr;
    costs::TraversalCosts costs;
    std::shared_ptr<const CostModel> model;
    PlannerOptions options;
    PlannerStats stats;
    Diagnostics diagnostics;

    PassageGraph passages;
    Landmarks landmarks;
    Hierarchy hierarchy;
    PointLocator locator;
    AreaCells cells;

    PlannerCore() = default;
    // The parts point into each other and into `costs`: the core stays where it is built.
    PlannerCore(const PlannerCore&) = delete;
    PlannerCore& operator=(const PlannerCore&) = delete;

    /// Everything, computing the traversal costs first when `compute_costs`.
    void build(bool compute_costs);
    /// What depends on the cost model, in two steps (refresh_costs() runs both): the
    /// passage graph's costs, components, dead ends and landmarks; then the hierarchy
    /// (when PlannerOptions::hierarchy).
    void build_graph();
    /// CostOptions::store_paths_max_passages: none for a point robot, whose legs are
    /// pulled through the convex cells.
    std::size_t stored_paths() const { return model->radius_m() == 0.0 ? 0 : options.store_paths_max_passages; }
    /// Planner::update.
    std::size_t update(const model::AreaGraph& next);
    void build_hierarchy();
    /// The parts after the graph in the prepared planner file (prepared.cpp), one section
    /// each. Loading (graph, model and options set) runs begin_costs, the cost tables'
    /// chunks (TraversalCosts::read_chunks, on both of the loader's threads), finish_costs,
    /// then load_search;
    /// the cells are read (AreaCells::read on sections.cells) and, on a large map, once
    /// finish_costs is done, the point index is built by whichever of the loader's two
    /// threads is free first, maybe beside load_search (locator.build reads only the graph
    /// and the passage graph's tables, which load_search leaves alone; a small map's is
    /// built after the join); then finish_load checks the cells against the tables and
    /// rebuilds the diagnostics.
    /// `section_written` runs after each section (the file writer empties `out` there).
    void save(BinaryWriter& out, const std::function<void()>& section_written) const;
    std::shared_ptr<costs::TraversalCosts::SharedLoad> begin_costs(PreparedSections& sections);
    void finish_costs(PreparedSections& sections, costs::TraversalCosts::SharedLoad& load);
    void load_search(PreparedSections& sections);
    void finish_load(const PreparedSections& sections);

    /// Whether a query in `mode` uses the hierarchy.
    bool hierarchical(SearchMode mode) const {
        return mode == SearchMode::hierarchical && options.hierarchy && !hierarchy.empty();
    }
};

/// The planner's state (Planner::impl_): the core, for planner.cpp and the prepared file.
struct Planner::Impl : PlannerCore {};

}  // namespace osmag::planning
