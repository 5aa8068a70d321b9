// The planner's public face: building its parts, the queries (each on a search state of
// the calling thread, so that they run in parallel), run-time closures.
#include "osmag/planning/planner.hpp"

#include <chrono>
#include <stdexcept>

#include "planner_core.hpp"
#include "query.hpp"
#include "table.hpp"

namespace osmag::planning {

namespace {

double elapsed_ms(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

// --- Building -------------------------------------------------------------------------

void PlannerCore::build(bool compute_costs) {
    auto t0 = std::chrono::steady_clock::now();
    if (compute_costs) {
        costs::CostOptions cost_options;
        cost_options.radius = model->radius_m();
        cost_options.store_paths_max_passages = stored_paths();
        cost_options.threads = options.threads;
        costs.compute(*graph, cost_options);
    }
    stats.costs_ms = compute_costs ? elapsed_ms(t0) : 0.0;
    passages.prepare(*graph, costs, *model);
    locator.build(passages);
    diagnostics = passages.report_passages();
    t0 = std::chrono::steady_clock::now();
    build_graph();
    stats.graph_ms = elapsed_ms(t0);
    t0 = std::chrono::steady_clock::now();
    build_hierarchy();
    stats.hierarchy_ms = elapsed_ms(t0);
    // Convex cells up front (joins and refinement pull strings through them), so that no
    // query pays for them.
    t0 = std::chrono::steady_clock::now();
    stats.cell_areas = cells.build(passages, nullptr, nullptr, options.threads);
    stats.cells_ms = elapsed_ms(t0);
}

std::size_t PlannerCore::update(const model::AreaGraph& next) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<io::ElementId> blocked_areas, blocked_passages;
    for (AreaIndex a = 0; a < passages.blocked.size(); ++a)
        if (passages.blocked[a]) blocked_areas.push_back(graph->area(a).way_id);
    for (PassageIndex p = 0; p < passages.passage_blocked.size(); ++p)
        if (passages.passage_blocked[p]) blocked_passages.push_back(graph->passage(p).way_id);
    graph = &next;
    costs::CostOptions cost_options;
    cost_options.radius = model->radius_m();
    cost_options.store_paths_max_passages = stored_paths();
    // An edit changes a few areas: starting threads would cost more than it saves.
    cost_options.threads = 1;
    stats.updated_cost_areas = costs.update(next, cost_options);
    AreaCells previous = std::move(cells);
    passages.prepare(next, costs, *model);
    locator.build(passages);
    diagnostics = passages.report_passages();
    build_graph();
    build_hierarchy();
    std::size_t reused = 0;
    stats.cell_areas = cells.build(passages, &previous, &reused, 1);
    stats.updated_cell_areas = stats.cell_areas - reused;
    for (const auto id : blocked_areas)
        if (const auto a = next.find_area_by_way(id)) passages.blocked[*a] = 1, passages.mark_dirty(*a, 1);
    for (const auto id : blocked_passages)
        if (const auto p = next.find_passage_by_way(id)) {
            passages.passage_blocked[*p] = 1;
            for (AreaIndex side : {next.passage(*p).from.target, next.passage(*p).to.target})
                if (side != none) passages.mark_dirty(side, 1);
        }
    stats.update_ms = elapsed_ms(t0);
    return stats.updated_cost_areas;
}

void PlannerCore::build_graph() {
    passages.evaluate_model();
    passages.build_edges(stats);
    passages.build_components();
    passages.build_dead_ends(options.skip_dead_ends);
    landmarks.build(passages, options.landmarks);
}

void PlannerCore::build_hierarchy() {
    if (options.hierarchy) hierarchy.build(passages, stats);
}

// --- Public API ------------------------------------------------------------------------------

Planner::Planner(const model::AreaGraph& graph, std::shared_ptr<const CostModel> cost_model,
                 PlannerOptions options)
    : impl_(std::make_unique<Impl>()) {
    impl_->graph = &graph;
    impl_->model = std::move(cost_model);
    impl_->options = options;
    impl_->build(true);
}

Planner::Planner(const model::AreaGraph& graph, costs::TraversalCosts costs,
                 std::shared_ptr<const CostModel> cost_model, PlannerOptions options)
    : impl_(std::make_unique<Impl>()) {
    impl_->graph = &graph;
    impl_->costs = std::move(costs);
    impl_->model = std::move(cost_model);
    impl_->options = options;
    impl_->build(false);
}

Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const model::AreaGraph& Planner::graph() const noexcept { return *impl_->graph; }
const costs::TraversalCosts& Planner::costs() const noexcept { return impl_->costs; }
const CostModel& Planner::cost_model() const noexcept { return *impl_->model; }
const PlannerStats& Planner::stats() const noexcept { return impl_->stats; }
const Diagnostics& Planner::diagnostics() const noexcept { return impl_->diagnostics; }

LocatedPoint Planner::locate(const PlacePoint& point) const {
    return impl_->locator.locate(point, impl_->options.snap_distance_m);
}

std::optional<double> Planner::passage_to_passage(PassageIndex from, PassageIndex to, SearchMode mode) const {
    const SearchStateLease state;
    return passage_cost_between(*impl_, *state, from, to, mode);
}

PlanResult Planner::plan(const PlacePoint& start, const PlacePoint& goal, SearchMode mode) const {
    const SearchStateLease state;
    return plan_route(*impl_, *state, start, goal, mode);
}

CostTable Planner::table(const std::vector<PlacePoint>& sources, const std::vector<PlacePoint>& destinations,
                         unsigned threads) const {
    return cost_table(*impl_, sources, destinations, threads);
}

RouteGraph Planner::route_graph() const {
    const auto& g = impl_->passages;
    RouteGraph out;
    std::vector<char> used(g.crossing.size(), 0);
    for (PassageIndex p = 0; p < g.crossing.size(); ++p) {
        if (!g.passage_open(p)) continue;
        const EdgeRun* runs = g.runs_of(p);
        for (const EdgeRun* run = runs; run != runs + 2; ++run) {
            if (run->begin == run->end || g.blocked[run->area]) continue;
            for (std::uint32_t e = run->begin; e < run->end; ++e) {
                const PassageEdge& edge = g.edges[e];
                if (!g.passage_open(edge.to)) continue;
                const double length = *g.table[run->area]->cost(run->i, edge.j);
                out.edges.push_back({p, edge.to, run->area, edge.cost, length, run->i, edge.j});
                used[p] = used[edge.to] = 1;
            }
        }
    }
    for (PassageIndex p = 0; p < used.size(); ++p)
        if (used[p]) out.nodes.push_back({p, g.crossing[p], g.level[p], g.z[p]});
    return out;
}

void Planner::block_passage(PassageIndex passage) {
    auto& passages = impl_->passages;
    if (passages.passage_blocked.at(passage)) return;
    passages.passage_blocked[passage] = 1;
    const auto& p = impl_->graph->passage(passage);
    for (AreaIndex side : {p.from.target, p.to.target})
        if (side != none) passages.mark_dirty(side, 1);
}

void Planner::unblock_passage(PassageIndex passage) {
    auto& passages = impl_->passages;
    if (!passages.passage_blocked.at(passage)) return;
    passages.passage_blocked[passage] = 0;
    const auto& p = impl_->graph->passage(passage);
    for (AreaIndex side : {p.from.target, p.to.target})
        if (side != none) passages.mark_dirty(side, -1);
}

void Planner::block_area(AreaIndex area) {
    auto& passages = impl_->passages;
    if (passages.blocked.at(area)) return;
    passages.blocked[area] = 1;
    passages.mark_dirty(area, 1);
}

void Planner::unblock_area(AreaIndex area) {
    auto& passages = impl_->passages;
    if (!passages.blocked.at(area)) return;
    passages.blocked[area] = 0;
    passages.mark_dirty(area, -1);
}

bool Planner::block(const std::string& reference) {
    const auto t = impl_->graph->resolve_element(reference);
    for (AreaIndex a : t.areas) block_area(a);
    for (PassageIndex p : t.passages) block_passage(p);
    return t.found();
}

bool Planner::unblock(const std::string& reference) {
    const auto t = impl_->graph->resolve_element(reference);
    for (AreaIndex a : t.areas) unblock_area(a);
    for (PassageIndex p : t.passages) unblock_passage(p);
    return t.found();
}

void Planner::unblock_all() {
    for (AreaIndex a = 0; a < impl_->passages.blocked.size(); ++a) unblock_area(a);
    for (PassageIndex p = 0; p < impl_->passages.passage_blocked.size(); ++p) unblock_passage(p);
}

std::size_t Planner::update(const model::AreaGraph& graph) { return impl_->update(graph); }

void Planner::refresh_costs() {
    impl_->build_graph();
    impl_->build_hierarchy();
}

std::string area_ref(const model::AreaGraph& graph, AreaIndex area) { return graph.area(area).ref().str(); }
std::string passage_ref(const model::AreaGraph& graph, PassageIndex passage) {
    return graph.passage(passage).ref().str();
}

}  // namespace osmag::planning
