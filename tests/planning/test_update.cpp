// Planner::update: after any sequence of random edits (a vertex moved, a door closed by
// its tags or removed, a room removed, an area retyped, a passage added), every query
// answers exactly as a planner built fresh on the edited map; unchanged areas keep their
// costs and cells; closures survive an update.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"
#include "planning_support.hpp"
#include "support/support.hpp"

using namespace osmag;

namespace {

/// A document and the graph built from it, kept together (the graph must outlive the
/// planner that uses it).
struct Version {
    io::Document document;
    Diagnostics diagnostics;
    std::unique_ptr<model::AreaGraph> graph;
    explicit Version(io::Document d) : document(std::move(d)) {
        document.reindex();
        graph = std::make_unique<model::AreaGraph>(model::AreaGraph::build(document, diagnostics));
    }
};

std::shared_ptr<const planning::CostModel> pedestrian() {
    return planning::make_cost_model(*planning::builtin_profile("pedestrian"));
}

io::Node& node_of(io::Document& d, io::ElementId id) {
    return *std::find_if(d.nodes.begin(), d.nodes.end(), [&](const io::Node& n) { return n.id == id; });
}

std::vector<std::size_t> ways_of(const io::Document& d, const char* type) {
    std::vector<std::size_t> out;
    for (std::size_t w = 0; w < d.ways.size(); ++w)
        if (const auto t = d.ways[w].tag("osmAG:type"); t && *t == type) out.push_back(w);
    return out;
}

// One random edit of the kinds a live map sees; returns what it did.
std::string edit(io::Document& d, std::mt19937& random) {
    const auto areas = ways_of(d, "area"), passages = ways_of(d, "passage");
    switch (random() % 6) {
    case 0: {  // a vertex of an area moved by up to 20 cm
        auto& way = d.ways[areas[random() % areas.size()]];
        auto& node = node_of(d, way.nodes[random() % way.nodes.size()]);
        node.lat += (double(random() % 2001) - 1000.0) * 1.8e-9;
        node.lon += (double(random() % 2001) - 1000.0) * 2.1e-9;
        return "moved node/" + std::to_string(node.id);
    }
    case 1: {  // a door closed by its tags
        auto& way = d.ways[passages[random() % passages.size()]];
        way.set_tag("access", "no");
        return "closed way/" + std::to_string(way.id);
    }
    case 2: {  // a passage removed
        const auto w = passages[random() % passages.size()];
        const auto id = d.ways[w].id;
        d.ways.erase(d.ways.begin() + static_cast<std::ptrdiff_t>(w));
        return "removed way/" + std::to_string(id);
    }
    case 3: {  // an area removed
        const auto w = areas[random() % areas.size()];
        const auto id = d.ways[w].id;
        d.ways.erase(d.ways.begin() + static_cast<std::ptrdiff_t>(w));
        return "removed area way/" + std::to_string(id);
    }
    case 4: {  // an area retyped
        auto& way = d.ways[areas[random() % areas.size()]];
        way.set_tag("osmAG:areaType", random() % 2 ? "stairs" : "corridor");
        return "retyped way/" + std::to_string(way.id);
    }
    default: {  // a passage added: a copy of one, under a new id
        io::Way copy = d.ways[passages[random() % passages.size()]];
        copy.id = d.fresh_id();
        d.add_way(copy);
        return "added way/" + std::to_string(copy.id);
    }
    }
}

void check_same(const planning::Planner& updated, const planning::Planner& fresh, const model::AreaGraph& graph,
                std::mt19937& random) {
    CHECK(updated.stats().edges == fresh.stats().edges);
    CHECK(updated.stats().usable_passages == fresh.stats().usable_passages);
    for (int q = 0; q < 25; ++q) {
        const auto a = test::random_place(graph, fresh, random), b = test::random_place(graph, fresh, random);
        const auto x = updated.plan(a, b), y = fresh.plan(a, b);
        REQUIRE(x.found == y.found);
        CHECK(x.reason == y.reason);
        CHECK(x.cost == y.cost);
        CHECK(x.length_m == y.length_m);
        CHECK(x.passages == y.passages);
    }
}

}  // namespace

TEST_CASE("update: random edits of the campus answer as a fresh planner", "[planning][update]") {
    auto version = std::make_unique<Version>(mapgen::generate_map({}).document);
    planning::Planner planner(*version->graph, pedestrian());
    std::mt19937 random(17);
    for (int step = 0; step < 30; ++step) {
        io::Document next = version->document;
        const std::string what = edit(next, random);
        INFO("step " << step << ": " << what);
        auto edited = std::make_unique<Version>(std::move(next));
        planner.update(*edited->graph);
        version = std::move(edited);  // the old graph goes only now
        const planning::Planner fresh(*version->graph, pedestrian());
        check_same(planner, fresh, *version->graph, random);
    }
}

TEST_CASE("update: one changed area is re-costed, the others reused, closures kept", "[planning][update]") {
    auto version = std::make_unique<Version>(mapgen::generate_map({}).document);
    planning::Planner planner(*version->graph, pedestrian());
    const std::size_t leaves = planner.stats().leaf_areas;
    REQUIRE(planner.block("way/-6"));  // a door of B1's first room
    io::Document next = version->document;
    auto& corridor = *std::find_if(next.ways.begin(), next.ways.end(), [](const io::Way& w) { return w.id == -4; });
    node_of(next, corridor.nodes[1]).lat += 1e-8;  // about a millimetre  // about a millimetre: B1's corridor changes, and its neighbours sharing the node
    auto edited = std::make_unique<Version>(std::move(next));
    const std::size_t recosted = planner.update(*edited->graph);
    // The node is a corner of B1's first room and an end of its door (way/-6) too: the
    // corridor and that room change, the other 43 leaves are reused.
    CHECK(recosted == 2);
    CHECK(leaves == 45);
    CHECK(planner.stats().updated_cell_areas == recosted);
    CHECK(leaves == planner.stats().leaf_areas);
    planning::Planner fresh(*edited->graph, pedestrian());
    REQUIRE(fresh.block("way/-6"));
    std::mt19937 random(5);
    check_same(planner, fresh, *edited->graph, random);
}
