// osmag table: many-to-many costs, lengths and times between places (OSRM's table
// service for osmAG maps): one search per source over the passage graph.
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "planner_source.hpp"
#include "osmag/core/parallel.hpp"
#include "osmag/interop/places_csv.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::cli {
namespace {

struct TableOptions {
    MapOptions map;
    OutputOptions output;
    std::string points, sources, destinations;
    std::string profile;  ///< empty: pedestrian, or a prepared file's own
    bool csv = false;
    unsigned threads = 0;
};

// "0,2,5-9" → indices below `count`; empty text: all of them.
std::vector<std::size_t> parse_indices(const std::string& text, std::size_t count, const char* option) {
    std::vector<std::size_t> out;
    if (text.empty()) {
        for (std::size_t k = 0; k < count; ++k) out.push_back(k);
        return out;
    }
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, ',')) {
        const auto dash = item.find('-');
        std::size_t first = 0, last = 0, used = 0;
        try {
            first = std::stoul(item.substr(0, dash), &used);
            if (used != dash && !(dash == std::string::npos && used == item.size())) throw std::invalid_argument(item);
            last = dash == std::string::npos ? first : std::stoul(item.substr(dash + 1), &used);
            if (dash != std::string::npos && used != item.size() - dash - 1) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw CLI::ValidationError(option, "expected indices such as 0,2,5-9, not '" + item + "'");
        }
        if (last < first || last >= count)
            throw CLI::ValidationError(option, "'" + item + "': the points are numbered 0 to " + std::to_string(count - 1));
        for (std::size_t k = first; k <= last; ++k) out.push_back(k);
    }
    return out;
}

nlohmann::json number_or_null(const planning::TableCell& c, double value) {
    return c.found ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json end_json(const model::AreaGraph& graph, const interop::PlaceRow& row, std::size_t index,
                        const planning::LocatedPoint& located) {
    nlohmann::json j{{"index", index}, {"id", row.id}};
    j["area"] = located.found ? nlohmann::json(graph.area(located.area).ref().str()) : nlohmann::json(nullptr);
    return j;
}

std::string to_json(const model::AreaGraph& graph, const std::vector<interop::PlaceRow>& rows,
                    const std::vector<std::size_t>& from, const std::vector<std::size_t>& to,
                    const planning::CostTable& table) {
    nlohmann::json j;
    j["sources"] = nlohmann::json::array();
    j["destinations"] = nlohmann::json::array();
    for (std::size_t s = 0; s < from.size(); ++s) j["sources"].push_back(end_json(graph, rows[from[s]], from[s], table.sources[s]));
    for (std::size_t d = 0; d < to.size(); ++d)
        j["destinations"].push_back(end_json(graph, rows[to[d]], to[d], table.destinations[d]));
    for (const char* key : {"costs", "lengths_m", "times_s", "reasons"}) j[key] = nlohmann::json::array();
    for (std::size_t s = 0; s < from.size(); ++s) {
        nlohmann::json costs = nlohmann::json::array(), lengths = costs, times = costs, reasons = costs;
        for (std::size_t d = 0; d < to.size(); ++d) {
            const auto& c = table.at(s, d);
            costs.push_back(number_or_null(c, c.cost));
            lengths.push_back(number_or_null(c, c.length_m));
            times.push_back(number_or_null(c, c.time_s));
            reasons.push_back(c.found ? nlohmann::json(nullptr) : nlohmann::json(c.reason));
        }
        j["costs"].push_back(costs), j["lengths_m"].push_back(lengths), j["times_s"].push_back(times);
        j["reasons"].push_back(reasons);
    }
    return j.dump() + "\n";
}

std::string to_csv(const std::vector<interop::PlaceRow>& rows, const std::vector<std::size_t>& from,
                   const std::vector<std::size_t>& to, const planning::CostTable& table) {
    std::ostringstream out;
    out.precision(17);
    out << "source,destination,source_id,destination_id,found,cost,length_m,time_s,reason\n";
    const auto quoted = [](const std::string& text) {
        std::string q = "\"";
        for (const char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    };
    for (std::size_t s = 0; s < from.size(); ++s)
        for (std::size_t d = 0; d < to.size(); ++d) {
            const auto& c = table.at(s, d);
            out << from[s] << ',' << to[d] << ',' << quoted(rows[from[s]].id) << ',' << quoted(rows[to[d]].id) << ','
                << (c.found ? "true" : "false") << ',';
            if (c.found) out << c.cost << ',' << c.length_m << ',' << c.time_s << ",\n";
            else out << ",,," << c.reason << '\n';
        }
    return out.str();
}

int run(const TableOptions& o) {
    const auto source = load_planner(o.map, o.profile, {}, "table");
    if (!source) return exit_fatal;
    const auto& map = source->map;
    const planning::Planner& planner = *source->planner;
    std::vector<interop::PlaceRow> rows;
    try {
        rows = interop::read_places_csv(o.points, map->graph.frame(), {""});
    } catch (const interop::PlacesError& e) {
        std::cerr << "osmag table: " << e.what() << '\n';
        return exit_fatal;
    }
    if (rows.empty()) throw CLI::ValidationError("--points", o.points + " has no points");
    const auto from = parse_indices(o.sources, rows.size(), "--sources");
    const auto to = parse_indices(o.destinations, rows.size(), "--destinations");
    std::vector<planning::PlacePoint> sources, destinations;
    for (const auto k : from) sources.push_back(rows[k].places[0]);
    for (const auto k : to) destinations.push_back(rows[k].places[0]);
    const auto table = planner.table(sources, destinations, thread_count(o.threads));
    std::size_t found = 0;
    for (const auto& c : table.cells) found += c.found;
    write_output(o.output, o.csv ? to_csv(rows, from, to, table) : to_json(map->graph, rows, from, to, table));
    std::cerr << "osmag table: " << sources.size() << " × " << destinations.size() << " places, " << found << " of "
              << table.cells.size() << " pairs with a route\n";
    return exit_ok;
}

const Registrar registrar{
    "table", "costs, lengths and times between many places (one search per source)", 65, [](CLI::App& app) {
        auto o = std::make_shared<TableOptions>();
        add_map_options(app, o->map, true);
        app.add_option("--points", o->points, "CSV of places: x,y,level (local metres) or lat,lon,level, an id column")
            ->required();
        app.add_option("--sources", o->sources, "the points to start from, by index (0,2,5-9; default all)");
        app.add_option("--destinations", o->destinations, "the points to go to, by index (default all)");
        app.add_option("--profile", o->profile,
                       "built-in profile (pedestrian, wheeled, legged) or a profile JSON file (default: pedestrian; "
                       "a prepared file's own, which it must match)");
        app.add_option("--threads", o->threads, "threads to search on (default 0: all cores)");
        app.add_flag("--csv", o->csv, "one line per pair instead of JSON matrices");
        add_output_options(app, o->output);
        return [o] { return run(*o); };
    }};

}  // namespace
}  // namespace osmag::cli
