// Path refinement (internal): shortens a route through its corridor of areas and passages.
#pragma once

#include <vector>

#include "osmag/model/area_graph.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::planning {

/// Moves each passage crossing of `legs` along its passage to shorten the total 2D length;
/// never makes it longer, and keeps every leg inside its (closed) area polygon.
void refine_corridor(const model::AreaGraph& graph, std::vector<Leg>& legs);

}  // namespace osmag::planning
