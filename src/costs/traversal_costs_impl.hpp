// What a TraversalCosts holds (internal): one shared result per area and the cache of
// results by content, for traversal_costs.cpp and its file form (traversal_costs_binary.cpp).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include "osmag/costs/traversal_costs.hpp"

namespace osmag::costs {

using geometry::PolygonShortestPaths;
using geometry::Site;

using Key = std::vector<std::uint64_t>;

inline std::uint64_t bits(double value) {
    if (value == 0.0) value = 0.0;  // -0 and +0 are the same geometry
    std::uint64_t result;
    std::memcpy(&result, &value, sizeof result);
    return result;
}

struct KeyHash {
    std::size_t operator()(const Key& key) const noexcept {
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        for (std::uint64_t v : key) {
            h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xbf58476d1ce4e5b9ull;
        }
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
};

/// One area's result, shared between successive compute/update calls.
struct AreaResult {
    /// Filled while the area is computed, then moved into its view (TraversalCosts::areas,
    /// the one copy): empty afterwards.
    AreaCosts costs;
    /// With a radius: the components of the area's free space. Without one the planner
    /// is the area's polygon, and once the pairs are solved it is dropped (the visibility
    /// graphs of every area are most of the costs' memory on a big map): `planner()`
    /// builds it again from `polygon`, once, when a query needs it.
    std::vector<PolygonShortestPaths> planners;
    std::vector<Site> sites;              // per passage
    std::vector<int> site_planner;        // per passage: index into planners, -1 unusable
    bool rebuild = false;
    std::vector<LocalPoint> polygon;      // rebuild: the area's polygon as given
    std::vector<LocalPoint> outline;      // rebuild: the planner's cleaned ring
    bool outline_simple = false;
    mutable std::once_flag rebuilt_once;
    mutable std::optional<PolygonShortestPaths> rebuilt;

    std::size_t planner_count() const noexcept { return rebuild ? 1 : planners.size(); }
    const PolygonShortestPaths& planner(std::size_t k) const {
        if (!rebuild) return planners[k];
        std::call_once(rebuilt_once, [this] { rebuilt.emplace(polygon); });
        return *rebuilt;
    }
    /// Keeps what the outline needs and drops the polygon's planner (radius 0 only).
    void drop_planner(const std::vector<LocalPoint>& area_polygon) {
        polygon = area_polygon;
        outline = planners.front().ring();
        outline_simple = planners.front().is_simple();
        planners.clear();
        rebuild = true;
    }
};

struct TraversalCosts::Impl {
    CostOptions options;
    std::vector<AreaCosts> areas;         // copies for the public view
    std::vector<std::shared_ptr<const AreaResult>> results;  // parallel to areas
    std::unordered_map<AreaIndex, std::size_t> by_area;
    std::unordered_map<Key, std::shared_ptr<const AreaResult>, KeyHash> cache;
    CostStats stats;
    /// The graph loaded results were computed on (TraversalCosts::load), whose keys the
    /// cache gets at the next update (key_loaded_results): a loaded planner that is never
    /// updated does not pay for them.
    const model::AreaGraph* unkeyed = nullptr;

    void key_loaded_results();
    static Key key_of(const model::AreaGraph& graph, const model::Area& area, const CostOptions& options);
    /// key_of and the options that change what is stored: the cache's key.
    static Key cache_key(const model::AreaGraph& graph, const model::Area& area, const CostOptions& options);
    static std::shared_ptr<AreaResult> compute_area(const model::AreaGraph& graph, const model::Area& area,
                                                          const CostOptions& options);
    void run(const model::AreaGraph& graph, const CostOptions& options, bool reuse);
    const AreaResult& result_of(AreaIndex area) const;
};

/// The passages of `area`, each once, in model order.
std::vector<PassageIndex> unique_passages(const model::Area& area);

}  // namespace osmag::costs
