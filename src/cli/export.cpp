// osmag export: areas and passages as GeoJSON in WGS84 (QGIS, JOSM, web maps).
#include <algorithm>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "osmag/model/levels.hpp"
#include "osmag/render/geojson_export.hpp"

namespace osmag::cli {
namespace {

struct ExportOptions {
    MapOptions map;
    OutputOptions output;
    bool geojson = false;
    std::optional<double> level;
    bool leaves = false;
    bool no_areas = false;
    bool no_passages = false;
    bool compact = false;
};

int run(const ExportOptions& options) {
    if (!options.geojson) throw CLI::ValidationError("export", "choose the format: --geojson");
    const auto map = load_map(options.map);
    if (options.level) {
        const auto& levels = map->graph.levels();
        if (std::find(levels.begin(), levels.end(), *options.level) == levels.end()) {
            std::string list;
            for (double l : levels) list += (list.empty() ? "" : ", ") + model::level_to_string(l);
            std::cerr << "osmag export: the map has no level " << model::level_to_string(*options.level)
                      << " (levels: " << list << ")\n";
            return exit_fatal;
        }
    }
    render::GeoJsonExportOptions export_options;
    export_options.level = options.level;
    export_options.leaves_only = options.leaves;
    export_options.areas = !options.no_areas;
    export_options.passages = !options.no_passages;
    export_options.indent = options.compact ? -1 : 2;
    render::GeoJsonExportStats stats;
    write_output(options.output, render::export_geojson(map->graph, export_options, &stats));
    if (!options.output.path.empty() && options.output.path != "-")
        std::cerr << "osmag export: wrote " << options.output.path << " (" << stats.areas << " areas, "
                  << stats.passages << " passages)\n";
    return exit_ok;
}

const Registrar registrar{
    "export", "areas and passages as GeoJSON (WGS84) with their osmAG tags, for QGIS, JOSM and web maps", 90,
    [](CLI::App& app) {
        auto options = std::make_shared<ExportOptions>();
        add_map_options(app, options->map);
        app.add_flag("--geojson", options->geojson, "GeoJSON FeatureCollection (RFC 7946, WGS84)");
        app.add_option("--level", options->level, "only areas and passages on this level");
        app.add_flag("--leaves", options->leaves, "only leaf areas (passages are kept)");
        auto* no_areas = app.add_flag("--no-areas", options->no_areas, "passages only");
        app.add_flag("--no-passages", options->no_passages, "areas only")->excludes(no_areas);
        app.add_flag("--compact", options->compact, "one line instead of pretty-printed");
        add_output_options(app, options->output);
        return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace osmag::cli
