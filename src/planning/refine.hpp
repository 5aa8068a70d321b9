// Path refinement (internal): shortens a route through its corridor of areas and passages.
#pragma once

#include <functional>
#include <vector>

#include "osmag/geometry/shortest_path.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::planning {

using PolygonOf = std::function<const geometry::PolygonShortestPaths&(AreaIndex)>;

/// Moves each passage crossing of `legs` along its (two-node) passage to shorten the total
/// 2D length by coordinate descent: for each passage in turn, candidates along the passage
/// (a golden-section search where every constructed point lies exactly on the passage —
/// axis-parallel passages —, else its end nodes, eighths that happen to lie exactly on it,
/// and the midpoint). A candidate is taken only when it shortens the route, so the result
/// is never longer; every leg is recomputed as the exact shortest path in its polygon.
/// Returns the number of crossings moved.
std::size_t refine_corridor(const model::AreaGraph& graph, std::vector<Leg>& legs, const PolygonOf& polygon_of);

}  // namespace osmag::planning
