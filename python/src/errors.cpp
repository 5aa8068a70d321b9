// Python exceptions for the library's errors: osmag.Error and its subclasses, with the
// file and line of a ReadError as attributes too. Errors that are about a bad value the
// caller gave (a profile, a grid, a level to draw) are ValueErrors as well.
#include "bindings.hpp"

#include "osmag/generation/occupancy_grid.hpp"
#include "osmag/generation/rasterize.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"
#include "osmag/render/picture.hpp"
#include "osmag/render/route.hpp"

namespace osmag::python {
namespace {

// The exception classes live as long as the module (the interpreter keeps it).
struct ExceptionTypes {
    PyObject* error = nullptr;
    PyObject* read = nullptr;
    PyObject* write = nullptr;
    PyObject* profile = nullptr;
    PyObject* grid = nullptr;
    PyObject* render = nullptr;
    PyObject* rasterize = nullptr;
    PyObject* prepared = nullptr;
};
ExceptionTypes types;

PyObject* new_exception(py::module_& m, const char* name, PyObject* bases, const char* doc) {
    const std::string qualified = std::string("osmag.") + name;
    PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
    if (!type) throw py::error_already_set();
    m.add_object(name, py::handle(type));
    return type;
}

// Raises `type(message)` with extra attributes (file, line, problem) set on it.
void raise_with_attributes(PyObject* type, const std::string& message, const py::dict& attributes) {
    py::object instance = py::reinterpret_steal<py::object>(PyObject_CallOneArg(type, lenient_str(message).ptr()));
    if (!instance) return;  // the call set an error already
    for (const auto& item : attributes) instance.attr(item.first) = item.second;
    PyErr_SetObject(type, instance.ptr());
}

void raise(PyObject* type, const std::string& message) { PyErr_SetObject(type, lenient_str(message).ptr()); }

void translate(std::exception_ptr pointer) {
    try {
        if (pointer) std::rethrow_exception(pointer);
    } catch (const io::ReadError& e) {
        py::dict attributes;
        attributes["file"] = file_name(e.file());
        attributes["line"] = e.line();
        attributes["problem"] = lenient_str(e.problem());
        raise_with_attributes(types.read, e.what(), attributes);
    } catch (const io::WriteError& e) {
        raise(types.write, e.what());
    } catch (const planning::ProfileError& e) {
        raise(types.profile, e.what());
    } catch (const generation::GridError& e) {
        py::dict attributes;
        attributes["file"] = file_name(e.file());
        attributes["line"] = e.line();
        attributes["problem"] = lenient_str(e.problem());
        raise_with_attributes(types.grid, e.what(), attributes);
    } catch (const render::RenderError& e) {
        raise(types.render, e.what());
    } catch (const render::RouteError& e) {
        raise(types.render, e.what());
    } catch (const generation::RasterizeError& e) {
        raise(types.rasterize, e.what());
    } catch (const planning::PreparedError& e) {
        static const char* const kinds[] = {"unreadable", "not_prepared", "version", "truncated",
                                            "corrupt",    "stale",        "mismatch", "unsupported"};
        py::dict attributes;
        attributes["kind"] = kinds[static_cast<int>(e.kind())];
        raise_with_attributes(types.prepared, e.what(), attributes);
    }
}

}  // namespace

void bind_errors(py::module_& m) {
    types.error = new_exception(m, "Error", PyExc_Exception, "Base class of osmag's errors.");
    const auto bases = [](PyObject* first, PyObject* second) {
        return py::make_tuple(py::handle(first), py::handle(second));
    };
    types.read = new_exception(m, "ReadError", types.error,
                               "A map that cannot be read: not there, or not well-formed OSM XML. "
                               "Attributes: file, line (0 when unknown), problem.");
    types.write = new_exception(m, "WriteError", types.error,
                                "A file that cannot be written (it exists without overwrite, no such folder, "
                                "disk full, text XML cannot hold).");
    types.profile = new_exception(m, "ProfileError", bases(types.error, PyExc_ValueError).ptr(),
                                  "A robot profile that is not valid (unknown key, wrong type, negative speed).");
    types.grid = new_exception(m, "GridError", bases(types.error, PyExc_ValueError).ptr(),
                               "An occupancy grid or map_server YAML that is not valid. Attributes: file, line, problem.");
    types.render = new_exception(m, "RenderError", bases(types.error, PyExc_ValueError).ptr(),
                                 "A picture that cannot be drawn as asked.");
    types.rasterize = new_exception(m, "RasterizeError", bases(types.error, PyExc_ValueError).ptr(),
                                    "A floor that cannot be rasterised as asked.");
    types.prepared = new_exception(m, "PreparedError", types.error,
                                   "A prepared planner file that cannot serve: attribute kind is one of unreadable, "
                                   "not_prepared, version, truncated, corrupt, stale, mismatch, unsupported.");
    py::register_exception_translator(&translate);
}

}  // namespace osmag::python
