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

/// One area's result, shared between successive compute/update calls; its costs are held
/// by its view (TraversalCosts::areas, the one copy).
struct AreaResult {
    /// The area's free space: its polygon, or with a radius the components of the area
    /// shrunk by it. The visibility graphs of every area are most of the costs' memory on
    /// a big map, so a point robot's planner is dropped once the pairs are solved, and a
    /// loaded result (TraversalCosts::load) never has them: `planner(k)` builds them
    /// again from its rings, once, when a query needs them.
    std::vector<PolygonShortestPaths> planners;
    /// What the planners are built from: the polygon as given, or the free space's
    /// components (with a radius, kept beside the planners for the prepared file).
    std::vector<std::vector<LocalPoint>> rings;
    /// Instead of `rings`, a loaded point robot's one ring: its area's polygon in the graph
    /// it was loaded for (TraversalCosts::load), not copied: every polygon again at load.
    /// The result copies it (own_rings) before the cache keeps it past that graph.
    const std::vector<LocalPoint>* borrowed_ring = nullptr;
    /// Per passage: the planner its crossing site (the view's `crossing_sites`) lies in,
    /// -1 when unusable.
    SharedArray<int> site_planner;  ///< a loaded planner's in place views the prepared file
    bool rebuild = false;                 // planners dropped: built from the rings on demand
    /// rebuild: the single planner's cleaned ring (free_space_outline), when it is valid;
    /// `outline` is empty when it is ring(0) (most are: the polygon is clean).
    bool has_outline = false;
    std::vector<LocalPoint> outline;
    bool outline_simple = false;
    mutable std::once_flag rebuilt_once;
    mutable std::vector<PolygonShortestPaths> rebuilt;

    std::size_t ring_count() const noexcept { return borrowed_ring ? 1 : rings.size(); }
    const std::vector<LocalPoint>& ring(std::size_t k) const { return borrowed_ring ? *borrowed_ring : rings[k]; }
    /// The borrowed ring copied into `rings`. Not while queries run (an update's).
    void own_rings() {
        if (!borrowed_ring) return;
        rings.assign(1, *borrowed_ring);
        borrowed_ring = nullptr;
    }
    std::size_t planner_count() const noexcept { return rebuild ? ring_count() : planners.size(); }
    const PolygonShortestPaths& planner(std::size_t k) const {
        if (!rebuild) return planners[k];
        std::call_once(rebuilt_once, [this] {
            std::vector<PolygonShortestPaths> built;  // assigned whole: a throw leaves none
            built.reserve(ring_count());
            for (std::size_t r = 0; r < ring_count(); ++r) built.emplace_back(ring(r));
            rebuilt = std::move(built);
        });
        return rebuilt[k];
    }
    /// The single planner's cleaned ring and whether it is simple (free_space_outline),
    /// or nullopt when there is not exactly one valid planner.
    std::optional<FreeSpaceOutline> outline_of_free_space() const {
        if (rebuild) {
            if (!has_outline) return std::nullopt;
            return FreeSpaceOutline{outline.empty() ? &ring(0) : &outline, outline_simple};
        }
        if (planners.size() != 1 || !planners.front().valid()) return std::nullopt;
        return FreeSpaceOutline{&planners.front().ring(), planners.front().is_simple()};
    }
    /// Keeps what the outline needs and drops the polygon's planner (radius 0 only).
    void drop_planner(const std::vector<LocalPoint>& area_polygon) {
        rings.assign(1, area_polygon);
        has_outline = true;
        if (planners.front().ring() != area_polygon) outline = planners.front().ring();
        outline_simple = planners.front().is_simple();
        planners.clear();
        rebuild = true;
    }
};

/// A computed area: its result and its costs, for the view.
struct ComputedArea {
    std::shared_ptr<AreaResult> result;
    AreaCosts costs;
};

struct TraversalCosts::Impl {
    CostOptions options;
    std::vector<AreaCosts> areas;         // copies for the public view
    std::vector<std::shared_ptr<const AreaResult>> results;  // parallel to areas
    /// Per area of the graph: the index of its table in `areas`, or no_slot.
    std::vector<std::uint32_t> slot_of_area;
    static constexpr std::uint32_t no_slot = ~std::uint32_t{0};
    const std::uint32_t* slot(AreaIndex area) const noexcept {
        return area < slot_of_area.size() && slot_of_area[area] != no_slot ? &slot_of_area[area] : nullptr;
    }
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
    static ComputedArea compute_area(const model::AreaGraph& graph, const model::Area& area,
                                     const CostOptions& options);
    void run(const model::AreaGraph& graph, const CostOptions& options, bool reuse);
    const AreaResult& result_of(AreaIndex area) const;
};

/// The passages of `area`, each once, in model order.
std::vector<PassageIndex> unique_passages(const model::Area& area);
/// Whether `passages` equals unique_passages(area), without building it (a load checks
/// every table).
bool is_unique_passages(const std::vector<PassageIndex>& passages, const model::Area& area) noexcept;

}  // namespace osmag::costs
