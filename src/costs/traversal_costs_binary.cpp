// TraversalCosts::save / load: the cost tables in the prepared planner file
// (planning/prepared.hpp). Nothing of CGAL's is stored: an area's free space (its polygon,
// or with a radius the components of the area shrunk by it) is rebuilt from its rings
// when a query needs it.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "osmag/core/arena.hpp"
#include "osmag/core/binary.hpp"
#include "traversal_costs_impl.hpp"

namespace osmag::costs {

namespace {

void check_sites(const BinaryReader& in, const SharedArray<Site>& sites) {
    for (const auto& site : sites) {
        if (!(site.t >= 0.0 && site.t <= 1.0)) in.fail("site parameter outside [0, 1]");
        in.check_point(site.a.x, site.a.y, "site");
        in.check_point(site.b.x, site.b.y, "site");
    }
}

void put_costs(BinaryWriter& out, const AreaCosts& c) {
    out.put(c.area);
    out.put_vector(c.passages);
    out.put_shared(c.crossing_points);
    out.put_shared(c.crossing_sites);
    out.put_strings(c.passage_status);
    out.put_shared(c.matrix);
    out.put_shared(c.reasons);
    out.put_diagnostics(c.problems);
    out.put_bool(c.paths != nullptr);
    if (c.paths) {
        out.put_count(c.paths->size());
        for (const auto& path : *c.paths) out.put_vector(path);
    }
}

AreaCosts get_costs(BinaryReader& in, const model::AreaGraph& graph, const std::shared_ptr<MonotonicArena>& arena) {
    AreaCosts c;
    const auto areas = static_cast<std::uint32_t>(graph.areas().size());
    c.area = in.get_index(areas, "cost table area");
    c.passages = in.get_vector<PassageIndex>("cost table passages");
    in.check_indices(c.passages, static_cast<std::uint32_t>(graph.passages().size()), "cost table passage");
    if (!is_unique_passages(c.passages, graph.area(c.area))) in.fail("cost table passages differ from the area's");
    c.crossing_points = in.get_shared<LocalPoint>("crossing points", arena);
    c.crossing_sites = in.get_shared<Site>("crossing sites", arena);
    c.passage_status = in.get_strings("passage status");
    c.matrix = in.get_shared<double>("cost matrix", arena);
    c.reasons = in.get_shared<std::uint8_t>("reasons", arena);
    const std::size_t n = c.passages.size();
    if (c.crossing_points.size() != n || c.crossing_sites.size() != n || c.passage_status.size() != n ||
        c.matrix.size() != n * n || c.reasons.size() != n * n)
        in.fail("cost table of area " + std::to_string(c.area) + " has the wrong sizes");
    for (const auto r : c.reasons)
        if (r >= 8) in.fail("unknown reason number");
    for (const double m : c.matrix) in.check_cost(m, "cost matrix");
    in.check_points(c.crossing_points, "crossing points");
    check_sites(in, c.crossing_sites);
    c.problems = in.get_diagnostics("cost problems");
    if (in.get_bool("stored paths")) {
        std::vector<std::vector<LocalPoint>> paths(in.get_count("stored paths", 4));
        if (paths.size() != n * n) in.fail("stored paths: wrong count");
        for (auto& path : paths) path = in.get_vector<LocalPoint>("stored path");
        c.paths = std::make_shared<const std::vector<std::vector<LocalPoint>>>(std::move(paths));
    }
    return c;
}

// Where a result's planners are built from, in the file: a point robot's from the area's
// polygon (not stored again), a robot with a radius from the stored free-space components.
enum class RingSource : std::uint8_t { none = 0, polygon = 1, stored = 2 };

// The view holds the costs (its area and passages are the current graph's after an update).
void put_result(BinaryWriter& out, const AreaResult& r, const AreaCosts& view, double radius) {
    put_costs(out, view);
    out.put_shared(r.site_planner);
    const RingSource source = radius > 0        ? RingSource::stored
                              : r.ring_count() == 0 ? RingSource::none
                                                : RingSource::polygon;
    out.put(static_cast<std::uint8_t>(source));
    if (source == RingSource::stored) {
        out.put_count(r.rings.size());
        for (const auto& ring : r.rings) out.put_vector(ring);
    }
    const auto outline = r.outline_of_free_space();
    out.put_bool(outline.has_value());
    if (!outline) return;
    // Most outlines are the ring itself (already counter-clockwise and clean).
    const bool outline_is_ring = r.ring_count() > 0 && *outline->ring == r.ring(0);
    out.put_bool(outline_is_ring);
    if (!outline_is_ring) out.put_vector(*outline->ring);
    out.put_bool(outline->simple);
}

void get_rings(BinaryReader& in, const model::AreaGraph& graph, const AreaCosts& view, AreaResult& r) {
    const auto source = in.get<std::uint8_t>("ring source");
    if (source == static_cast<std::uint8_t>(RingSource::polygon)) {
        // The polygon a dropped planner is rebuilt from is the area's (AreaResult::drop_planner).
        r.borrowed_ring = &graph.area(view.area).polygon;
    } else if (source == static_cast<std::uint8_t>(RingSource::stored)) {
        r.rings.resize(in.get_count("free-space components", 4));
        for (auto& ring : r.rings) {
            ring = in.get_vector<LocalPoint>("free-space component");
            in.check_points(ring, "free-space component");
        }
    } else if (source != static_cast<std::uint8_t>(RingSource::none)) {
        in.fail("unknown ring source");
    }
    r.rebuild = true;
    r.has_outline = in.get_bool("outline");
    if (!r.has_outline) return;
    const bool outline_is_ring = in.get_bool("outline is the ring");
    if (outline_is_ring && r.ring_count() == 0) in.fail("an outline without a ring");
    if (!outline_is_ring) {
        r.outline = in.get_vector<LocalPoint>("free-space outline");
        if (r.outline.empty()) in.fail("an empty free-space outline");
        in.check_points(r.outline, "free-space outline");
    }
    r.outline_simple = in.get_bool("outline simple");
}

std::shared_ptr<const AreaResult> get_result(BinaryReader& in, const model::AreaGraph& graph, AreaCosts& view,
                                             const std::shared_ptr<MonotonicArena>& arena) {
    auto r = std::allocate_shared<AreaResult>(ArenaAllocator<AreaResult>(arena));
    view = get_costs(in, graph, arena);
    r->site_planner = in.get_shared<int>("site planners", arena);
    get_rings(in, graph, view, *r);
    if (r->site_planner.size() != view.size()) in.fail("site planners: wrong size");
    for (const int k : r->site_planner)
        if (k < -1 || k >= static_cast<int>(r->planner_count())) in.fail("site planner out of range");
    return r;
}

}  // namespace

namespace {

/// Cost tables per chunk of the file: a campus's 100,000 tables make about fifty chunks,
/// which two threads share evenly; a chunk's header (12 bytes) is lost in its tables.
constexpr std::size_t tables_per_chunk = 2048;
/// Fewer bytes than the smallest table takes (its counts, flags and area: 39), so that
/// a corrupt count cannot ask for more tables than the section could hold.
constexpr std::size_t least_table_bytes = 32;

}  // namespace

void TraversalCosts::save(BinaryWriter& out) const { save(out, tables_per_chunk); }

void TraversalCosts::save(BinaryWriter& out, std::size_t per_chunk) const {
    if (per_chunk == 0) throw std::invalid_argument("TraversalCosts::save: no tables per chunk");
    out.put(impl_->options.radius);
    out.put(impl_->options.snap_distance);
    out.put_size(impl_->options.store_paths_max_passages);
    const std::size_t count = impl_->areas.size();
    out.put_count(count);
    out.put_count(per_chunk);
    for (std::size_t first = 0; first < count; first += per_chunk) {
        const std::size_t opened = out.begin_section("CTAB");
        for (std::size_t k = first; k < std::min(count, first + per_chunk); ++k)
            put_result(out, *impl_->results[k], impl_->areas[k], impl_->options.radius);
        out.end_section(opened);
    }
    const CostStats& s = impl_->stats;
    for (const std::size_t n : {s.areas, s.areas_with_pairs, s.pairs, s.unreachable_pairs, s.recomputed, s.reused})
        out.put_size(n);
    out.put_count(s.unreachable_by_reason.size());
    for (const auto& [code, n] : s.unreachable_by_reason) out.put_string(code), out.put_size(n);
}

class TraversalCosts::SharedLoad {
public:
    explicit SharedLoad(const model::AreaGraph& g) : graph(g) {}

    const model::AreaGraph& graph;
    Impl next;                          ///< filled table by table, at the tables' own slots
    std::size_t per_chunk = 0;
    std::vector<BinaryReader> chunks;   ///< each read by the one thread that took it
    std::vector<std::exception_ptr> errors;  ///< per chunk
    std::atomic<std::size_t> next_chunk{0};
    /// The first chunk known to be damaged: later ones are not read (an earlier one's
    /// error is still found, so the error reported does not depend on the threads).
    std::atomic<std::size_t> first_failed{std::numeric_limits<std::size_t>::max()};
    std::mutex mutex;
    std::condition_variable all_read;
    std::size_t chunks_done = 0;        ///< guarded by `mutex`

    void read_chunk(std::size_t k, const std::shared_ptr<MonotonicArena>& arena) {
        BinaryReader& in = chunks[k];
        const std::size_t first = k * per_chunk, last = std::min(next.areas.size(), first + per_chunk);
        for (std::size_t i = first; i < last; ++i) {
            next.results[i] = get_result(in, graph, next.areas[i], arena);
            const auto& a = graph.area(next.areas[i].area);  // in cache: get_costs read its passages
            if (!a.is_leaf() || !model::is_free_space(a.type)) in.fail("cost table for an area that has none");
        }
        in.expect_end();
    }
    void note_failure(std::size_t k) noexcept {
        errors[k] = std::current_exception();
        for (std::size_t seen = first_failed; k < seen && !first_failed.compare_exchange_weak(seen, k);) {
        }
    }
};

std::shared_ptr<TraversalCosts::SharedLoad> TraversalCosts::begin_load(BinaryReader& in,
                                                                       const model::AreaGraph& graph) {
    auto load = std::make_shared<SharedLoad>(graph);
    Impl& next = load->next;
    next.options.radius = in.get<double>("radius");
    next.options.snap_distance = in.get<double>("snap distance");
    next.options.store_paths_max_passages = in.get<std::uint64_t>("stored paths");
    if (!(next.options.radius >= 0.0 && next.options.radius < 1e6)) in.fail("radius out of range");
    const std::size_t count = in.get_count("cost tables", least_table_bytes);
    load->per_chunk = in.get_count("cost tables per chunk");
    if (load->per_chunk == 0) in.fail("no cost tables per chunk");
    const std::size_t chunks = (count + load->per_chunk - 1) / load->per_chunk;
    for (std::size_t k = 0; k < chunks; ++k)
        load->chunks.push_back(in.section("CTAB", std::to_string(k + 1) + " of " + std::to_string(chunks)));
    load->errors.resize(load->chunks.size());
    reserve_huge(next.areas, count);
    next.areas.resize(count);
    next.results.resize(count);
    next.slot_of_area.assign(graph.areas().size(), Impl::no_slot);
    CostStats& s = next.stats;
    for (std::size_t* n : {&s.areas, &s.areas_with_pairs, &s.pairs, &s.unreachable_pairs, &s.recomputed, &s.reused})
        *n = in.get<std::uint64_t>("cost counts");
    const std::size_t reasons = in.get_count("reason counts", 12);
    for (std::size_t k = 0; k < reasons; ++k) {
        std::string code = in.get_string("reason");
        s.unreachable_by_reason[std::move(code)] = in.get<std::uint64_t>("reason count");
    }
    in.expect_end();
    return load;
}

void TraversalCosts::read_chunks(SharedLoad& load) noexcept {
    // This thread's arena for the results and the arrays not viewed in the file (an arena
    // has one writer at a time); the results keep it alive.
    std::shared_ptr<MonotonicArena> arena;
    for (std::size_t k = 0; (k = load.next_chunk.fetch_add(1)) < load.chunks.size();) {
        if (k < load.first_failed) {
            try {
                if (!arena) arena = std::make_shared<MonotonicArena>();
                load.read_chunk(k, arena);
            } catch (...) {
                load.note_failure(k);
            }
        }
        const std::lock_guard<std::mutex> lock(load.mutex);
        if (++load.chunks_done == load.chunks.size()) load.all_read.notify_all();
    }
}

void TraversalCosts::finish_load(SharedLoad& load) {
    read_chunks(load);
    {
        std::unique_lock<std::mutex> lock(load.mutex);
        load.all_read.wait(lock, [&load] { return load.chunks_done == load.chunks.size(); });
    }
    for (const auto& error : load.errors)
        if (error) std::rethrow_exception(error);
    Impl& next = load.next;
    for (std::size_t k = 0; k < next.areas.size(); ++k) {
        const AreaIndex area = next.areas[k].area;
        if (next.slot(area)) load.chunks[k / load.per_chunk].fail("two cost tables for one area");
        next.slot_of_area[area] = static_cast<std::uint32_t>(k);
    }
    next.unkeyed = &load.graph;
    *impl_ = std::move(next);
}

void TraversalCosts::load(BinaryReader& in, const model::AreaGraph& graph) {
    const auto shared = begin_load(in, graph);
    finish_load(*shared);
}

}  // namespace osmag::costs
