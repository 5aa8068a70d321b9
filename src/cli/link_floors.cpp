// osmag link-floors: the missing inter-floor passages between stairs and elevator areas
// stacked on consecutive levels.
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/link_floors.hpp"

namespace osmag::cli {
namespace {

struct LinkCliOptions {
    MapOptions map;
    std::string output;
    bool overwrite = false, json = false;
    merge::LinkOptions link;
};

nlohmann::json to_json(const model::AreaGraph& g, const merge::LinkReport& r) {
    const auto area = [&](model::AreaIndex a) { return g.area(a).ref().str(); };
    nlohmann::json added = nlohmann::json::array(), unlinked = nlohmann::json::array(), unpaired = nlohmann::json::array();
    for (const auto& link : r.added)
        added.push_back({{"lower", area(link.lower)},
                         {"upper", area(link.upper)},
                         {"passage", io::ElementRef{io::ElementType::way, link.way_id}.str()},
                         {"snapped", link.snapped}});
    for (const auto& [lower, upper] : r.no_shared_wall) unlinked.push_back({{"lower", area(lower)}, {"upper", area(upper)}});
    for (const auto a : r.unpaired) unpaired.push_back(area(a));
    return {{"added", added}, {"existing", r.existing}, {"no_shared_wall", unlinked}, {"unpaired", unpaired}};
}

int run(const LinkCliOptions& o) {
    auto map = load_map(o.map);
    const auto report = merge::link_floors(map->document, map->graph, o.link);
    io::write_file(map->document, o.output, io::WriteOptions{o.overwrite});
    const auto describe = [&](model::AreaIndex a) {
        const auto& area = map->graph.area(a);
        return (area.name.empty() ? area.ref().str() : "\"" + area.name + "\"") + " (level " + area.level_text + ")";
    };
    if (o.json) {
        std::cout << to_json(map->graph, report).dump(2) << '\n';
    } else {
        for (const auto& link : report.added)
            std::cout << "linked " << describe(link.lower) << " to " << describe(link.upper)
                      << (link.snapped ? " (walls joined within --snap)" : "") << '\n';
    }
    for (const auto& [lower, upper] : report.no_shared_wall)
        std::cerr << "osmag link-floors: " << describe(lower) << " and " << describe(upper)
                  << " overlap but share no wall (no two nodes in common, none within --snap): not linked\n";
    for (const auto a : report.unpaired)
        std::cerr << "osmag link-floors: " << describe(a) << " has no partner on the level above or below\n";
    std::cerr << "osmag link-floors: " << report.added.size() << " inter-floor passages added, " << report.existing
              << " already there; wrote " << o.output << '\n';
    return exit_ok;
}

const Registrar registrar{
    "link-floors", "inter-floor passages between stairs and elevators stacked on consecutive levels", 89,
    [](CLI::App& app) -> std::function<int()> {
        auto o = std::make_shared<LinkCliOptions>();
        add_map_options(app, o->map);
        app.add_option("-o,--output", o->output, "the map with the passages added")->required();
        app.add_flag("-O,--overwrite", o->overwrite, "replace the output file if it exists");
        app.add_option("--min-overlap", o->link.min_overlap,
                       "share of the smaller footprint two areas must overlap to be one shaft (default 0.5)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--snap", o->link.snap_m,
                       "metres within which a wall of each area is joined when they share none (default 0.05; 0: never)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_flag("--json", o->json, "what was linked, as JSON");
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
