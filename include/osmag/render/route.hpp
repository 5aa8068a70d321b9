// A route to draw: the metric 3D path of a plan, read from `osmag plan --json` output
// (docs/schemas/plan.schema.json) or taken from a planning::PlanResult.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "osmag/planning/planner.hpp"

namespace osmag::render {

/// One point of a route in the map's local frame (x east, y north, z up, metres) and the
/// OSM level it lies on.
struct RoutePoint {
    double x = 0.0, y = 0.0, z = 0.0;
    double level = 0.0;
};

struct Route {
    std::vector<RoutePoint> points;  ///< start first, goal last
    double length_m = 0.0;           ///< 3D length as the planner reported it (0 if unknown)
};

/// A route file that is not the JSON `osmag plan --json` writes, or holds no path.
class RouteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The path of a plan (empty when none was found). O(path length).
Route route_from_plan(const planning::PlanResult& plan);

/// Parses the JSON object of `osmag plan --json` (one query; for `--queries` output, one
/// line of it): its "path" array of {x, y, z, level} and "length_m". Throws RouteError for
/// malformed JSON, "found": false, a missing or empty path, or a point without finite
/// x, y and level (z defaults to 0). O(text size).
Route parse_route_json(std::string_view text);

}  // namespace osmag::render
