// The planner's passage graph as a Nav2 Route Server graph (GeoJSON, as its loader reads
// it: docs/interop.md): a Point feature per passage crossing point, a LineString feature
// per directed edge with the profile's cost and the exact path inside its area.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "osmag/planning/planner.hpp"

namespace osmag::interop {

struct Nav2Options {
    /// Only the nodes of passages on this level and the edges through areas on it whose two
    /// ends are such nodes (Nav2 serves one floor per graph file).
    std::optional<double> level;
    /// Coordinates [lon, lat] (WGS84, through the map's frame) instead of [x, y] metres in
    /// the map's local frame, the frame a robot's `map` frame uses.
    bool wgs84 = false;
    /// `properties.frame` of every node.
    std::string frame = "map";
};

struct Nav2Graph {
    nlohmann::json collection;  ///< the FeatureCollection
    std::size_t nodes = 0, edges = 0;
};

/// The graph of `planner` now (Planner::route_graph: blocked elements left out). Node ids
/// are 1 … nodes in passage order, edge ids follow (unique across both, as Nav2 wants);
/// each node has metadata {passage, osmag_id, name, level, z}, each edge cost and metadata
/// {area, area_name, level, class (the area's osmAG:areaType), length_m}. O(P + E + the
/// paths' points); paths not stored by the costs are computed (TraversalCosts::path).
Nav2Graph nav2_route_graph(const planning::Planner& planner, const Nav2Options& options = {});

}  // namespace osmag::interop
