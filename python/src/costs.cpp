// osmag.traversal_costs (`osmag costs`): per free-space leaf, its passages, where they are
// crossed and the exact shortest-path cost matrix between them (numpy, inf where no path),
// the polylines on demand.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "osmag/costs/traversal_costs.hpp"

namespace osmag::python {
namespace {

struct CostsBinding {
    MapPtr map;
    std::shared_ptr<const costs::TraversalCosts> costs;
};

/// One area's table; `position` indexes costs->areas().
struct AreaCostsBinding {
    MapPtr map;
    std::shared_ptr<const costs::TraversalCosts> costs;
    std::size_t position = 0;
    const costs::AreaCosts& get() const { return costs->areas().at(position); }
};

py::array_t<double> cost_matrix(const costs::AreaCosts& table) {
    const auto n = static_cast<py::ssize_t>(table.size());
    py::array_t<double> matrix({n, n});
    auto view = matrix.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i)
        for (py::ssize_t j = 0; j < n; ++j) {
            const auto cost = table.cost(std::size_t(i), std::size_t(j));
            view(i, j) = cost ? *cost : std::numeric_limits<double>::infinity();
        }
    return matrix;
}

py::list optional_texts(const std::vector<std::string>& texts) {
    py::list list;
    for (const auto& text : texts) list.append(text.empty() ? py::object(py::none()) : py::object(py::str(text)));
    return list;
}

py::array_t<double> pair_path(const AreaCostsBinding& a, py::ssize_t i, py::ssize_t j) {
    const auto n = static_cast<py::ssize_t>(a.get().size());
    if (i < 0 || j < 0 || i >= n || j >= n)
        throw py::index_error("passage positions must be in [0, " + std::to_string(n) + ")");
    std::vector<model::LocalPoint> points;
    {
        py::gil_scoped_release release;
        points = a.costs->path(a.get().area, std::size_t(i), std::size_t(j));
    }
    return points_array(points);
}

CostsBinding traversal_costs(const std::shared_ptr<model::Map>& map, double radius, double snap_distance) {
    if (!map) throw py::type_error("traversal_costs needs a Map");
    if (!(radius >= 0) || !std::isfinite(radius)) throw py::value_error("radius must be a finite number >= 0");
    if (!(snap_distance >= 0) || !std::isfinite(snap_distance))
        throw py::value_error("snap_distance must be a finite number >= 0");
    auto computed = std::make_shared<costs::TraversalCosts>();
    costs::CostOptions options;
    options.radius = radius;
    options.snap_distance = snap_distance;
    {
        py::gil_scoped_release release;
        computed->compute(map->graph, options);
    }
    return {map, computed};
}

AreaCostsBinding table_of(const CostsBinding& self, const py::handle& area) {
    model::AreaIndex index = model::no_index;
    if (py::isinstance<AreaHandle>(area)) {
        const auto& handle = area.cast<const AreaHandle&>();
        if (handle.map != self.map) throw py::value_error("the area is of another map");
        index = handle.index;
    } else {
        const auto matches = self.map->graph.resolve_element(text_argument(area, "area"));
        if (matches.areas.size() != 1)
            throw py::key_error(std::string(matches.areas.empty() ? "no area: " : "ambiguous: ") +
                                model::describe(self.map->graph, matches));
        index = matches.areas.front();
    }
    const auto& areas = self.costs->areas();
    const auto it = std::lower_bound(areas.begin(), areas.end(), index,
                                     [](const costs::AreaCosts& c, model::AreaIndex i) { return c.area < i; });
    if (it == areas.end() || it->area != index)
        throw py::key_error(self.map->graph.area(index).ref().str() + " has no cost table (not a free-space leaf)");
    return {self.map, self.costs, std::size_t(it - areas.begin())};
}

py::list all_tables(const CostsBinding& self) {
    py::list list;
    for (std::size_t k = 0; k < self.costs->areas().size(); ++k) list.append(AreaCostsBinding{self.map, self.costs, k});
    return list;
}

}  // namespace

void bind_costs(py::module_& m) {
    py::class_<AreaCostsBinding>(m, "AreaCosts", "The traversal costs inside one free-space leaf area.")
        .def_property_readonly("area", [](const AreaCostsBinding& a) { return AreaHandle{a.map, a.get().area}; })
        .def_property_readonly("passages", [](const AreaCostsBinding& a) { return passage_list(a.map, a.get().passages); })
        .def_property_readonly("crossing_points", [](const AreaCostsBinding& a) { return points_array(a.get().crossing_points); },
                               "(n, 2) float64: where each passage is crossed (its midpoint, or snapped onto the boundary).")
        .def_property_readonly("matrix", [](const AreaCostsBinding& a) { return cost_matrix(a.get()); },
                               "(n, n) float64 metres between crossing points; inf where unreachable.")
        .def_property_readonly("passage_status", [](const AreaCostsBinding& a) { return optional_texts(a.get().passage_status); },
                               "None for a usable passage, else a costs.* reason code.")
        .def_property_readonly("reasons", [](const AreaCostsBinding& a) {
            const auto& table = a.get();
            py::list rows;
            for (std::size_t i = 0; i < table.size(); ++i) {
                py::list row;
                for (std::size_t j = 0; j < table.size(); ++j) {
                    const auto& why = table.why_unreachable(i, j);
                    row.append(why.empty() ? py::object(py::none()) : py::object(py::str(why)));
                }
                rows.append(row);
            }
            return rows;
        })
        .def_property_readonly("problems", [](const AreaCostsBinding& a) { return diagnostic_list(a.get().problems); })
        .def("path", &pair_path, py::arg("i"), py::arg("j"),
             "(M, 2) float64: the shortest path from crossing point i to j (empty where unreachable).")
        .def("__len__", [](const AreaCostsBinding& a) { return a.get().size(); })
        .def("__repr__", [](const AreaCostsBinding& a) {
            return "<osmag.AreaCosts " + a.map->graph.area(a.get().area).ref().str() + ": " +
                   std::to_string(a.get().size()) + " passages>";
        });
    py::class_<CostsBinding>(m, "TraversalCosts", "Traversal costs of every free-space leaf of a map.")
        .def_property_readonly("areas", &all_tables)
        .def_property_readonly("radius", [](const CostsBinding& c) { return c.costs->options().radius; })
        .def_property_readonly("stats", [](const CostsBinding& c) {
            const auto& s = c.costs->stats();
            py::dict d;
            d["areas"] = s.areas;
            d["areas_with_pairs"] = s.areas_with_pairs;
            d["pairs"] = s.pairs;
            d["unreachable_pairs"] = s.unreachable_pairs;
            d["unreachable_by_reason"] = s.unreachable_by_reason;
            return d;
        })
        .def("of", &table_of, py::arg("area"), "The table of an Area (or a reference). KeyError when it has none.")
        .def("__getitem__", &table_of, py::arg("area"))
        .def("__len__", [](const CostsBinding& c) { return c.costs->areas().size(); })
        .def("__repr__", [](const CostsBinding& c) {
            return "<osmag.TraversalCosts " + std::to_string(c.costs->areas().size()) + " areas>";
        });
    m.def("traversal_costs", &traversal_costs, py::arg("map"), py::arg("radius") = 0.0, py::kw_only(),
          py::arg("snap_distance") = 0.01, "Exact traversal costs inside every free-space leaf (as `osmag costs`).");
}

}  // namespace osmag::python
