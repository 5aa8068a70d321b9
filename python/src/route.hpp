// The Python Route: a planner's result with the map it refers to.
#pragma once

#include "bindings.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::python {

struct RouteBinding {
    MapPtr map;
    planning::PlanResult result;
};

/// The route's path as an (N, 4) float64 array of x, y, z, level.
py::array_t<double> path_array(const planning::PlanResult& result);

}  // namespace osmag::python
