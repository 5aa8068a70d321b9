// Queries on one const Planner from several threads at once (no lock on the query path):
// every result equals the single-threaded one, field for field.
#include <catch2/catch.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "building_map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "planning_support.hpp"
#include "support/support.hpp"

using namespace osmag;
using planning::PlacePoint;
using planning::PlanResult;
using planning::SearchMode;

namespace {

constexpr std::size_t thread_count = 6;

struct Query {
    PlacePoint start, goal;
    SearchMode mode = SearchMode::hierarchical;
};

/// `count` point pairs inside leaves of `planner`'s map (a vertex of a random leaf pulled
/// 30% towards another of its vertices), alternately hierarchical and flat.
std::vector<Query> random_queries(const planning::Planner& planner, std::size_t count, unsigned seed) {
    const auto& graph = planner.graph();
    std::mt19937 random(seed);
    std::vector<PlacePoint> places;
    while (places.size() < 2 * count) {
        const auto& area = graph.area(graph.leaves()[random() % graph.leaves().size()]);
        if (area.polygon.size() < 3 || area.levels.empty()) continue;
        const auto u = area.polygon[random() % area.polygon.size()];
        const auto v = area.polygon[random() % area.polygon.size()];
        const PlacePoint p{u.x + 0.3 * (v.x - u.x), u.y + 0.3 * (v.y - u.y), area.levels.lowest()};
        if (planner.locate(p).found) places.push_back(p);
    }
    std::vector<Query> queries;
    for (std::size_t k = 0; k < count; ++k)
        queries.push_back({places[2 * k], places[2 * k + 1], k % 2 ? SearchMode::flat : SearchMode::hierarchical});
    return queries;
}

/// Everything a caller reads of a result, written out exactly (hexadecimal doubles), so
/// that two results are the same route exactly when their texts are equal.
std::string fingerprint(const PlanResult& r) {
    std::ostringstream s;
    s << std::hexfloat << r.found << ' ' << r.reason << ' ' << r.message << ' ' << r.cost << ' ' << r.length_m << ' '
      << r.unrefined_length_m << ' ' << r.time_s << ' ' << r.climbed_m << ' ' << r.expanded << ' ' << r.hierarchical
      << ' ' << static_cast<int>(r.refinement) << ' ' << r.start.area << ' ' << r.goal.area << " areas";
    for (auto a : r.areas) s << ' ' << a;
    s << " passages";
    for (auto p : r.passages) s << ' ' << p;
    s << " path";
    for (const auto& p : r.path) s << ' ' << p.x << ',' << p.y << ',' << p.z << ',' << p.level;
    s << " legs " << r.legs.size();
    for (const auto& leg : r.legs) s << ' ' << leg.area << ':' << leg.points.size();
    return s.str();
}

/// Runs every query on `thread_count` threads at once, each starting at a different query
/// (so that different queries overlap), and returns the fingerprints per thread and query.
std::vector<std::vector<std::string>> plan_in_parallel(const planning::Planner& planner,
                                                       const std::vector<Query>& queries) {
    std::vector<std::vector<std::string>> results(thread_count, std::vector<std::string>(queries.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < thread_count; ++t) {
        threads.emplace_back([&, t] {
            for (std::size_t n = 0; n < queries.size(); ++n) {
                const std::size_t k = (n + t * queries.size() / thread_count) % queries.size();
                results[t][k] = fingerprint(planner.plan(queries[k].start, queries[k].goal, queries[k].mode));
            }
        });
    }
    for (auto& thread : threads) thread.join();
    return results;
}

/// The number of (thread, query) results that differ from the single-threaded ones.
std::size_t mismatches(const std::vector<std::vector<std::string>>& results, const std::vector<std::string>& want) {
    std::size_t differ = 0;
    for (const auto& per_thread : results)
        for (std::size_t k = 0; k < want.size(); ++k) differ += per_thread[k] != want[k];
    return differ;
}

std::vector<std::string> plan_serially(const planning::Planner& planner, const std::vector<Query>& queries) {
    std::vector<std::string> want;
    for (const auto& q : queries) want.push_back(fingerprint(planner.plan(q.start, q.goal, q.mode)));
    return want;
}

}  // namespace

TEST_CASE("concurrency: point queries on the real map from several threads", "[planning][real][concurrency]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("pedestrian")));
    const auto queries = random_queries(planner, 300, 23);
    const auto want = plan_serially(planner, queries);
    std::size_t found = 0;
    for (const auto& q : queries) found += planner.plan(q.start, q.goal, q.mode).found;
    CHECK(found > 100);  // most pairs lie in one component; the rest end at the component test
    CHECK(mismatches(plan_in_parallel(planner, queries), want) == 0);
}

TEST_CASE("concurrency: passage to passage and locate on the real map from several threads",
          "[planning][real][concurrency]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const planning::Planner planner(map->graph, planning::make_cost_model(*planning::builtin_profile("wheeled")));
    const std::size_t n = map->graph.passages().size();
    std::vector<std::pair<model::PassageIndex, model::PassageIndex>> pairs;
    for (model::PassageIndex a = 0; a < n; a += 7)
        for (model::PassageIndex b = 0; b < n; b += 3) pairs.push_back({a, b});
    const auto queries = random_queries(planner, 200, 29);
    const auto cost_text = [&](std::size_t k, SearchMode mode) {
        const auto cost = planner.passage_to_passage(pairs[k].first, pairs[k].second, mode);
        std::ostringstream s;
        s << std::hexfloat << (cost ? *cost : -1.0);
        return s.str();
    };
    const auto locate_text = [&](const PlacePoint& p) {
        const auto where = planner.locate(p);
        std::ostringstream s;
        s << std::hexfloat << where.found << ' ' << where.area << ' ' << where.point.x << ' ' << where.point.y;
        return s.str();
    };
    std::vector<std::string> want;
    for (std::size_t k = 0; k < pairs.size(); ++k)
        want.push_back(cost_text(k, k % 2 ? SearchMode::flat : SearchMode::hierarchical));
    for (const auto& q : queries) want.push_back(locate_text(q.start));
    std::ostringstream unreachable;
    unreachable << std::hexfloat << -1.0;
    std::size_t reachable = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) reachable += want[k] != unreachable.str();
    CHECK(reachable > 1000);
    std::vector<std::vector<std::string>> results(thread_count, std::vector<std::string>(want.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < thread_count; ++t) {
        threads.emplace_back([&, t] {
            for (std::size_t n = 0; n < want.size(); ++n) {
                const std::size_t k = (n + t * want.size() / thread_count) % want.size();
                results[t][k] = k < pairs.size() ? cost_text(k, k % 2 ? SearchMode::flat : SearchMode::hierarchical)
                                                 : locate_text(queries[k - pairs.size()].start);
            }
        });
    }
    for (auto& thread : threads) thread.join();
    CHECK(mismatches(results, want) == 0);
}

TEST_CASE("concurrency: the bundled campus with closures, and a second planner on the same threads",
          "[planning][concurrency]") {
    const auto campus = test::load_map_file(test::data_file("campus.osm"));
    const auto building = test::load_map_string(test::building_map().xml);
    const auto model = planning::make_cost_model(*planning::builtin_profile("pedestrian"));
    planning::Planner planner(campus->graph, model);
    // A smaller map and other options: the per-thread search states serve both planners.
    planning::PlannerOptions plain;
    plain.landmarks = 0;
    plain.hierarchy = false;
    const planning::Planner other(building->graph, model, plain);
    const auto queries = random_queries(planner, 300, 31);
    const auto other_queries = random_queries(other, 300, 37);
    // A closed passage bypasses the hierarchy tables around it: close every 9th.
    std::size_t blocked = 0;
    for (model::PassageIndex p = 0; p < campus->graph.passages().size(); p += 9, ++blocked) planner.block_passage(p);
    REQUIRE(blocked > 5);
    const auto want = plan_serially(planner, queries);
    const auto want_other = plan_serially(other, other_queries);
    std::size_t found = 0, found_other = 0;
    for (const auto& q : queries) found += planner.plan(q.start, q.goal, q.mode).found;
    for (const auto& q : other_queries) found_other += other.plan(q.start, q.goal, q.mode).found;
    CHECK(found > 100);
    CHECK(found_other > 100);
    std::vector<std::vector<std::string>> results(thread_count), results_other(thread_count);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < thread_count; ++t) {
        threads.emplace_back([&, t] {
            results[t].resize(queries.size());
            results_other[t].resize(other_queries.size());
            for (std::size_t n = 0; n < queries.size(); ++n) {
                const std::size_t k = (n + t * queries.size() / thread_count) % queries.size();
                results[t][k] = fingerprint(planner.plan(queries[k].start, queries[k].goal, queries[k].mode));
                const auto& q = other_queries[k];
                results_other[t][k] = fingerprint(other.plan(q.start, q.goal, q.mode));
            }
        });
    }
    for (auto& thread : threads) thread.join();
    CHECK(mismatches(results, want) == 0);
    CHECK(mismatches(results_other, want_other) == 0);
}

namespace {

/// A pedestrian whose every segment cost at query time first plans a route on another
/// planner (a query inside a query, on one thread) and counts the answers that differ
/// from the one expected.
class PlanningPedestrian : public planning::ProfileCostModel {
public:
    PlanningPedestrian() : ProfileCostModel(*planning::builtin_profile("pedestrian")) {}
    std::optional<double> segment_cost(const model::AreaGraph& graph, model::AreaIndex area,
                                       const planning::TravelSegment& segment) const override {
        if (inner) {
            ++calls;
            differ += fingerprint(inner->plan(query.start, query.goal, query.mode)) != want;
        }
        return ProfileCostModel::segment_cost(graph, area, segment);
    }
    const planning::Planner* inner = nullptr;
    Query query;
    std::string want;
    mutable std::size_t calls = 0, differ = 0;
};

}  // namespace

TEST_CASE("concurrency: a query inside a query on one thread (a cost model that plans)", "[planning][concurrency]") {
    const auto campus = test::load_map_file(test::data_file("campus.osm"));
    const auto building = test::load_map_string(test::building_map().xml);
    const auto pedestrian = planning::make_cost_model(*planning::builtin_profile("pedestrian"));
    const planning::Planner inner(campus->graph, pedestrian);
    const auto model = std::make_shared<PlanningPedestrian>();
    const planning::Planner outer(building->graph, model);
    const planning::Planner reference(building->graph, pedestrian);
    const auto inner_queries = random_queries(inner, 10, 41);
    const auto queries = random_queries(reference, 40, 43);
    std::size_t found = 0;
    for (std::size_t k = 0; k < queries.size(); ++k) {
        const auto& q = queries[k];
        const auto want = fingerprint(reference.plan(q.start, q.goal, q.mode));
        model->inner = &inner;
        model->query = inner_queries[k % inner_queries.size()];
        model->want = fingerprint(inner.plan(model->query.start, model->query.goal, model->query.mode));
        const auto got = outer.plan(q.start, q.goal, q.mode);
        model->inner = nullptr;
        found += got.found;
        CHECK(fingerprint(got) == want);
    }
    CHECK(found > 20);
    CHECK(model->calls > 100);
    CHECK(model->differ == 0);
}

TEST_CASE("concurrency: a planner built on two threads answers as one built on one", "[planning][real][concurrency]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = test::load_map_file(path);
    const auto model = planning::make_cost_model(*planning::builtin_profile("pedestrian"));
    planning::PlannerOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const planning::Planner serial(map->graph, model, one), parallel(map->graph, model, two);
    CHECK(serial.stats().cell_areas == parallel.stats().cell_areas);
    CHECK(serial.stats().edges == parallel.stats().edges);
    const auto queries = random_queries(serial, 300, 29);
    CHECK(plan_serially(parallel, queries) == plan_serially(serial, queries));
}
