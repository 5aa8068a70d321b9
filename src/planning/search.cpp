// A* over the passage graph (flat, or jumping through the hierarchy's tables), lazy joins,
// and the per-thread cache of search states.
#include "search.hpp"

#include <cmath>

namespace osmag::planning {

// --- Search states ---------------------------------------------------------------------

void SearchState::fit(std::size_t passage_count, std::size_t area_count) {
    if (g.size() < passage_count + 1) {
        g.resize(passage_count + 1, infinity);
        stamp.resize(passage_count + 1, 0);
        parent.resize(passage_count + 1, Parent{});
        goal_stamp.resize(passage_count, 0);
        goal_cost.resize(passage_count, infinity);
        goal_exact.resize(passage_count, 1);
        goal_position.resize(passage_count, 0);
    }
    if (open_stamp.size() < area_count) open_stamp.resize(area_count, 0);
}

namespace {

/// The calling thread's idle states.
std::vector<std::unique_ptr<SearchState>>& idle_states() {
    thread_local std::vector<std::unique_ptr<SearchState>> idle;
    return idle;
}

}  // namespace

SearchStateLease::SearchStateLease() {
    auto& idle = idle_states();
    if (idle.empty()) {
        state_ = std::make_unique<SearchState>();
    } else {
        state_ = std::move(idle.back());
        idle.pop_back();
    }
}

SearchStateLease::~SearchStateLease() { idle_states().push_back(std::move(state_)); }

// --- Search ------------------------------------------------------------------------------

std::uint32_t Search::begin(LocalPoint goal_xy, double goal_z) {
    const auto& graph = *core_.graph;
    state_.fit(graph.passages().size(), graph.areas().size());
    if (++state_.generation == 0) {
        std::fill(state_.stamp.begin(), state_.stamp.end(), 0);
        std::fill(state_.goal_stamp.begin(), state_.goal_stamp.end(), 0);
        std::fill(state_.open_stamp.begin(), state_.open_stamp.end(), 0);
        state_.generation = 1;
    }
    state_.target = goal_xy;
    state_.target_z = goal_z;
    state_.queue.clear();
    return static_cast<std::uint32_t>(graph.passages().size());
}

void Search::open_ancestors(AreaIndex area) {
    for (AreaIndex x = area; x != none; x = core_.graph->area(x).parent) state_.open_stamp[x] = state_.generation;
}

void Search::set_goal(PassageIndex p, double cost, bool exact, std::uint32_t position) {
    state_.goal_stamp[p] = state_.generation;
    state_.goal_cost[p] = cost;
    state_.goal_exact[p] = exact;
    state_.goal_position[p] = position;
}

void Search::set_landmark_goal(const std::vector<std::pair<PassageIndex, double>>& goals) {
    core_.landmarks.goal_costs(goals, state_.landmark_goal);
}

double Search::heuristic(std::uint32_t node) const {
    const std::size_t np = core_.graph->passages().size();
    if (node == np) return 0.0;
    double h = 0.0;
    if (passages_.lower_bound > 0.0) {
        const auto& at = passages_.crossing[node];
        const double dx = at.x - state_.target.x, dy = at.y - state_.target.y,
                     dz = passages_.z[node] - state_.target_z;
        h = passages_.lower_bound * std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return core_.landmarks.bound(node, state_.landmark_goal, h);
}

void Search::relax(std::uint32_t node, double cost, const Parent& from) {
    if (state_.stamp[node] != state_.generation) {
        state_.stamp[node] = state_.generation;
        state_.g[node] = infinity;
    }
    if (cost < state_.g[node]) {
        state_.g[node] = cost;
        state_.parent[node] = from;
        push_link({cost + heuristic(node), cost, node});
    }
}

std::size_t Search::run(bool hierarchical) {
    const std::uint32_t goal_node = static_cast<std::uint32_t>(core_.graph->passages().size());
    auto& queue = state_.queue;
    const std::uint32_t gen = state_.generation;  // a local: writes through the arrays cannot change it
    std::size_t expanded = 0;
    while (!queue.empty()) {
        std::pop_heap(queue.begin(), queue.end(), std::greater<QueueItem>());
        const QueueItem top = queue.back();
        queue.pop_back();
        const std::uint32_t u = top.node;
        if (top.link != Link::none) {
            measure_link(top);
            continue;
        }
        if (top.g > state_.g[u]) continue;  // stale entry
        if (u == goal_node) break;
        ++expanded;
        const double gu = state_.g[u];
        if (state_.goal_stamp[u] == gen) offer_goal(u, gu);
        if (!hierarchical) {
            expand_edges(u, gu, none, gen);
            continue;
        }
        const auto& passage = core_.graph->passage(u);
        for (const AreaIndex side : {passage.from.target, passage.to.target}) {
            if (side == none || !passages_.table[side]) continue;
            if (side == passage.to.target && passage.to.target == passage.from.target) continue;
            const AreaIndex jump = top_jump(side, gen);
            if (jump == none) expand_edges(u, gu, side, gen);
            else expand_table(u, gu, jump);
        }
    }
    return expanded;
}

void Search::offer_goal(std::uint32_t u, double gu) {
    const std::uint32_t goal_node = static_cast<std::uint32_t>(core_.graph->passages().size());
    const double join = state_.goal_cost[u];
    if (state_.goal_exact[u]) {
        relax(goal_node, gu + join, {u, Via::goal, state_.goal_position[u], 0, 0});
    } else {
        // A lower bound of the join: h(u) bounds it too (the join is one way to the goal).
        push_link({gu + std::max(join, heuristic(u)), gu + join, u, Link::goal, state_.goal_position[u]});
    }
}

void Search::expand_edges(std::uint32_t u, double gu, AreaIndex only_area, std::uint32_t gen) {
    const EdgeRun* runs = passages_.runs_of(u);
    for (const EdgeRun* run = runs; run != runs + 2; ++run) {
        if (run->begin == run->end || (only_area != none && run->area != only_area) || passages_.blocked[run->area])
            continue;
        for (std::uint32_t e = run->begin; e < run->end; ++e) {
            const auto& edge = passages_.edges[e];
            if (passages_.passage_blocked[edge.to]) continue;
            if (passages_.dead_end[edge.to] && state_.goal_stamp[edge.to] != gen) continue;
            relax(edge.to, gu + edge.cost, {u, Via::edge, e, 0, 0});
        }
    }
}

void Search::expand_table(std::uint32_t u, double gu, AreaIndex jump) {
    const auto& s = core_.hierarchy.summary(jump);
    const std::size_t i = s.position(u);
    if (i == s.boundary.size()) return;
    const std::size_t nb = s.boundary.size();
    for (std::size_t j = 0; j < nb; ++j) {
        const double c = s.cost[i * nb + j];
        if (j == i || !std::isfinite(c) || passages_.passage_blocked[s.boundary[j]]) continue;
        relax(s.boundary[j], gu + c, {u, Via::summary, jump, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
}

/// The highest ancestor of `leaf` whose table the search may use: it holds neither end,
/// nothing inside it is blocked. none when there is none.
AreaIndex Search::top_jump(AreaIndex leaf, std::uint32_t gen) const {
    const auto& graph = *core_.graph;
    AreaIndex best = none;
    for (AreaIndex x = graph.area(leaf).parent; x != none; x = graph.area(x).parent) {
        if (state_.open_stamp[x] == gen || passages_.dirty[x] > 0 || !core_.hierarchy.summary(x).valid)
            break;
        best = x;
    }
    return best;
}

void Search::measure_link(const QueueItem& item) {
    const std::uint32_t goal_node = static_cast<std::uint32_t>(core_.graph->passages().size());
    switch (item.link) {
        case Link::start: {
            const PassageIndex p = item.node;
            const auto& join = state_.start_join;
            const auto& path = measure(state_.start_join, item.position);
            if (!path) return;
            const double c = passages_.segment_cost(join.area, geometry::polyline_length(*path), passages_.z[p] - state_.start_z);
            if (std::isfinite(c)) relax(p, c + passages_.penalty[p], {none, Via::start, item.position, 0, 0});
            return;
        }
        case Link::goal: {
            const PassageIndex u = item.node;
            const auto& join = state_.goal_join;
            const auto& path = measure(state_.goal_join, item.position);
            if (!path) return;
            const double c = passages_.segment_cost(join.area, geometry::polyline_length(*path), state_.target_z - passages_.z[u]);
            if (std::isfinite(c)) relax(goal_node, state_.g[u] + c, {u, Via::goal, item.position, 0, 0});
            return;
        }
        case Link::direct: {
            const auto& start = state_.start_join;
            const auto& goal = state_.goal_join;
            auto points = core_.cells.cells(start.area)->shortest_path(geometry::Site::point(start.point), start.cell,
                                                                       geometry::Site::point(goal.point), goal.cell);
            if (!points) return;
            const double c = passages_.segment_cost(start.area, geometry::polyline_length(*points), state_.target_z - state_.start_z);
            state_.direct_path = std::move(points);
            if (std::isfinite(c)) relax(goal_node, c, {none, Via::direct, 0, 0, 0});
            return;
        }
        case Link::none: return;
    }
}

// --- Joins -------------------------------------------------------------------------------

void Search::prepare_join(Join& join, AreaIndex area, LocalPoint point) const {
    const auto* t = passages_.table[area];
    join.area = area;
    join.point = point;
    join.lazy = false;
    join.paths.assign(t->size(), std::nullopt);
    join.measured.assign(t->size(), 0);
    if (core_.options.lazy_joins && core_.model->radius_m() == 0.0) {
        if (const auto* cells = core_.cells.cells(area)) {
            if (const auto c = cells->locate(geometry::Site::point(point))) {
                join.lazy = true;
                join.cell = *c;
                return;
            }
        }
    }
    auto paths = core_.costs.from_point(area, point);
    for (std::size_t i = 0; i < t->size(); ++i) {
        join.measured[i] = 1;
        if (paths[i]) join.paths[i] = std::move(paths[i]->points);
    }
}

const std::optional<std::vector<LocalPoint>>& Search::measure(Join& join, std::size_t i) const {
    auto& path = join.paths[i];
    if (join.measured[i]) return path;
    join.measured[i] = 1;
    const std::int32_t target = core_.cells.crossing_cell(join.area, i);
    if (target < 0) return path;
    path = core_.cells.cells(join.area)->shortest_path(geometry::Site::point(join.point), join.cell,
                                                       passages_.table[join.area]->crossing_sites[i],
                                                       static_cast<std::uint32_t>(target));
    return path;
}

}  // namespace osmag::planning
