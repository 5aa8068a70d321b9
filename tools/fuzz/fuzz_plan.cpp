// libFuzzer harness: planning on a fuzzed map between fuzzed query points. Input is
// "<map XML>" or "<map XML>\0<query bytes>" (fuzz_support.hpp); the query bytes pick the
// profile, blocked elements and the points: raw doubles (NaN, inf, 1e308 …), vertices of
// leaves, points between two vertices, or passage points. Without query bytes the points
// are the first vertices of the first and last leaves.
// With OSMAG_FUZZ_INVARIANTS=1 it also checks hierarchical = flat and, for each found
// path, length ≥ the straight-line distance between its ends.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "osmag/io/reader.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace {

using osmag::planning::PlacePoint;

/// Reads bytes from the query part; zeros once it is used up.
class QueryBytes {
public:
    QueryBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return size_ == 0; }
    std::uint8_t byte() {
        if (at_ >= size_) return 0;
        return data_[at_++];
    }
    std::uint32_t u32() {
        std::uint32_t value = 0;
        for (int i = 0; i < 4; ++i) value = (value << 8) | byte();
        return value;
    }
    double raw_double() {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
        double value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    double unit() { return u32() / 4294967295.0; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

double level_of(const osmag::model::Area& area) { return area.levels.empty() ? 0.0 : area.levels.lowest(); }

PlacePoint query_point(const osmag::model::AreaGraph& graph, QueryBytes& bytes) {
    const auto& leaves = graph.leaves();
    const std::uint8_t mode = bytes.byte() % 5;
    if (mode == 0 || leaves.empty()) return {bytes.raw_double(), bytes.raw_double(), bytes.raw_double()};
    const auto& area = graph.area(leaves[bytes.u32() % leaves.size()]);
    if (area.polygon.empty()) return {0.0, 0.0, level_of(area)};
    const auto& a = area.polygon[bytes.u32() % area.polygon.size()];
    const auto& b = area.polygon[bytes.u32() % area.polygon.size()];
    switch (mode) {
    case 1:  // a vertex
        return {a.x, a.y, level_of(area)};
    case 2: {  // between two vertices (inside a convex part, on an edge, or outside)
        const double t = bytes.unit();
        return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), level_of(area)};
    }
    case 3: {  // a tiny step off a vertex
        const int steps = static_cast<int>(bytes.byte() % 5) - 2, other = static_cast<int>(bytes.byte() % 5) - 2;
        double x = a.x, y = a.y;
        for (int i = 0; i < std::abs(steps); ++i) x = std::nextafter(x, steps > 0 ? INFINITY : -INFINITY);
        for (int i = 0; i < std::abs(other); ++i) y = std::nextafter(y, other > 0 ? INFINITY : -INFINITY);
        return {x, y, level_of(area)};
    }
    default: {  // a passage point
        if (graph.passages().empty()) return {a.x, a.y, level_of(area)};
        const auto& passage = graph.passage(bytes.u32() % graph.passages().size());
        if (passage.points.empty()) return {a.x, a.y, level_of(area)};
        const auto& p = passage.points[bytes.u32() % passage.points.size()];
        return {p.x, p.y, passage.levels.empty() ? 0.0 : passage.levels.lowest()};
    }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto input = osmag::fuzz::split_input(data, size);
    const auto map = osmag::fuzz::load_map(input.xml);
    if (!map) return 0;
    const auto& graph = map->graph;
    // Precomputing costs and the hierarchy of a real map takes seconds under ASan: the
    // fuzzer learns more from many small maps (the real maps are planned in the tests).
    if (graph.areas().size() > 64 || graph.passages().size() > 128) return 0;
    for (const auto& area : graph.areas())
        if (area.polygon.size() > 256) return 0;

    QueryBytes bytes(input.query, input.query_size);
    const auto& names = osmag::planning::builtin_profile_names();
    const auto profile = osmag::planning::builtin_profile(names[bytes.byte() % names.size()]);
    OSMAG_FUZZ_CHECK(profile.has_value());
    osmag::planning::Planner planner(graph, osmag::planning::make_cost_model(*profile));
    const std::uint8_t blocks = bytes.byte() % 4;
    for (std::uint8_t i = 0; i < blocks; ++i) {
        const std::uint32_t which = bytes.u32();
        if ((which & 1) && !graph.passages().empty())
            planner.block_passage((which >> 1) % graph.passages().size());
        else if (!graph.areas().empty())
            planner.block_area((which >> 1) % graph.areas().size());
    }

    std::vector<std::pair<PlacePoint, PlacePoint>> queries;
    if (bytes.empty()) {
        const auto& leaves = graph.leaves();
        if (leaves.empty()) return 0;
        const auto& first = graph.area(leaves.front());
        const auto& last = graph.area(leaves.back());
        if (first.polygon.empty() || last.polygon.empty()) return 0;
        queries.push_back({{first.polygon[0].x, first.polygon[0].y, level_of(first)},
                           {last.polygon[0].x, last.polygon[0].y, level_of(last)}});
    } else {
        const int count = 1 + bytes.byte() % 3;
        for (int i = 0; i < count; ++i) {
            const PlacePoint start = query_point(graph, bytes);
            const PlacePoint goal = query_point(graph, bytes);
            queries.push_back({start, goal});
        }
    }
    for (const auto& [start, goal] : queries) {
        const auto fast = planner.plan(start, goal);
        const auto flat = planner.plan(start, goal, osmag::planning::SearchMode::flat);
        OSMAG_FUZZ_CHECK(!fast.reason.empty());
        if (!osmag::fuzz::check_invariants()) continue;
        OSMAG_FUZZ_CHECK(fast.found == flat.found);
        OSMAG_FUZZ_CHECK(fast.reason == flat.reason);
        if (!fast.found) continue;
        OSMAG_FUZZ_CHECK(std::isfinite(fast.length_m));
        OSMAG_FUZZ_CHECK(std::abs(fast.cost - flat.cost) <= 1e-9 * std::max(1.0, flat.cost));
        const double dx = fast.goal.point.x - fast.start.point.x, dy = fast.goal.point.y - fast.start.point.y;
        OSMAG_FUZZ_CHECK(fast.length_m >= std::hypot(dx, dy) * (1 - 1e-12));
    }
    return 0;
}
