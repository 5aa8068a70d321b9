// osmag passages: shared boundaries of neighbouring areas, declared passages on or off
// them, walls and point contacts; --suggest writes a copy of the map with a passage on
// every chosen wall.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/passages/shared_boundaries.hpp"
#include "osmag/passages/suggest.hpp"
#include "osmag/validation/report.hpp"

namespace osmag::cli {
namespace {

using model::LocalPoint;
using passages::PassagePlacement;

struct PassagesOptions {
    MapOptions map;
    OutputOptions output;
    bool json = false;
    bool suggest = false;
    bool all_areas = false;
    std::string between;
    double min_width = 0.0;
    double door_width = 0.0;
    double boundary_tolerance_m = 0.01;
};

std::string fixed(double value, int digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return buffer;
}

std::string area_text(const model::AreaGraph& graph, model::AreaIndex index) {
    const auto& area = graph.area(index);
    std::string text = area.ref().str();
    if (!area.name.empty()) text += " \"" + area.name + "\"";
    return text;
}

std::string pair_text(const model::AreaGraph& graph, const passages::AreaPair& pair) {
    return area_text(graph, pair.first) + " \u2014 " + area_text(graph, pair.second) + " level " + pair.levels.str();
}

std::string point_text(LocalPoint p) { return "(" + fixed(p.x, 2) + ", " + fixed(p.y, 2) + ")"; }

nlohmann::json point_json(const model::AreaGraph& graph, LocalPoint p) {
    const auto geo = graph.frame().to_geo(p);
    return {{"x", p.x}, {"y", p.y}, {"lat", geo.lat}, {"lon", geo.lon}};
}

nlohmann::json area_json(const model::AreaGraph& graph, model::AreaIndex index) {
    const auto& area = graph.area(index);
    nlohmann::json j{{"ref", area.ref().str()}, {"name", area.name}, {"type", area.type_text}};
    if (!area.osmag_id.empty()) j["osmag_id"] = area.osmag_id;
    return j;
}

nlohmann::json refs_json(const model::AreaGraph& graph, const std::vector<model::PassageIndex>& list) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto p : list) j.push_back(graph.passage(p).ref().str());
    return j;
}

nlohmann::json summary_json(const passages::SharedBoundaries& result) {
    return {{"pairs", result.pairs.size()},
            {"pairs_with_shared_boundary", result.pairs_with_shared_boundary()},
            {"segments", result.segment_count()},
            {"runs", result.run_count()},
            {"walls_without_passage", result.walls_without_passage()},
            {"point_contacts", result.point_contacts()},
            {"passages_on_shared_boundary", result.placements_with(PassagePlacement::Status::on_shared_boundary)},
            {"passages_node_off_boundary", result.placements_with(PassagePlacement::Status::node_off_boundary)},
            {"passages_not_on_shared_boundary",
             result.placements_with(PassagePlacement::Status::not_on_shared_boundary)},
            {"passages_not_checked", result.placements_with(PassagePlacement::Status::not_checked)}};
}

nlohmann::json report_json(const model::Map& map, const passages::SharedBoundaries& result) {
    const auto& graph = map.graph;
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& pair : result.pairs) {
        nlohmann::json segments = nlohmann::json::array();
        for (const auto& s : pair.segments)
            segments.push_back({{"from", point_json(graph, s.from)},
                                {"to", point_json(graph, s.to)},
                                {"length_m", s.length},
                                {"same_direction", s.same_direction},
                                {"run", s.run},
                                {"passages", refs_json(graph, s.passages)}});
        nlohmann::json runs = nlohmann::json::array();
        for (const auto& r : pair.runs) {
            nlohmann::json indices = nlohmann::json::array();
            for (std::size_t k = 0; k < r.segment_count; ++k) indices.push_back(r.first_segment + k);
            runs.push_back({{"from", point_json(graph, r.from)},
                            {"to", point_json(graph, r.to)},
                            {"length_m", r.length},
                            {"same_direction", r.same_direction},
                            {"wall", r.is_wall()},
                            {"segments", indices},
                            {"passages", refs_json(graph, r.passages)}});
        }
        nlohmann::json contacts = nlohmann::json::array();
        for (const auto& p : pair.contact_points) contacts.push_back(point_json(graph, p));
        pairs.push_back({{"first", area_json(graph, pair.first)},
                         {"second", area_json(graph, pair.second)},
                         {"level", pair.levels.str()},
                         {"length_m", pair.shared_length()},
                         {"overlapping", pair.overlapping},
                         {"point_contact_only", pair.point_contact_only()},
                         {"segments", segments},
                         {"runs", runs},
                         {"contact_points", contacts},
                         {"passages", refs_json(graph, pair.passages)}});
    }
    nlohmann::json placements = nlohmann::json::array();
    for (const auto& placement : result.placements) {
        const auto& passage = graph.passage(placement.passage);
        nlohmann::json j{{"ref", passage.ref().str()},
                         {"name", passage.name},
                         {"status", passages::to_string(placement.status)},
                         {"shared_length_m", placement.shared_length_m},
                         {"segments", placement.segments}};
        j["pair"] = placement.pair ? nlohmann::json(*placement.pair) : nlohmann::json(nullptr);
        if (placement.status == PassagePlacement::Status::node_off_boundary) j["distance_m"] = placement.distance_m;
        nlohmann::json line = nlohmann::json::array();
        for (const auto& p : placement.geometry) line.push_back(point_json(graph, p));
        j["geometry"] = line;
        placements.push_back(j);
    }
    const auto diagnostics = nlohmann::json::parse(validation::to_json(result.diagnostics, -1));
    return {{"map", map.path},
            {"summary", summary_json(result)},
            {"pairs", pairs},
            {"passages", placements},
            {"diagnostics", diagnostics["diagnostics"]}};
}

std::string report_text(const model::Map& map, const passages::SharedBoundaries& result) {
    const auto& graph = map.graph;
    std::ostringstream out;
    double total = 0.0;
    for (const auto& pair : result.pairs) {
        if (pair.segments.empty()) continue;
        total += pair.shared_length();
        out << pair_text(graph, pair) << ": " << pair.segments.size()
            << (pair.segments.size() == 1 ? " segment, " : " segments, ") << fixed(pair.shared_length(), 2)
            << " m, passages: ";
        if (pair.passages.empty()) out << "none";
        for (std::size_t k = 0; k < pair.passages.size(); ++k)
            out << (k ? ", " : "") << graph.passage(pair.passages[k]).ref().str();
        if (pair.overlapping) out << " (overlapping)";
        out << '\n';
    }
    for (const auto& pair : result.pairs)
        for (const auto& r : pair.runs)
            if (r.is_wall())
                out << "wall without passage: " << pair_text(graph, pair) << ": " << fixed(r.length, 2) << " m from "
                    << point_text(r.from) << " to " << point_text(r.to)
                    << (r.segment_count > 1 ? " (" + std::to_string(r.segment_count) + " segments)" : std::string())
                    << '\n';
    for (const auto& pair : result.pairs) {
        if (!pair.point_contact_only()) continue;
        out << "point contact: " << pair_text(graph, pair) << " at ";
        for (std::size_t k = 0; k < pair.contact_points.size(); ++k)
            out << (k ? ", " : "") << point_text(pair.contact_points[k]);
        out << '\n';
    }
    for (const auto& d : result.diagnostics) out << format_diagnostic(d, map.path) << '\n';
    const auto off_nodes = result.placements_with(PassagePlacement::Status::node_off_boundary);
    const auto off_shared = result.placements_with(PassagePlacement::Status::not_on_shared_boundary);
    out << map.path << ": " << result.pairs_with_shared_boundary() << " pairs with shared boundary ("
        << result.segment_count() << " segments, " << fixed(total, 2) << " m), " << result.walls_without_passage()
        << " walls without passage, " << result.point_contacts() << " point contacts; declared passages: "
        << result.placements_with(PassagePlacement::Status::on_shared_boundary) << " on a shared boundary, "
        << off_nodes + off_shared << " off (" << off_nodes << " passage.node_off_boundary, " << off_shared
        << " passage.not_on_shared_boundary), " << result.placements_with(PassagePlacement::Status::not_checked)
        << " not checked\n";
    return out.str();
}

int run(const PassagesOptions& options) {
    const auto map = load_map(options.map);
    passages::AnalysisOptions analysis_options;
    analysis_options.leaves_only = !options.all_areas;
    analysis_options.boundary_tolerance_m = options.boundary_tolerance_m;
    const auto result = passages::analyse(map->graph, analysis_options);
    if (!options.suggest) {
        write_output(options.output, options.json ? report_json(*map, result).dump(2) + "\n" : report_text(*map, result));
        return result.diagnostics.has_errors() ? int(exit_data_problem) : int(exit_ok);
    }

    passages::SuggestOptions suggest;
    if (!options.between.empty()) {
        const auto kinds = passages::parse_between(options.between);
        if (!kinds) throw CLI::ValidationError("--between", "expected KIND or KIND,KIND, got '" + options.between + "'");
        suggest.between = *kinds;
    }
    suggest.min_width = options.min_width;
    if (options.door_width > 0.0) suggest.door_width = options.door_width;
    const auto report = passages::suggest_passages(map->document, map->graph, result, suggest);
    io::write_file(map->document, options.output.path, {options.output.overwrite});

    if (options.json) {
        nlohmann::json added = nlohmann::json::array();
        for (const auto& s : report.passages) {
            nlohmann::json nodes = nlohmann::json::array();
            for (const auto id : s.nodes) nodes.push_back(io::ElementRef{io::ElementType::node, id}.str());
            added.push_back({{"ref", io::ElementRef{io::ElementType::way, s.way_id}.str()},
                             {"first", area_json(map->graph, s.first)},
                             {"second", area_json(map->graph, s.second)},
                             {"level", s.level},
                             {"nodes", nodes},
                             {"from", point_json(map->graph, s.from)},
                             {"to", point_json(map->graph, s.to)},
                             {"width_m", s.width}});
        }
        nlohmann::json j{{"map", map->path},
                         {"output", options.output.path},
                         {"suggested", added},
                         {"nodes_created", report.nodes_created},
                         {"nodes_inserted", report.nodes_inserted},
                         {"skipped_short", report.skipped_short},
                         {"skipped_filter", report.skipped_filter},
                         {"openings_widened", report.openings_widened}};
        std::cout << j.dump(2) << '\n';
    } else {
        for (const auto& s : report.passages)
            std::cout << "suggested " << io::ElementRef{io::ElementType::way, s.way_id}.str() << ": "
                      << area_text(map->graph, s.first) << " \u2014 " << area_text(map->graph, s.second) << " level "
                      << s.level << ": " << fixed(s.width, 2) << " m\n";
        std::cout << options.output.path << ": " << report.passages.size() << " passages suggested, "
                  << report.nodes_created << " nodes created, " << report.nodes_inserted
                  << " node references inserted; " << report.skipped_short << " walls shorter than --min-width, "
                  << report.skipped_filter << " walls outside --between, " << report.openings_widened
                  << " openings widened to the whole wall\n";
    }
    return int(exit_ok);
}

const Registrar registrar{
    "passages", "shared boundaries of neighbouring areas, passages on or off them; --suggest adds passages", 45,
    [](CLI::App& app) -> std::function<int()> {
        auto options = std::make_shared<PassagesOptions>();
        add_map_options(app, options->map);
        add_output_options(app, options->output);
        app.add_flag("--json", options->json, "machine-readable report (docs/schemas/passages.schema.json)");
        app.add_flag("--suggest", options->suggest,
                     "write a copy of the map (-o OUT) with a passage on every wall chosen by --between");
        app.add_option("--between", options->between,
                       "with --suggest: kinds of the two areas, e.g. 'corridor,room' (osmAG:areaType or indoor=*)");
        app.add_option("--min-width", options->min_width, "with --suggest: skip walls shorter than W metres")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--door-width", options->door_width,
                       "with --suggest: a centred opening of W metres instead of the whole wall")
            ->check(CLI::PositiveNumber);
        app.add_flag("--all-areas", options->all_areas, "pair every area, not only leaves");
        app.add_option("--boundary-tolerance", options->boundary_tolerance_m,
                       "metres a passage node may be off its area's boundary before it is an error (default 0.01)")
            ->check(CLI::NonNegativeNumber);
        return [options]() {
            if (options->suggest && (options->output.path.empty() || options->output.path == "-"))
                throw CLI::ValidationError("--suggest", "needs -o OUT, the map file to write");
            if (!options->suggest && (!options->between.empty() || options->min_width > 0.0 || options->door_width > 0.0))
                throw CLI::ValidationError("--between/--min-width/--door-width", "only apply with --suggest");
            return run(*options);
        };
    }};

}  // namespace
}  // namespace osmag::cli
