// Many-to-many cost tables (internal): Planner::table on a planner's core.
#pragma once

#include <vector>

#include "planner_core.hpp"

namespace osmag::planning {

CostTable cost_table(const PlannerCore& core, const std::vector<PlacePoint>& sources,
                     const std::vector<PlacePoint>& destinations, unsigned threads);

}  // namespace osmag::planning
