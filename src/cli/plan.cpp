// osmag plan: routes between two points (or many, from a CSV file) for a robot profile.
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "planner_source.hpp"
#include "ordered_batch.hpp"
#include "osmag/core/parallel.hpp"
#include "osmag/interop/places_csv.hpp"
#include "osmag/interop/route_json.hpp"
#include "osmag/geojson/geojson.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::cli {
namespace {

struct PlanOptions {
    MapOptions map;
    OutputOptions output;
    std::string from, to, from_latlon, to_latlon;
    std::string profile;  ///< empty: pedestrian, or a prepared file's own
    std::vector<std::string> avoid;
    std::string queries;
    bool flat = false;
    bool json = false;
    bool geojson = false;
    bool no_refine = false;
    bool no_path = false;
    unsigned threads = 0;
};

using interop::path_json;
using interop::refinement_name;
using interop::route_geojson;
using interop::route_json;

std::string to_text(const planning::PlanResult& r, const model::AreaGraph& graph) {
    std::ostringstream o;
    if (!r.found) {
        o << "no route (" << r.reason << "): " << r.message << '\n';
        return o.str();
    }
    o << std::fixed << std::setprecision(2);
    o << "route: " << r.length_m << " m, cost " << r.cost << ", " << r.time_s << " s, climbs "
      << r.climbed_m << " m (" << r.unrefined_length_m << " m through the crossing points, refinement "
      << refinement_name(r.refinement) << ")\n";
    o << "areas (" << r.areas.size() << "):";
    for (auto a : r.areas) {
        o << ' ' << planning::area_ref(graph, a);
        if (!graph.area(a).name.empty()) o << " (" << graph.area(a).name << ')';
    }
    o << "\npassages (" << r.passages.size() << "):";
    for (auto p : r.passages) o << ' ' << planning::passage_ref(graph, p);
    o << "\npath:\n";
    o << std::setprecision(3);
    for (const auto& p : r.path)
        o << "  " << p.x << ' ' << p.y << ' ' << p.z << " level " << model::level_to_string(p.level) << '\n';
    return o.str();
}

// --queries: the rows planned on --threads threads, one JSON object a line in input order,
// written as each block completes.
int run_queries(const PlanOptions& options, const model::Map& map, const planning::Planner& planner,
                planning::SearchMode mode) {
    std::vector<interop::PlaceRow> rows;
    try {
        rows = interop::read_places_csv(options.queries, map.graph.frame(), {"start_", "goal_"});
    } catch (const interop::PlacesError& e) {
        std::cerr << "osmag plan: " << e.what() << '\n';
        return exit_fatal;
    }
    std::atomic<bool> all_found{true};
    const auto work = [&](std::size_t k) {
        const auto& row = rows[k];
        auto result = planner.plan(row.places[0], row.places[1], mode);
        if (!result.found) all_found = false;
        if (options.no_path) result.path.clear();
        auto j = options.geojson ? route_geojson(result, map.graph) : route_json(result, map.graph, false);
        if (!row.id.empty()) j["id"] = row.id;
        std::string line = j.dump();
        if (!options.geojson && !options.no_path) line.insert(line.size() - 1, ",\"path\":" + path_json(result.path));
        return line + '\n';
    };
    const bool to_stdout = options.output.path.empty() || options.output.path == "-";
    std::string file;
    run_ordered(rows.size(), options.threads, work, [&](const std::vector<std::string>& lines) {
        for (const auto& line : lines) {
            if (to_stdout) std::cout.write(line.data(), static_cast<std::streamsize>(line.size()));
            else file += line;
        }
        if (to_stdout) std::cout.flush();
    });
    if (!to_stdout) write_output(options.output, file);
    return all_found ? exit_ok : exit_data_problem;
}

int run(const PlanOptions& options) {
    const bool single = !(options.from.empty() && options.from_latlon.empty()) ||
                        !(options.to.empty() && options.to_latlon.empty());
    if (options.queries.empty()) {
        if ((options.from.empty() == options.from_latlon.empty()) || (options.to.empty() == options.to_latlon.empty()))
            throw CLI::ValidationError("plan", "give the start (--from or --from-latlon) and the goal (--to or --to-latlon), or --queries");
    } else if (single) {
        throw CLI::ValidationError("plan", "--queries cannot be combined with --from/--to");
    }
    planning::PlannerOptions planner_options;
    planner_options.hierarchy = !options.flat;
    planner_options.refine = !options.no_refine;
    auto source = load_planner(options.map, options.profile, planner_options, "plan");
    if (!source) return exit_fatal;
    const auto& map = source->map;
    planning::Planner& planner = *source->planner;
    for (const auto& ref : options.avoid) {
        // One element per --avoid: a name or id shared by several is refused, not guessed.
        const auto matches = map->graph.resolve_element(ref);
        if (!matches.unique()) {
            std::cerr << "osmag plan: --avoid " << ref << ": "
                      << (matches.found() ? "ambiguous: " : "") << model::describe(map->graph, matches)
                      << (matches.found() ? "; name one of them as way/ID" : "") << '\n';
            return exit_fatal;
        }
        for (const model::AreaIndex area : matches.areas) planner.block_area(area);
        for (const model::PassageIndex passage : matches.passages) planner.block_passage(passage);
    }
    const auto mode = options.flat ? planning::SearchMode::flat : planning::SearchMode::hierarchical;
    if (!options.queries.empty()) return run_queries(options, *map, planner, mode);

    const auto point = [&](const std::string& local, const std::string& latlon, const char* name) {
        const auto v = parse_place(local.empty() ? latlon : local, name, map->graph, local.empty());
        return planning::PlacePoint{v[0], v[1], v[2]};
    };
    const auto start = point(options.from, options.from_latlon, "--from");
    const auto goal = point(options.to, options.to_latlon, "--to");
    const auto result = planner.plan(start, goal, mode);
    if (options.geojson) write_output(options.output, geojson::to_text(route_geojson(result, map->graph), 1));
    else if (options.json) write_output(options.output, route_json(result, map->graph).dump(1) + "\n");
    else write_output(options.output, to_text(result, map->graph));
    if (!result.found) std::cerr << "osmag plan: " << result.message << '\n';
    return result.found ? exit_ok : exit_data_problem;
}

const Registrar registrar{
    "plan", "plan a route between two points for a robot profile", 60, [](CLI::App& app) {
        auto options = std::make_shared<PlanOptions>();
        add_map_options(app, options->map, true);
        app.add_option("--from", options->from, "start X,Y,LEVEL in the local frame (metres)");
        app.add_option("--to", options->to, "goal X,Y,LEVEL in the local frame (metres)");
        app.add_option("--from-latlon", options->from_latlon, "start LAT,LON,LEVEL (WGS84)");
        app.add_option("--to-latlon", options->to_latlon, "goal LAT,LON,LEVEL (WGS84)");
        app.add_option("--profile", options->profile,
                       "built-in profile (pedestrian, wheeled, legged) or a profile JSON file (default: pedestrian; "
                       "a prepared file's own, which it must match)");
        app.add_option("--avoid", options->avoid, "block these areas / passages (way/-179125, osmAG:id, way id, name; one element each)");
        app.add_option("--queries", options->queries, "CSV of queries; one JSON object per line, in input order");
        app.add_option("--threads", options->threads, "with --queries: threads to plan on (default 0: all cores)");
        app.add_flag("--no-path", options->no_path, "with --queries: leave the path out (costs, lengths, areas only)");
        app.add_flag("--flat", options->flat, "flat search (no hierarchy)");
        app.add_flag("--no-refine", options->no_refine, "keep the crossing points at the passages' midpoints");
        auto* json = app.add_flag("--json", options->json, "machine-readable output");
        app.add_flag("--geojson", options->geojson, "GeoJSON output (WGS84)")->excludes(json);
        add_output_options(app, options->output);
        return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace osmag::cli
