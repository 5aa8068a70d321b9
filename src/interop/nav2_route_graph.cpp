// Nav2 Route Server graphs from the passage graph (docs/interop.md).
#include "osmag/interop/nav2_route_graph.hpp"

#include <unordered_map>

#include "osmag/geojson/geojson.hpp"

namespace osmag::interop {
namespace {

bool on_level(const model::LevelSet& levels, const std::optional<double>& level) {
    return !level || levels.contains(*level);
}

}  // namespace

Nav2Graph nav2_route_graph(const planning::Planner& planner, const Nav2Options& options) {
    const auto& graph = planner.graph();
    const auto route = planner.route_graph();
    geojson::Writer writer(graph.frame(), options.wgs84 ? geojson::Coordinates::wgs84 : geojson::Coordinates::local_metres);
    std::unordered_map<model::PassageIndex, std::uint64_t> node_id;
    Nav2Graph out;
    for (const auto& node : route.nodes) {
        const auto& passage = graph.passage(node.passage);
        if (options.level && node.level != *options.level) continue;
        const std::uint64_t id = node_id.size() + 1;
        node_id[node.passage] = id;
        nlohmann::json metadata{{"passage", passage.ref().str()}, {"osmag_id", passage.osmag_id}, {"name", passage.name},
                                {"level", node.level}, {"z", node.z}};
        writer.add(writer.point(node.crossing), {{"id", id}, {"frame", options.frame}, {"metadata", metadata}});
    }
    out.nodes = node_id.size();
    std::uint64_t next_id = out.nodes + 1;
    for (const auto& edge : route.edges) {
        const auto from = node_id.find(edge.from), to = node_id.find(edge.to);
        const auto& area = graph.area(edge.area);
        if (from == node_id.end() || to == node_id.end() || !on_level(area.levels, options.level)) continue;
        const auto path = planner.costs().path(edge.area, edge.from_position, edge.to_position);
        nlohmann::json metadata{{"area", area.ref().str()}, {"area_name", area.name}, {"level", area.level_text},
                                {"class", area.type_text}, {"length_m", edge.length_m}};
        writer.add(writer.line_string(path),
                   {{"id", next_id++}, {"startid", from->second}, {"endid", to->second}, {"cost", edge.cost},
                    {"metadata", metadata}});
        ++out.edges;
    }
    out.collection = writer.take_collection();
    out.collection["name"] = "osmag route graph";
    // As in Nav2's example graphs, which carry it although their coordinates are metres in
    // the map frame; the loader reads only the features.
    out.collection["crs"] = {{"type", "name"},
                             {"properties",
                              {{"name", options.wgs84 ? "urn:ogc:def:crs:OGC:1.3:CRS84" : "urn:ogc:def:crs:EPSG::3857"}}}};
    return out;
}

}  // namespace osmag::interop
