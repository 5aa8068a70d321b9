// Planner.table (`osmag table`): many-to-many costs as numpy matrices, every cell what
// plan() between the two points finds (without the path).
#include <algorithm>
#include <limits>
#include <thread>

#include "planner.hpp"

namespace osmag::python {
namespace {

struct TableBinding {
    MapPtr map;
    planning::CostTable table;
};

// One (sources, destinations) float64 matrix of a cell field; inf where no route.
template <typename Field>
py::array_t<double> matrix(const TableBinding& t, Field field) {
    const auto rows = static_cast<py::ssize_t>(t.table.sources.size());
    const auto columns = static_cast<py::ssize_t>(t.table.destinations.size());
    py::array_t<double> result({rows, columns});
    auto out = result.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows; ++i)
        for (py::ssize_t j = 0; j < columns; ++j) {
            const auto& cell = t.table.at(std::size_t(i), std::size_t(j));
            out(i, j) = cell.found ? field(cell) : std::numeric_limits<double>::infinity();
        }
    return result;
}

py::array_t<bool> found_matrix(const TableBinding& t) {
    const auto rows = static_cast<py::ssize_t>(t.table.sources.size());
    const auto columns = static_cast<py::ssize_t>(t.table.destinations.size());
    py::array_t<bool> result({rows, columns});
    auto out = result.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows; ++i)
        for (py::ssize_t j = 0; j < columns; ++j) out(i, j) = t.table.at(std::size_t(i), std::size_t(j)).found;
    return result;
}

py::list located_areas(const MapPtr& map, const std::vector<planning::LocatedPoint>& points) {
    py::list areas;
    for (const auto& p : points) areas.append(p.found ? area_or_none(map, p.area) : py::object(py::none()));
    return areas;
}

TableBinding table(const PlannerBinding& self, const py::handle& sources, const py::object& destinations,
                   bool latlon, int threads) {
    const auto from = places_argument(*self.map, sources, latlon, "sources");
    const auto to = destinations.is_none() ? from : places_argument(*self.map, destinations, latlon, "destinations");
    if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned workers = threads == 0 ? cores : std::min(unsigned(threads), 4 * cores);
    TableBinding result{self.map, {}};
    py::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> lock(self.mutex);
    result.table = self.planner->table(from, to, workers);
    return result;
}

}  // namespace

void bind_table(py::module_& m, py::class_<PlannerBinding>& planner) {
    py::class_<TableBinding>(m, "CostTable", "Costs from every source to every destination (Planner.table).")
        .def_property_readonly("found", &found_matrix, "(S, D) bool.")
        .def_property_readonly("cost", [](const TableBinding& t) {
            return matrix(t, [](const planning::TableCell& c) { return c.cost; });
        }, "(S, D) float64, the planner's cost (plan().cost); inf where no route.")
        .def_property_readonly("length_m", [](const TableBinding& t) {
            return matrix(t, [](const planning::TableCell& c) { return c.length_m; });
        }, "(S, D) float64 metres through the passages' crossing points (plan().unrefined_length_m); inf where no route.")
        .def_property_readonly("time_s", [](const TableBinding& t) {
            return matrix(t, [](const planning::TableCell& c) { return c.time_s; });
        }, "(S, D) float64 seconds; inf where no route.")
        .def_property_readonly("reasons", [](const TableBinding& t) {
            py::list rows;
            for (std::size_t i = 0; i < t.table.sources.size(); ++i) {
                py::list row;
                for (std::size_t j = 0; j < t.table.destinations.size(); ++j) row.append(t.table.at(i, j).reason);
                rows.append(row);
            }
            return rows;
        }, "(S × D) lists of plan.* reason codes.")
        .def_property_readonly("source_areas", [](const TableBinding& t) { return located_areas(t.map, t.table.sources); })
        .def_property_readonly("destination_areas", [](const TableBinding& t) {
            return located_areas(t.map, t.table.destinations);
        })
        .def_property_readonly("shape", [](const TableBinding& t) {
            return py::make_tuple(t.table.sources.size(), t.table.destinations.size());
        })
        .def("__repr__", [](const TableBinding& t) {
            return "<osmag.CostTable " + std::to_string(t.table.sources.size()) + " x " +
                   std::to_string(t.table.destinations.size()) + ">";
        });
    planner.def("table", &table, py::arg("sources"), py::arg("destinations") = py::none(), py::kw_only(),
                py::arg("latlon") = false, py::arg("threads") = 0,
                "Many-to-many costs (as `osmag table`): (S, 3) sources × (D, 3) destinations (default: the sources), "
                "one search per source, on all cores, without the GIL.");
}

}  // namespace osmag::python
