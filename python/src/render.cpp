// Map.render_svg / render_png (`osmag render`) and Map.to_geojson (`osmag export --geojson`).
#include <cmath>

#include "osmag/render/geojson_export.hpp"
#include "osmag/render/picture.hpp"
#include "osmag/validation/validator.hpp"
#include "route.hpp"

namespace osmag::python {
namespace {

std::vector<double> levels_argument(const model::Map& map, const py::object& level) {
    if (level.is_none()) return {};
    std::vector<double> levels;
    if (py::isinstance<py::sequence>(level) && !py::isinstance<py::str>(level)) {
        for (const auto& item : level) levels.push_back(finite_argument(item, "level"));
    } else {
        levels.push_back(finite_argument(level, "level"));
    }
    for (const double l : levels) check_level(map.graph, l, "level");
    return levels;
}

Severity severity_argument(const std::string& text) {
    if (text == "error") return Severity::error;
    if (text == "warning") return Severity::warning;
    if (text == "info") return Severity::info;
    throw py::value_error("min_severity must be 'error', 'warning' or 'info', not '" + text + "'");
}

// What render_svg draws on top of the map: nothing, the validator's findings
// (diagnostics=True), or the given list of osmag.Diagnostic.
std::optional<Diagnostics> diagnostics_argument(const model::Map& map, const py::object& diagnostics) {
    if (diagnostics.is_none()) return std::nullopt;
    if (py::isinstance<py::bool_>(diagnostics)) {
        if (!diagnostics.cast<bool>()) return std::nullopt;
        py::gil_scoped_release release;
        return validation::validate(map.graph, map.diagnostics);
    }
    if (!py::isinstance<py::sequence>(diagnostics) || py::isinstance<py::str>(diagnostics))
        throw py::type_error("diagnostics must be a bool or a list of osmag.Diagnostic");
    Diagnostics list;
    for (const auto& item : diagnostics) {
        if (!py::isinstance<Diagnostic>(item)) throw py::type_error("diagnostics must hold osmag.Diagnostic values");
        list.add(item.cast<Diagnostic>());
    }
    return list;
}

std::optional<render::Route> route_argument(const model::Map& map, const py::object& route) {
    if (route.is_none()) return std::nullopt;
    if (!py::isinstance<RouteBinding>(route)) throw py::type_error("route must be an osmag.Route");
    const auto& binding = route.cast<const RouteBinding&>();
    if (binding.map.get() != &map) throw py::value_error("route was planned on another map");
    render::Route drawn;
    if (!binding.result.found) return drawn;
    drawn.length_m = binding.result.length_m;
    for (const auto& p : binding.result.path) drawn.points.push_back({p.x, p.y, p.z, p.level});
    return drawn;
}

struct RenderArguments {
    py::object level, route, diagnostics;
    int width = 1600, height = 0;
    bool leaves_only = false, labels = true, legend = true;
    std::string title, min_severity = "warning";
};

render::Picture draw(const model::Map& map, const RenderArguments& a) {
    if (a.width < 200 || a.width > 20000) throw py::value_error("width must be in [200, 20000]");
    if (a.height != 0 && (a.height < 150 || a.height > 20000)) throw py::value_error("height must be 0 or in [150, 20000]");
    render::PictureOptions options;
    options.levels = levels_argument(map, a.level);
    options.width = a.width;
    options.height = a.height;
    options.leaves_only = a.leaves_only;
    options.labels = a.labels;
    options.legend = a.legend;
    options.min_severity = severity_argument(a.min_severity);
    options.title = a.title;
    const auto route = route_argument(map, a.route);
    const auto diagnostics = diagnostics_argument(map, a.diagnostics);
    py::gil_scoped_release release;
    return render::render_svg(map.graph, options, route ? &*route : nullptr, diagnostics ? &*diagnostics : nullptr);
}

std::string render_svg(const model::Map& map, const py::object& level, const py::object& route,
                       const py::object& diagnostics, int width, int height, bool leaves_only, bool labels, bool legend,
                       const std::string& title, const std::string& min_severity) {
    return draw(map, {level, route, diagnostics, width, height, leaves_only, labels, legend, title, min_severity}).svg;
}

py::bytes render_png(const model::Map& map, const py::object& level, const py::object& route,
                     const py::object& diagnostics, int width, int height, bool leaves_only, bool labels, bool legend,
                     const std::string& title, const std::string& min_severity) {
    const auto picture =
        draw(map, {level, route, diagnostics, width, height, leaves_only, labels, legend, title, min_severity});
    std::string png;
    {
        py::gil_scoped_release release;
        png = render::svg_to_png(picture.svg, picture.width, picture.height);
    }
    return py::bytes(png);
}

py::object to_geojson(const model::Map& map, const py::object& level, bool leaves_only, bool areas, bool passages) {
    render::GeoJsonExportOptions options;
    if (!level.is_none()) {
        options.level = finite_argument(level, "level");
        check_level(map.graph, *options.level, "level");
    }
    options.leaves_only = leaves_only;
    options.areas = areas;
    options.passages = passages;
    options.indent = -1;
    return parse_json(render::export_geojson(map.graph, options));
}

}  // namespace

void bind_render(py::module_& m) {
    auto cls = map_class(m);
    cls.def("render_svg", &render_svg, py::arg("level") = py::none(), py::arg("route") = py::none(),
            py::arg("diagnostics") = false, py::kw_only(), py::arg("width") = 1600, py::arg("height") = 0,
            py::arg("leaves_only") = false, py::arg("labels") = true, py::arg("legend") = true, py::arg("title") = "",
            py::arg("min_severity") = "warning",
            "The floors as SVG text (as `osmag render`): level None (all), a level or a list; a Route; "
            "diagnostics True (validate first) or a list of Diagnostic.");
    cls.def("render_png", &render_png, py::arg("level") = py::none(), py::arg("route") = py::none(),
            py::arg("diagnostics") = false, py::kw_only(), py::arg("width") = 1600, py::arg("height") = 0,
            py::arg("leaves_only") = false, py::arg("labels") = true, py::arg("legend") = true, py::arg("title") = "",
            py::arg("min_severity") = "warning", "The same picture as PNG bytes.");
    cls.def("to_geojson", &to_geojson, py::arg("level") = py::none(), py::kw_only(), py::arg("leaves_only") = false,
            py::arg("areas") = true, py::arg("passages") = true,
            "Areas and passages as a GeoJSON FeatureCollection (WGS84) dict, as `osmag export --geojson`.");
}

}  // namespace osmag::python
