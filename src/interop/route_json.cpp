// A planned route as `osmag plan --json` / `--geojson` write it (docs/schemas/plan.schema.json),
// shared by the command and the Python package.
#include "osmag/interop/route_json.hpp"

#include <charconv>
#include <cmath>
#include <utility>

#include "osmag/geojson/geojson.hpp"

namespace osmag::interop {

const char* refinement_name(planning::Refinement refinement) {
    switch (refinement) {
    case planning::Refinement::funnel: return "funnel";
    case planning::Refinement::descent: return "descent";
    case planning::Refinement::none: break;
    }
    return "none";
}

std::string path_json(const std::vector<planning::PathPoint>& path) {
    std::string out = "[";
    char buffer[32];
    const auto number = [&](double v) {
        if (!std::isfinite(v)) return out.append("null"), void();
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
        out.append(buffer, ec == std::errc() ? end : buffer);
    };
    for (std::size_t k = 0; k < path.size(); ++k) {
        out += k ? ",{\"level\":" : "{\"level\":";
        number(path[k].level);
        out += ",\"x\":";
        number(path[k].x);
        out += ",\"y\":";
        number(path[k].y);
        out += ",\"z\":";
        number(path[k].z);
        out += '}';
    }
    return out + ']';
}

nlohmann::json route_json(const planning::PlanResult& r, const model::AreaGraph& graph, bool with_path) {
    nlohmann::json j;
    j["found"] = r.found;
    j["reason"] = r.reason;
    if (!r.message.empty()) j["message"] = r.message;
    j["length_m"] = r.found ? nlohmann::json(r.length_m) : nlohmann::json(nullptr);
    j["cost"] = r.found ? nlohmann::json(r.cost) : nlohmann::json(nullptr);
    j["time_s"] = r.found ? nlohmann::json(r.time_s) : nlohmann::json(nullptr);
    j["climbed_m"] = r.found ? nlohmann::json(r.climbed_m) : nlohmann::json(nullptr);
    auto areas = nlohmann::json::array(), area_names = nlohmann::json::array();
    for (auto a : r.areas) {
        areas.push_back(planning::area_ref(graph, a));
        area_names.push_back(graph.area(a).name);
    }
    auto passages = nlohmann::json::array(), passage_names = nlohmann::json::array();
    for (auto p : r.passages) {
        passages.push_back(planning::passage_ref(graph, p));
        passage_names.push_back(graph.passage(p).name);
    }
    j["areas"] = areas;
    j["area_names"] = area_names;
    j["passages"] = passages;
    j["passage_names"] = passage_names;
    if (with_path) {
        auto path = nlohmann::json::array();
        for (const auto& p : r.path) path.push_back({{"x", p.x}, {"y", p.y}, {"z", p.z}, {"level", p.level}});
        j["path"] = path;
    }
    const auto end = [&](const planning::LocatedPoint& l) {
        nlohmann::json e;
        e["area"] = l.found ? nlohmann::json(planning::area_ref(graph, l.area)) : nlohmann::json(nullptr);
        if (!l.found && l.nearest != model::no_index) {
            e["nearest_area"] = planning::area_ref(graph, l.nearest);
            e["nearest_distance_m"] = l.nearest_distance_m;
        }
        return e;
    };
    j["start"] = end(r.start);
    j["goal"] = end(r.goal);
    j["hierarchical"] = r.hierarchical;
    j["unrefined_length_m"] = r.found ? nlohmann::json(r.unrefined_length_m) : nlohmann::json(nullptr);
    j["refinement"] = refinement_name(r.refinement);
    return j;
}

nlohmann::json route_geojson(const planning::PlanResult& r, const model::AreaGraph& graph) {
    geojson::Writer writer(graph.frame());
    auto props = route_json(r, graph, false);
    if (r.found && !r.path.empty()) {
        std::vector<geojson::LocalPoint3> line;
        line.reserve(r.path.size());
        for (const auto& p : r.path) line.push_back({p.x, p.y, p.z});
        writer.add(writer.line_string(line), std::move(props));
        for (const auto& [role, p] : {std::pair{"start", r.path.front()}, std::pair{"goal", r.path.back()}})
            writer.add(writer.point(geojson::LocalPoint3{p.x, p.y, p.z}), {{"role", role}, {"level", p.level}});
    } else {
        writer.add(nullptr, std::move(props));
    }
    return writer.take_collection();
}

}  // namespace osmag::interop
