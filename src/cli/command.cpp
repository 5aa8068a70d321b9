#include "command.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "osmag/io/writer.hpp"

namespace osmag::cli {

std::vector<CommandInfo>& command_registry() {
    static std::vector<CommandInfo> registry;
    return registry;
}

Registrar::Registrar(std::string name, std::string description, int order, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(description), order, std::move(setup)});
}

void add_map_options(CLI::App& app, MapOptions& options, bool prepared) {
    app.add_option("MAP", options.path, prepared ? "osmAG map (OSM XML), or a prepared planner (osmag prepare)"
                                                 : "osmAG map (OSM XML)")
        ->required();
    app.add_option("--origin", options.origin,
                   "LAT,LON origin of the local frame when the map has no root node");
}

static model::GeoPoint parse_origin(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) throw CLI::ValidationError("--origin", "expected LAT,LON, got '" + text + "'");
    try {
        std::size_t used_lat = 0, used_lon = 0;
        const std::string lat_text = text.substr(0, comma), lon_text = text.substr(comma + 1);
        const double lat = std::stod(lat_text, &used_lat), lon = std::stod(lon_text, &used_lon);
        if (used_lat != lat_text.size() || used_lon != lon_text.size() || !std::isfinite(lat) ||
            !std::isfinite(lon) || std::abs(lat) > 90 || std::abs(lon) > 180)
            throw std::invalid_argument("range");
        return {lat, lon};
    } catch (const std::exception&) {
        throw CLI::ValidationError("--origin", "expected LAT,LON in degrees, got '" + text + "'");
    }
}

std::unique_ptr<model::Map> load_map(const MapOptions& options) {
    model::BuildOptions build;
    if (!options.origin.empty()) build.origin = parse_origin(options.origin);
    return model::Map::load(options.path, build);
}

void add_output_options(CLI::App& app, OutputOptions& options) {
    app.add_option("-o,--output", options.path, "write the result to this file (default: stdout)");
    app.add_flag("-O,--overwrite", options.overwrite, "replace the output file if it exists");
}

void write_output(const OutputOptions& options, const std::string& content) {
    if (options.path.empty() || options.path == "-") {
        std::cout << content;
        std::cout.flush();
        return;
    }
    io::write_text_file_atomically(content, options.path, {options.overwrite});
}

std::optional<planning::Profile> profile_or_report(const std::string& name, const std::string& command) {
    try {
        return planning::resolve_profile(name);
    } catch (const planning::ProfileError& e) {
        std::cerr << "osmag " << command << ": " << e.what() << '\n';
        return std::nullopt;
    }
}

std::string format_diagnostic(const Diagnostic& d, const std::string& fallback_file) {
    std::ostringstream s;
    s << (d.file.empty() ? fallback_file : d.file);
    if (d.line > 0) s << ':' << d.line;
    s << ": " << to_string(d.severity) << ' ' << d.code << ": " << d.message;
    if (!d.elements.empty()) {
        s << " (";
        for (std::size_t i = 0; i < d.elements.size(); ++i) s << (i ? ", " : "") << d.elements[i];
        s << ')';
    }
    return s.str();
}

double parse_place_number(const std::string& text) {
    std::size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
        throw std::invalid_argument("not a number: '" + text + "'");
    return value;
}

std::array<double, 3> place_from_numbers(const std::array<double, 3>& values, const model::AreaGraph& graph,
                                         bool latlon) {
    if (!latlon) return values;
    const auto text = [](double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    };
    if (std::abs(values[0]) > 90) throw std::invalid_argument("latitude out of range: " + text(values[0]));
    if (std::abs(values[1]) > 180) throw std::invalid_argument("longitude out of range: " + text(values[1]));
    const auto p = graph.frame().to_local(values[0], values[1]);
    return {p.x, p.y, values[2]};
}

std::array<double, 3> parse_place(const std::string& text, const std::string& option, const model::AreaGraph& graph,
                                  bool latlon) {
    const char* expected = latlon ? "expected LAT,LON,LEVEL: " : "expected X,Y,LEVEL: ";
    std::array<double, 3> values{};
    std::stringstream in(text);
    std::string item;
    std::size_t k = 0;
    try {
        while (std::getline(in, item, ',')) {
            if (k == 3) throw CLI::ValidationError(option, expected + text);
            values[k++] = parse_place_number(item);
        }
        if (k != 3) throw CLI::ValidationError(option, expected + text);
        return place_from_numbers(values, graph, latlon);
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError(option, e.what());
    }
}

}  // namespace osmag::cli
