// The command-line tool's plumbing (osmium-tool's conventions): one file per subcommand,
// each registering itself with a static Registrar; results on stdout, messages on stderr;
// exit 0 ok, 1 data problem, 2 usage or fatal error.
#pragma once

#include <CLI/CLI.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::cli {

enum ExitCode : int { exit_ok = 0, exit_data_problem = 1, exit_fatal = 2 };

/// Configures the subcommand's options on `app` and returns the function that runs it
/// after parsing (capture option storage in a shared_ptr).
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandInfo {
    std::string name;
    std::string description;
    int order;  ///< position in `osmag -h`
    CommandSetup setup;
};

std::vector<CommandInfo>& command_registry();

struct Registrar {
    Registrar(std::string name, std::string description, int order, CommandSetup setup);
};

/// Options every map-reading subcommand shares.
struct MapOptions {
    std::string path;
    std::string origin;  ///< "lat,lon" when the map has no root node
};

/// Adds the positional MAP argument and --origin to `app`; `prepared`: MAP may also be a
/// prepared planner file (osmag prepare).
void add_map_options(CLI::App& app, MapOptions& options, bool prepared = false);

/// Reads and builds. Throws io::ReadError (the caller reports it and exits 2) and
/// CLI::ValidationError for a malformed --origin.
std::unique_ptr<model::Map> load_map(const MapOptions& options);

/// Where results go: stdout, or a file written atomically (replaced only with overwrite).
struct OutputOptions {
    std::string path;  ///< empty or "-": stdout
    bool overwrite = false;
};
void add_output_options(CLI::App& app, OutputOptions& options);
/// Writes `content` to the chosen output. Throws io::WriteError.
void write_output(const OutputOptions& options, const std::string& content);

/// One number of a place (a coordinate or a level): the whole text is a finite number.
/// Throws std::invalid_argument "not a number: 'TEXT'" otherwise.
double parse_place_number(const std::string& text);
/// A place from its three numbers: x, y, level in the local frame (metres), or with
/// `latlon` lat, lon, level (WGS84) converted through the map's frame. Returns x, y, level.
/// Throws std::invalid_argument "latitude out of range: 91" (or longitude) otherwise.
std::array<double, 3> place_from_numbers(const std::array<double, 3>& values, const model::AreaGraph& graph,
                                         bool latlon);
/// A place given on the command line: "X,Y,LEVEL", or with `latlon` "LAT,LON,LEVEL";
/// the numbers as parse_place_number and place_from_numbers read them. Throws
/// CLI::ValidationError naming `option`.
std::array<double, 3> parse_place(const std::string& text, const std::string& option, const model::AreaGraph& graph,
                                  bool latlon);

/// The profile a --profile names (a built-in one or a JSON file), or nullopt after
/// "osmag COMMAND: what is wrong" on stderr (the caller exits 2).
std::optional<planning::Profile> profile_or_report(const std::string& name, const std::string& command);

/// "MAP:LINE: severity code: message (way/-1, node/-2)".
std::string format_diagnostic(const Diagnostic& diagnostic, const std::string& fallback_file);

}  // namespace osmag::cli
