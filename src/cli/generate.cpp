// osmag generate: an occupancy grid (map_server YAML + PGM / PNG) segmented into an osmAG
// floor of rooms, corridors and passages.
#include <cmath>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "osmag/generation/generate.hpp"
#include "osmag/io/writer.hpp"

namespace osmag::cli {
namespace {

struct GenerateCliOptions {
    std::string yaml, image, origin_xy, origin, output;
    double resolution = 0.0;
    bool overwrite = false, json = false;
    generation::GenerateOptions generate;
};

generation::OccupancyGrid read_input(const GenerateCliOptions& o) {
    if (!o.yaml.empty()) return generation::read_grid_yaml(o.yaml);
    double x = 0, y = 0;
    if (!o.origin_xy.empty()) {
        const auto comma = o.origin_xy.find(',');
        if (comma == std::string::npos) throw CLI::ValidationError("--origin-xy", "expected X,Y in metres");
        try {
            x = parse_place_number(o.origin_xy.substr(0, comma));
            y = parse_place_number(o.origin_xy.substr(comma + 1));
        } catch (const std::invalid_argument& e) {
            throw CLI::ValidationError("--origin-xy", e.what());
        }
    }
    return generation::read_grid_image(o.image, generation::image_metadata(o.resolution, x, y));
}

std::optional<model::GeoPoint> parse_origin(const std::string& text) {
    if (text.empty()) return std::nullopt;
    const auto comma = text.find(',');
    if (comma == std::string::npos) throw CLI::ValidationError("--origin", "expected LAT,LON");
    try {
        const double lat = parse_place_number(text.substr(0, comma)), lon = parse_place_number(text.substr(comma + 1));
        if (std::abs(lat) > 90 || std::abs(lon) > 180) throw std::invalid_argument("latitude or longitude out of range");
        return model::GeoPoint{lat, lon};
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--origin", e.what());
    }
}

nlohmann::json to_json(const GenerateCliOptions& o, const generation::OccupancyGrid& grid,
                       const generation::GenerateReport& r) {
    return {{"input", o.yaml.empty() ? o.image : o.yaml},
            {"output", o.output},
            {"grid", {{"width", grid.width()}, {"height", grid.height()}, {"resolution", grid.resolution()}}},
            {"georeferenced", r.georeferenced},
            {"noise",
             {{"specks_dropped", r.noise.regions_dropped},
              {"speck_cells", r.noise.region_cells_dropped},
              {"obstacles_filled", r.noise.obstacles_filled},
              {"obstacle_cells_filled", r.noise.obstacle_cells_filled},
              {"spur_cells_pruned", r.noise.spur_cells_pruned},
              {"pinch_cells_cleared", r.noise.pinch_cells_cleared}}},
            {"free_space", {{"regions", r.regions}, {"obstacles", r.obstacles}, {"free_cells", r.free_cells}}},
            {"walls", {{"corners_traced", r.walls.corners_before}, {"corners_kept", r.walls.corners_after}}},
            {"segmentation",
             {{"doorway_candidates", r.segment.doorway_cuts},
              {"openings_added", r.segment.openings_added},
              {"doorways_dropped", r.segment.doorways_dropped},
              {"faces_merged", r.segment.faces_merged},
              {"small_faces_dropped", r.segment.small_faces_dropped},
              {"small_face_cells_dropped", r.segment.small_face_cells_dropped},
              {"small_faces_kept", r.segment.small_faces_kept}}},
            {"map",
             {{"rooms", r.rooms},
              {"corridors", r.corridors},
              {"doorways", r.doorways},
              {"openings", r.openings},
              {"nodes", r.nodes}}}};
}

int run(const GenerateCliOptions& o) {
    if (o.yaml.empty() == o.image.empty()) {
        std::cerr << "osmag generate: give either MAP.yaml or --image FILE --resolution R\n";
        return exit_fatal;
    }
    generation::GenerateOptions options = o.generate;
    options.origin = parse_origin(o.origin);
    try {
        const generation::OccupancyGrid grid = read_input(o);
        const generation::GeneratedMap map = generation::generate_osmag(grid, options);
        io::write_file(map.document, o.output, io::WriteOptions{o.overwrite});
        const auto& r = map.report;
        if (!r.georeferenced)
            std::cerr << "osmag generate: warning: no --origin: the map frame's (0, 0) is written at latitude 0, "
                         "longitude 0; the map is not georeferenced\n";
        std::cerr << "osmag generate: " << grid.width() << " × " << grid.height() << " px at " << grid.resolution()
                  << " m: " << r.regions << " free regions (" << r.noise.regions_dropped << " specks dropped, "
                  << r.noise.obstacles_filled << " noise obstacles filled, " << r.noise.spur_cells_pruned
                  << " spur cells pruned), " << r.obstacles << " obstacles → "
                  << r.rooms << " rooms, " << r.corridors << " corridors, " << r.doorways << " doorways, "
                  << r.openings << " openings (" << r.segment.faces_merged << " small areas merged); wrote "
                  << o.output << '\n';
        if (o.json) std::cout << to_json(o, grid, r).dump(2) << '\n';
    } catch (const generation::GridError& e) {
        std::cerr << "osmag generate: " << e.what() << '\n';
        return exit_fatal;
    } catch (const std::invalid_argument& e) {
        std::cerr << "osmag generate: " << e.what() << '\n';
        return exit_fatal;
    }
    return exit_ok;
}

void add_segmentation_options(CLI::App& app, generation::GenerateOptions& g) {
    app.add_option("--door-width", g.door_width, "widest narrowing that is a doorway, metres (default 1.2)");
    app.add_option("--max-door-width", g.max_door_width,
                   "widest gap in a straight wall that is a doorway, metres (default 2.0)");
    app.add_option("--min-area", g.min_area, "areas smaller than this are merged into a neighbour, m² (default 2)");
    app.add_option("--min-region", g.min_region_area, "free components smaller than this are dropped, m² (default 1)");
    app.add_option("--min-obstacle", g.min_obstacle,
                   "obstacles smaller than this are noise and filled, m² (default 0.05); larger ones are kept");
    app.add_option("--spur-width", g.spur_width,
                   "free spurs and cracks narrower than this are pruned, metres (default 0.15; 0: none)");
    app.add_option("--corridor-aspect", g.corridor_aspect,
                   "an area this many times longer than wide is a corridor (default 3)");
    app.add_option("--wall-tolerance", g.wall_tolerance_px, "how far a straight wall may leave the pixels (default 1 px)");
}

const Registrar registrar{
    "generate", "an occupancy grid (map_server YAML + PGM / PNG) segmented into rooms, corridors and passages", 84,
    [](CLI::App& app) -> std::function<int()> {
        auto o = std::make_shared<GenerateCliOptions>();
        app.add_option("MAP", o->yaml, "the map_server YAML (image, resolution, origin, thresholds)");
        app.add_option("--image", o->image, "an image without a YAML (PGM or PNG; trinary, default thresholds)");
        app.add_option("--resolution", o->resolution, "metres per pixel, with --image");
        app.add_option("--origin-xy", o->origin_xy, "X,Y of the image's lower-left corner in metres, with --image");
        app.add_option("-o,--output", o->output, "the osmAG map to write")->required();
        app.add_flag("-O,--overwrite", o->overwrite, "replace the output file if it exists");
        app.add_option("--origin", o->origin, "LAT,LON where the map frame's (0, 0) lies (root node)");
        app.add_option("--yaw", o->generate.yaw_deg, "degrees from east to the map frame's x axis, counter-clockwise");
        app.add_option("--level", o->generate.level, "the floor's level (default 1)");
        app.add_option("--height", o->generate.height, "the floor's height in metres (default 3)");
        app.add_option("--name", o->generate.name_prefix, "prefix of names and osmAG:ids (default F<level>)");
        add_segmentation_options(app, o->generate);
        app.add_flag("--json", o->json, "print the report as JSON on stdout (docs/schemas/generate.schema.json)");
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
