// The planner's parts in the prepared planner file (prepared.cpp): what the passage graph,
// the landmarks, the hierarchy and the convex cells computed, read back with every index
// checked against the tables it points into, so that no query on a loaded planner leaves
// them. The point locator and the passage graph's per-area facts are rebuilt instead
// (O(n), no geometry).
#include <cmath>

#include "area_cells.hpp"
#include "hierarchy.hpp"
#include "landmarks.hpp"
#include "osmag/core/binary.hpp"
#include "passage_graph.hpp"

namespace osmag::planning {

namespace {

static_assert(sizeof(PassageEdge) == 16, "PassageEdge is stored as raw bytes: no padding");
static_assert(sizeof(EdgeRun) == 16, "EdgeRun is stored as raw bytes: no padding");
static_assert(sizeof(Summary::Step) == 16, "Summary::Step is stored as raw bytes: no padding");

template <class Array>
void check_size(BinaryReader& in, const Array& values, std::size_t expected, const char* what) {
    if (values.size() != expected) in.fail(std::string(what) + ": wrong size");
}

/// The runs cover the edges in order, two per passage; each edge joins its passage and
/// `to` through positions i and j of its run's cost table.
void check_runs(BinaryReader& in, const PassageGraph& g) {
    const std::size_t na = g.table.size(), np = g.crossing.size();
    std::uint32_t next = 0;
    for (std::size_t k = 0; k < g.runs.size(); ++k) {
        const EdgeRun& run = g.runs[k];
        const auto u = static_cast<PassageIndex>(k / 2);
        if (run.begin != next || run.end < run.begin || run.end > g.edges.size())
            in.fail("edge runs do not cover the edges in order");
        next = run.end;
        if (run.begin == run.end) {
            if (run.area != none || run.i != 0) in.fail("an empty edge run names an area");
            continue;
        }
        const auto* t = run.area < na ? g.table[run.area] : nullptr;
        if (!t || run.i >= t->size() || t->passages[run.i] != u)
            in.fail("edge run " + std::to_string(k) + " does not match its area's cost table");
        for (std::uint32_t e = run.begin; e < run.end; ++e) {
            const PassageEdge& edge = g.edges[e];
            if (edge.to >= np || edge.j >= t->size() || t->passages[edge.j] != edge.to || !(edge.cost >= 0.0))
                in.fail("edge " + std::to_string(e) + " does not match its area's cost table");
        }
    }
    if (next != g.edges.size()) in.fail("edge runs do not cover the edges in order");
}

}  // namespace

// --- Passage graph ----------------------------------------------------------------------

void PassageGraph::save(BinaryWriter& out) const {
    out.put_bools(allowed);
    out.put_vector(component);
    out.put_vector(component_size_of);
    out.put_bools(usable);
    out.put_vector(penalty);
    out.put_vector(passage_seconds);
    out.put_vector(level);
    out.put_vector(z);
    out.put_vector(dead_end);
    out.put_shared(runs);
    out.put_shared(edges);
    out.put(lower_bound);
}

void PassageGraph::load(BinaryReader& in) {
    const std::size_t na = table.size(), np = crossing.size();
    allowed = in.get_bools("allowed areas");
    component = in.get_vector<std::uint32_t>("components");
    component_size_of = in.get_vector<std::size_t>("component sizes");
    usable = in.get_bools("usable passages");
    penalty = in.get_vector<double>("penalties");
    passage_seconds = in.get_vector<double>("passage times");
    level = in.get_vector<double>("passage levels");
    z = in.get_vector<double>("passage elevations");
    dead_end = in.get_vector<char>("dead ends");
    runs = in.get_shared<EdgeRun>("edge runs");
    edges = in.get_shared<PassageEdge>("edges");
    lower_bound = in.get<double>("lower bound");
    check_size(in, allowed, na, "allowed areas");
    check_size(in, component, na, "components");
    check_size(in, usable, np, "usable passages");
    check_size(in, penalty, np, "penalties");
    check_size(in, passage_seconds, np, "passage times");
    check_size(in, level, np, "passage levels");
    check_size(in, z, np, "passage elevations");
    check_size(in, dead_end, np, "dead ends");
    check_size(in, runs, 2 * np, "edge runs");
    if (!(lower_bound >= 0.0) || !std::isfinite(lower_bound)) in.fail("lower bound not a cost");
    for (const double p : penalty) in.check_cost(p, "penalty");
    for (const double s : passage_seconds) in.check_cost(s, "passage time");
    for (std::size_t p = 0; p < np; ++p)
        if (!(std::abs(level[p]) <= 1e6) || !std::isfinite(z[p])) in.fail("passage level or elevation out of range");
    for (std::size_t a = 0; a < na; ++a)
        if (component[a] != none ? component[a] >= component_size_of.size() : table[a] != nullptr)
            in.fail("component of area " + std::to_string(a) + " out of range");
    check_runs(in, *this);
    in.expect_end();
}

// --- Landmarks --------------------------------------------------------------------------

void Landmarks::save(BinaryWriter& out) const {
    out.put_vector(landmarks_);
    out.put_shared(cost_);
}

void Landmarks::load(BinaryReader& in, const PassageGraph& passages) {
    landmarks_ = in.get_vector<PassageIndex>("landmarks");
    cost_ = in.get_shared<double>("landmark costs");
    const std::size_t np = passages.crossing.size();
    in.check_indices(landmarks_, static_cast<std::uint32_t>(np), "landmark");
    if (cost_.size() != np * landmarks_.size()) in.fail("landmark costs: wrong size");
    for (const double c : cost_) in.check_cost(c, "landmark cost");
    in.expect_end();
}

// --- Hierarchy --------------------------------------------------------------------------

void Hierarchy::save(BinaryWriter& out) const {
    out.put_count(slot_.size());
    out.put_count(summaries_.size());
    for (AreaIndex a = 0; a < slot_.size(); ++a) {
        if (slot_[a] == no_summary) continue;
        const Summary& s = summaries_[slot_[a]];
        out.put(a);
        out.put_bool(s.valid);
        out.put_vector(s.boundary);
        out.put_vector(s.cost);
        out.put_vector(s.offset);
        out.put_vector(s.hops);
    }
}

namespace {

void get_summary(BinaryReader& in, Summary& s, std::uint32_t passages) {
    s.valid = in.get_bool("summary");
    s.boundary = in.get_vector<PassageIndex>("boundary");
    s.cost = in.get_vector<double>("boundary costs");
    s.offset = in.get_vector<std::uint32_t>("boundary routes");
    s.hops = in.get_vector<Summary::Step>("boundary steps");
    in.check_indices(s.boundary, passages, "boundary passage");
    for (const double c : s.cost) in.check_cost(c, "boundary cost");
    if (!std::is_sorted(s.boundary.begin(), s.boundary.end())) in.fail("boundary not sorted");
    const std::size_t nb = s.boundary.size();
    if (s.cost.size() != nb * nb || (s.valid && s.offset.size() != nb * nb + 1)) in.fail("summary tables: wrong size");
    for (std::size_t k = 0; k + 1 < s.offset.size(); ++k)
        if (s.offset[k] > s.offset[k + 1]) in.fail("summary routes not ascending");
    if (!s.offset.empty() && (s.offset.front() != 0 || s.offset.back() != s.hops.size()))
        in.fail("summary routes do not cover the steps");
}

}  // namespace

void Hierarchy::load(BinaryReader& in, const PassageGraph& passages) {
    const model::AreaGraph& graph = *passages.graph;
    const std::size_t na = passages.table.size();
    const auto np = static_cast<std::uint32_t>(passages.crossing.size());
    const std::size_t areas = in.get<std::uint32_t>("hierarchy areas");  // checked: no count to allocate by
    if (areas != 0 && areas != na) in.fail("hierarchy: wrong number of areas");
    const std::size_t count = in.get_count("summaries", 21);
    // The graph's leaves are checked against its children when it is read (GRPH).
    const std::size_t non_leaves = graph.areas().size() - graph.leaves().size();
    if (areas != 0 && count != non_leaves) in.fail("hierarchy: not one summary per area with children");
    std::vector<std::uint32_t> slot(areas, no_summary);
    std::vector<Summary> summaries(count);
    std::vector<AreaIndex> area_of(count);
    for (std::size_t k = 0; k < count; ++k) {
        area_of[k] = in.get_index(static_cast<std::uint32_t>(areas), "summary area");
        if (k > 0 && area_of[k] <= area_of[k - 1]) in.fail("summary areas not ascending");
        if (graph.area(area_of[k]).is_leaf()) in.fail("a summary of a leaf");
        slot[area_of[k]] = static_cast<std::uint32_t>(k);
        get_summary(in, summaries[k], np);
    }
    // A step goes through a leaf's table or a child summary's boundary; a summary's steps
    // use only its children, so expand() recurses down the (acyclic) hierarchy.
    for (std::size_t k = 0; k < count; ++k)
        for (const auto& step : summaries[k].hops) {
            const bool inside = step.via < na && step.to < np && graph.area(step.via).parent == area_of[k];
            const Summary* child = inside && slot[step.via] != no_summary ? &summaries[slot[step.via]] : nullptr;
            const std::size_t limit = !inside                   ? 0
                                      : passages.table[step.via] ? passages.table[step.via]->size()
                                      : child && child->valid    ? child->boundary.size()
                                                                 : 0;
            if (step.i >= limit || step.j >= limit)
                in.fail("summary step of area " + std::to_string(area_of[k]) + " out of range");
        }
    in.expect_end();
    slot_ = std::move(slot);
    summaries_ = std::move(summaries);
}

// --- Convex cells ---------------------------------------------------------------------

void AreaCells::save(BinaryWriter& out) const {
    out.put_count(tables_.size());
    for (std::size_t a = 0; a < tables_.size(); ++a) {
        out.put_bool(tables_[a].has_value());
        if (tables_[a]) tables_[a]->save(out);
        out.put_vector(crossing_cell_[a]);
    }
}

void AreaCells::read(BinaryReader& in) {
    const std::size_t na = in.get_count("cell tables", 5);
    tables_.clear();
    tables_.resize(na);
    crossing_cell_.assign(na, {});
    sources_.assign(na, nullptr);
    // Every area's cells in one arena: a few chunks instead of a heap block per array.
    const auto arena = std::make_shared<MonotonicArena>();
    for (std::size_t a = 0; a < na; ++a) {
        if (in.get_bool("cells")) tables_[a] = geometry::ConvexCells::load(in, arena);
        crossing_cell_[a] = in.get_vector<std::int32_t>("crossing cells");
        const std::size_t cells = tables_[a] ? tables_[a]->cell_count() : 0;
        for (const auto c : crossing_cell_[a])
            if (c < -1 || c >= static_cast<std::int64_t>(cells)) in.fail("crossing cell out of range");
    }
    in.expect_end();
}

void AreaCells::check(const BinaryReader& in, const PassageGraph& passages) {
    passages_ = &passages;
    const std::size_t na = tables_.size();
    if (na != 0 && na != passages.table.size()) in.fail("cell tables: wrong size");
    for (std::size_t a = 0; a < na; ++a) {
        if (tables_[a] && !passages.table[a]) in.fail("cells for an area without a cost table");
        if (tables_[a] && crossing_cell_[a].size() != passages.table[a]->size()) in.fail("crossing cells: wrong size");
        if (tables_[a]) sources_[a] = passages.costs->table_handle(static_cast<AreaIndex>(a));
    }
}

}  // namespace osmag::planning
