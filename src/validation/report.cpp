#include "osmag/validation/report.hpp"

#include <nlohmann/json.hpp>

namespace osmag::validation {
namespace {

using nlohmann::json;

json diagnostic_json(const Diagnostic& d) {
    json item;
    item["code"] = d.code;
    item["severity"] = to_string(d.severity);
    item["elements"] = d.elements;
    item["message"] = d.message;
    if (!d.file.empty()) item["file"] = d.file;
    item["line"] = d.line;
    if (d.location) {
        item["location"] = {{"x", d.location->x}, {"y", d.location->y}, {"level", d.location->level}};
    } else {
        item["location"] = nullptr;
    }
    json values = json::object();
    for (const auto& [name, value] : d.values) {
        values[name] = value;
        // Measured values also sit at the top level ("distance_m": 19.8) for easy filtering,
        // unless the name clashes with a fixed key.
        if (!item.contains(name)) item[name] = value;
    }
    item["values"] = values;
    return item;
}

json geometry_json(const Shape& shape, const model::LocalFrame& frame) {
    const auto position = [&frame](const std::array<double, 2>& p) {
        const auto geo = frame.to_geo({p[0], p[1]});
        return json::array({geo.lon, geo.lat});
    };
    json coordinates = json::array();
    switch (shape.kind) {
        case Shape::Kind::point:
            if (shape.rings.empty() || shape.rings[0].empty()) return nullptr;
            return {{"type", "Point"}, {"coordinates", position(shape.rings[0][0])}};
        case Shape::Kind::line:
            if (shape.rings.empty()) return nullptr;
            for (const auto& p : shape.rings[0]) coordinates.push_back(position(p));
            return {{"type", "LineString"}, {"coordinates", coordinates}};
        case Shape::Kind::polygon:
            for (const auto& ring : shape.rings) {
                json r = json::array();
                for (const auto& p : ring) r.push_back(position(p));
                coordinates.push_back(r);
            }
            return {{"type", "Polygon"}, {"coordinates", coordinates}};
    }
    return nullptr;
}

}  // namespace

ReportSummary summarise(const Diagnostics& diagnostics) {
    return {diagnostics.count(Severity::error), diagnostics.count(Severity::warning),
            diagnostics.count(Severity::info)};
}

std::string to_json(const Diagnostics& diagnostics, int indent) {
    const auto summary = summarise(diagnostics);
    json root;
    root["summary"] = {{"errors", summary.errors}, {"warnings", summary.warnings}, {"infos", summary.infos}};
    root["diagnostics"] = json::array();
    for (const auto& d : diagnostics) root["diagnostics"].push_back(diagnostic_json(d));
    return root.dump(indent) + "\n";
}

std::string to_geojson(const Diagnostics& diagnostics, const model::LocalFrame& frame, int indent) {
    json features = json::array();
    for (const auto& d : diagnostics) {
        json properties = {{"code", d.code},
                           {"severity", to_string(d.severity)},
                           {"message", d.message},
                           // JOSM and QGIS show strings best: elements joined as well as a list.
                           {"elements", d.elements},
                           {"line", d.line}};
        if (d.location) properties["level"] = d.location->level;
        for (const auto& [name, value] : d.values) properties[name] = value;
        std::vector<json> geometries;
        for (const auto& shape : d.shapes) {
            auto g = geometry_json(shape, frame);
            if (!g.is_null()) geometries.push_back(std::move(g));
        }
        if (geometries.empty() && d.location) {
            const auto geo = frame.to_geo({d.location->x, d.location->y});
            geometries.push_back({{"type", "Point"}, {"coordinates", json::array({geo.lon, geo.lat})}});
        }
        for (auto& g : geometries) {
            features.push_back({{"type", "Feature"}, {"geometry", std::move(g)}, {"properties", properties}});
        }
    }
    json root = {{"type", "FeatureCollection"}, {"features", features}};
    return root.dump(indent) + "\n";
}

}  // namespace osmag::validation
