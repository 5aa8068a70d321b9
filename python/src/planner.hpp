// The Python Planner (planner.cpp) and what the table binding (table.cpp) shares with it.
#pragma once

#include <shared_mutex>

#include "route.hpp"

namespace osmag::python {

struct PlannerBinding {
    std::shared_ptr<model::Map> map;
    std::string profile_name;
    std::unique_ptr<planning::Planner> planner;
    mutable std::shared_mutex mutex;  ///< shared: queries; exclusive: block / unblock
};

inline planning::PlacePoint place(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

/// (K, 3) places from an array-like of numbers, each row checked as plan() checks one
/// ("what[k]: …" in the error). TypeError for a dtype that is not numeric.
std::vector<planning::PlacePoint> places_argument(const model::Map& map, const py::handle& places, bool latlon,
                                                  const char* what);

/// Planner.table and osmag.CostTable.
void bind_table(py::module_& m, py::class_<PlannerBinding>& planner);

}  // namespace osmag::python
