// osmag validate: exact-geometry checks of a map, as text, JSON or a GeoJSON error layer.
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "osmag/validation/report.hpp"
#include "osmag/validation/validator.hpp"

namespace osmag::cli {
namespace {

struct ValidateOptions {
    MapOptions map;
    OutputOptions output;
    bool json = false;
    bool geojson = false;
    bool strict = false;
    std::string checks;
    double outside_tolerance_m = 0.01;
    double boundary_tolerance_m = 0.01;
    double overlap_tolerance_m2 = 0.01;
    double duplicate_tolerance_m = 0.01;
    bool no_areas = false;
};

// `way/-123` → `way/-123 "name"` when the way is a named area or passage.
std::string element_with_name(const model::AreaGraph& graph, const std::string& element) {
    if (element.rfind("way/", 0) != 0) return element;
    try {
        const io::ElementId id = std::stoll(element.substr(4));
        const std::string* name = nullptr;
        if (const auto a = graph.find_area_by_way(id)) {
            name = &graph.area(*a).name;
        } else if (const auto p = graph.find_passage_by_way(id)) {
            name = &graph.passage(*p).name;
        }
        if (name && !name->empty()) return element + " \"" + *name + "\"";
    } catch (const std::exception&) {
    }
    return element;
}

std::string format_text(const model::Map& map, const Diagnostics& diagnostics) {
    std::ostringstream out;
    for (const auto& d : diagnostics) {
        Diagnostic plain = d;
        plain.elements.clear();
        out << format_diagnostic(plain, map.path);
        if (!d.elements.empty()) {
            out << " (";
            for (std::size_t i = 0; i < d.elements.size(); ++i)
                out << (i ? ", " : "") << element_with_name(map.graph, d.elements[i]);
            out << ')';
        }
        out << '\n';
    }
    const auto summary = validation::summarise(diagnostics);
    out << map.path << ": " << summary.errors << (summary.errors == 1 ? " error, " : " errors, ") << summary.warnings
        << (summary.warnings == 1 ? " warning, " : " warnings, ") << summary.infos
        << (summary.infos == 1 ? " info" : " infos") << '\n';
    return out.str();
}

const Registrar registrar{
    "validate", "check a map: references, hierarchy, overlaps, passages, levels, connectivity (exact geometry)", 30,
    [](CLI::App& app) -> std::function<int()> {
        auto options = std::make_shared<ValidateOptions>();
        add_map_options(app, options->map);
        add_output_options(app, options->output);
        auto* json = app.add_flag("--json", options->json, "machine-readable report (docs/schemas/validate.schema.json)");
        app.add_flag("--geojson", options->geojson, "GeoJSON error layer in WGS84 (for JOSM, QGIS)")->excludes(json);
        app.add_flag("--strict", options->strict, "exit 1 on warnings as well as errors");
        app.add_option("--checks", options->checks,
                       "checks to run, e.g. 'hierarchy.*,-graph.*' (docs/diagnostics.md lists the codes)");
        app.add_option("--outside-tolerance", options->outside_tolerance_m,
                       "metres a child may stick out of its parent before it is an error (default 0.01)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--boundary-tolerance", options->boundary_tolerance_m,
                       "metres a passage node may be off its area's boundary before it is an error (default 0.01)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--overlap-tolerance", options->overlap_tolerance_m2,
                       "m² of overlap below which an overlap is reported one severity lower (default 0.01)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--duplicate-tolerance", options->duplicate_tolerance_m,
                       "metres below which distinct nodes of neighbouring areas should be one node (default 0.01; 0: off)")
            ->check(CLI::NonNegativeNumber);
        app.add_flag("--no-areas", options->no_areas, "do not measure overlap/outside areas (faster)");
        return [options]() {
            validation::ValidationOptions validation_options;
            validation_options.checks = validation::split_patterns(options->checks);
            validation_options.outside_tolerance_m = options->outside_tolerance_m;
            validation_options.boundary_tolerance_m = options->boundary_tolerance_m;
            validation_options.overlap_tolerance_m2 = options->overlap_tolerance_m2;
            validation_options.duplicate_tolerance_m = options->duplicate_tolerance_m;
            validation_options.measure_areas = !options->no_areas;
            const auto map = load_map(options->map);
            const auto diagnostics = validation::validate(map->graph, map->diagnostics, validation_options);
            std::string content;
            if (options->json) {
                content = validation::to_json(diagnostics);
            } else if (options->geojson) {
                content = validation::to_geojson(diagnostics, map->graph.frame());
            } else {
                content = format_text(*map, diagnostics);
            }
            write_output(options->output, content);
            if (diagnostics.has_errors()) return int(exit_data_problem);
            if (options->strict && diagnostics.count(Severity::warning) > 0) return int(exit_data_problem);
            return int(exit_ok);
        };
    }};

}  // namespace
}  // namespace osmag::cli
