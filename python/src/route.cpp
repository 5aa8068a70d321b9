// osmag.Route: found, reason, lengths and times, the areas and passages crossed, the 3D
// path as numpy, and the same dict / GeoJSON as `osmag plan --json` / `--geojson`.
#include <sstream>

#include "osmag/geojson/geojson.hpp"
#include "route.hpp"

namespace osmag::python {
namespace {

const char* refinement_name(planning::Refinement refinement) {
    switch (refinement) {
    case planning::Refinement::funnel: return "funnel";
    case planning::Refinement::descent: return "descent";
    case planning::Refinement::none: break;
    }
    return "none";
}

// A number that only means something for a route found.
py::object if_found(const RouteBinding& r, double value) {
    return r.result.found ? py::object(py::float_(value)) : py::object(py::none());
}

// The plan as nlohmann JSON with `osmag plan --json`'s keys (docs/schemas/plan.schema.json).
nlohmann::json route_json(const RouteBinding& r) {
    const auto& graph = r.map->graph;
    const auto& result = r.result;
    const auto number = [&](double v) { return result.found ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json j{{"found", result.found}, {"reason", result.reason}, {"length_m", number(result.length_m)},
                     {"cost", number(result.cost)}, {"time_s", number(result.time_s)},
                     {"climbed_m", number(result.climbed_m)}, {"unrefined_length_m", number(result.unrefined_length_m)},
                     {"hierarchical", result.hierarchical}, {"refinement", refinement_name(result.refinement)}};
    if (!result.message.empty()) j["message"] = result.message;
    auto areas = nlohmann::json::array(), area_names = nlohmann::json::array();
    for (const auto a : result.areas) {
        areas.push_back(planning::area_ref(graph, a));
        area_names.push_back(graph.area(a).name);
    }
    auto passages = nlohmann::json::array(), passage_names = nlohmann::json::array();
    for (const auto p : result.passages) {
        passages.push_back(planning::passage_ref(graph, p));
        passage_names.push_back(graph.passage(p).name);
    }
    j["areas"] = areas;
    j["area_names"] = area_names;
    j["passages"] = passages;
    j["passage_names"] = passage_names;
    auto path = nlohmann::json::array();
    for (const auto& p : result.path) path.push_back({{"x", p.x}, {"y", p.y}, {"z", p.z}, {"level", p.level}});
    j["path"] = path;
    const auto end = [&](const planning::LocatedPoint& l) {
        nlohmann::json e{{"area", l.found ? nlohmann::json(planning::area_ref(graph, l.area)) : nlohmann::json(nullptr)}};
        if (!l.found && l.nearest != model::no_index) {
            e["nearest_area"] = planning::area_ref(graph, l.nearest);
            e["nearest_distance_m"] = l.nearest_distance_m;
        }
        return e;
    };
    j["start"] = end(result.start);
    j["goal"] = end(result.goal);
    return j;
}

// A LineString of the path (3D, WGS84) carrying the plan's fields, then the start and the
// goal as Points; without a path, one feature with null geometry.
std::string route_geojson(const RouteBinding& r) {
    geojson::Writer writer(r.map->graph.frame());
    auto properties = route_json(r);
    properties.erase("path");
    const auto& path = r.result.path;
    if (r.result.found && !path.empty()) {
        std::vector<geojson::LocalPoint3> line;
        line.reserve(path.size());
        for (const auto& p : path) line.push_back({p.x, p.y, p.z});
        writer.add(writer.line_string(line), std::move(properties));
        writer.add(writer.point(geojson::LocalPoint3{path.front().x, path.front().y, path.front().z}),
                   {{"role", "start"}, {"level", path.front().level}});
        writer.add(writer.point(geojson::LocalPoint3{path.back().x, path.back().y, path.back().z}),
                   {{"role", "goal"}, {"level", path.back().level}});
    } else {
        writer.add(nullptr, std::move(properties));
    }
    return geojson::to_text(writer.take_collection(), -1);
}

std::string route_repr(const RouteBinding& r) {
    std::ostringstream s;
    if (!r.result.found) {
        s << "<osmag.Route not found: " << r.result.reason << '>';
        return s.str();
    }
    s.precision(6);
    s << "<osmag.Route " << r.result.length_m << " m, " << r.result.time_s << " s, " << r.result.areas.size()
      << " areas, " << r.result.passages.size() << " passages>";
    return s.str();
}

}  // namespace

py::array_t<double> path_array(const planning::PlanResult& result) {
    py::array_t<double> array({static_cast<py::ssize_t>(result.path.size()), py::ssize_t{4}});
    auto view = array.mutable_unchecked<2>();
    for (std::size_t k = 0; k < result.path.size(); ++k) {
        const auto& p = result.path[k];
        view(k, 0) = p.x;
        view(k, 1) = p.y;
        view(k, 2) = p.z;
        view(k, 3) = p.level;
    }
    return array;
}

void bind_route(py::module_& m) {
    py::class_<RouteBinding>(m, "Route", "A planned route (Planner.plan): found or why not, lengths, the 3D path.")
        .def_property_readonly("found", [](const RouteBinding& r) { return r.result.found; })
        .def_property_readonly("reason", [](const RouteBinding& r) { return r.result.reason; })
        .def_property_readonly("message", [](const RouteBinding& r) { return r.result.message; })
        .def_property_readonly("length_m", [](const RouteBinding& r) { return if_found(r, r.result.length_m); })
        .def_property_readonly("unrefined_length_m", [](const RouteBinding& r) { return if_found(r, r.result.unrefined_length_m); })
        .def_property_readonly("cost", [](const RouteBinding& r) { return if_found(r, r.result.cost); })
        .def_property_readonly("time_s", [](const RouteBinding& r) { return if_found(r, r.result.time_s); })
        .def_property_readonly("climbed_m", [](const RouteBinding& r) { return if_found(r, r.result.climbed_m); })
        .def_property_readonly("areas", [](const RouteBinding& r) { return area_list(r.map, r.result.areas); })
        .def_property_readonly("passages", [](const RouteBinding& r) { return passage_list(r.map, r.result.passages); })
        .def_property_readonly("path", [](const RouteBinding& r) { return path_array(r.result); },
                               "(N, 4) float64: x, y, z (metres, local frame), level.")
        .def_property_readonly("start_area", [](const RouteBinding& r) {
            return r.result.start.found ? area_or_none(r.map, r.result.start.area) : py::object(py::none());
        })
        .def_property_readonly("goal_area", [](const RouteBinding& r) {
            return r.result.goal.found ? area_or_none(r.map, r.result.goal.area) : py::object(py::none());
        })
        .def_property_readonly("hierarchical", [](const RouteBinding& r) { return r.result.hierarchical; })
        .def_property_readonly("refinement", [](const RouteBinding& r) { return std::string(refinement_name(r.result.refinement)); })
        .def_property_readonly("expanded", [](const RouteBinding& r) { return r.result.expanded; })
        .def("to_dict", [](const RouteBinding& r) { return parse_json(route_json(r).dump()); },
             "The route as `osmag plan --json` writes it.")
        .def("to_geojson", [](const RouteBinding& r) { return parse_json(route_geojson(r)); },
             "The route as `osmag plan --geojson` writes it (WGS84), as a dict.")
        .def("__bool__", [](const RouteBinding& r) { return r.result.found; })
        .def("__repr__", &route_repr);
}

}  // namespace osmag::python
