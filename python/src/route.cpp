// osmag.Route: found, reason, lengths and times, the areas and passages crossed, the 3D
// path as numpy, and the same dict / GeoJSON as `osmag plan --json` / `--geojson`.
#include <sstream>

#include "osmag/geojson/geojson.hpp"
#include "osmag/interop/route_json.hpp"
#include "route.hpp"

namespace osmag::python {
namespace {

// A number that only means something for a route found.
py::object if_found(const RouteBinding& r, double value) {
    return r.result.found ? py::object(py::float_(value)) : py::object(py::none());
}

// The plan as `osmag plan --json` / `--geojson` write it (docs/schemas/plan.schema.json).
nlohmann::json route_json(const RouteBinding& r) { return interop::route_json(r.result, r.map->graph); }
std::string route_geojson(const RouteBinding& r) {
    return geojson::to_text(interop::route_geojson(r.result, r.map->graph), -1);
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
        .def_property_readonly("refinement", [](const RouteBinding& r) { return std::string(interop::refinement_name(r.result.refinement)); })
        .def_property_readonly("expanded", [](const RouteBinding& r) { return r.result.expanded; })
        .def("to_dict", [](const RouteBinding& r) { return parse_json(route_json(r).dump()); },
             "The route as `osmag plan --json` writes it.")
        .def("to_geojson", [](const RouteBinding& r) { return parse_json(route_geojson(r)); },
             "The route as `osmag plan --geojson` writes it (WGS84), as a dict.")
        .def("__bool__", [](const RouteBinding& r) { return r.result.found; })
        .def("__repr__", &route_repr);
}

}  // namespace osmag::python
