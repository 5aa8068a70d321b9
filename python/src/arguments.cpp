// Argument checks and conversions shared by the bindings: a bad value from Python becomes
// TypeError / ValueError / KeyError here, never undefined behaviour further down.
#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::python {

std::string path_argument(const py::handle& path, const char* what) {
    // os.fsencode: str (surrogate-escaped names too), bytes and os.PathLike, as open() takes them.
    py::object encoded;
    try {
        encoded = py::module_::import("os").attr("fsencode")(path);
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_TypeError)) throw;
        throw py::type_error(std::string(what) + " must be str, bytes or os.PathLike, not " +
                             std::string(py::str(py::type::handle_of(path).attr("__name__"))));
    }
    const auto result = encoded.cast<std::string>();
    if (result.find('\0') != std::string::npos) throw py::value_error(std::string(what) + ": embedded null character");
    return result;
}

py::str lenient_str(const std::string& text) {
    PyObject* decoded = PyUnicode_DecodeUTF8(text.data(), Py_ssize_t(text.size()), "replace");
    if (!decoded) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(decoded);
}

py::object file_name(const std::string& name) {
    return py::module_::import("os").attr("fsdecode")(py::bytes(name));
}

std::string utf8_text(const py::handle& text) {
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(text.ptr(), &size);
    if (!data) throw py::error_already_set();  // UnicodeEncodeError (a ValueError): lone surrogates
    return std::string(data, std::size_t(size));
}

std::string text_argument(const py::handle& text, const char* what) {
    if (!py::isinstance<py::str>(text))
        throw py::type_error(std::string(what) + " must be str, not " +
                             std::string(py::str(py::type::handle_of(text).attr("__name__"))));
    const auto result = utf8_text(text);
    if (result.find('\0') != std::string::npos) throw py::value_error(std::string(what) + ": embedded null character");
    return result;
}

double finite_argument(const py::handle& value, const char* what) {
    if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || value.is_none())
        throw py::type_error(std::string(what) + " must be a number");
    const double number = PyFloat_AsDouble(value.ptr());
    if (number == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw py::type_error(std::string(what) + " must be a number, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    }
    if (!std::isfinite(number)) throw py::value_error(std::string(what) + " must be finite, not " + std::to_string(number));
    return number;
}

void check_level(const model::AreaGraph& graph, double level, const std::string& what) {
    for (const double known : graph.levels())
        if (known == level) return;
    std::ostringstream message;
    message << what << ": level " << model::level_to_string(level) << " is not a level of the map (levels";
    for (std::size_t k = 0; k < graph.levels().size(); ++k)
        message << (k ? ", " : " ") << model::level_to_string(graph.levels()[k]);
    if (graph.levels().empty()) message << ": none";
    message << ')';
    throw py::value_error(message.str());
}

std::array<double, 3> place_argument(const model::Map& map, const py::handle& place, bool latlon, const char* what) {
    if (py::isinstance<py::str>(place) || py::isinstance<py::bytes>(place) || !py::isinstance<py::sequence>(place))
        throw py::type_error(std::string(what) + " must be a sequence " + (latlon ? "(lat, lon, level)" : "(x, y, level)"));
    const auto items = py::reinterpret_borrow<py::sequence>(place);
    if (items.size() != 3)
        throw py::value_error(std::string(what) + " must have 3 numbers " + (latlon ? "(lat, lon, level)" : "(x, y, level)") +
                              ", not " + std::to_string(items.size()));
    std::array<double, 3> values{};
    for (std::size_t k = 0; k < 3; ++k) values[k] = finite_argument(items[k], what);
    return checked_place(map, values, latlon, what);
}

std::array<double, 3> checked_place(const model::Map& map, std::array<double, 3> values, bool latlon,
                                    const std::string& what) {
    for (const double v : values)
        if (!std::isfinite(v)) throw py::value_error(what + " must be finite numbers");
    if (latlon) {
        if (std::abs(values[0]) > 90) throw py::value_error(what + ": latitude out of range");
        if (std::abs(values[1]) > 180) throw py::value_error(what + ": longitude out of range");
        const auto local = map.graph.frame().to_local(values[0], values[1]);
        values[0] = local.x;
        values[1] = local.y;
    }
    check_level(map.graph, values[2], what);
    return values;
}

namespace {

py::array_t<double> points_array(const model::LocalPoint* points, std::size_t count) {
    py::array_t<double> array({static_cast<py::ssize_t>(count), py::ssize_t{2}});
    auto view = array.mutable_unchecked<2>();
    for (std::size_t k = 0; k < count; ++k) {
        view(k, 0) = points[k].x;
        view(k, 1) = points[k].y;
    }
    return array;
}

}  // namespace

py::array_t<double> points_array(const std::vector<model::LocalPoint>& points) {
    return points_array(points.data(), points.size());
}

py::array_t<double> points_array(const SharedArray<model::LocalPoint>& points) {
    return points_array(points.data(), points.size());
}

py::dict tags_dict(const io::Element& element) {
    py::dict tags;
    for (const auto& tag : element.tags) tags[py::str(tag.key)] = py::str(tag.value);
    return tags;
}

py::object area_or_none(const MapPtr& map, model::AreaIndex index) {
    if (index == model::no_index) return py::none();
    return py::cast(AreaHandle{map, index});
}

py::object passage_or_none(const MapPtr& map, model::PassageIndex index) {
    if (index == model::no_index) return py::none();
    return py::cast(PassageHandle{map, index});
}

py::list area_list(const MapPtr& map, const std::vector<model::AreaIndex>& indices) {
    py::list list;
    for (const auto index : indices) list.append(AreaHandle{map, index});
    return list;
}

py::list passage_list(const MapPtr& map, const std::vector<model::PassageIndex>& indices) {
    py::list list;
    for (const auto index : indices) list.append(PassageHandle{map, index});
    return list;
}

py::list diagnostic_list(const Diagnostics& diagnostics) {
    py::list list;
    for (const auto& diagnostic : diagnostics) list.append(diagnostic);
    return list;
}

py::object parse_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::shared_ptr<model::Map> map_from_document(io::Document document, const std::string& name) {
    // Through the text, as the CLI reads what it wrote: the map then has source lines in
    // its diagnostics and is exactly what saving and loading it gives.
    const std::string text = io::write_string(document);
    return model::Map::from_string(text, name);
}

}  // namespace osmag::python
