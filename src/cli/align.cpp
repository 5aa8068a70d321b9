// osmag align: map B moved onto map A through the transform that best fits pairs of
// corresponding points (Umeyama; robust with RANSAC).
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/merge/align.hpp"

namespace osmag::cli {
namespace {

struct AlignCliOptions {
    MapOptions map;
    std::string to, pairs, output;
    bool overwrite = false, json = false;
    merge::AlignOptions align;
};

constexpr double degrees = 180.0 / 3.14159265358979323846;

nlohmann::json to_json(const std::vector<merge::PointPair>& pairs, const merge::AlignResult& r, bool with_scale) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < pairs.size(); ++k)
        list.push_back({{"line", pairs[k].line}, {"residual_m", r.residuals[k]}, {"inlier", bool(r.inliers[k])}});
    return {{"transform",
             {{"rotation_deg", r.transform.rotation * degrees},
              {"scale", r.transform.scale},
              {"tx_m", r.transform.tx},
              {"ty_m", r.transform.ty},
              {"kind", with_scale ? "similarity" : "rigid"}}},
            {"pairs", list},
            {"inliers", r.inlier_count},
            {"rms_m", r.rms}};
}

void print_text(const std::vector<merge::PointPair>& pairs, const merge::AlignResult& r, bool with_scale) {
    std::cout << "transform: rotation " << r.transform.rotation * degrees << "°, scale " << r.transform.scale
              << (with_scale ? "" : " (rigid)") << ", translation (" << r.transform.tx << ", " << r.transform.ty
              << ") m\n";
    for (std::size_t k = 0; k < pairs.size(); ++k)
        std::cout << "pair at line " << pairs[k].line << ": residual " << r.residuals[k] << " m"
                  << (r.inliers[k] ? "" : " (rejected)") << '\n';
    std::cout << "RMS " << r.rms << " m over " << r.inlier_count << " of " << pairs.size() << " pairs\n";
}

int run(const AlignCliOptions& o) {
    auto b = load_map(o.map);
    const auto a = load_map({o.to, o.map.origin});
    try {
        const auto pairs = merge::read_pairs_csv(o.pairs, b->graph.frame(), a->graph.frame());
        const auto result = merge::estimate_alignment(pairs, o.align);
        merge::move_document(b->document, b->graph.frame(), a->graph.frame(), result.transform);
        io::write_file(b->document, o.output, io::WriteOptions{o.overwrite});
        if (o.json) std::cout << to_json(pairs, result, o.align.with_scale).dump(2) << '\n';
        else print_text(pairs, result, o.align.with_scale);
        std::cerr << "osmag align: moved " << b->document.nodes.size() << " nodes of " << o.map.path << " onto "
                  << o.to << "; wrote " << o.output << '\n';
    } catch (const merge::AlignError& e) {
        std::cerr << "osmag align: " << e.what() << '\n';
        return exit_fatal;
    }
    return exit_ok;
}

const Registrar registrar{
    "align", "map B moved onto map A by the transform that best fits pairs of points (Umeyama, RANSAC)", 88,
    [](CLI::App& app) -> std::function<int()> {
        auto o = std::make_shared<AlignCliOptions>();
        add_map_options(app, o->map);
        app.add_option("--to", o->to, "map A, whose frame B is moved into")->required();
        app.add_option("--pairs", o->pairs, "CSV of corresponding points: b_x,b_y,a_x,a_y or b_lat,b_lon,a_lat,a_lon")
            ->required();
        app.add_option("-o,--output", o->output, "B moved, as an OSM file")->required();
        app.add_flag("-O,--overwrite", o->overwrite, "replace the output file if it exists");
        app.add_flag("--scale", o->align.with_scale, "fit a similarity (with scale), not a rigid transform");
        app.add_flag("--robust", o->align.robust, "reject wrong pairs (RANSAC over every pair of pairs)");
        app.add_option("--threshold", o->align.inlier_threshold_m, "metres within which a pair agrees (default 0.5)")
            ->check(CLI::PositiveNumber);
        app.add_flag("--json", o->json, "the transform and residuals as JSON (docs/schemas/align.schema.json)");
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
