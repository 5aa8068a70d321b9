// The prepared planner file (osmag prepare): a loaded planner answers every query exactly
// as the planner that was saved, on the real map and on generated campuses; saving the
// loaded planner again gives the same bytes; stale, foreign, truncated and corrupt files
// are refused with their kind; flipped bytes behind the checksum never crash the reader.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "generator/map_generator.hpp"
#include "osmag/io/writer.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/prepared.hpp"
#include "osmag/planning/profile.hpp"
#include "planning_support.hpp"
#include "support/support.hpp"

using namespace osmag;
using planning::PlacePoint;
using planning::PreparedError;

namespace {

std::shared_ptr<const planning::CostModel> model_of(const char* profile) {
    return planning::make_cost_model(*planning::builtin_profile(profile));
}

std::string generated_map(const mapgen::Layout& layout, const std::string& name) {
    const std::string path = test::temp_dir() + "/" + name;
    io::write_file(mapgen::generate_map(layout).document, path);
    return path;
}

std::vector<PlacePoint> places(const planning::Planner& planner, std::size_t count, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<PlacePoint> points;
    for (std::size_t k = 0; k < count; ++k) points.push_back(test::random_place(planner.graph(), planner, random));
    return points;
}

// Every field a caller sees, compared exactly (the loaded planner is the same bits).
void check_same_result(const planning::PlanResult& a, const planning::PlanResult& b) {
    REQUIRE(a.found == b.found);
    CHECK(a.reason == b.reason);
    CHECK(a.message == b.message);
    CHECK(a.cost == b.cost);
    CHECK(a.length_m == b.length_m);
    CHECK(a.unrefined_length_m == b.unrefined_length_m);
    CHECK(a.time_s == b.time_s);
    CHECK(a.areas == b.areas);
    CHECK(a.passages == b.passages);
    CHECK(a.expanded == b.expanded);
    CHECK(a.refinement == b.refinement);
    REQUIRE(a.path.size() == b.path.size());
    for (std::size_t k = 0; k < a.path.size(); ++k) {
        CHECK(a.path[k].x == b.path[k].x);
        CHECK(a.path[k].y == b.path[k].y);
        CHECK(a.path[k].z == b.path[k].z);
    }
}

void check_same_planner(const planning::Planner& built, const planning::Planner& loaded, std::size_t queries) {
    CHECK(loaded.stats().leaf_areas == built.stats().leaf_areas);
    CHECK(loaded.stats().edges == built.stats().edges);
    CHECK(loaded.stats().boundary_pairs == built.stats().boundary_pairs);
    CHECK(loaded.stats().cell_areas == built.stats().cell_areas);
    CHECK(loaded.diagnostics().size() == built.diagnostics().size());
    CHECK(loaded.costs().stats().pairs == built.costs().stats().pairs);
    const auto points = places(built, 2 * queries, 7);
    for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
        INFO("query " << k / 2);
        for (const auto mode : {planning::SearchMode::hierarchical, planning::SearchMode::flat})
            check_same_result(built.plan(points[k], points[k + 1], mode), loaded.plan(points[k], points[k + 1], mode));
    }
    const std::vector<PlacePoint> some(points.begin(), points.begin() + 12);
    const auto a = built.table(some, some), b = loaded.table(some, some);
    REQUIRE(a.cells.size() == b.cells.size());
    for (std::size_t k = 0; k < a.cells.size(); ++k) CHECK(a.cells[k].cost == b.cells[k].cost);
    const auto ga = built.route_graph(), gb = loaded.route_graph();
    CHECK(ga.nodes.size() == gb.nodes.size());
    CHECK(ga.edges.size() == gb.edges.size());
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

PreparedError::Kind refusal(const std::string& path, const planning::LoadPreparedOptions& options = {}) {
    try {
        planning::Planner::load_prepared(path, options);
    } catch (const PreparedError& e) {
        INFO(e.what());
        return e.kind();
    }
    FAIL("loaded " << path);
    return PreparedError::Kind::unreadable;
}

/// What loading `path` throws (fails when it loads).
std::string refusal_message(const std::string& path, const planning::LoadPreparedOptions& options = {}) {
    try {
        planning::Planner::load_prepared(path, options);
    } catch (const PreparedError& e) {
        return e.what();
    }
    FAIL("loaded " << path);
    return {};
}

/// Whether `address` lies in a mapping of the file at `path` (/proc/self/maps).
bool in_mapping_of(const void* address, const std::string& path) {
    std::ifstream maps("/proc/self/maps");
    const auto at = reinterpret_cast<std::uintptr_t>(address);
    const std::string name = std::filesystem::canonical(path).string();
    for (std::string line; std::getline(maps, line);) {
        std::uintptr_t begin = 0, end = 0;
        char dash = 0;
        std::istringstream range(line);
        if (!(range >> std::hex >> begin >> dash >> end) || dash != '-') continue;
        if (begin <= at && at < end && line.size() >= name.size() &&
            line.compare(line.size() - name.size(), name.size(), name) == 0)
            return true;
    }
    return false;
}

/// A prepared file of the 2 × 2 × 3 generated grid (pedestrian), with its source map.
struct SmallPrepared {
    std::string map_path = generated_map({2, 2, 3}, "small.osm");
    std::string path = test::temp_dir() + "/small.osmagp";
    SmallPrepared() {
        const auto map = model::Map::load(map_path);
        planning::Planner(map->graph, model_of("pedestrian")).save_prepared(path, map_path, {});
    }
};

}  // namespace

TEST_CASE("prepared planner: the real map loads back query for query", "[planning][prepared][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    const planning::Planner built(map->graph, model_of("pedestrian"));
    const std::string file = test::temp_dir() + "/real.osmagp";
    built.save_prepared(file, path, {});
    planning::LoadPreparedOptions options;
    options.source_map = path;
    const auto loaded = planning::Planner::load_prepared(file, options);
    CHECK(loaded.info.profile.name == "pedestrian");
    CHECK(loaded.map->graph.areas().size() == map->graph.areas().size());
    CHECK(loaded.map->graph.passages().size() == map->graph.passages().size());
    CHECK(loaded.map->document.nodes.empty());
    CHECK(loaded.map->document.ways.size() == map->document.ways.size());
    // The real map's dead ends, as when built from the XML (test_real_map.cpp).
    CHECK(loaded.planner->diagnostics().count("plan.passage_dead_end") == 56);
    CHECK(loaded.planner->diagnostics().count("plan.passage_unusable") == 4);
    check_same_planner(built, *loaded.planner, 150);
    // Loaded into huge pages (LoadPreparedOptions::huge_pages), or in place, the same planner.
    options.huge_pages = true;
    check_same_planner(built, *planning::Planner::load_prepared(file, options).planner, 150);
    options.huge_pages = false;
    options.in_place = true;
    check_same_planner(built, *planning::Planner::load_prepared(file, options).planner, 150);
    // Every area's free-space outline (the ring the cells are cut from) comes back.
    std::size_t outlines = 0;
    for (const auto& c : built.costs().areas()) {
        const auto a = built.costs().free_space_outline(c.area);
        const auto b = loaded.planner->costs().free_space_outline(c.area);
        REQUIRE(a.has_value() == b.has_value());
        if (!a) continue;
        ++outlines;
        CHECK(*a->ring == *b->ring);
        CHECK(a->simple == b->simple);
    }
    CHECK(outlines == built.costs().areas().size());
    // Names and references resolve as on the XML's graph; blocking works on the loaded one.
    const auto& first = map->graph.passages().front();
    CHECK(loaded.map->graph.resolve_element(first.ref().str()).passages == std::vector<model::PassageIndex>{0});
    CHECK(loaded.map->graph.node_point(first.node_ids.front()) == map->graph.node_point(first.node_ids.front()));
    // Saving the loaded planner gives the same file, byte for byte.
    const std::string again = test::temp_dir() + "/real-again.osmagp";
    loaded.planner->save_prepared(again, path, {});
    CHECK(file_bytes(again) == file_bytes(file));
}

TEST_CASE("prepared planner: generated campus, every profile, update after load", "[planning][prepared]") {
    const std::string path = generated_map({3, 3, 4}, "campus.osm");
    const auto map = model::Map::load(path);
    for (const char* profile : {"pedestrian", "wheeled", "legged"}) {
        INFO(profile);
        const planning::Planner built(map->graph, model_of(profile));
        const std::string file = test::temp_dir() + "/campus-" + profile + ".osmagp";
        built.save_prepared(file, path, {});
        planning::LoadPreparedOptions options;
        options.profile = planning::builtin_profile(profile);
        options.in_place = std::string(profile) == "wheeled";  // the update below on views too
        auto loaded = planning::Planner::load_prepared(file, options);
        check_same_planner(built, *loaded.planner, 60);
        // The costs' cache is keyed again: an update to the same map recomputes nothing.
        const auto same = model::Map::load(path);
        CHECK(loaded.planner->update(same->graph) == 0);
        // The reused tables no longer need the graph they were loaded for (a loaded table
        // borrows its area's polygon until an update keys it).
        loaded.map.reset();
        check_same_planner(built, *loaded.planner, 10);
        // And a planner saved after an update loads back the same (its tables now index
        // the new graph).
        const std::string updated = test::temp_dir() + "/updated.osmagp";
        loaded.planner->save_prepared(updated, path, {});
        check_same_planner(built, *planning::Planner::load_prepared(updated).planner, 10);
    }
}

TEST_CASE("prepared planner: a map of ten thousand areas loads back query for query", "[planning][prepared]") {
    // From 10,000 areas the loader builds the point index on its second thread, beside the
    // search tables (prepared_load.cpp); smaller maps build it after the join.
    const mapgen::Layout layout{4, 5, 240};
    const std::string path = generated_map(layout, "ten-thousand.osm");
    const auto map = model::Map::load(path);
    REQUIRE(map->graph.areas().size() >= 10000);
    const planning::Planner built(map->graph, model_of("pedestrian"));
    const std::string file = test::temp_dir() + "/ten-thousand.osmagp";
    built.save_prepared(file, path, {});
    const auto loaded = planning::Planner::load_prepared(file);
    CHECK(loaded.map->graph.areas().size() == map->graph.areas().size());
    check_same_planner(built, *loaded.planner, 40);
    planning::LoadPreparedOptions in_place;
    in_place.in_place = true;
    check_same_planner(built, *planning::Planner::load_prepared(file, in_place).planner, 40);
    // Every leaf's centre is located in the same area by both.
    std::size_t located = 0;
    for (const auto leaf : map->graph.leaves()) {
        const auto& polygon = map->graph.area(leaf).polygon;
        if (polygon.size() < 3 || map->graph.area(leaf).levels.empty()) continue;
        double x = 0, y = 0;
        for (const auto& p : polygon) x += p.x, y += p.y;
        const PlacePoint centre{x / static_cast<double>(polygon.size()), y / static_cast<double>(polygon.size()),
                                map->graph.area(leaf).levels.lowest()};
        const auto a = built.locate(centre), b = loaded.planner->locate(centre);
        REQUIRE(a.found == b.found);
        CHECK(a.area == b.area);
        located += a.found ? 1 : 0;
    }
    CHECK(located > 9000);
    // Its passage section (GPAS) is large enough to be read on the second thread, whose
    // failure is reported as the checksum's when the checksum is checked.
    const std::string bytes = file_bytes(file);
    // Its cost tables are in chunks of 2,048, which both of the loader's threads read.
    std::size_t chunks = 0;
    for (std::size_t k = bytes.find("CTAB"); k != std::string::npos; k = bytes.find("CTAB", k + 4)) ++chunks;
    CHECK(chunks == (built.costs().areas().size() + 2047) / 2048);
    CHECK(chunks >= 4);
    const std::size_t gpas = bytes.find("GPAS");
    REQUIRE(gpas != std::string::npos);
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + gpas + 4, sizeof length);
    REQUIRE(length >= (std::uint64_t{1} << 20));  // prepared_load.cpp: passages_beside_bytes
    std::string absurd = bytes;
    for (std::size_t k = 16; k < 20; ++k) absurd[gpas + k] = '\xff';
    const std::string damaged = test::temp_dir() + "/ten-thousand-damaged.osmagp";
    write_bytes(damaged, absurd);
    CHECK_THAT(refusal_message(damaged), Catch::Contains("checksum mismatch"));
    planning::LoadPreparedOptions unchecked;
    unchecked.verify_checksum = false;
    CHECK_THAT(refusal_message(damaged, unchecked), Catch::Contains("section GPAS: truncated"));
    // The checks' order does not depend on which thread takes them: the payload's checksum,
    // then the source map's, then what the damage made a section's reader refuse.
    planning::LoadPreparedOptions changed_source;
    changed_source.source_map = damaged;  // not the map it was prepared from
    for (int round = 0; round < 5; ++round) {
        CHECK_THAT(refusal_message(damaged, changed_source), Catch::Contains("checksum mismatch"));
        changed_source.verify_checksum = false;
        CHECK(refusal(damaged, changed_source) == PreparedError::Kind::stale);
        changed_source.verify_checksum = true;
    }
}

TEST_CASE("prepared planner: preparing a map twice gives the same file", "[planning][prepared]") {
    const std::string path = generated_map({2, 3, 3}, "twice.osm");
    const auto map = model::Map::load(path);
    const std::string first = test::temp_dir() + "/twice-1.osmagp", second = test::temp_dir() + "/twice-2.osmagp";
    const planning::Planner built(map->graph, model_of("pedestrian"));
    REQUIRE(built.stats().costs_ms > 0.0);
    built.save_prepared(first, path, {});
    planning::Planner(model::Map::load(path)->graph, model_of("pedestrian")).save_prepared(second, path, {});
    const std::string bytes = file_bytes(first);
    CHECK(bytes.size() > 1000);
    CHECK(file_bytes(second) == bytes);
    // A loaded planner computed nothing: its build times are 0, its counts the built one's.
    const auto loaded = planning::Planner::load_prepared(first);
    CHECK(loaded.planner->stats().costs_ms == 0.0);
    CHECK(loaded.planner->stats().cells_ms == 0.0);
    CHECK(loaded.planner->stats().edges == built.stats().edges);
    CHECK(loaded.planner->stats().cell_areas == built.stats().cell_areas);
}

TEST_CASE("prepared planner: refusals name their kind", "[planning][prepared]") {
    const SmallPrepared small;
    const std::string bytes = file_bytes(small.path);
    const std::string dir = test::temp_dir();
    SECTION("not a prepared file") { CHECK(refusal(small.map_path) == PreparedError::Kind::not_prepared); }
    SECTION("missing") { CHECK(refusal(dir + "/absent.osmagp") == PreparedError::Kind::unreadable); }
    SECTION("truncated") {
        write_bytes(dir + "/cut.osmagp", bytes.substr(0, bytes.size() / 2));
        CHECK(refusal(dir + "/cut.osmagp") == PreparedError::Kind::truncated);
        write_bytes(dir + "/cut.osmagp", bytes.substr(0, 20));
        CHECK(refusal(dir + "/cut.osmagp") == PreparedError::Kind::truncated);
    }
    SECTION("a byte changed") {
        std::string changed = bytes;
        changed[changed.size() / 2] = static_cast<char>(changed[changed.size() / 2] ^ 0x10);
        write_bytes(dir + "/changed.osmagp", changed);
        CHECK(refusal(dir + "/changed.osmagp") == PreparedError::Kind::corrupt);
        write_bytes(dir + "/longer.osmagp", bytes + "x");
        CHECK(refusal(dir + "/longer.osmagp") == PreparedError::Kind::corrupt);
    }
    SECTION("the passage tables changed") {
        // GPAS, read on the loader's second thread: its area count (the first u32 after
        // the tag and the u64 length) no longer the graph's, or its passage count absurd.
        const std::size_t gpas = bytes.find("GPAS");
        REQUIRE(gpas != std::string::npos);
        planning::LoadPreparedOptions unchecked;
        unchecked.verify_checksum = false;
        std::string other_graph = bytes;
        ++other_graph[gpas + 12];
        write_bytes(dir + "/gpas.osmagp", other_graph);
        CHECK_THAT(refusal_message(dir + "/gpas.osmagp"), Catch::Contains("checksum mismatch"));
        CHECK_THAT(refusal_message(dir + "/gpas.osmagp", unchecked),
                   Catch::Contains("the passage tables were saved with another graph"));
        std::string absurd = bytes;
        for (std::size_t k = 16; k < 20; ++k) absurd[gpas + k] = '\xff';
        write_bytes(dir + "/gpas.osmagp", absurd);
        // The checksum is reported in preference to what the damage caused.
        CHECK_THAT(refusal_message(dir + "/gpas.osmagp"), Catch::Contains("checksum mismatch"));
        CHECK_THAT(refusal_message(dir + "/gpas.osmagp", unchecked), Catch::Contains("section GPAS: truncated"));
    }
    SECTION("another format version") {
        std::string other = bytes;
        other[8] = static_cast<char>(planning::prepared_format_version + 1);
        write_bytes(dir + "/next.osmagp", other);
        CHECK(refusal(dir + "/next.osmagp") == PreparedError::Kind::version);
    }
    SECTION("the map changed since") {
        planning::LoadPreparedOptions options;
        options.source_map = dir + "/edited.osm";
        std::string xml = file_bytes(small.map_path);
        xml.insert(xml.find("<way"), "<!-- edited -->\n");
        write_bytes(options.source_map, xml);
        CHECK(refusal(small.path, options) == PreparedError::Kind::stale);
        options.source_map = small.map_path;
        CHECK(planning::Planner::load_prepared(small.path, options).source_checked);
        // The recorded source (the map it was prepared from) is found and checked.
        planning::LoadPreparedOptions recorded;
        recorded.check_recorded_source = true;
        CHECK(planning::Planner::load_prepared(small.path, recorded).source_checked);
        CHECK_FALSE(planning::Planner::load_prepared(small.path).source_checked);
        write_bytes(small.map_path, xml);
        CHECK(refusal(small.path, recorded) == PreparedError::Kind::stale);
    }
    SECTION("another profile or other options") {
        planning::LoadPreparedOptions options;
        options.profile = planning::builtin_profile("wheeled");
        CHECK(refusal(small.path, options) == PreparedError::Kind::mismatch);
        options.profile.reset();
        options.expect_options = planning::PlannerOptions{};
        options.expect_options->landmarks = 4;
        CHECK(refusal(small.path, options) == PreparedError::Kind::mismatch);
        options.expect_options->landmarks = 8;
        options.expect_options->refine = false;  // a query option: not compared
        CHECK(planning::Planner::load_prepared(small.path, options).planner != nullptr);
        options.query_options = planning::PlannerOptions{};
        options.query_options->refine = false;
        const auto unrefined = planning::Planner::load_prepared(small.path, options);
        const auto points = places(*unrefined.planner, 2, 3);
        const auto r = unrefined.planner->plan(points[0], points[1]);
        CHECK(r.refinement == planning::Refinement::none);
        CHECK(r.length_m == r.unrefined_length_m);
    }
    SECTION("the header alone") {
        const auto info = planning::read_prepared_info(small.path);
        CHECK(info.format_version == planning::prepared_format_version);
        CHECK(info.profile.name == "pedestrian");
        CHECK(info.source_checksum != 0);
        CHECK(planning::is_prepared_file(small.path));
        CHECK_FALSE(planning::is_prepared_file(small.map_path));
    }
}

TEST_CASE("prepared planner: a robot with a radius loads back query for query", "[planning][prepared][real]") {
    REAL_MAP_OR_SKIP(path, "ShanghaiTech_merge_2.osm");
    const auto map = model::Map::load(path);
    auto profile = *planning::builtin_profile("wheeled");
    profile.name = "wheeled-0.5";
    profile.radius_m = 0.5;
    const planning::Planner built(map->graph, planning::make_cost_model(profile));
    // The real map with this radius: areas split into free-space components, passages
    // closed for the robot (the figures of test_costs_real.cpp's radius run).
    std::size_t components = 0, blocked = 0;
    for (const auto& c : built.costs().areas())
        for (const auto& status : c.passage_status)
            blocked += status == costs::reason::passage_blocked || status == costs::reason::passage_too_narrow;
    // Split: no single free space, yet passages in use (in two or more components).
    for (const auto& c : built.costs().areas())
        components += built.costs().free_space(c.area) == nullptr &&
                      std::count(c.passage_status.begin(), c.passage_status.end(), "") > 0;
    CHECK(blocked == 138);
    CHECK(components == 3);
    const std::string file = test::temp_dir() + "/radius.osmagp";
    built.save_prepared(file, path, {});
    planning::LoadPreparedOptions options;
    options.profile = profile;
    const auto loaded = planning::Planner::load_prepared(file, options);
    CHECK(loaded.info.profile.radius_m == 0.5);
    check_same_planner(built, *loaded.planner, 100);
    // Paths from a point inside an area (attachment) use the rebuilt free space.
    for (const auto& c : built.costs().areas()) {
        CHECK((built.costs().free_space(c.area) == nullptr) == (loaded.planner->costs().free_space(c.area) == nullptr));
        const auto a = built.costs().free_space_outline(c.area), b = loaded.planner->costs().free_space_outline(c.area);
        REQUIRE(a.has_value() == b.has_value());
        if (a) CHECK(*a->ring == *b->ring);
        if (a) CHECK(a->simple == b->simple);
    }
    // From a point in a split area, the paths go through the component that holds it.
    std::size_t from_split = 0;
    for (const auto& c : built.costs().areas()) {
        if (built.costs().free_space(c.area) != nullptr) continue;
        for (std::size_t i = 0; i < c.size(); ++i) {
            if (!c.passage_status[i].empty()) continue;
            const auto a = built.costs().from_point(c.area, c.crossing_points[i]);
            const auto b = loaded.planner->costs().from_point(c.area, c.crossing_points[i]);
            REQUIRE(a.size() == b.size());
            for (std::size_t j = 0; j < a.size(); ++j) {
                REQUIRE(a[j].has_value() == b[j].has_value());
                if (a[j]) CHECK(a[j]->points == b[j]->points);
                from_split += a[j].has_value();
            }
        }
    }
    CHECK(from_split == 269);
    // The point robot's file is another: its profile is refused for this one.
    options.profile = *planning::builtin_profile("wheeled");
    CHECK(refusal(file, options) == PreparedError::Kind::mismatch);
    // Saving the loaded planner gives the same bytes; an update recomputes nothing.
    const std::string again = test::temp_dir() + "/radius-again.osmagp";
    loaded.planner->save_prepared(again, path, {});
    CHECK(file_bytes(again) == file_bytes(file));
    const auto same = model::Map::load(path);
    CHECK(loaded.planner->update(same->graph) == 0);
    check_same_planner(built, *loaded.planner, 10);
}

namespace {

// A cost model of the caller's own: not a profile, so there is nothing to record it by.
class FlatCost : public planning::CostModel {
public:
    bool area_allowed(const model::AreaGraph&, planning::AreaIndex) const override { return true; }
    std::optional<double> passage_cost(const model::AreaGraph&, planning::PassageIndex) const override { return 0.0; }
    std::optional<double> segment_cost(const model::AreaGraph&, planning::AreaIndex,
                                       const planning::TravelSegment& s) const override {
        return s.horizontal_m;
    }
};

}  // namespace

TEST_CASE("prepared planner: a cost model of one's own is not prepared", "[planning][prepared]") {
    const std::string path = generated_map({1, 1, 2}, "tiny.osm");
    const auto map = model::Map::load(path);
    const planning::Planner planner(map->graph, std::make_shared<FlatCost>());
    const std::string dir = test::temp_dir();
    try {
        planner.save_prepared(dir + "/own.osmagp", path, {});
        FAIL("saved a planner on its own cost model");
    } catch (const PreparedError& e) {
        CHECK(e.kind() == PreparedError::Kind::unsupported);
        CHECK(std::string(e.what()) == "only a planner on a profile's cost model can be prepared");
    }
    CHECK(test::entries(dir).empty());  // nothing written
}

TEST_CASE("prepared planner: changed bytes behind the checksum are refused, never a crash", "[planning][prepared]") {
    const SmallPrepared small;
    const std::string bytes = file_bytes(small.path);
    const std::string path = test::temp_dir() + "/mutated.osmagp";
    planning::LoadPreparedOptions options;
    options.verify_checksum = false;
    std::mt19937 random(11);
    std::size_t refused = 0, loaded = 0;
    for (int round = 0; round < 300; ++round) {
        std::string mutated = bytes;
        for (int k = 0; k < 1 + round % 4; ++k) {
            const std::size_t at = 32 + random() % (mutated.size() - 32);
            mutated[at] = static_cast<char>(random() % 256);
        }
        write_bytes(path, mutated);
        try {
            const auto p = planning::Planner::load_prepared(path, options);
            ++loaded;
        } catch (const PreparedError& e) {
            ++refused;
        }
    }
    CHECK(refused + loaded == 300);
    CHECK(refused > 0);
}

TEST_CASE("prepared planner: in place, the largest tables stay in the file, and outlive the planner",
          "[planning][prepared]") {
    const SmallPrepared small;
    const auto map = model::Map::load(small.map_path);
    const planning::Planner built(map->graph, model_of("pedestrian"));
    planning::LoadPreparedOptions in_place;
    in_place.in_place = true;
    auto loaded = planning::Planner::load_prepared(small.path, in_place);
    // In place, the cost tables view the file's mapping; by default, or from bytes in
    // memory (which need not outlive the call), they are copies. All answer as built.
    const auto& tables = loaded.planner->costs().areas();
    REQUIRE(tables.size() == built.costs().areas().size());
    REQUIRE(tables.size() > 20);
    const auto in_file = [&](const costs::AreaCosts& c) {
        return in_mapping_of(c.matrix.data(), small.path) && in_mapping_of(c.crossing_sites.data(), small.path);
    };
    CHECK(std::all_of(tables.begin(), tables.end(), in_file));
    // So do the ways' tag blocks.
    const auto& ways = loaded.map->document.ways;
    REQUIRE(ways.size() > 20);
    const auto tags_in_file = [&](const io::Way& w) {
        return w.tags.is_view() && in_mapping_of(w.tags.packed().data(), small.path);
    };
    CHECK(std::all_of(ways.begin(), ways.end(), [&](const io::Way& w) { return w.tags.empty() || tags_in_file(w); }));
    const auto copied = planning::Planner::load_prepared(small.path);
    const auto& copies = copied.planner->costs().areas();
    CHECK(std::none_of(copies.begin(), copies.end(), in_file));
    const auto& copied_ways = copied.map->document.ways;
    CHECK(std::none_of(copied_ways.begin(), copied_ways.end(), tags_in_file));
    CHECK(copied_ways[0].tags == ways[0].tags);
    check_same_planner(built, *copied.planner, 20);
    const auto from_bytes = planning::Planner::load_prepared_bytes(file_bytes(small.path), small.path, {});
    const auto& from_memory = from_bytes.planner->costs().areas();
    CHECK(std::none_of(from_memory.begin(), from_memory.end(), in_file));
    check_same_planner(built, *from_bytes.planner, 20);
    // Preparing again at the path (a new file renamed over it) leaves the loaded planner's
    // mapping as it was.
    const planning::Planner legged(map->graph, model_of("legged"));
    legged.save_prepared(small.path, small.map_path, {}, true);
    CHECK(planning::Planner::load_prepared(small.path).info.profile.name == "legged");
    check_same_planner(built, *loaded.planner, 20);
    // A table copied out keeps the mapping after the planner and its map are gone.
    const auto widest = std::max_element(tables.begin(), tables.end(),
                                         [](const auto& a, const auto& b) { return a.size() < b.size(); });
    REQUIRE(widest->size() >= 3);
    const costs::AreaCosts copy = *widest;
    const costs::AreaCosts& original = built.costs().of(copy.area);
    loaded.planner.reset();
    loaded.map.reset();
    CHECK(copy.matrix == original.matrix);
    CHECK(copy.crossing_points == original.crossing_points);
    CHECK(copy.reasons == original.reasons);
}

TEST_CASE("prepared planner: the hierarchy holds a summary per area with children, each checked",
          "[planning][prepared]") {
    const SmallPrepared small;
    const auto map = model::Map::load(small.map_path);
    std::size_t non_leaves = 0;
    for (const auto& a : map->graph.areas()) non_leaves += !a.is_leaf();
    REQUIRE(non_leaves > 0);
    REQUIRE(non_leaves < map->graph.areas().size() / 4);
    const std::string bytes = file_bytes(small.path);
    // HIER: its tag and length, the graph's area count, the summaries' count, then each
    // summary after its area's index.
    const std::size_t hier = bytes.find("HIER");
    REQUIRE(hier != std::string::npos);
    const auto u32_at = [&](std::size_t at) {
        std::uint32_t value = 0;
        std::memcpy(&value, bytes.data() + at, sizeof value);
        return value;
    };
    const std::size_t areas_at = hier + 12, count_at = hier + 16, first_area_at = hier + 20;
    CHECK(u32_at(areas_at) == map->graph.areas().size());
    CHECK(u32_at(count_at) == non_leaves);
    const model::AreaIndex first = u32_at(first_area_at);
    REQUIRE(first < map->graph.areas().size());
    CHECK_FALSE(map->graph.area(first).is_leaf());
    planning::LoadPreparedOptions unchecked;
    unchecked.verify_checksum = false;
    const std::string damaged = test::temp_dir() + "/small-hierarchy.osmagp";
    const auto refused_with = [&](std::size_t at, std::uint32_t value) {
        std::string changed = bytes;
        std::memcpy(&changed[at], &value, sizeof value);
        write_bytes(damaged, changed);
        return refusal_message(damaged, unchecked);
    };
    CHECK_THAT(refused_with(areas_at, u32_at(areas_at) + 1), Catch::Contains("hierarchy: wrong number of areas"));
    CHECK_THAT(refused_with(count_at, u32_at(count_at) - 1),
               Catch::Contains("not one summary per area with children"));
    CHECK_THAT(refused_with(first_area_at, map->graph.leaves().front()), Catch::Contains("a summary of a leaf"));
    // Routes through it are those of the planner it was saved from.
    const auto loaded = planning::Planner::load_prepared(small.path);
    const planning::Planner built(map->graph, model_of("pedestrian"));
    check_same_planner(built, *loaded.planner, 20);
}
