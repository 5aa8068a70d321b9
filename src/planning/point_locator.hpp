// Point location (internal): the free-space leaf holding a point of a level, through a
// uniform grid of the leaves' bounding boxes per level, then the exact test; snapping of
// points just outside; the nearest leaf for the message when none holds the point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "osmag/core/arena.hpp"
#include "osmag/geometry/polygon.hpp"
#include "passage_graph.hpp"

namespace osmag::planning {

class PointLocator {
public:
    /// Indexes the free-space leaves (with a cost table and at least three points):
    /// measure(*passages.graph), then index(passages).
    void build(const PassageGraph& passages);
    /// The part of build() that needs only the graph: every area's size and box (a
    /// loader does it before the cost tables are read). O(vertices).
    void measure(const model::AreaGraph& graph);
    /// The rest: the grids of each level's leaves. Precondition: measure() on the graph
    /// of `passages`. O(leaves + grid cells).
    void index(const PassageGraph& passages);
    /// See Planner::locate. `snap_distance_m`: PlannerOptions::snap_distance_m.
    LocatedPoint locate(const PlacePoint& point, double snap_distance_m) const;

private:
    /// A uniform grid of area bounding boxes for one level.
    struct LevelIndex {
        geometry::Box box;
        double cell = 1.0;
        std::size_t columns = 1, rows = 1;
        /// The grid's cells in one array (row-major): cell k holds
        /// cell_members[cell_begin[k], cell_begin[k + 1]), not a heap block per cell.
        std::vector<std::size_t> cell_begin;
        std::vector<AreaIndex> cell_members;
        std::vector<AreaIndex> members;

        std::size_t clamp_column(double x) const;
        std::size_t clamp_row(double y) const;
        ArrayView<AreaIndex> in_cell(std::size_t row, std::size_t column) const noexcept {
            const std::size_t k = row * columns + column;
            return {cell_members.data() + cell_begin[k], cell_begin[k + 1] - cell_begin[k]};
        }
    };
    LevelIndex make_index(const std::vector<AreaIndex>& members) const;
    /// The smallest leaf of `index` holding p (then the lowest way id) into `result`.
    void find_containing(const LevelIndex& index, LocalPoint p, double& best_size, LocatedPoint& result) const;
    /// The leaves of `index` within `tolerance` of p, with their distances.
    void gather_near(const LevelIndex& index, LocalPoint p, double tolerance,
                     std::vector<std::pair<double, AreaIndex>>& near) const;
    /// A point just inside the nearest leaf within `tolerance`, when there is one.
    bool snap(const LevelIndex* level, LocalPoint p, double tolerance, LocatedPoint& result) const;
    /// When no leaf holds the point: the nearest leaf of its level and the message.
    void describe_miss(const LevelIndex* level, const PlacePoint& point, LocatedPoint& result) const;

    const model::AreaGraph* graph_ = nullptr;
    std::vector<double> size_m2_;          // per area
    std::vector<geometry::Box> area_box_;  // per area
    std::map<double, LevelIndex> level_index_;
    LevelIndex levelless_;  // free-space leaves without a level: on every level
};

}  // namespace osmag::planning
