// Occupancy grids and the generation module: osmag.OccupancyGrid (cells as numpy, row 0 the
// bottom row, as map_server and nav_msgs/OccupancyGrid keep them), osmag.generate /
// generate_from_yaml (`osmag generate`) and Map.rasterize (`osmag rasterize`).
#include <cmath>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/generation/rasterize.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::python {
namespace {

using generation::Cell;
using generation::OccupancyGrid;

/// Cells from a 2-D numpy array: bool (True free, False occupied) or uint8 (0 free,
/// 1 occupied, 2 unknown: osmag.FREE, OCCUPIED, UNKNOWN). cells[j, i] is column i of row j,
/// row 0 the bottom row.
OccupancyGrid grid_from_array(const py::handle& cells, double resolution, const py::object& origin) {
    const py::array any = py::array::ensure(cells);
    if (!any) throw py::type_error("grid must be a numpy array (uint8 or bool)");
    const bool is_bool = any.dtype().kind() == 'b';
    if (!is_bool && !(any.dtype().kind() == 'u' && any.dtype().itemsize() == 1))
        throw py::type_error("grid must have dtype uint8 (0 free, 1 occupied, 2 unknown) or bool (True free), not " +
                             std::string(py::str(any.dtype())));
    if (any.ndim() != 2 || any.shape(0) < 1 || any.shape(1) < 1)
        throw py::value_error("grid must be a non-empty 2-D array (rows, columns), not shape " +
                              std::string(py::str(any.attr("shape"))));
    const auto bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(any);
    const auto view = bytes.unchecked<2>();
    const py::ssize_t height = view.shape(0), width = view.shape(1);
    if (height > 30000 || width > 30000) throw py::value_error("grid is larger than 30000 cells a side");
    std::vector<Cell> grid_cells(static_cast<std::size_t>(width * height));
    for (py::ssize_t j = 0; j < height; ++j)
        for (py::ssize_t i = 0; i < width; ++i) {
            const std::uint8_t v = view(j, i);
            if (!is_bool && v > 2)
                throw py::value_error("grid values must be 0 (free), 1 (occupied) or 2 (unknown); found " +
                                      std::to_string(v) + " at row " + std::to_string(j) + ", column " + std::to_string(i));
            grid_cells[std::size_t(j * width + i)] = is_bool ? (v ? Cell::free : Cell::occupied) : Cell(v);
        }
    generation::GridPose pose;
    if (!origin.is_none()) {
        if (!py::isinstance<py::sequence>(origin) || py::isinstance<py::str>(origin) ||
            (py::len(origin) != 2 && py::len(origin) != 3))
            throw py::type_error("origin must be (x, y) or (x, y, yaw)");
        const auto items = py::reinterpret_borrow<py::sequence>(origin);
        pose.x = finite_argument(items[0], "origin");
        pose.y = finite_argument(items[1], "origin");
        if (items.size() == 3) pose.yaw = finite_argument(items[2], "origin");
    }
    if (!(resolution > 0) || !std::isfinite(resolution)) throw py::value_error("resolution must be a finite number > 0");
    return OccupancyGrid(int(width), int(height), resolution, pose, std::move(grid_cells));
}

py::array_t<std::uint8_t> cells_array(const OccupancyGrid& grid) {
    py::array_t<std::uint8_t> array({py::ssize_t(grid.height()), py::ssize_t(grid.width())});
    auto* out = array.mutable_data();
    for (const Cell cell : grid.cells()) *out++ = static_cast<std::uint8_t>(cell);
    return array;
}

/// The keyword options of generate (those of `osmag generate`).
generation::GenerateOptions generate_options(const py::dict& kwargs) {
    generation::GenerateOptions o;
    for (const auto& item : kwargs) {
        const auto key = utf8_text(item.first);
        const py::handle value = item.second;
        if (key == "level") {
            o.level = py::isinstance<py::str>(value) ? text_argument(value, "level")
                                                     : model::level_to_string(finite_argument(value, "level"));
        } else if (key == "name_prefix") {
            o.name_prefix = text_argument(value, "name_prefix");
        } else if (key == "geo_origin") {
            if (value.is_none()) continue;
            if (!py::isinstance<py::sequence>(value) || py::len(value) != 2) throw py::type_error("geo_origin must be (lat, lon)");
            const auto items = py::reinterpret_borrow<py::sequence>(value);
            o.origin = model::GeoPoint{finite_argument(items[0], "geo_origin"), finite_argument(items[1], "geo_origin")};
            if (std::abs(o.origin->lat) > 90 || std::abs(o.origin->lon) > 180)
                throw py::value_error("geo_origin: latitude or longitude out of range");
        } else {
            double* target = key == "door_width" ? &o.door_width
                           : key == "max_door_width" ? &o.max_door_width
                           : key == "min_wall_run" ? &o.min_wall_run
                           : key == "min_region_area" ? &o.min_region_area
                           : key == "min_obstacle" ? &o.min_obstacle
                           : key == "spur_width" ? &o.spur_width
                           : key == "min_area" ? &o.min_area
                           : key == "wall_tolerance_px" ? &o.wall_tolerance_px
                           : key == "corridor_aspect" ? &o.corridor_aspect
                           : key == "height" ? &o.height
                           : key == "yaw_deg" ? &o.yaw_deg : nullptr;
            if (!target) throw py::type_error("generate() got an unexpected keyword argument '" + key + "'");
            *target = finite_argument(value, key.c_str());
        }
    }
    return o;
}

std::shared_ptr<model::Map> generate_map(const OccupancyGrid& grid, const generation::GenerateOptions& options) {
    io::Document document;
    {
        py::gil_scoped_release release;
        document = generation::generate_osmag(grid, options).document;
    }
    return map_from_document(std::move(document), "<generated>");
}

std::shared_ptr<model::Map> generate(const py::object& grid, const py::object& resolution, const py::object& origin,
                                     const py::kwargs& kwargs) {
    const auto options = generate_options(kwargs);
    if (py::isinstance<OccupancyGrid>(grid)) {
        if (!resolution.is_none() || !origin.is_none())
            throw py::type_error("an OccupancyGrid has its resolution and origin: give neither");
        return generate_map(grid.cast<const OccupancyGrid&>(), options);
    }
    if (resolution.is_none()) throw py::type_error("generate() from an array needs resolution=");
    return generate_map(grid_from_array(grid, finite_argument(resolution, "resolution"), origin), options);
}

std::shared_ptr<model::Map> generate_from_yaml(const py::object& path, const py::kwargs& kwargs) {
    const auto options = generate_options(kwargs);
    const std::string yaml = path_argument(path);
    std::optional<OccupancyGrid> grid;
    {
        py::gil_scoped_release release;
        grid = generation::read_grid_yaml(yaml);
    }
    return generate_map(*grid, options);
}

OccupancyGrid rasterize(const model::Map& map, double level, double resolution, double wall, bool closed_doors) {
    if (!std::isfinite(level)) throw py::value_error("level must be finite");
    check_level(map.graph, level, "level");
    if (!(resolution > 0) || !std::isfinite(resolution)) throw py::value_error("resolution must be a finite number > 0");
    if (!(wall >= 0) || !std::isfinite(wall)) throw py::value_error("wall must be a finite number >= 0");
    generation::RasterizeOptions options;
    options.resolution = resolution;
    options.wall = wall;
    options.closed_doors = closed_doors;
    py::gil_scoped_release release;
    return generation::rasterize_level(map.graph, level, options).grid;
}

}  // namespace

void bind_generation(py::module_& m) {
    m.attr("FREE") = std::uint8_t(Cell::free);
    m.attr("OCCUPIED") = std::uint8_t(Cell::occupied);
    m.attr("UNKNOWN") = std::uint8_t(Cell::unknown);
    py::class_<OccupancyGrid>(m, "OccupancyGrid", "An occupancy grid: cells (rows, columns) uint8, row 0 at the bottom.")
        .def(py::init(&grid_from_array), py::arg("cells"), py::arg("resolution"), py::arg("origin") = py::none())
        .def_static("read", [](const py::object& path) {
            const std::string yaml = path_argument(path);
            py::gil_scoped_release release;
            return generation::read_grid_yaml(yaml);
        }, py::arg("yaml_path"), "Reads a map_server / Nav2 YAML and its image.")
        .def_property_readonly("cells", &cells_array, "(height, width) uint8: 0 free, 1 occupied, 2 unknown.")
        .def_property_readonly("width", &OccupancyGrid::width)
        .def_property_readonly("height", &OccupancyGrid::height)
        .def_property_readonly("resolution", &OccupancyGrid::resolution)
        .def_property_readonly("origin", [](const OccupancyGrid& g) {
            return py::make_tuple(g.origin().x, g.origin().y, g.origin().yaw);
        }, "(x, y, yaw) of the lower-left corner in the map frame.")
        .def("count", [](const OccupancyGrid& g, int value) {
            if (value < 0 || value > 2) throw py::value_error("value must be FREE, OCCUPIED or UNKNOWN");
            return g.count(Cell(value));
        }, py::arg("value"))
        .def("save", [](const OccupancyGrid& g, const py::object& path, bool overwrite) {
            const std::string yaml = path_argument(path);
            py::gil_scoped_release release;
            generation::write_map_server(g, yaml, overwrite);
        }, py::arg("yaml_path"), py::arg("overwrite") = false, "Writes map_server YAML + PGM (the PGM next to it).")
        .def("__array__", [](const OccupancyGrid& g, const py::object& dtype, const py::object&) -> py::object {
                 py::object cells = cells_array(g);
                 return dtype.is_none() ? cells : cells.attr("astype")(dtype);
             }, py::arg("dtype") = py::none(), py::arg("copy") = py::none())
        .def("__repr__", [](const OccupancyGrid& g) {
            std::ostringstream s;
            s << "<osmag.OccupancyGrid " << g.width() << " x " << g.height() << " at " << g.resolution() << " m>";
            return s.str();
        });
    m.def("generate", &generate, py::arg("grid"), py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
          "An occupancy grid segmented into an osmAG floor (as `osmag generate`); options as keywords: level, height, "
          "name_prefix, geo_origin=(lat, lon), yaw_deg, door_width, max_door_width, min_wall_run, min_region_area, "
          "min_obstacle, spur_width, min_area, wall_tolerance_px, corridor_aspect.");
    m.def("generate_from_yaml", &generate_from_yaml, py::arg("yaml_path"),
          "generate() from a map_server YAML and its image.");
    map_class(m).def("rasterize", &rasterize, py::arg("level"), py::arg("resolution") = 0.05, py::kw_only(),
                     py::arg("wall") = 0.15, py::arg("closed_doors") = false,
                     "One floor as an OccupancyGrid (as `osmag rasterize`); numpy.asarray(grid) gives the cells.");
}

}  // namespace osmag::python
