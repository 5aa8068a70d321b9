// osmag._core: the compiled half of the Python package `osmag` (python/osmag/__init__.py
// re-exports it). One bind_* per topic, in the order their classes are needed.
#include "bindings.hpp"

#include "osmag/version.hpp"

PYBIND11_MODULE(_core, m) {
    namespace python = osmag::python;
    m.doc() = "osmag: exact-geometry osmAG maps (load, validate, plan, costs, render, generate, merge)";
    m.attr("__version__") = osmag::version;
    python::bind_errors(m);
    python::bind_map(m);
    python::bind_diagnostics(m);
    python::bind_route(m);
    python::bind_planner(m);
    python::bind_render(m);
    python::bind_costs(m);
    python::bind_generation(m);
    python::bind_merge(m);
}
