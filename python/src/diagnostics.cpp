// osmag.Diagnostic and Map.validate: the validator's findings as Python values, with the
// codes of `osmag validate` (docs/diagnostics.md).
#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "osmag/validation/report.hpp"
#include "osmag/validation/validator.hpp"

namespace osmag::python {
namespace {

py::object location_tuple(const Diagnostic& d) {
    if (!d.location) return py::none();
    return py::make_tuple(d.location->x, d.location->y, d.location->level);
}

py::dict values_dict(const Diagnostic& d) {
    py::dict values;
    for (const auto& [name, value] : d.values) values[py::str(name)] = value;
    return values;
}

// The keys of `osmag validate --json`'s diagnostics.
py::dict diagnostic_dict(const Diagnostic& d) {
    py::dict result;
    result["code"] = d.code;
    result["severity"] = to_string(d.severity);
    result["message"] = d.message;
    result["elements"] = d.elements;
    result["file"] = file_name(d.file);
    result["line"] = d.line;
    if (d.location) {
        py::dict location;
        location["x"] = d.location->x;
        location["y"] = d.location->y;
        location["level"] = d.location->level;
        result["location"] = location;
    } else {
        result["location"] = py::none();
    }
    result["values"] = values_dict(d);
    return result;
}

std::vector<std::string> check_patterns(const py::object& checks) {
    if (checks.is_none()) return {};
    if (py::isinstance<py::str>(checks)) return validation::split_patterns(text_argument(checks, "checks"));
    if (!py::isinstance<py::sequence>(checks)) throw py::type_error("checks must be None, a str or a list of str");
    std::vector<std::string> patterns;
    for (const auto& item : checks) patterns.push_back(text_argument(item, "checks"));
    return patterns;
}

double tolerance(double value, const char* name) {
    if (!(value >= 0) || !std::isfinite(value)) throw py::value_error(std::string(name) + " must be a finite number >= 0");
    return value;
}

py::list validate(const model::Map& map, const py::object& checks, double outside, double boundary, double overlap,
                  double duplicate, bool measure_areas) {
    validation::ValidationOptions options;
    options.checks = check_patterns(checks);
    options.outside_tolerance_m = tolerance(outside, "outside_tolerance_m");
    options.boundary_tolerance_m = tolerance(boundary, "boundary_tolerance_m");
    options.overlap_tolerance_m2 = tolerance(overlap, "overlap_tolerance_m2");
    options.duplicate_tolerance_m = tolerance(duplicate, "duplicate_tolerance_m");
    options.measure_areas = measure_areas;
    Diagnostics diagnostics;
    {
        py::gil_scoped_release release;
        diagnostics = validation::validate(map.graph, map.diagnostics, options);
    }
    return diagnostic_list(diagnostics);
}

// `osmag validate --geojson`: one feature per shape of each diagnostic, in WGS84.
py::object diagnostics_geojson(const model::Map& map, const py::object& diagnostics) {
    Diagnostics list;
    if (diagnostics.is_none()) {
        py::gil_scoped_release release;
        list = validation::validate(map.graph, map.diagnostics);
    } else {
        if (!py::isinstance<py::sequence>(diagnostics) || py::isinstance<py::str>(diagnostics))
            throw py::type_error("diagnostics must be a list of osmag.Diagnostic");
        for (const auto& item : diagnostics) {
            if (!py::isinstance<Diagnostic>(item)) throw py::type_error("diagnostics must hold osmag.Diagnostic values");
            list.add(item.cast<Diagnostic>());
        }
    }
    return parse_json(validation::to_geojson(list, map.graph.frame(), -1));
}

py::list check_catalog() {
    py::list list;
    for (const auto& check : validation::check_catalog()) {
        py::dict entry;
        entry["code"] = check.code;
        entry["severity"] = to_string(check.severity);
        entry["summary"] = check.summary;
        entry["from_loading"] = check.from_loading;
        list.append(entry);
    }
    return list;
}

}  // namespace

void bind_diagnostics(py::module_& m) {
    py::class_<Diagnostic>(m, "Diagnostic", "A problem found in a map: a stable dotted code, a severity, the elements.")
        .def_readonly("code", &Diagnostic::code)
        .def_property_readonly("severity", [](const Diagnostic& d) { return std::string(to_string(d.severity)); })
        .def_readonly("message", &Diagnostic::message)
        .def_readonly("elements", &Diagnostic::elements)
        .def_property_readonly("file", [](const Diagnostic& d) { return file_name(d.file); })
        .def_readonly("line", &Diagnostic::line)
        .def_property_readonly("location", &location_tuple, "(x, y, level text) in the local frame, or None.")
        .def_property_readonly("values", &values_dict, "What was measured: {'distance_m': 19.8, …}.")
        .def("to_dict", &diagnostic_dict, "The diagnostic as `osmag validate --json` writes it.")
        .def("__repr__", [](const Diagnostic& d) {
            std::ostringstream s;
            s << "<osmag.Diagnostic " << to_string(d.severity) << ' ' << d.code;
            for (const auto& element : d.elements) s << ' ' << element;
            s << '>';
            return s.str();
        });
    map_class(m).def("validate", &validate, py::arg("checks") = py::none(), py::kw_only(),
                     py::arg("outside_tolerance_m") = 0.01, py::arg("boundary_tolerance_m") = 0.01,
                     py::arg("overlap_tolerance_m2") = 0.01, py::arg("duplicate_tolerance_m") = 0.01,
                     py::arg("measure_areas") = true,
                     "Runs the validator (as `osmag validate`); checks: glob patterns such as 'hierarchy.*,-graph.*'.");
    map_class(m).def("diagnostics_geojson", &diagnostics_geojson, py::arg("diagnostics") = py::none(),
                     "Diagnostics (default: validate()) as the GeoJSON error layer of `osmag validate --geojson`.");
    m.def("check_catalog", &check_catalog, "Every code the validator can report, with its usual severity.");
}

}  // namespace osmag::python
