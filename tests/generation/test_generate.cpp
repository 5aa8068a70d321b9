// generate_osmag: grids segmented into osmAG floors. Rasterised floors of generated
// campuses come back as their areas and doors (compare_level as the oracle); Nav2's maps
// keep their free space and obstacles; every map validates with 0 errors; map-frame points
// come back in the written file's local frame to 1 mm; the same grid gives the same file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include "generator/map_generator.hpp"
#include "clutter.hpp"
#include "drawn_grid.hpp"
#include "grid_data.hpp"
#include "osmag/generation/compare.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/generation/rasterize.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/validation/validator.hpp"

using namespace osmag::generation;
using osmag::test::grid_from;

namespace {

std::unique_ptr<osmag::model::Map> load(const osmag::io::Document& document) {
    return osmag::model::Map::from_string(osmag::io::write_string(document), "generated.osm");
}

std::size_t validation_errors(const osmag::model::Map& map) {
    const auto diagnostics = osmag::validation::validate(map.graph, map.diagnostics);
    return static_cast<std::size_t>(std::count_if(diagnostics.begin(), diagnostics.end(), [](const auto& d) {
        return d.severity == osmag::Severity::error;
    }));
}

// Pixels whose centre lies inside some face (scanline over the face's edges).
std::vector<char> inside_faces(const OccupancyGrid& grid, const Segmentation& seg) {
    std::vector<char> inside(std::size_t(grid.width()) * std::size_t(grid.height()), 0);
    for (const auto& face : seg.faces) {
        const double s = subpixel;
        int lo = grid.height(), hi = 0;
        for (const auto c : face.ring) lo = std::min(lo, int(std::floor(c.j / s))), hi = std::max(hi, int(std::ceil(c.j / s)));
        for (int j = std::max(lo, 0); j < std::min(hi, grid.height()); ++j) {
            const double y = (j + 0.5) * s;
            std::vector<double> xs;
            for (std::size_t k = 0; k < face.ring.size(); ++k) {
                const auto a = face.ring[k], b = face.ring[(k + 1) % face.ring.size()];
                if ((a.j <= y) == (b.j <= y)) continue;
                xs.push_back((a.i + (y - a.j) * (b.i - a.i) / double(b.j - a.j)) / s);
            }
            std::sort(xs.begin(), xs.end());
            for (std::size_t s = 0; s + 1 < xs.size(); s += 2)
                for (int i = std::max(0, int(std::ceil(xs[s] - 0.5))); i < grid.width() && i + 0.5 < xs[s + 1]; ++i)
                    inside[std::size_t(j) * std::size_t(grid.width()) + std::size_t(i)] = 1;
        }
    }
    return inside;
}

// Sizes of the connected components of the cells where `member` holds (4- or 8-connected),
// as a label per cell (-1 outside) and the size of each label.
std::pair<std::vector<long>, std::vector<std::size_t>> components(int w, int h, const std::vector<char>& member,
                                                                  bool eight) {
    std::vector<long> label(member.size(), -1);
    std::vector<std::size_t> sizes;
    for (std::size_t start = 0; start < member.size(); ++start) {
        if (!member[start] || label[start] >= 0) continue;
        const long id = long(sizes.size());
        sizes.push_back(0);
        std::deque<std::size_t> queue{start};
        label[start] = id;
        while (!queue.empty()) {
            const std::size_t c = queue.front();
            queue.pop_front();
            ++sizes.back();
            const int i = int(c % std::size_t(w)), j = int(c / std::size_t(w));
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    if ((di == 0 && dj == 0) || (!eight && di != 0 && dj != 0)) continue;
                    const int ni = i + di, nj = j + dj;
                    if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
                    const std::size_t n = std::size_t(nj) * std::size_t(w) + std::size_t(ni);
                    if (member[n] && label[n] < 0) label[n] = id, queue.push_back(n);
                }
        }
    }
    return {label, sizes};
}

struct FloorScore {
    CompareResult compare;
    std::size_t errors = 0;
    GenerateReport report;
};

FloorScore score_floor(const osmag::model::Map& truth, double level, GenerateOptions options = {},
                       osmag::test::Clutter clutter = {}) {
    auto raster = rasterize_level(truth.graph, level);
    osmag::test::add_clutter(raster.grid, truth.graph, level, clutter);
    options.origin = truth.graph.frame().origin();
    options.level = osmag::model::level_to_string(level);
    const auto generated = generate_osmag(raster.grid, options);
    const auto candidate = load(generated.document);
    return {compare_level(truth.graph, candidate->graph, level), validation_errors(*candidate), generated.report};
}

}  // namespace

TEST_CASE("the bundled campus's floors come back as their areas and doors", "[generation][generate]") {
    const auto truth = load(osmag::mapgen::generate_map({}).document);
    const auto floor1 = score_floor(*truth, 1.0);
    CHECK(floor1.errors == 0);
    CHECK(floor1.compare.truth_areas.size() == 23);
    CHECK(floor1.compare.candidate_areas.size() == 23);
    CHECK(floor1.compare.matched == 23);
    CHECK(floor1.compare.truth_doorways == 22);
    CHECK(floor1.compare.matched_doorways == 22);
    CHECK(floor1.report.rooms == 20);
    CHECK(floor1.report.corridors == 3);
    CHECK(floor1.report.openings == 0);
    CHECK(floor1.compare.mean_iou > 0.93);
    CHECK(floor1.compare.segmentation.precision_micro > 0.99);
}

TEST_CASE("campus floors of other sizes, doors 0.8 to 2.0 m, corridors 2.0 to 3.0 m", "[generation][generate]") {
    struct Case {
        int buildings, floors, rooms;
        double door, corridor;
    };
    for (const Case c : {Case{1, 1, 4, 0.8, 2.0}, Case{1, 2, 6, 1.0, 2.5}, Case{2, 1, 5, 1.5, 3.0},
                         Case{1, 1, 8, 2.0, 2.5}, Case{1, 1, 3, 1.2, 2.0}}) {
        osmag::mapgen::Layout layout;
        layout.buildings = c.buildings, layout.floors = c.floors, layout.rooms = c.rooms;
        layout.door_width = c.door, layout.corridor_width = c.corridor;
        const auto truth = load(osmag::mapgen::generate_map(layout).document);
        for (double level = 1; level <= c.floors; ++level) {
            INFO("rooms " << c.rooms << ", door " << c.door << " m, corridor " << c.corridor << " m, level " << level);
            const auto s = score_floor(*truth, level);
            CHECK(s.errors == 0);
            CHECK(s.compare.room_precision >= 0.95);
            CHECK(s.compare.room_recall >= 0.95);
            CHECK(s.compare.doorway_recall >= 0.95);
        }
    }
}

TEST_CASE("campus floors with tables in every room and speckle noise", "[generation][generate]") {
    osmag::mapgen::Layout layout;
    layout.rooms = 5;
    const auto truth = load(osmag::mapgen::generate_map(layout).document);
    using osmag::test::Clutter;
    for (const Clutter clutter : {Clutter{true, 0.0}, Clutter{false, 0.0005}, Clutter{true, 0.0005}}) {
        for (double level = 1; level <= 2; ++level) {
            INFO("tables " << clutter.tables << ", speckle " << clutter.speckle << ", level " << level);
            const auto s = score_floor(*truth, level, {}, clutter);
            CHECK(s.errors == 0);
            CHECK(s.compare.room_precision >= 0.85);
            CHECK(s.compare.room_recall >= 0.85);
            CHECK(s.compare.doorway_recall >= 0.9);
        }
    }
}

TEST_CASE("a map-frame point comes back at the same local point to 1 mm", "[generation][generate]") {
    // A rotated grid pose, a yaw and an origin far from (0, 0).
    const auto grid = grid_from({"##########", "#........#", "#...##...#", "#........#", "##########"}, 0.1,
                                GridPose{12.5, -3.25, 0.3});
    GenerateOptions options;
    options.min_area = 0.0;
    options.min_region_area = 0.0;
    options.origin = osmag::model::GeoPoint{31.2, 121.5};
    options.yaw_deg = 30.0;
    const auto generated = generate_osmag(grid, options);
    const auto map = load(generated.document);
    REQUIRE(map->graph.areas().size() == generated.segmentation.faces.size() + 1);
    const double yaw = 30.0 * 3.14159265358979323846 / 180;
    for (std::size_t f = 0; f < generated.segmentation.faces.size(); ++f) {
        const auto& face = generated.segmentation.faces[f];
        const auto& polygon = map->graph.area(f + 1).polygon;  // area 0 is the structure
        REQUIRE(polygon.size() >= face.ring.size());
        for (std::size_t k = 0; k < face.ring.size(); ++k) {
            // Independently: the grid's pose, then the yaw.
            const double u = face.ring[k].i * 0.1 / subpixel, v = face.ring[k].j * 0.1 / subpixel;
            const double mx = 12.5 + std::cos(0.3) * u - std::sin(0.3) * v;
            const double my = -3.25 + std::sin(0.3) * u + std::cos(0.3) * v;
            CHECK(std::abs(polygon[k].x - (std::cos(yaw) * mx - std::sin(yaw) * my)) < 1e-3);
            CHECK(std::abs(polygon[k].y - (std::sin(yaw) * mx + std::cos(yaw) * my)) < 1e-3);
        }
    }
    CHECK(generated.report.georeferenced);
    CHECK(validation_errors(*map) == 0);
}

TEST_CASE("the same grid gives the same file, bad options are refused", "[generation][generate]") {
    const auto grid = grid_from({"##############", "#.....##.....#", "#.....##.....#", "#............#",
                                 "#............#", "#.....##.....#", "#.....##.....#", "##############"});
    GenerateOptions options;
    options.min_area = 0.0;
    options.min_region_area = 0.0;
    options.door_width = 0.15;
    options.spur_width = 0.0;  // the opening is 2 cells (0.1 m): below the default spur width
    const auto first = osmag::io::write_string(generate_osmag(grid, options).document);
    CHECK(first == osmag::io::write_string(generate_osmag(grid, options).document));
    const auto map = load(generate_osmag(grid, options).document);
    CHECK(map->graph.areas().size() == 3);  // the structure and two rooms
    CHECK(map->graph.passages().size() == 1);
    using Edit = void (*)(GenerateOptions&);
    for (const Edit bad : {+[](GenerateOptions& o) { o.door_width = 0; }, +[](GenerateOptions& o) { o.level = "x"; },
                           +[](GenerateOptions& o) { o.min_area = -1; }, +[](GenerateOptions& o) { o.yaw_deg = NAN; },
                           +[](GenerateOptions& o) { o.origin = osmag::model::GeoPoint{91, 0}; }}) {
        GenerateOptions o;
        bad(o);
        CHECK_THROWS_AS(generate_osmag(grid, o), std::invalid_argument);
    }
}

TEST_CASE("Nav2's maps: free space kept, obstacles kept out, 0 validation errors", "[generation][generate][real]") {
    struct Expected {
        const char* file;
        std::size_t rooms, corridors, doorways, openings;
    };
    for (const Expected e : {Expected{"depot.yaml", 12, 4, 13, 5}, Expected{"warehouse.yaml", 2, 6, 0, 14},
                             Expected{"tb3_sandbox.yaml", 1, 2, 10, 0}}) {
        GRID_OR_SKIP(yaml, e.file);
        INFO(e.file);
        const auto grid = read_grid_yaml(yaml);
        const auto generated = generate_osmag(grid);
        CHECK(validation_errors(*load(generated.document)) == 0);
        const auto inside = inside_faces(grid, generated.segmentation);
        const double cell_m2 = grid.resolution() * grid.resolution();
        // Free pixels in free components of at least 1 m²: at least 97 % inside some area.
        std::vector<char> free(inside.size()), blocked(inside.size());
        for (int j = 0; j < grid.height(); ++j)
            for (int i = 0; i < grid.width(); ++i) {
                const std::size_t c = std::size_t(j) * std::size_t(grid.width()) + std::size_t(i);
                free[c] = grid.at(i, j) == Cell::free;
                blocked[c] = !free[c] && inside[c];
            }
        const auto [label, sizes] = components(grid.width(), grid.height(), free, false);
        std::size_t counted = 0, covered = 0;
        for (std::size_t c = 0; c < free.size(); ++c)
            if (label[c] >= 0 && double(sizes[std::size_t(label[c])]) * cell_m2 >= 1.0) ++counted, covered += inside[c];
        CHECK(double(covered) >= 0.97 * double(counted));
        // No obstacle of 1 m² or more inside an area.
        const auto [blocked_label, blocked_sizes] = components(grid.width(), grid.height(), blocked, true);
        const std::size_t largest = blocked_sizes.empty() ? 0 : *std::max_element(blocked_sizes.begin(), blocked_sizes.end());
        CHECK(double(largest) * cell_m2 < 1.0);
        const auto& r = generated.report;
        CHECK(r.rooms == e.rooms);
        CHECK(r.corridors == e.corridors);
        CHECK(r.doorways == e.doorways);
        CHECK(r.openings == e.openings);
    }
}
