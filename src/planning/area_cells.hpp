// Convex cells of the free-space leaves (internal), built with the planner for point
// robots: joins and refinement pull strings through them. Read-only after build().
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "osmag/geometry/convex_cells.hpp"
#include "osmag/geometry/site.hpp"
#include "passage_graph.hpp"

namespace osmag::planning {

class AreaCells {
public:
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    /// The cells of every free-space leaf whose free space is one simple polygon (the
    /// passages' nodes kept as vertices, so that a door is one edge) when the model's
    /// robot is a point; none otherwise. Returns the number of leaves with cells.
    /// The same, taking the cells of an area from `previous` (the cells of the map before
    /// an edit: Planner::update) when its cost table is the one they were cut from
    /// (TraversalCosts::update reused it); they are moved out of it. `reused` counts
    /// those. Areas are cut on `threads` threads (0: every core); the cells do not depend
    /// on it.
    std::size_t build(const PassageGraph& passages, AreaCells* previous = nullptr, std::size_t* reused = nullptr,
                      unsigned threads = 1);

    /// For the prepared planner file in two steps, so that reading can run beside the
    /// rest of the load: read() parses and checks the cells themselves, check() then
    /// checks them against `passages`' tables (ArchiveError, in `in`'s words).
    void save(BinaryWriter& out) const;
    void read(BinaryReader& in);
    void check(const BinaryReader& in, const PassageGraph& passages);

    /// The cells of `area`, or nullptr when it has none.
    const geometry::ConvexCells* cells(AreaIndex area) const {
        return area < tables_.size() && tables_[area] ? &*tables_[area] : nullptr;
    }
    /// The cell holding the crossing of passage position i of `area`, or -1 (none, or the
    /// passage is unusable). Precondition: cells(area).
    std::int32_t crossing_cell(AreaIndex area, std::size_t i) const { return crossing_cell_[area][i]; }

    /// The shortest path inside one leaf between two sites (i, j: their passage positions,
    /// when they are crossings): string pulling through the area's cells, else the costs'
    /// free space. Empty when there is none.
    std::vector<LocalPoint> path(AreaIndex area, const geometry::Site& from, const geometry::Site& to,
                                 std::size_t i = npos, std::size_t j = npos) const;

private:
    /// One area's cells, taken from previous's area `source` (whether they were); source
    /// may be no_index.
    bool build_area(AreaIndex area, AreaCells* previous, AreaIndex source);
    /// crossing_cell_ of `area`.
    void locate_crossings(AreaIndex area, const geometry::ConvexCells& cells);

    const PassageGraph* passages_ = nullptr;
    std::vector<std::optional<geometry::ConvexCells>> tables_;  // per area
    std::vector<std::vector<std::int32_t>> crossing_cell_;        // per area and passage position; -1: none
    // Per area: the cost table the cells were cut from (TraversalCosts::table_handle),
    // held so that its identity stays unique: Planner::update reuses the cells for it.
    std::vector<std::shared_ptr<const void>> sources_;
};

}  // namespace osmag::planning
