#include "osmag/render/geojson_export.hpp"

#include <nlohmann/json.hpp>

#include "osmag/io/document.hpp"

namespace osmag::render {
namespace {

using nlohmann::json;

bool area_on_level(const model::Area& area, double level) { return area.levels.contains(level); }

bool passage_on_level(const model::AreaGraph& graph, const model::Passage& passage, double level) {
    if (!passage.levels.empty()) return passage.levels.contains(level);
    for (const auto* end : {&passage.from, &passage.to})
        if (end->resolved() && graph.area(end->target).levels.contains(level)) return true;
    return false;
}

json ref_or_null(const model::AreaGraph& graph, model::AreaIndex area) {
    if (area == model::no_index) return nullptr;
    return graph.area(area).ref().str();
}

json properties(const model::AreaGraph& graph, std::size_t way, const io::ElementRef& ref, int line,
                const char* kind) {
    json props = json::object();
    for (const auto& tag : graph.document().ways.at(way).tags) props[tag.key] = tag.value;
    props["element"] = ref.str();
    props["line"] = line;
    props["kind"] = kind;
    return props;
}

// [lon, lat] as in the GeoJSON of `osmag validate` and `osmag plan`.
json position(const model::LocalFrame& frame, const model::LocalPoint& p) {
    const auto geo = frame.to_geo(p);
    return json::array({geo.lon, geo.lat});
}

json area_geometry(const model::AreaGraph& graph, const model::Area& area) {
    const auto& ring = area.polygon;
    if (ring.size() < 3) return nullptr;
    // Shoelace sign in the local frame (x east, y north) = orientation on the map.
    double twice_area = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const auto& a = ring[i];
        const auto& b = ring[(i + 1) % ring.size()];
        twice_area += a.x * b.y - b.x * a.y;
    }
    json coordinates = json::array();
    const auto add = [&](std::size_t i) { coordinates.push_back(position(graph.frame(), ring[i])); };
    if (twice_area >= 0) {
        for (std::size_t i = 0; i < ring.size(); ++i) add(i);
    } else {
        for (std::size_t i = ring.size(); i-- > 0;) add(i);
    }
    coordinates.push_back(coordinates.front());
    return {{"type", "Polygon"}, {"coordinates", json::array({coordinates})}};
}

json passage_geometry(const model::AreaGraph& graph, const model::Passage& passage) {
    if (passage.points.size() < 2) return nullptr;
    json coordinates = json::array();
    for (const auto& p : passage.points) coordinates.push_back(position(graph.frame(), p));
    return {{"type", "LineString"}, {"coordinates", coordinates}};
}

}  // namespace

std::string export_geojson(const model::AreaGraph& graph, const GeoJsonExportOptions& options,
                           GeoJsonExportStats* stats) {
    GeoJsonExportStats counted;
    json features = json::array();
    if (options.areas) {
        for (const auto& area : graph.areas()) {
            if (options.leaves_only && !area.is_leaf()) continue;
            if (options.level && !area_on_level(area, *options.level)) continue;
            auto props = properties(graph, area.way, area.ref(), area.line, "area");
            props["parent"] = ref_or_null(graph, area.parent);
            features.push_back({{"type", "Feature"},
                                {"id", area.ref().str()},
                                {"geometry", area_geometry(graph, area)},
                                {"properties", std::move(props)}});
            ++counted.areas;
        }
    }
    if (options.passages) {
        for (const auto& passage : graph.passages()) {
            if (options.level && !passage_on_level(graph, passage, *options.level)) continue;
            auto props = properties(graph, passage.way, passage.ref(), passage.line, "passage");
            props["from"] = ref_or_null(graph, passage.from.target);
            props["to"] = ref_or_null(graph, passage.to.target);
            features.push_back({{"type", "Feature"},
                                {"id", passage.ref().str()},
                                {"geometry", passage_geometry(graph, passage)},
                                {"properties", std::move(props)}});
            ++counted.passages;
        }
    }
    if (stats) *stats = counted;
    const json root = {{"type", "FeatureCollection"}, {"features", std::move(features)}};
    return root.dump(options.indent, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace osmag::render
