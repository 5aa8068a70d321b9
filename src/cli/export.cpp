// osmag export: areas and passages as GeoJSON in WGS84 (QGIS, JOSM, web maps), or the
// passage graph as a Nav2 Route Server graph (--nav2-route-graph).
#include <algorithm>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "osmag/geojson/geojson.hpp"
#include "osmag/interop/nav2_route_graph.hpp"
#include "osmag/model/levels.hpp"
#include "osmag/planning/profile.hpp"
#include "osmag/render/geojson_export.hpp"

namespace osmag::cli {
namespace {

struct ExportOptions {
    MapOptions map;
    OutputOptions output;
    bool geojson = false;
    bool nav2 = false;
    std::string profile = "pedestrian", crs = "map";
    std::optional<double> level;
    bool leaves = false;
    bool no_areas = false;
    bool no_passages = false;
    bool compact = false;
};

// --nav2-route-graph: the profile's passage graph for Nav2's Route Server.
int run_nav2(const ExportOptions& options, const model::Map& map) {
    const auto profile = profile_or_report(options.profile, "export");
    if (!profile) return exit_fatal;
    const planning::Planner planner(map.graph, planning::make_cost_model(*profile));
    interop::Nav2Options nav2;
    nav2.level = options.level;
    nav2.wgs84 = options.crs == "wgs84";
    const auto graph = interop::nav2_route_graph(planner, nav2);
    write_output(options.output, geojson::to_text(graph.collection, options.compact ? -1 : 1));
    std::cerr << "osmag export: Nav2 route graph of " << graph.nodes << " nodes and " << graph.edges << " edges ("
              << options.profile << ", " << (nav2.wgs84 ? "WGS84" : "local metres, frame 'map'") << ")\n";
    if (graph.nodes == 0 || graph.edges == 0)
        std::cerr << "osmag export: Nav2 refuses a graph without nodes or edges\n";
    return graph.nodes == 0 || graph.edges == 0 ? exit_data_problem : exit_ok;
}

int run(const ExportOptions& options) {
    if (options.geojson == options.nav2)
        throw CLI::ValidationError("export", "choose one format: --geojson or --nav2-route-graph");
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
    if (options.nav2) {
        map->document.drop_source_layout();  // only the graph is read
        return run_nav2(options, *map);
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
    "export", "areas and passages as GeoJSON (WGS84) for QGIS, JOSM and web maps, or a Nav2 route graph", 90,
    [](CLI::App& app) {
        auto options = std::make_shared<ExportOptions>();
        add_map_options(app, options->map);
        app.add_flag("--geojson", options->geojson, "GeoJSON FeatureCollection (RFC 7946, WGS84)");
        app.add_flag("--nav2-route-graph", options->nav2,
                     "the passage graph as a Nav2 Route Server graph (GeoJSON; docs/interop.md)");
        app.add_option("--profile", options->profile, "with --nav2-route-graph: the robot profile for the costs")
            ->capture_default_str();
        app.add_option("--crs", options->crs, "with --nav2-route-graph: map (local metres, default) or wgs84")
            ->check(CLI::IsMember({"map", "wgs84"}));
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
