// The Nav2 route graph: read back as Nav2's loader reads it (ids unique across nodes and
// edges, every edge's ends are nodes), a Dijkstra over its edges — written here, apart from
// the planner — gives the planner's passage-to-passage cost for every pair, on the campus
// and on the real map; --level keeps one floor; blocked passages are left out.
#include <catch2/catch.hpp>

#include <limits>
#include <map>
#include <queue>
#include <set>

#include "generator/map_generator.hpp"
#include "osmag/interop/nav2_route_graph.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/profile.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

struct Loaded {
    std::map<std::uint64_t, std::string> node_passage;  // id → metadata.passage
    std::map<std::uint64_t, std::vector<std::pair<std::uint64_t, double>>> out;  // startid → (endid, cost)
    std::size_t edges = 0;
};

// As nav2_route's GeoJSON loader: Points are nodes, LineStrings edges; ids unique; an
// edge's start and end must be nodes.
Loaded load(const nlohmann::json& collection) {
    Loaded g;
    std::set<std::uint64_t> ids;
    for (const auto& f : collection.at("features")) {
        const auto& p = f.at("properties");
        const auto id = p.at("id").get<std::uint64_t>();
        REQUIRE(ids.insert(id).second);
        if (f.at("geometry").at("type") == "Point") {
            CHECK(p.at("frame") == "map");
            g.node_passage[id] = p.at("metadata").at("passage");
        }
    }
    for (const auto& f : collection.at("features")) {
        if (f.at("geometry").at("type") != "LineString") continue;
        const auto& p = f.at("properties");
        const auto start = p.at("startid").get<std::uint64_t>(), end = p.at("endid").get<std::uint64_t>();
        REQUIRE(g.node_passage.count(start));
        REQUIRE(g.node_passage.count(end));
        REQUIRE(f.at("geometry").at("coordinates").size() >= 2);
        g.out[start].push_back({end, p.at("cost").get<double>()});
        ++g.edges;
    }
    return g;
}

std::map<std::uint64_t, double> dijkstra(const Loaded& g, std::uint64_t source) {
    std::map<std::uint64_t, double> best{{source, 0.0}};
    using Item = std::pair<double, std::uint64_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    queue.push({0.0, source});
    while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d > best[u]) continue;
        const auto edges = g.out.find(u);
        if (edges == g.out.end()) continue;
        for (const auto& [v, c] : edges->second)
            if (!best.count(v) || d + c < best[v]) best[v] = d + c, queue.push({d + c, v});
    }
    return best;
}

// Every pair from up to `sources` nodes against Planner::passage_to_passage; returns the
// number of reachable pairs compared.
std::size_t compare(const planning::Planner& planner, const Loaded& g, std::size_t sources) {
    const auto& graph = planner.graph();
    std::map<std::string, model::PassageIndex> index;
    for (const auto& p : graph.passages()) index[p.ref().str()] = p.index;
    std::size_t pairs = 0, k = 0;
    for (const auto& [a, ref_a] : g.node_passage) {
        if (k++ == sources) break;
        const auto best = dijkstra(g, a);
        for (const auto& [b, ref_b] : g.node_passage) {
            if (a == b) continue;
            const auto cost = planner.passage_to_passage(index.at(ref_a), index.at(ref_b), planning::SearchMode::flat);
            INFO(ref_a << " → " << ref_b);
            REQUIRE(cost.has_value() == (best.count(b) > 0));
            if (!cost) continue;
            CHECK(best.at(b) == Approx(*cost).epsilon(1e-12).margin(1e-9));
            ++pairs;
        }
    }
    return pairs;
}

}  // namespace

TEST_CASE("nav2 route graph: the campus's passage costs, pair by pair", "[interop][nav2]") {
    const auto map = model::Map::from_string(io::write_string(mapgen::generate_map({}).document), "campus.osm");
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto exported = interop::nav2_route_graph(planner);
    CHECK(exported.nodes == 46);
    CHECK(exported.edges == 418);
    const auto g = load(exported.collection);
    CHECK(g.edges == exported.edges);
    CHECK(compare(planner, g, 1000) == 46 * 45);  // the campus is connected
    // One floor: its passages only, every edge inside it.
    interop::Nav2Options one_floor;
    one_floor.level = 2.0;
    const auto floor = interop::nav2_route_graph(planner, one_floor);
    CHECK(floor.nodes < exported.nodes);
    for (const auto& f : floor.collection["features"])
        if (f["geometry"]["type"] == "Point") CHECK(f["properties"]["metadata"]["level"] == 2.0);
    load(floor.collection);
}

TEST_CASE("nav2 route graph: blocked passages are left out", "[interop][nav2]") {
    const auto map = model::Map::from_string(io::write_string(mapgen::generate_map({}).document), "campus.osm");
    planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto all = interop::nav2_route_graph(planner);
    REQUIRE(planner.block("way/-6"));
    const auto blocked = interop::nav2_route_graph(planner);
    CHECK(blocked.nodes == all.nodes - 1);
    for (const auto& f : blocked.collection["features"])
        if (f["geometry"]["type"] == "Point") CHECK(f["properties"]["metadata"]["passage"] != "way/-6");
}

TEST_CASE("nav2 route graph: the real map's passage costs", "[interop][nav2][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto exported = interop::nav2_route_graph(planner);
    CHECK(exported.nodes == 278);
    CHECK(exported.edges == 3510);
    const auto g = load(exported.collection);
    CHECK(compare(planner, g, 40) == 9600);  // of 40 × 277 pairs: the real map has several components
}
