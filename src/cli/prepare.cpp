// osmag prepare: the planner's precomputation for a profile, in a prepared planner file
// that `plan` and `table` (and Planner::load_prepared) load in a fraction of the time the
// XML takes (OSRM's extract → routed). docs/planning.md, "The prepared planner file".
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::cli {
namespace {

struct PrepareOptions {
    MapOptions map;
    std::string output;
    bool overwrite = false;
    std::string profile = "pedestrian";
    bool flat = false;
    std::size_t landmarks = 8;
    unsigned threads = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const PrepareOptions& o) {
    if (planning::is_prepared_file(o.map.path))
        throw CLI::ValidationError("MAP", o.map.path + " is a prepared planner already; give the osmAG map");
    const auto profile = profile_or_report(o.profile, "prepare");
    if (!profile) return exit_fatal;
    const auto t0 = std::chrono::steady_clock::now();
    const auto map = load_map(o.map);
    map->document.drop_source_layout();  // nothing is written back as XML: a third of a big map's document
    model::BuildOptions build;
    if (!o.map.origin.empty()) build.origin = map->graph.frame().origin();
    planning::PlannerOptions options;
    options.hierarchy = !o.flat;
    options.landmarks = o.landmarks;
    options.threads = o.threads;
    const planning::Planner planner(map->graph, planning::make_cost_model(*profile), options);
    const double built = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    try {
        planner.save_prepared(o.output, o.map.path, build, o.overwrite);
    } catch (const planning::PreparedError& e) {
        std::cerr << "osmag prepare: " << e.what() << '\n';
        return exit_fatal;
    }
    char line[256];
    std::snprintf(line, sizeof line, "%zu areas, %zu passages, %zu edges; %.1f MB; built in %.2f s, written in %.2f s",
                  map->graph.areas().size(), map->graph.passages().size(), planner.stats().edges,
                  static_cast<double>(std::filesystem::file_size(o.output)) / 1e6, built, seconds_since(t1));
    std::cerr << "osmag prepare: " << o.output << " (profile " << profile->name << "): " << line << '\n';
    return exit_ok;
}

const Registrar registrar{
    "prepare", "the planner's precomputation for a profile in a file that plan and table load in milliseconds", 58,
    [](CLI::App& app) {
        auto o = std::make_shared<PrepareOptions>();
        add_map_options(app, o->map);
        app.add_option("-o,--output", o->output, "the prepared planner file to write (MAP.osmagp, say)")->required();
        app.add_flag("-O,--overwrite", o->overwrite, "replace the output file if it exists");
        app.add_option("--profile", o->profile, "built-in profile (pedestrian, wheeled, legged) or a profile JSON file")
            ->capture_default_str();
        app.add_flag("--flat", o->flat, "no hierarchy tables (plan then always searches flat)");
        app.add_option("--landmarks", o->landmarks, "landmarks of the A* heuristic (0: the straight-line bound only)")
            ->capture_default_str();
        app.add_option("--threads", o->threads, "threads for the per-area precomputation (default 0: all cores)");
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
