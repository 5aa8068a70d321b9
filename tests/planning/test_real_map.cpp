// The planner on the real map ShanghaiTech_merge_2.osm and its 22 reference queries.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "planning_support.hpp"
#include "support/support.hpp"

using namespace osmag;
using planning::PlacePoint;

namespace {

struct Query {
    int id = 0;
    PlacePoint start, goal;
    std::string start_passage, goal_passage;
    bool original_found = false;
    double fixed_length = 0.0;
};

std::vector<Query> read_queries(const std::string& path, const model::AreaGraph& graph) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<Query> queries;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream s(line);
        std::string item;
        while (std::getline(s, item, ',')) f.push_back(item);
        Query q;
        q.id = std::stoi(f[0]);
        const auto a = graph.frame().to_local(std::stod(f[1]), std::stod(f[2]));
        const auto b = graph.frame().to_local(std::stod(f[4]), std::stod(f[5]));
        q.start = {a.x, a.y, std::stod(f[3])};
        q.goal = {b.x, b.y, std::stod(f[6])};
        q.start_passage = f[7];
        q.goal_passage = f[8];
        q.original_found = f[9] == "1";
        q.fixed_length = f[11].empty() ? 0.0 : std::stod(f[11]);
        queries.push_back(q);
    }
    return queries;
}

std::string queries_path(const std::string& map_path) {
    return map_path.substr(0, map_path.size() - 4) + ".queries.csv";
}

}  // namespace

TEST_CASE("real map: the 22 reference queries", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const auto queries = read_queries(queries_path(path), graph);
    REQUIRE(queries.size() == 22);
    planning::Planner planner(graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    std::size_t answered = 0;
    for (const auto& q : queries) {
        INFO("query " << q.id);
        const auto r = planner.plan(q.start, q.goal);
        const auto flat = planner.plan(q.start, q.goal, planning::SearchMode::flat);
        REQUIRE(r.start.found);
        REQUIRE(r.goal.found);
        CHECK(r.found == q.original_found);
        CHECK(flat.found == r.found);
        if (!r.found) {
            CHECK(r.reason == planning::reason::no_route);
            CHECK(r.message.find("different components") != std::string::npos);
            continue;
        }
        ++answered;
        INFO("length " << r.length_m << " unrefined " << r.unrefined_length_m << " original fixed "
                       << q.fixed_length << " climbed " << r.climbed_m);
        CHECK(r.length_m <= q.fixed_length + r.climbed_m + 1e-9);
        CHECK(r.length_m <= r.unrefined_length_m + 1e-9);
        CHECK(flat.cost == Approx(r.cost).epsilon(1e-12));
        const auto problems = test::path_problems(graph, r, q.start, q.goal);
        INFO((problems.empty() ? std::string() : problems.front()));
        CHECK(problems.empty());
    }
    CHECK(answered == 20);
    // The 56 passages naming `out` / `out1`, 2 leading into non-leaf areas, 4 whose
    // crossing point is off their area (costs.passage_outside_area): skipped, not fatal.
    CHECK(planner.diagnostics().count("plan.passage_dead_end") == 56);
    CHECK(planner.diagnostics().count("plan.passage_to_non_leaf") == 2);
    CHECK(planner.diagnostics().count("plan.passage_unusable") == 4);
}

TEST_CASE("real map: queries 19 and 20 fall in different components", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const auto queries = read_queries(queries_path(path), graph);
    planning::Planner planner(graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    // 19: F2-44 sits in the isolated part of building F's level 2 (query 18's component);
    // 20: E1c-F1-01 is cut off from E1d's level 1.
    const auto r19 = planner.plan(queries[18].start, queries[18].goal);
    const auto r20 = planner.plan(queries[19].start, queries[19].goal);
    CHECK(r19.reason == planning::reason::no_route);
    CHECK(r20.reason == planning::reason::no_route);
    WARN("query 19: " << r19.message);
    WARN("query 20: " << r20.message);
    const auto r18 = planner.plan(queries[17].start, queries[17].goal);
    REQUIRE(r18.found);
    CHECK(r18.areas.size() == 2);
}

TEST_CASE("real map: hierarchical equals flat for all passage pairs and every profile", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const std::size_t n = graph.passages().size();
    for (const auto& name : planning::builtin_profile_names()) {
        INFO(name);
        planning::Planner planner(graph, planning::make_cost_model(*planning::builtin_profile(name)));
        std::size_t found = 0, mismatches = 0;
        // Every pair for the pedestrian; every 5th source for the others (the real map has
        // no tags that separate them, only speeds), to keep the test within seconds.
        const model::PassageIndex stride = name == "pedestrian" ? 1 : 5;
        for (model::PassageIndex a = 0; a < n; a += stride) {
            for (model::PassageIndex b = 0; b < n; ++b) {
                const auto flat = planner.passage_to_passage(a, b, planning::SearchMode::flat);
                const auto fast = planner.passage_to_passage(a, b, planning::SearchMode::hierarchical);
                if (flat.has_value() != fast.has_value() ||
                    (flat && std::abs(*flat - *fast) > 1e-9 * std::max(1.0, *flat)))
                    ++mismatches;
                found += flat.has_value();
            }
        }
        CHECK(mismatches == 0);
        // The biggest component (193 leaves) alone joins far more than 10,000 ordered pairs.
        CHECK(found > 10000 / stride);
    }
}

TEST_CASE("real map: random point queries, hierarchical equals flat, paths in free space", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    planning::Planner planner(graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    // Random points: a random vertex of a random leaf pulled 30% towards another vertex,
    // kept when the planner locates it.
    std::mt19937 random(7);
    std::vector<PlacePoint> points;
    while (points.size() < 40) {
        const auto& area = graph.area(graph.leaves()[random() % graph.leaves().size()]);
        if (area.polygon.size() < 3 || area.levels.empty()) continue;
        const auto a = area.polygon[random() % area.polygon.size()];
        const auto b = area.polygon[random() % area.polygon.size()];
        const PlacePoint p{a.x + 0.3 * (b.x - a.x), a.y + 0.3 * (b.y - a.y), area.levels.lowest()};
        if (planner.locate(p).found) points.push_back(p);
    }
    std::size_t found = 0;
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
        for (std::size_t j = 1; j < points.size(); j += 2) {
            const auto flat = planner.plan(points[i], points[j], planning::SearchMode::flat);
            const auto fast = planner.plan(points[i], points[j]);
            REQUIRE(flat.found == fast.found);
            if (!fast.found) continue;
            ++found;
            REQUIRE(fast.cost == Approx(flat.cost).epsilon(1e-12));
            REQUIRE(fast.length_m <= fast.unrefined_length_m + 1e-9);
            const auto problems = test::path_problems(graph, fast, points[i], points[j]);
            INFO((problems.empty() ? std::string() : problems.front()));
            REQUIRE(problems.empty());
        }
    }
    CHECK(found > 100);
}

TEST_CASE("real map: an elevator door out of service, then the other elevator", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const auto queries = read_queries(queries_path(path), graph);
    planning::Planner planner(graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto& q = queries[0];
    const auto area_names = [&](const planning::PlanResult& r) {
        std::vector<std::string> names;
        for (auto a : r.areas) names.push_back(graph.area(a).name);
        return names;
    };
    const auto before = planner.plan(q.start, q.goal);
    REQUIRE(before.found);
    CHECK(area_names(before)[6] == "E2-P4");
    REQUIRE(planner.block("way/-179125"));
    const auto detour = planner.plan(q.start, q.goal);
    REQUIRE(detour.found);
    CHECK(area_names(detour)[6] == "E2-P3");
    CHECK(detour.cost >= before.cost);
    REQUIRE(planner.block("E2-P3"));
    const auto none = planner.plan(q.start, q.goal);
    CHECK_FALSE(none.found);
    CHECK(none.reason == planning::reason::no_route);
    planner.unblock_all();
    CHECK(planner.plan(q.start, q.goal).cost == Approx(before.cost).epsilon(1e-12));
}

TEST_CASE("real map: landmarks and skipped dead-end doors change no cost, only the work", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const auto model = planning::make_cost_model(*planning::builtin_profile("wheeled"));
    planning::PlannerOptions plain;
    plain.landmarks = 0;
    plain.hierarchy = false;
    plain.skip_dead_ends = false;
    const planning::Planner reference(graph, model, plain);  // Euclidean bound only, flat, every door
    const planning::Planner planner(graph, model);            // 8 landmarks, hierarchy, dead ends skipped
    const std::size_t n = graph.passages().size();
    std::size_t mismatches = 0, found = 0;
    for (model::PassageIndex a = 0; a < n; a += 3) {
        for (model::PassageIndex b = 0; b < n; ++b) {
            const auto want = reference.passage_to_passage(a, b, planning::SearchMode::flat);
            for (const auto mode : {planning::SearchMode::flat, planning::SearchMode::hierarchical}) {
                const auto got = planner.passage_to_passage(a, b, mode);
                mismatches += want.has_value() != got.has_value() ||
                              (want && std::abs(*want - *got) > 1e-9 * std::max(1.0, *want));
            }
            found += want.has_value();
        }
    }
    CHECK(mismatches == 0);
    CHECK(found > 3000);
    // Point queries: the same cost, and fewer nodes settled over all of them.
    std::mt19937 random(5);
    std::size_t expanded_plain = 0, expanded_alt = 0, routes = 0;
    for (int q = 0; q < 200; ++q) {
        const auto s = test::random_place(graph, reference, random);
        const auto g = test::random_place(graph, reference, random);
        const auto want = reference.plan(s, g, planning::SearchMode::flat);
        const auto got = planner.plan(s, g, planning::SearchMode::flat);
        REQUIRE(want.found == got.found);
        if (!want.found) continue;
        ++routes;
        REQUIRE(got.cost == Approx(want.cost).epsilon(1e-12));
        expanded_plain += want.expanded;
        expanded_alt += got.expanded;
    }
    CHECK(routes > 50);
    CHECK(expanded_alt < expanded_plain);
}

TEST_CASE("real map: lazy joins and the funnel agree with measured joins and the descent", "[planning][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto& graph = map->graph;
    const auto model = planning::make_cost_model(*planning::builtin_profile("pedestrian"));
    planning::PlannerOptions reference_options;
    reference_options.lazy_joins = false;
    reference_options.funnel = false;
    const planning::Planner reference(graph, model, reference_options);
    const planning::Planner planner(graph, model);
    std::mt19937 random(17);
    std::size_t routes = 0, shorter = 0, by_funnel = 0, refined = 0;
    for (int q = 0; q < 400; ++q) {
        const auto s = test::random_place(graph, planner, random);
        const auto g = test::random_place(graph, planner, random);
        const auto want = reference.plan(s, g);
        const auto got = planner.plan(s, g);
        REQUIRE(want.found == got.found);
        REQUIRE(want.reason == got.reason);
        if (!want.found) continue;
        ++routes;
        // The same search costs with joins measured lazily or all at once.
        REQUIRE(got.cost == Approx(want.cost).epsilon(1e-9));
        // The funnel's path is the exact shortest through the corridor: never longer than
        // the descent's.
        REQUIRE(got.length_m <= want.length_m + 1e-6);
        shorter += got.length_m < want.length_m - 1e-6;
        if (got.legs.size() > 1) {
            ++refined;
            by_funnel += got.refinement == planning::Refinement::funnel;
        }
        const auto problems = test::path_problems(graph, got, s, g);
        INFO((problems.empty() ? std::string() : problems.front()));
        REQUIRE(problems.empty());
    }
    CHECK(routes > 150);
    CHECK(refined > 100);
    CHECK(by_funnel == refined);  // no corridor of the real map needs the fallback
    WARN("funnel shorter than the descent on " << shorter << " of " << routes << " routes");
}
