// Traversal costs: for every free-space leaf area, the exact Euclidean shortest path
// inside the area between each pair of its passages (the edges of the passage graph),
// and from any point inside the area to each of its passages. Results are cached per
// area and recomputed only for areas whose geometry, passages or options changed.
// See docs/costs.md for the crossing-point choice, the radius model and the reasons.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/core/shared_array.hpp"
#include "osmag/geometry/shortest_path.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::costs {

using model::AreaIndex;
using model::LocalPoint;
using model::PassageIndex;

struct CostOptions {
    /// Robot radius in metres. 0: a point robot (paths may touch walls). With R > 0 a
    /// path keeps at least R from walls (straight-skeleton interior offset) and a passage
    /// narrower than 2R is impassable.
    double radius = 0.0;
    /// A crossing point outside its area but at most this far (metres) from the area's
    /// boundary is moved to the nearest boundary point (exactly on it) and reported as
    /// costs.crossing_point_snapped: drawing noise, not a missing link. Farther ones are
    /// costs.passage_outside_area. 0 disables snapping.
    double snap_distance = 0.01;
    /// Keep the polyline of every pair only in areas with at most this many passages; in
    /// larger ones (a corridor with hundreds of doors stores n² polylines) TraversalCosts::path
    /// recomputes a pair's polyline when asked. Costs are stored either way.
    std::size_t store_paths_max_passages = std::numeric_limits<std::size_t>::max();
    /// Areas computed at once (they are independent); 0: every core. The result does not
    /// depend on it, bit for bit.
    unsigned threads = 1;
};

/// Stable codes of why a pair has no cost (also the codes of the area's diagnostics).
namespace reason {
/// The passage's crossing point is outside the area's polygon.
inline constexpr const char* passage_outside_area = "costs.passage_outside_area";
/// The passage has fewer than two points.
inline constexpr const char* passage_degenerate = "costs.passage_degenerate";
/// With --radius: the passage is narrower than 2R.
inline constexpr const char* passage_too_narrow = "costs.passage_too_narrow";
/// With --radius: the crossing point is not in the shrunken free space.
inline constexpr const char* passage_blocked = "costs.passage_blocked_by_radius";
/// The area's polygon has fewer than three distinct vertices or no area.
inline constexpr const char* degenerate_area = "costs.degenerate_area";
/// With --radius: the polygon could not be shrunk (it is not simple).
inline constexpr const char* offset_failed = "costs.offset_failed";
/// Both crossing points are in the free space, but no path joins them (a pinched or
/// non-simple polygon, or parts separated by the radius).
inline constexpr const char* not_connected = "costs.not_connected";
}  // namespace reason

/// The code (of `reason`) of a number of AreaCosts::reasons; "" for 0 (reachable).
/// Throws std::out_of_range for a number that is none.
const std::string& reason_text(std::uint8_t number);
/// The number of a code of `reason` (0 for ""). Throws std::invalid_argument for another.
std::uint8_t reason_number(std::string_view code);

/// The costs of one free-space leaf area. Indices i, j below are positions in `passages`.
struct AreaCosts {
    AreaIndex area = model::no_index;
    /// Passages whose from or to resolved to this area, each once, in model order.
    std::vector<PassageIndex> passages;
    // The four arrays below are read like const vectors and replaced whole (SharedArray): a
    // loaded planner's views them in the prepared file instead of copying them.
    /// Where each passage is crossed (its midpoint, rounded to doubles for output).
    SharedArray<LocalPoint> crossing_points;
    /// The same points exactly (the midpoint of two passage nodes is generally not a
    /// double; a snapped point lies exactly on the boundary edge).
    SharedArray<geometry::Site> crossing_sites;
    /// Empty when the passage can be used; else a reason code.
    std::vector<std::string> passage_status;
    /// n×n row-major, metres; +infinity where unreachable. Symmetric, 0 on the diagonal
    /// of usable passages. (Plain doubles and one-byte reasons: a corridor with hundreds
    /// of doors has 10⁵ pairs, and a campus thousands of such corridors.)
    SharedArray<double> matrix;
    /// n×n polylines from crossing point i to crossing point j; empty where unreachable.
    /// Null when the area has more passages than CostOptions::store_paths_max_passages
    /// (TraversalCosts::path computes them then). Shared between copies of the table.
    std::shared_ptr<const std::vector<std::vector<LocalPoint>>> paths;
    /// n×n; 0 where reachable, else the number of the reason (reason_text).
    SharedArray<std::uint8_t> reasons;
    /// What went wrong in this area (codes as in `reason`, plus costs.area_not_simple and
    /// costs.crossing_point_snapped).
    Diagnostics problems;

    std::size_t size() const noexcept { return passages.size(); }
    std::optional<double> cost(std::size_t i, std::size_t j) const {
        const double c = matrix.at(i * size() + j);
        if (std::isinf(c)) return std::nullopt;
        return c;
    }
    bool has_paths() const noexcept { return paths != nullptr; }
    /// The stored polyline. Precondition: has_paths() (else use TraversalCosts::path).
    const std::vector<LocalPoint>& path(std::size_t i, std::size_t j) const { return paths->at(i * size() + j); }
    /// Empty where reachable, else a code of `reason`.
    const std::string& why_unreachable(std::size_t i, std::size_t j) const;
    /// Position of `passage` in `passages`.
    std::optional<std::size_t> position(PassageIndex passage) const noexcept;
};

struct CostStats {
    std::size_t areas = 0;             ///< free-space leaves with a cost table
    std::size_t areas_with_pairs = 0;  ///< of those, with at least two passages
    std::size_t pairs = 0;             ///< unordered passage pairs i < j
    std::size_t unreachable_pairs = 0;
    std::map<std::string, std::size_t> unreachable_by_reason;
    std::size_t recomputed = 0;        ///< areas computed by the last compute/update
    std::size_t reused = 0;            ///< areas taken from the cache by the last update
};

/// A free-space polygon's ring (cleaned, counter-clockwise; owned by the TraversalCosts)
/// and whether it is simple.
struct FreeSpaceOutline {
    const std::vector<LocalPoint>* ring = nullptr;
    bool simple = false;
};

class TraversalCosts {
public:
    TraversalCosts();
    ~TraversalCosts();
    TraversalCosts(TraversalCosts&&) noexcept;
    TraversalCosts& operator=(TraversalCosts&&) noexcept;

    /// Computes every free-space leaf of `graph` (model::is_free_space, no children).
    /// Structure areas and non-leaves get no table. Never throws on bad geometry: pairs
    /// that cannot be joined get nullopt and a reason. Results are copies: the graph may
    /// go away afterwards. O(Σ over areas of r² n + k (r n + r² log r)) for n vertices,
    /// r reflex vertices and k passages — see PolygonShortestPaths.
    void compute(const model::AreaGraph& graph, const CostOptions& options = {});
    /// Like compute, but reuses the result of every area whose content (way ids, polygon,
    /// passage points, options) equals one of the previous compute/update. Returns the
    /// number of areas computed anew.
    std::size_t update(const model::AreaGraph& graph, const CostOptions& options = {});

    const CostOptions& options() const noexcept;
    /// One entry per free-space leaf, by ascending area index.
    const std::vector<AreaCosts>& areas() const noexcept;
    /// The table of `area`, or nullptr when it has none.
    const AreaCosts* find(AreaIndex area) const noexcept;
    /// The table of `area`. Throws std::out_of_range when it has none.
    const AreaCosts& of(AreaIndex area) const;
    const CostStats& stats() const noexcept;

    /// Shortest paths from `point` (inside the area) to each of its passages, in the order
    /// of of(area).passages; nullopt for passages that cannot be reached (and for all when
    /// the point is outside the area's free space). Throws std::out_of_range when the area
    /// has no table. O(r n + r² log r).
    std::vector<std::optional<geometry::PolygonPath>> from_point(AreaIndex area, LocalPoint point) const;
    /// The polyline from crossing point i to crossing point j of `area` (positions in
    /// of(area).passages): the stored one, or computed now when the area's paths are not
    /// stored. Empty where unreachable. Throws std::out_of_range for a bad area or index.
    std::vector<LocalPoint> path(AreaIndex area, std::size_t i, std::size_t j) const;
    /// The shortest path inside the area's free space between two exact sites (for path
    /// refinement: crossing points moved along their passages), or nullopt. The sites must
    /// lie in the same component of the free space.
    std::optional<geometry::PolygonPath> shortest_path(AreaIndex area, const geometry::Site& from,
                                                       const geometry::Site& to) const;
    /// The area's free space when it is one polygon (no radius: the area's polygon), else
    /// nullptr (with a radius it may fall apart into several). Without a radius its
    /// visibility graph is dropped once the pairs are solved and built again here, once
    /// (thread-safe), when first asked for. Throws std::out_of_range when the area has no
    /// table.
    const geometry::PolygonShortestPaths* free_space(AreaIndex area) const;
    /// The same polygon's outline, without building its visibility graph again: nullopt
    /// when free_space would give nullptr or an invalid polygon. Throws std::out_of_range
    /// when the area has no table.
    std::optional<FreeSpaceOutline> free_space_outline(AreaIndex area) const;

    /// The area's computed table as an opaque handle: handles are equal exactly when
    /// update() reused the table (same way, polygon, passage points and options), and
    /// holding one keeps that table alive (so its identity is not reused). nullptr when
    /// the area has none. O(1).
    std::shared_ptr<const void> table_handle(AreaIndex area) const;

    /// The tables as the prepared planner file holds them (planning/prepared.hpp), with
    /// what each area's free space is built from (its polygon, or with a radius the rings
    /// of its shrunk components), not the shortest-path structures. O(size).
    void save(BinaryWriter& out) const;
    /// save() with this many tables in each chunk of the file (≥ 1; save() puts 2,048,
    /// which shares a campus's tables evenly between two loading threads).
    void save(BinaryWriter& out, std::size_t tables_per_chunk) const;
    /// Reads what save() wrote for `graph` (the graph it was computed on, as loaded): every
    /// index and size is checked (ArchiveError). The next update() reuses the tables (it
    /// keys them on `graph` then, which must still be alive). O(size).
    void load(BinaryReader& in, const model::AreaGraph& graph);

    /// load() shared between threads: the tables are stored in chunks, which any thread
    /// may read (read_chunks), while begin_load's caller reads its share and finish_load
    /// puts them together. The result, and the error a damaged file gives (the first
    /// damaged chunk's), are those of load().
    class SharedLoad;
    /// Reads what comes before and after the chunks and finds the chunks; reads none.
    /// `graph`, complete (the chunks' tables are checked against it), must outlive the
    /// load. O(number of tables): their slots are made here.
    static std::shared_ptr<SharedLoad> begin_load(BinaryReader& in, const model::AreaGraph& graph);
    /// Reads chunks no thread has taken yet until none is left. Thread-safe; never throws
    /// (an error is kept for finish_load). O(size of the chunks read).
    static void read_chunks(SharedLoad& load) noexcept;
    /// Reads the chunks left, waits for those other threads are reading, checks the whole
    /// (one table per area) and takes it; throws ArchiveError as load() would. Once per
    /// load.
    void finish_load(SharedLoad& load);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace osmag::costs
