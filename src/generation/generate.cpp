// The whole pipeline from a grid to a segmented floor: options in metres become cells once
// here, every later step works in pixel corners.
#include "osmag/generation/generate.hpp"

#include <cmath>
#include <stdexcept>

#include "osmag/model/levels.hpp"

namespace osmag::generation {
namespace {

void require(bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(message);
}

void check_options(const GenerateOptions& o) {
    require(std::isfinite(o.door_width) && o.door_width > 0, "the door width must be a positive number of metres");
    require(std::isfinite(o.max_door_width) && o.max_door_width >= 0, "the wall-gap width must be finite and >= 0");
    require(std::isfinite(o.min_wall_run) && o.min_wall_run >= 0, "the wall run must be finite and >= 0");
    for (const double area : {o.min_region_area, o.min_obstacle, o.min_area})
        require(std::isfinite(area) && area >= 0 && area < 1e12, "areas must be finite and >= 0 (square metres)");
    require(std::isfinite(o.spur_width) && o.spur_width >= 0 && o.spur_width < 1e3,
            "the spur width must be finite and >= 0 (metres)");
    require(std::isfinite(o.wall_tolerance_px) && o.wall_tolerance_px >= 0, "the wall tolerance must be >= 0 pixels");
    require(std::isfinite(o.corridor_aspect) && o.corridor_aspect >= 1, "the corridor aspect must be >= 1");
    require(model::parse_decimal(o.level).has_value(), "the level must be one number (1, -1, 0.5)");
    require(std::isfinite(o.height) && o.height > 0, "the height must be a positive number of metres");
    require(std::isfinite(o.yaw_deg), "the yaw must be a finite number of degrees");
    if (o.origin)
        require(std::isfinite(o.origin->lat) && std::isfinite(o.origin->lon) && std::abs(o.origin->lat) <= 90 &&
                    std::abs(o.origin->lon) <= 180,
                "the origin must be a latitude in [-90, 90] and a longitude in [-180, 180]");
}

std::size_t cells_of(double square_metres, double resolution) {
    return static_cast<std::size_t>(std::ceil(square_metres / (resolution * resolution)));
}

// Spurs narrower than `width` metres are pruned: a block of k = ⌈width / res⌉ cells must
// hold a free cell (a bit below, so that 0.15 m at 0.05 m is 3 cells, not 4). Capped at
// the grid's size, which then keeps nothing narrower than the whole grid.
int spur_cells(double width, double resolution, const OccupancyGrid& grid) {
    const double k = std::ceil(width / resolution - 1e-9);
    return static_cast<int>(std::min(k, double(std::max(grid.width(), grid.height()) + 1)));
}

}  // namespace

GeneratedMap generate_osmag(const OccupancyGrid& grid, const GenerateOptions& options) {
    check_options(options);
    const double res = grid.resolution();
    FreeSpaceOptions noise;
    noise.min_region_cells = cells_of(options.min_region_area, res);
    noise.min_obstacle_cells = cells_of(options.min_obstacle, res);
    noise.min_spur_cells = spur_cells(options.spur_width, res, grid);
    const FreeSpace traced = trace_free_space(grid, noise);
    SimplifyOptions walls;
    walls.tolerance_cells = options.wall_tolerance_px;
    const SimplifiedFreeSpace space = simplify_free_space(traced, walls);
    DoorwayOptions doors;
    doors.max_width_cells = options.door_width / res;
    doors.max_wall_gap_cells = options.max_door_width / res;
    doors.min_wall_run_cells = options.min_wall_run / res;
    doors.min_side_cells = options.min_area / (res * res);
    SegmentOptions segment;
    segment.min_area_cells = options.min_area / (res * res);
    segment.corridor_min_aspect = options.corridor_aspect;
    segment.drop_area_cells = double(noise.min_region_cells);
    segment.min_pair_side_cells = 0.5 / res;  // half a metre: a table's side, not a pixel step

    GeneratedMap out;
    out.segmentation = segment_free_space(space, doorway_cuts(space, doors), segment);
    out.document = floor_document(grid, out.segmentation, options);
    GenerateReport& report = out.report;
    report.noise = traced.report;
    report.walls = space.report;
    report.regions = space.regions.size();
    for (const auto& region : space.regions) report.obstacles += region.holes.size(), report.free_cells += region.cells;
    report.segment = out.segmentation.report;
    for (const auto& face : out.segmentation.faces) ++(face.kind == FaceKind::room ? report.rooms : report.corridors);
    for (const auto& cut : out.segmentation.cuts) ++(cut.kind == CutKind::doorway ? report.doorways : report.openings);
    report.nodes = out.document.nodes.size();
    report.georeferenced = options.origin.has_value();
    return out;
}

model::LocalPoint local_subpixel_corner(const OccupancyGrid& grid, GridCorner c, double yaw_deg) noexcept {
    // Dividing by a power of two is exact: whole pixel corners land where corner_point puts them.
    const double res = grid.resolution() / subpixel;
    const model::LocalPoint m = grid.map_point(c.i * res, c.j * res);
    if (yaw_deg == 0) return m;
    constexpr double pi = 3.14159265358979323846;
    const double yaw = yaw_deg * pi / 180, cs = std::cos(yaw), sn = std::sin(yaw);
    return {cs * m.x - sn * m.y, sn * m.x + cs * m.y};
}

}  // namespace osmag::generation
