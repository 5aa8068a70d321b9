// osmag.load / loads, Map, Area, Passage, Frame and the root node: the model as Python
// objects. Everything here is read-only: a Map is what was read, and saving it is lossless.
#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::python {
namespace {

/// The root node: the origin of the local frame.
struct RootNode {
    io::ElementId id = 0;
    double lat = 0.0, lon = 0.0;
};

model::BuildOptions build_options(const py::object& origin, double default_floor_height) {
    model::BuildOptions options;
    if (!(std::isfinite(default_floor_height) && default_floor_height > 0))
        throw py::value_error("default_floor_height must be a finite number > 0");
    options.default_floor_height = default_floor_height;
    if (origin.is_none()) return options;
    if (!py::isinstance<py::sequence>(origin) || py::isinstance<py::str>(origin) ||
        py::len(origin) != 2)
        throw py::type_error("origin must be (lat, lon)");
    const auto items = py::reinterpret_borrow<py::sequence>(origin);
    const double lat = finite_argument(items[0], "origin"), lon = finite_argument(items[1], "origin");
    if (std::abs(lat) > 90 || std::abs(lon) > 180) throw py::value_error("origin: latitude or longitude out of range");
    options.origin = model::GeoPoint{lat, lon};
    return options;
}

std::shared_ptr<model::Map> load(const py::object& path, const py::object& origin, double floor_height) {
    const std::string name = path_argument(path);
    const auto options = build_options(origin, floor_height);
    std::unique_ptr<model::Map> map;
    {
        py::gil_scoped_release release;
        map = model::Map::load(name, options);
    }
    return std::shared_ptr<model::Map>(std::move(map));
}

std::shared_ptr<model::Map> loads(const py::object& text, const std::string& source_name, const py::object& origin,
                                  double floor_height) {
    std::string xml;
    if (py::isinstance<py::bytes>(text)) xml = text.cast<std::string>();
    else if (py::isinstance<py::str>(text)) xml = utf8_text(text);
    else throw py::type_error("loads() takes the XML as str or bytes");
    const auto options = build_options(origin, floor_height);
    return std::shared_ptr<model::Map>(model::Map::from_string(xml, source_name, options));
}

/// The areas and passages a user's reference names (resolve_element's order), or KeyError.
model::ElementMatches matches_or_key_error(const model::Map& map, const py::handle& reference) {
    std::string text;
    if (py::isinstance<py::int_>(reference) && !py::isinstance<py::bool_>(reference))
        text = std::string(py::str(reference));
    else
        text = text_argument(reference, "reference");
    auto matches = map.graph.resolve_element(text);
    if (!matches.found()) throw py::key_error(model::describe(map.graph, matches));
    return matches;
}

AreaHandle area_by_reference(const std::shared_ptr<model::Map>& map, const py::handle& reference) {
    const auto matches = matches_or_key_error(*map, reference);
    if (matches.areas.empty()) throw py::key_error("no area: " + model::describe(map->graph, matches));
    if (matches.areas.size() > 1)
        throw py::key_error("ambiguous: " + model::describe(map->graph, matches) + "; name one of them as way/ID");
    return {map, matches.areas.front()};
}

PassageHandle passage_by_reference(const std::shared_ptr<model::Map>& map, const py::handle& reference) {
    const auto matches = matches_or_key_error(*map, reference);
    if (matches.passages.empty()) throw py::key_error("no passage: " + model::describe(map->graph, matches));
    if (matches.passages.size() > 1)
        throw py::key_error("ambiguous: " + model::describe(map->graph, matches) + "; name one of them as way/ID");
    return {map, matches.passages.front()};
}

py::object optional_float(const std::optional<double>& value) {
    return value ? py::object(py::float_(*value)) : py::object(py::none());
}

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Many points at once: an (N, 2) array in, an (N, 2) array out, each row converted by
// `convert` after `check` accepted it.
template <typename Check, typename Convert>
py::array_t<double> convert_rows(const PointArray& points, const char* what, Check check, Convert convert) {
    if (points.ndim() != 2 || points.shape(1) != 2)
        throw py::value_error(std::string(what) + ": expected an array of shape (N, 2)");
    const auto in = points.unchecked<2>();
    py::array_t<double> result({in.shape(0), py::ssize_t{2}});
    auto out = result.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < in.shape(0); ++k) {
        if (!check(in(k, 0), in(k, 1))) throw py::value_error(std::string(what) + ": row " + std::to_string(k) + " is out of range");
        const auto converted = convert(in(k, 0), in(k, 1));
        out(k, 0) = converted.first;
        out(k, 1) = converted.second;
    }
    return result;
}

bool valid_latlon(double lat, double lon) {
    return std::isfinite(lat) && std::isfinite(lon) && std::abs(lat) <= 90 && std::abs(lon) <= 180;
}

void bind_frame_arrays(py::class_<model::LocalFrame>& frame) {
    frame.def("to_local", [](const model::LocalFrame& f, const PointArray& latlon) {
        return convert_rows(latlon, "to_local", valid_latlon, [&](double lat, double lon) {
            const auto p = f.to_local(lat, lon);
            return std::pair{p.x, p.y};
        });
    }, py::arg("latlon"), "(N, 2) lat, lon → (N, 2) x, y.");
    frame.def("to_latlon", [](const model::LocalFrame& f, const PointArray& xy) {
        const auto finite = [](double x, double y) { return std::isfinite(x) && std::isfinite(y); };
        return convert_rows(xy, "to_latlon", finite, [&](double x, double y) {
            const auto g = f.to_geo({x, y});
            return std::pair{g.lat, g.lon};
        });
    }, py::arg("xy"), "(N, 2) x, y → (N, 2) lat, lon.");
}

void bind_frame(py::module_& m) {
    py::class_<model::LocalFrame> frame(m, "Frame", "The local metric frame: East-North-Up at an origin, metres.");
    frame.def(py::init([](double lat, double lon) {
                 if (!std::isfinite(lat) || !std::isfinite(lon) || std::abs(lat) > 90 || std::abs(lon) > 180)
                     throw py::value_error("origin: latitude must be in [-90, 90] and longitude in [-180, 180]");
                 return model::LocalFrame(lat, lon);
             }),
             py::arg("origin_lat"), py::arg("origin_lon"))
        .def_property_readonly("origin", [](const model::LocalFrame& f) {
            return py::make_tuple(f.origin().lat, f.origin().lon);
        })
        .def("to_local", [](const model::LocalFrame& f, double lat, double lon) {
                 if (!std::isfinite(lat) || !std::isfinite(lon) || std::abs(lat) > 90 || std::abs(lon) > 180)
                     throw py::value_error("to_local: latitude must be in [-90, 90] and longitude in [-180, 180]");
                 const auto p = f.to_local(lat, lon);
                 return py::make_tuple(p.x, p.y);
             }, py::arg("lat"), py::arg("lon"))
        .def("to_latlon", [](const model::LocalFrame& f, double x, double y) {
                 if (!std::isfinite(x) || !std::isfinite(y)) throw py::value_error("to_latlon: x and y must be finite");
                 const auto g = f.to_geo({x, y});
                 return py::make_tuple(g.lat, g.lon);
             }, py::arg("x"), py::arg("y"))
        .def("__repr__", [](const model::LocalFrame& f) {
            std::ostringstream s;
            s.precision(12);
            s << "osmag.Frame(" << f.origin().lat << ", " << f.origin().lon << ')';
            return s.str();
        });
    bind_frame_arrays(frame);
}

void bind_area(py::module_& m) {
    py::class_<AreaHandle>(m, "Area", "An osmAG area (a way with osmAG:type=area).")
        .def_property_readonly("ref", [](const AreaHandle& a) { return a.get().ref().str(); })
        .def_property_readonly("id", [](const AreaHandle& a) { return a.get().way_id; })
        .def_property_readonly("osmag_id", [](const AreaHandle& a) { return a.get().osmag_id; })
        .def_property_readonly("name", [](const AreaHandle& a) { return a.get().name; })
        .def_property_readonly("type", [](const AreaHandle& a) { return std::string(model::to_string(a.get().type)); })
        .def_property_readonly("levels", [](const AreaHandle& a) { return a.get().levels.values(); })
        .def_property_readonly("level_text", [](const AreaHandle& a) { return a.get().level_text; })
        .def_property_readonly("height", [](const AreaHandle& a) { return optional_float(a.get().height); })
        .def_property_readonly("parent", [](const AreaHandle& a) { return area_or_none(a.map, a.get().parent); })
        .def_property_readonly("children", [](const AreaHandle& a) { return area_list(a.map, a.get().children); })
        .def_property_readonly("passages", [](const AreaHandle& a) { return passage_list(a.map, a.get().passages); })
        .def_property_readonly("tags", [](const AreaHandle& a) { return tags_dict(a.map->document.ways.at(a.get().way)); })
        .def_property_readonly("polygon", [](const AreaHandle& a) { return points_array(a.get().polygon); })
        .def_property_readonly("node_ids", [](const AreaHandle& a) { return a.get().node_ids; })
        .def_property_readonly("is_leaf", [](const AreaHandle& a) { return a.get().is_leaf(); })
        .def_property_readonly("closed", [](const AreaHandle& a) { return a.get().closed; })
        .def_property_readonly("line", [](const AreaHandle& a) { return a.get().line; })
        .def_property_readonly("map", [](const AreaHandle& a) { return std::const_pointer_cast<model::Map>(a.map); })
        .def("__eq__", [](const AreaHandle& a, const AreaHandle& b) { return a.map == b.map && a.index == b.index; },
             py::is_operator())
        .def("__hash__", [](const AreaHandle& a) {
            return std::hash<const void*>()(a.map.get()) ^ (std::hash<std::size_t>()(a.index) * 31u);
        })
        .def("__repr__", [](const AreaHandle& a) {
            return "<osmag.Area " + a.get().ref().str() + " '" + a.get().name + "' " + model::to_string(a.get().type) +
                   " level " + a.get().level_text + ">";
        });
}

void bind_passage(py::module_& m) {
    py::class_<PassageHandle>(m, "Passage", "An osmAG passage (a way with osmAG:type=passage) between two areas.")
        .def_property_readonly("ref", [](const PassageHandle& p) { return p.get().ref().str(); })
        .def_property_readonly("id", [](const PassageHandle& p) { return p.get().way_id; })
        .def_property_readonly("osmag_id", [](const PassageHandle& p) { return p.get().osmag_id; })
        .def_property_readonly("name", [](const PassageHandle& p) { return p.get().name; })
        .def_property_readonly("from_area", [](const PassageHandle& p) { return area_or_none(p.map, p.get().from.target); })
        .def_property_readonly("to_area", [](const PassageHandle& p) { return area_or_none(p.map, p.get().to.target); })
        .def_property_readonly("from_text", [](const PassageHandle& p) { return p.get().from.text; })
        .def_property_readonly("to_text", [](const PassageHandle& p) { return p.get().to.text; })
        .def_property_readonly("levels", [](const PassageHandle& p) { return p.get().levels.values(); })
        .def_property_readonly("level", [](const PassageHandle& p) -> py::object {
            const auto& levels = p.get().levels;
            return levels.size() == 1 ? py::object(py::float_(levels.lowest())) : py::object(py::none());
        })
        .def_property_readonly("level_text", [](const PassageHandle& p) { return p.get().level_text; })
        .def_property_readonly("points", [](const PassageHandle& p) { return points_array(p.get().points); })
        .def_property_readonly("node_ids", [](const PassageHandle& p) { return p.get().node_ids; })
        .def_property_readonly("tags", [](const PassageHandle& p) { return tags_dict(p.map->document.ways.at(p.get().way)); })
        .def_property_readonly("line", [](const PassageHandle& p) { return p.get().line; })
        .def_property_readonly("map", [](const PassageHandle& p) { return std::const_pointer_cast<model::Map>(p.map); })
        .def("__eq__", [](const PassageHandle& a, const PassageHandle& b) { return a.map == b.map && a.index == b.index; },
             py::is_operator())
        .def("__hash__", [](const PassageHandle& p) {
            return std::hash<const void*>()(p.map.get()) ^ (std::hash<std::size_t>()(p.index) * 37u + 1u);
        })
        .def("__repr__", [](const PassageHandle& p) {
            return "<osmag.Passage " + p.get().ref().str() + " '" + p.get().name + "' " + p.get().from.text + " -> " +
                   p.get().to.text + ">";
        });
}

void bind_root(py::module_& m) {
    py::class_<RootNode>(m, "RootNode", "The map's root node: the origin of its local frame.")
        .def_property_readonly("ref", [](const RootNode& r) { return "node/" + std::to_string(r.id); })
        .def_readonly("id", &RootNode::id)
        .def_readonly("lat", &RootNode::lat)
        .def_readonly("lon", &RootNode::lon)
        .def("__repr__", [](const RootNode& r) {
            std::ostringstream s;
            s.precision(12);
            s << "<osmag.RootNode node/" << r.id << ' ' << r.lat << ", " << r.lon << '>';
            return s.str();
        });
}

py::object root_node(const model::Map& map) {
    const auto id = map.graph.root_node();
    if (!id) return py::none();
    for (const auto& node : map.document.nodes)
        if (node.id == *id && !node.deleted()) return py::cast(RootNode{node.id, node.lat, node.lon});
    return py::none();
}

std::string map_repr(const model::Map& map) {
    std::ostringstream s;
    s << "<osmag.Map '" << map.path << "': " << map.graph.areas().size() << " areas, " << map.graph.passages().size()
      << " passages, levels";
    for (std::size_t k = 0; k < map.graph.levels().size(); ++k)
        s << (k ? ", " : " ") << model::level_to_string(map.graph.levels()[k]);
    s << '>';
    return s.str();
}

std::vector<model::AreaIndex> all_indices(std::size_t count) {
    std::vector<model::AreaIndex> indices(count);
    for (std::size_t k = 0; k < count; ++k) indices[k] = static_cast<model::AreaIndex>(k);
    return indices;
}

void bind_map_class(py::module_& m) {
    using MapShared = std::shared_ptr<model::Map>;
    MapClass(m, "Map", "An osmAG map: the document as read (saved back losslessly) and its area graph.")
        .def_property_readonly("path", [](const model::Map& map) { return file_name(map.path); })
        .def_property_readonly("areas", [](const MapShared& map) { return area_list(map, all_indices(map->graph.areas().size())); })
        .def_property_readonly("passages", [](const MapShared& map) {
            return passage_list(map, all_indices(map->graph.passages().size()));
        })
        .def_property_readonly("levels", [](const model::Map& map) { return map.graph.levels(); })
        .def_property_readonly("root", [](const model::Map& map) { return root_node(map); })
        .def_property_readonly("root_areas", [](const MapShared& map) { return area_list(map, map->graph.roots()); })
        .def_property_readonly("leaves", [](const MapShared& map) { return area_list(map, map->graph.leaves()); })
        .def_property_readonly("frame", [](const model::Map& map) { return map.graph.frame(); })
        .def_property_readonly("diagnostics", [](const model::Map& map) { return diagnostic_list(map.diagnostics); },
                               "Problems found while reading and building the map (osm.*, reference.*, …).")
        .def("area", &area_by_reference, py::arg("ref"),
             "The area a reference names: 'way/-1', an osmAG:id, a way id or a name. KeyError when none or several.")
        .def("passage", &passage_by_reference, py::arg("ref"), "The passage a reference names (as area()).")
        .def("areas_on_level", [](const MapShared& map, double level) {
                 return area_list(map, map->graph.areas_on_level(level));
             }, py::arg("level"))
        .def("elevation", [](const model::Map& map, double level) {
                 if (!std::isfinite(level)) throw py::value_error("level must be finite");
                 return map.graph.elevation(level);
             }, py::arg("level"), "Floor elevation of a level in metres (level 0 at 0 m).")
        .def("save", [](const model::Map& map, const py::object& path, bool overwrite) {
                 const std::string name = path_argument(path);
                 py::gil_scoped_release release;
                 io::write_file(map.document, name, io::WriteOptions{overwrite});
             }, py::arg("path"), py::arg("overwrite") = false,
             "Writes the map atomically, byte for byte as read when unchanged. WriteError if it exists (without overwrite).")
        .def("to_xml", [](const model::Map& map) { return io::write_string(map.document); })
        .def("__repr__", [](const model::Map& map) { return lenient_str(map_repr(map)); });
}

}  // namespace

MapClass map_class(py::module_& m) { return py::reinterpret_borrow<MapClass>(m.attr("Map")); }

void bind_map(py::module_& m) {
    bind_frame(m);
    bind_root(m);
    bind_area(m);
    bind_passage(m);
    bind_map_class(m);
    m.def("load", &load, py::arg("path"), py::kw_only(), py::arg("origin") = py::none(),
          py::arg("default_floor_height") = 3.0,
          "Reads an osmAG map. ReadError when it cannot be read or is not well-formed OSM XML.");
    m.def("loads", &loads, py::arg("text"), py::kw_only(), py::arg("source_name") = "<string>",
          py::arg("origin") = py::none(), py::arg("default_floor_height") = 3.0,
          "Reads an osmAG map from XML text (str or bytes).");
}

}  // namespace osmag::python
