#include "planner_source.hpp"

#include <iostream>

#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::cli {

namespace {

std::optional<PlannerSource> load_prepared_planner(const MapOptions& map, const std::string& profile,
                                                   const planning::PlannerOptions& options,
                                                   const std::string& command) {
    if (!map.origin.empty())
        throw CLI::ValidationError("--origin", "the frame of a prepared planner is fixed: give --origin to osmag prepare");
    planning::LoadPreparedOptions load;
    load.check_recorded_source = true;
    load.query_options = options;
    // One command's lifetime: the tables are read in place (main.cpp reports a file
    // truncated under it).
    load.in_place = true;
    if (!profile.empty()) {
        load.profile = profile_or_report(profile, command);
        if (!load.profile) return std::nullopt;
    }
    try {
        auto prepared = planning::Planner::load_prepared(map.path, load);
        if (!prepared.source_checked)
            std::cerr << "osmag " << command << ": warning: " << prepared.info.source_path
                      << " (the map it was prepared from) is not there: not checked for changes\n";
        return PlannerSource{std::move(prepared.map), std::move(prepared.planner)};
    } catch (const planning::PreparedError& e) {
        std::cerr << "osmag " << command << ": " << e.what() << '\n';
        return std::nullopt;
    }
}

}  // namespace

std::optional<PlannerSource> load_planner(const MapOptions& map, const std::string& profile,
                                          const planning::PlannerOptions& options, const std::string& command) {
    if (planning::is_prepared_file(map.path)) return load_prepared_planner(map, profile, options, command);
    const auto chosen = profile_or_report(profile.empty() ? "pedestrian" : profile, command);
    if (!chosen) return std::nullopt;
    PlannerSource source;
    source.map = load_map(map);
    source.map->document.drop_source_layout();  // nothing is written back: a third of a big map's document
    source.planner = std::make_unique<planning::Planner>(source.map->graph, planning::make_cost_model(*chosen), options);
    return source;
}

}  // namespace osmag::cli
