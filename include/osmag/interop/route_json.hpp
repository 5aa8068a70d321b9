// A planned route as JSON for callers of the planner (`osmag plan`, the Python package):
// the keys of docs/schemas/plan.schema.json, and a GeoJSON FeatureCollection of the path.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "osmag/planning/planner.hpp"

namespace osmag::interop {

/// "funnel", "descent" or "none".
const char* refinement_name(planning::Refinement refinement);

/// The route's fields (found, reason, lengths, cost, time, areas, passages, the ends, …);
/// the path too when `with_path`. Numbers of a route not found are null.
nlohmann::json route_json(const planning::PlanResult& route, const model::AreaGraph& graph, bool with_path = true);

/// The path as a 3D LineString (WGS84) carrying route_json's fields without the path, then
/// the start and the goal as Points; a route without a path is one feature with null
/// geometry.
nlohmann::json route_geojson(const planning::PlanResult& route, const model::AreaGraph& graph);

/// The path as JSON text, route_json's "path" written directly: a batch's lines spend most
/// of their time on it through nlohmann::json (one object per point). Numbers in the
/// shortest form that reads back the same (std::to_chars), as nlohmann::json writes them.
std::string path_json(const std::vector<planning::PathPoint>& path);

}  // namespace osmag::interop
