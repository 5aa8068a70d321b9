// Path refinement (internal): shortens a route through its corridor of areas and passages.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "osmag/geometry/shortest_path.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::planning {

/// The free space of an area (its polygon; refinement runs for point robots only), or
/// nullptr when it has none.
using FreeSpaceOf = std::function<const geometry::PolygonShortestPaths*(AreaIndex)>;

/// Moves each crossing of `legs` along its (two-node) passage to shorten the total 2D
/// length, by coordinate descent: for one crossing, with the path's last corner u before it
/// and first corner w after it, the best point of the passage is where the straight line
/// u–w meets it (or the nearer end). The two neighbouring legs are updated by pulling the
/// string: the new end is joined to u when it sees it, and u is dropped while the path no
/// longer bends around it (exact visibility and bend tests; a leg that would need a new
/// corner is recomputed as an exact shortest path). The corners may change, and the step
/// repeats. A move is kept only when it shortens the route, so the result is never
/// longer, and every leg stays a shortest path in its area. Crossings stay
/// exactly on their passage (geometry::Site::on_segment); Leg::enter_site / exit_site hold
/// them. Passages with more than two nodes keep their crossing point.
/// Returns the number of crossings moved. O(sweeps · k · cost of two shortest paths).
std::size_t refine_corridor(const model::AreaGraph& graph, std::vector<Leg>& legs, const FreeSpaceOf& free_space);

}  // namespace osmag::planning
