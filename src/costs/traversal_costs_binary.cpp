// TraversalCosts::save / load: the cost tables in the prepared planner file
// (planning/prepared.hpp). Nothing of CGAL's is stored: an area's free space (its polygon,
// or with a radius the components of the area shrunk by it) is rebuilt from its rings
// when a query needs it.
#include <cmath>
#include <optional>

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

void TraversalCosts::save(BinaryWriter& out) const {
    out.put(impl_->options.radius);
    out.put(impl_->options.snap_distance);
    out.put_size(impl_->options.store_paths_max_passages);
    out.put_count(impl_->areas.size());
    for (std::size_t k = 0; k < impl_->results.size(); ++k)
        put_result(out, *impl_->results[k], impl_->areas[k], impl_->options.radius);
    const CostStats& s = impl_->stats;
    for (const std::size_t n : {s.areas, s.areas_with_pairs, s.pairs, s.unreachable_pairs, s.recomputed, s.reused})
        out.put_size(n);
    out.put_count(s.unreachable_by_reason.size());
    for (const auto& [code, n] : s.unreachable_by_reason) out.put_string(code), out.put_size(n);
}

void TraversalCosts::load(BinaryReader& in, const model::AreaGraph& graph) {
    Impl next;
    next.options.radius = in.get<double>("radius");
    next.options.snap_distance = in.get<double>("snap distance");
    next.options.store_paths_max_passages = in.get<std::uint64_t>("stored paths");
    if (!(next.options.radius >= 0.0 && next.options.radius < 1e6)) in.fail("radius out of range");
    const std::size_t count = in.get_count("cost tables");
    reserve_huge(next.areas, count);
    next.results.reserve(count);
    next.slot_of_area.assign(graph.areas().size(), Impl::no_slot);
    // The results and the views' arrays (when they are not viewed in the file) share one
    // arena: a few chunks, not heap blocks per area.
    const auto arena = std::make_shared<MonotonicArena>();
    for (std::size_t k = 0; k < count; ++k) {
        AreaCosts view;
        auto result = get_result(in, graph, view, arena);
        const auto& a = graph.area(view.area);
        if (!a.is_leaf() || !model::is_free_space(a.type) || next.slot(view.area))
            in.fail("cost table for an area that has none");
        next.slot_of_area[view.area] = static_cast<std::uint32_t>(k);
        next.areas.push_back(std::move(view));
        next.results.push_back(std::move(result));
    }
    next.unkeyed = &graph;
    CostStats& s = next.stats;
    for (std::size_t* n : {&s.areas, &s.areas_with_pairs, &s.pairs, &s.unreachable_pairs, &s.recomputed, &s.reused})
        *n = in.get<std::uint64_t>("cost counts");
    const std::size_t reasons = in.get_count("reason counts", 12);
    for (std::size_t k = 0; k < reasons; ++k) {
        std::string code = in.get_string("reason");
        s.unreachable_by_reason[std::move(code)] = in.get<std::uint64_t>("reason count");
    }
    in.expect_end();
    *impl_ = std::move(next);
}

}  // namespace osmag::costs
