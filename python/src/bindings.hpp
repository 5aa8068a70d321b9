// Shared pieces of the Python bindings (osmag._core): the handles Python holds, argument
// checks, and one bind_* function per topic (each in its own file).
//
// Lifetime: a model::Map is held by a shared_ptr; every object handed to Python that
// refers into a map (Area, Passage, Route, Planner, costs) holds that shared_ptr, so a
// Python `del map` never leaves a dangling view.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/core/shared_array.hpp"
#include "osmag/model/map.hpp"

namespace osmag::python {

namespace py = pybind11;

using MapPtr = std::shared_ptr<const model::Map>;
using MapClass = py::class_<model::Map, std::shared_ptr<model::Map>>;

/// An area of a map, as Python sees it.
struct AreaHandle {
    MapPtr map;
    model::AreaIndex index = model::no_index;
    const model::Area& get() const { return map->graph.area(index); }
};

/// A passage of a map, as Python sees it.
struct PassageHandle {
    MapPtr map;
    model::PassageIndex index = model::no_index;
    const model::Passage& get() const { return map->graph.passage(index); }
};

/// The Map class object registered by bind_map, to add methods from other files.
MapClass map_class(py::module_& m);

/// A file name from str, bytes or os.PathLike (os.fsencode). Throws TypeError (another
/// type) or ValueError (an embedded NUL, which would silently cut the name short).
std::string path_argument(const py::handle& path, const char* what = "path");
/// Text from C++ as str whatever its bytes (a file name in a message need not be UTF-8):
/// bad bytes become U+FFFD rather than a UnicodeDecodeError in place of the real text.
py::str lenient_str(const std::string& text);
/// A file name from C++ as Python gives file names (os.fsdecode: bytes that are not UTF-8
/// surrogate-escaped), so that a map loaded from such a path has a path.
py::object file_name(const std::string& name);
/// A str as UTF-8; UnicodeEncodeError (a ValueError) for lone surrogates.
std::string utf8_text(const py::handle& text);
/// A text argument without NUL bytes (names and references are matched as C++ strings).
std::string text_argument(const py::handle& text, const char* what);
/// A finite float (ints and numpy scalars too). TypeError / ValueError otherwise.
double finite_argument(const py::handle& value, const char* what);
/// Three finite numbers from a sequence (x, y, level). With `latlon` the first two are
/// latitude and longitude (range-checked) and are converted to the map's local frame.
/// The level must be one of the map's levels (ValueError otherwise).
std::array<double, 3> place_argument(const model::Map& map, const py::handle& place, bool latlon, const char* what);
/// The same checks on three numbers already read (plan_many's rows): finite, in range,
/// a known level; latitude and longitude converted with `latlon`.
std::array<double, 3> checked_place(const model::Map& map, std::array<double, 3> values, bool latlon,
                                    const std::string& what);
/// ValueError unless `level` is one of the map's levels ("what: level 7 is not a level of
/// the map (levels 1, 2)").
void check_level(const model::AreaGraph& graph, double level, const std::string& what);

/// Points as a new (N, 2) float64 array.
py::array_t<double> points_array(const std::vector<model::LocalPoint>& points);
py::array_t<double> points_array(const SharedArray<model::LocalPoint>& points);
/// The tags of an OSM element as a dict (in file order).
py::dict tags_dict(const io::Element& element);
/// Area / passage handles for indices (no_index → None).
py::object area_or_none(const MapPtr& map, model::AreaIndex index);
py::object passage_or_none(const MapPtr& map, model::PassageIndex index);
py::list area_list(const MapPtr& map, const std::vector<model::AreaIndex>& indices);
py::list passage_list(const MapPtr& map, const std::vector<model::PassageIndex>& indices);
/// Diagnostics as a list of osmag.Diagnostic.
py::list diagnostic_list(const Diagnostics& diagnostics);
/// json.loads(text).
py::object parse_json(const std::string& text);

/// A Map made from a document in memory (generate, merge): built as Map::load builds.
std::shared_ptr<model::Map> map_from_document(io::Document document, const std::string& name);

void bind_errors(py::module_& m);
void bind_map(py::module_& m);
void bind_diagnostics(py::module_& m);
void bind_planner(py::module_& m);
void bind_route(py::module_& m);
void bind_render(py::module_& m);
void bind_costs(py::module_& m);
void bind_generation(py::module_& m);
void bind_merge(py::module_& m);

}  // namespace osmag::python
