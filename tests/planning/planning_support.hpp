// Test helpers for planning: maps built in code, loading, and the free-space path checker.
#pragma once

#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::test {

/// A document and its graph (not movable: the graph points into the document).
struct Map {
    io::Document document;
    Diagnostics diagnostics;
    model::AreaGraph graph;
};
std::unique_ptr<Map> load_map_file(const std::string& path);
std::unique_ptr<Map> load_map_string(const std::string& xml);

/// Writes osmAG XML with nodes placed in metres of the local frame (origin 31 N, 121 E).
/// Nodes are shared by position and layer, so touching polygons share boundary nodes.
class MapBuilder {
public:
    using Tags = std::vector<std::pair<std::string, std::string>>;
    /// The node at (x, y) in `layer` (created once).
    long long node(double x, double y, int layer = 0);
    /// From now on (x, y) is one node in every layer (a wall common to several floors).
    void share(double x, double y);
    /// An area over the ring of points (without the closing repeat) and returns its way id.
    long long area(const std::vector<std::pair<double, double>>& ring, int layer, const Tags& tags);
    long long passage(std::pair<double, double> a, std::pair<double, double> b, int layer_a, int layer_b,
                      const Tags& tags);
    std::string xml(bool reverse_ways = false) const;

private:
    std::map<std::tuple<int, long long, long long>, long long> nodes_;
    std::map<std::pair<long long, long long>, bool> shared_;
    std::vector<std::pair<long long, std::pair<double, double>>> node_list_;
    std::vector<std::string> ways_;
    long long next_node_ = -2, next_way_ = -1000;
};

/// A random place: a random vertex of a random leaf pulled 30% towards another of its
/// vertices, kept when the planner locates it. Precondition: the map has a leaf the
/// planner locates such points in.
planning::PlacePoint random_place(const model::AreaGraph& graph, const planning::Planner& planner, std::mt19937& random);

/// Problems of a returned path: each leg must lie in the closed polygon of a free-space
/// leaf (exact visibility tests), consecutive legs must meet at a point of the passage
/// joining their areas, the start and goal legs must start/end at the query points.
/// Empty when the path is fine.
std::vector<std::string> path_problems(const model::AreaGraph& graph, const planning::PlanResult& result,
                                       const planning::PlacePoint& start, const planning::PlacePoint& goal);

/// The crossing point costs uses for a passage, rounded (docs/costs.md).
model::LocalPoint crossing_point(const model::Passage& passage);

}  // namespace osmag::test
