// osmag merge: several maps as one document (ids, references, osmAG:ids, names and the
// root reconciled; nodes within --snap consolidated), with validation findings per
// code before and after: exit 1 when the merged map has more errors than the inputs
// together (a seam repaired can move a passage from one error code to another) or
// overlaps that no input has; other new warnings, such as two pieces not yet joined,
// are only listed.
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/merge.hpp"
#include "osmag/model/levels.hpp"
#include "osmag/validation/validator.hpp"

namespace osmag::cli {
namespace {

struct MergeCliOptions {
    std::vector<std::string> inputs, levels;
    std::string origin, output;
    double snap = 0.05;
    bool stitch = false;
    std::string stitch_between, building;
    double stitch_min_width = 0.3;
    bool overwrite = false, json = false;
};

using Counts = std::map<std::string, std::size_t>;

// Errors and warnings per code; `errors` gets the codes that are errors.
Counts findings(const model::Map& map, std::set<std::string>& errors) {
    Counts counts;
    for (const auto& d : validation::validate(map.graph, map.diagnostics)) {
        if (d.severity != Severity::error && d.severity != Severity::warning) continue;
        ++counts[d.code];
        if (d.severity == Severity::error) errors.insert(d.code);
    }
    return counts;
}

// --level FILE=L: every area of that input without a `level` gets L.
void apply_levels(const MergeCliOptions& o, std::vector<std::unique_ptr<model::Map>>& maps) {
    for (const auto& spec : o.levels) {
        const auto eq = spec.rfind('=');
        if (eq == std::string::npos || !model::parse_decimal(spec.substr(eq + 1)))
            throw CLI::ValidationError("--level", "expected FILE=LEVEL (one number), not '" + spec + "'");
        const std::string file = spec.substr(0, eq), level = spec.substr(eq + 1);
        for (const auto& other : o.levels)
            if (other != spec && other.rfind(file + "=", 0) == 0 && other.find('=', file.size() + 1) == std::string::npos)
                throw CLI::ValidationError("--level", "'" + file + "' is given two levels ('" + spec + "', '" + other + "')");
        bool found = false;
        for (std::size_t k = 0; k < o.inputs.size(); ++k) {
            if (o.inputs[k] != file) continue;
            found = true;
            io::Document doc = maps[k]->document;
            std::size_t kept = 0;
            for (auto& way : doc.ways) {
                const auto type = way.tag("osmAG:type");
                if (!type || *type != "area") continue;
                if (!way.tag("level")) way.set_tag("level", level);
                else kept += *way.tag("level") != level;
            }
            if (kept)
                std::cerr << "osmag merge: " << file << ": " << kept << " areas keep their own level, not " << level << '\n';
            maps[k] = model::Map::from_string(io::write_string(doc), file);
        }
        if (!found) throw CLI::ValidationError("--level", "'" + file + "' is not one of the inputs");
    }
}

// The first input has no root and --origin is given: the merged map gets a root there.
void add_root(const model::Map& first, merge::MergeResult& result) {
    io::Node root;
    root.id = result.document.fresh_id();
    const auto at = first.graph.frame().to_geo({0.0, 0.0});
    root.lat = at.lat, root.lon = at.lon;
    root.set_tag("name", "root");
    result.document.add_node(std::move(root));
    result.node_input.push_back(0);
    std::cerr << "osmag merge: added a root node (node/" << result.document.nodes.back().id << ") at the --origin\n";
}

// --stitch: passages on the walls that areas of different inputs now share.
std::size_t stitch(const MergeCliOptions& o, merge::MergeResult& result) {
    passages::SuggestOptions options;
    options.min_width = o.stitch_min_width;
    if (!o.stitch_between.empty()) {
        const auto kinds = passages::parse_between(o.stitch_between);
        if (!kinds) throw CLI::ValidationError("--stitch-between", "expected KIND[,KIND], not '" + o.stitch_between + "'");
        options.between = *kinds;
    }
    const auto report = merge::stitch_seams(result, options);
    for (const auto& added : report.suggested.passages) {
        const auto& a = report.graph->area(added.first);
        const auto& b = report.graph->area(added.second);
        std::cerr << "osmag merge: stitched way/" << added.way_id << " between " << a.ref().str() << " \"" << a.name
                  << "\" and " << b.ref().str() << " \"" << b.name << "\", " << added.width << " m\n";
    }
    return report.suggested.passages.size();
}

// --building: the floors' structure areas under one new structure area.
void add_building(const MergeCliOptions& o, io::Document& document) {
    Diagnostics unused;
    const auto graph = model::AreaGraph::build(document, unused);
    try {
        const auto report = merge::add_building(document, graph, o.building);
        std::cerr << "osmag merge: building way/" << report.way_id << " '" << report.osmag_id << "' over "
                  << report.floors.size() << " floors\n";
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--building", e.what());
    }
}

int run(const MergeCliOptions& o) {
    std::vector<std::unique_ptr<model::Map>> maps;
    for (const auto& path : o.inputs) maps.push_back(load_map({path, o.origin}));
    apply_levels(o, maps);
    if (!maps.front()->graph.root_node()) {
        if (o.origin.empty())
            throw CLI::ValidationError("MAPS", o.inputs.front() +
                                                   " has no root node, and the merged map keeps the first input's: "
                                                   "put a map with a root first, or give --origin LAT,LON for one");
    }
    std::vector<merge::MergeInput> inputs;
    Counts before;
    std::set<std::string> errors;
    for (std::size_t k = 0; k < maps.size(); ++k) {
        inputs.push_back({o.inputs[k], &maps[k]->document, &maps[k]->graph});
        for (const auto& [code, n] : findings(*maps[k], errors)) before[code] += n;
    }
    auto result = merge::merge_documents(inputs);
    if (!maps.front()->graph.root_node()) add_root(*maps.front(), result);
    const auto snapped = merge::consolidate_nodes(result, {o.snap});
    std::size_t stitched = 0;
    if (o.stitch) stitched = stitch(o, result);
    if (!o.building.empty()) add_building(o, result.document);
    io::write_file(result.document, o.output, io::WriteOptions{o.overwrite});
    const auto merged = model::Map::from_string(io::write_string(result.document), o.output);
    const Counts after = findings(*merged, errors);
    const auto& r = result.report;
    for (const auto& line : r.changes) std::cerr << "osmag merge: " << line << '\n';
    for (const auto& line : snapped.refusals) std::cerr << "osmag merge: snap refused: " << line << '\n';
    std::cerr << "osmag merge: within " << o.snap << " m: " << snapped.merged << " nodes joined, " << snapped.inserted
              << " inserted into walls, " << snapped.refused << " snaps refused\n";
    if (o.stitch) std::cerr << "osmag merge: " << stitched << " passages stitched across the seams\n";
    std::cerr << "osmag merge: " << o.inputs.size() << " maps → " << result.document.nodes.size() << " nodes, "
              << result.document.ways.size() << " ways; shared " << r.shared_nodes << " nodes, " << r.shared_ways
              << " ways; renumbered " << r.renumbered_nodes << " nodes, " << r.renumbered_ways << " ways, "
              << r.renumbered_relations << " relations; " << r.references_rewritten << " references rewritten; wrote "
              << o.output << '\n';
    Counts codes = before;
    for (const auto& [code, n] : after) codes[code];
    std::size_t errors_before = 0, errors_after = 0, new_overlaps = 0;
    nlohmann::json table = nlohmann::json::object();
    for (const auto& [code, unused] : codes) {
        const std::size_t b = before.count(code) ? before.at(code) : 0, a = after.count(code) ? after.at(code) : 0;
        table[code] = {{"inputs", b}, {"merged", a}};
        if (!o.json) std::cout << code << ": inputs " << b << ", merged " << a << '\n';
        if (errors.count(code)) errors_before += b, errors_after += a;
        if (code.rfind("overlap.", 0) == 0 && a > b) new_overlaps += a - b;
    }
    if (o.json)
        std::cout << nlohmann::json{{"nodes", result.document.nodes.size()},
                                    {"ways", result.document.ways.size()},
                                    {"shared", {{"nodes", r.shared_nodes}, {"ways", r.shared_ways}, {"relations", r.shared_relations}}},
                                    {"renumbered",
                                     {{"nodes", r.renumbered_nodes}, {"ways", r.renumbered_ways}, {"relations", r.renumbered_relations}}},
                                    {"references_rewritten", r.references_rewritten},
                                    {"roots_demoted", r.roots_demoted},
                                    {"snap", {{"distance_m", o.snap}, {"joined", snapped.merged}, {"inserted", snapped.inserted}, {"refused", snapped.refused}}},
                                    {"stitched", stitched},
                                    {"changes", r.changes},
                                    {"findings", table}}
                         .dump(2)
                  << '\n';
    if (new_overlaps)
        std::cerr << "osmag merge: the inputs overlap: " << new_overlaps
                  << " overlaps of areas on a common level that no input has (osmag validate lists them)\n";
    if (errors_after > errors_before)
        std::cerr << "osmag merge: the merged map has " << errors_after - errors_before << " more errors than its inputs\n";
    return errors_after > errors_before || new_overlaps ? exit_data_problem : exit_ok;
}

const Registrar registrar{
    "merge", "several maps as one: ids, references, osmAG:ids, names and the root reconciled", 90,
    [](CLI::App& app) -> std::function<int()> {
        auto o = std::make_shared<MergeCliOptions>();
        app.add_option("MAPS", o->inputs, "the maps, in order (the first one's root and layout are kept)")
            ->required()
            ->expected(2, -1);
        app.add_option("-o,--output", o->output, "the merged map")->required();
        app.add_flag("-O,--overwrite", o->overwrite, "replace the output file if it exists");
        app.add_option("--level", o->levels, "FILE=L: every area of that input without a level gets L");
        app.add_option("--snap", o->snap, "metres within which nodes of different inputs become one (default 0.05; 0: none)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_flag("--stitch", o->stitch, "add passages where areas of different inputs now share a wall (as passages --suggest)");
        app.add_option("--stitch-between", o->stitch_between, "with --stitch: only between these kinds (corridor,room; room = room and any)");
        app.add_option("--stitch-min-width", o->stitch_min_width, "with --stitch: skip shared walls shorter than W metres (default 0.3)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--building", o->building,
                       "NAME: a structure area over the floors (structure areas with a level and no parent)");
        app.add_option("--origin", o->origin, "LAT,LON origin of the local frame for maps without a root node");
        app.add_flag("--json", o->json, "counts, changes and findings per code as JSON");
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
