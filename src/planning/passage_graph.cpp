// The passage graph: per-area and per-passage facts, the edges, components, dead ends.
#include "passage_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace osmag::planning {

namespace {

/// The level a passage is crossed at: its own `level`, else the level its two areas
/// share, else the level of the area that is not a stairs/elevator, else 0.
double passage_level(const model::AreaGraph& graph, const model::Passage& p) {
    if (!p.levels.empty()) return p.levels.lowest();
    const model::Area* from = p.from.resolved() ? &graph.area(p.from.target) : nullptr;
    const model::Area* to = p.to.resolved() ? &graph.area(p.to.target) : nullptr;
    if (from && to) {
        for (double level : from->levels.values())
            if (to->levels.contains(level)) return level;
        const auto vertical = [](const model::Area* a) {
            return a->type == model::AreaType::stairs || a->type == model::AreaType::elevator;
        };
        if (vertical(from) && !to->levels.empty()) return to->levels.lowest();
        if (!from->levels.empty()) return from->levels.lowest();
        if (!to->levels.empty()) return to->levels.lowest();
    }
    if (from && !from->levels.empty()) return from->levels.lowest();
    if (to && !to->levels.empty()) return to->levels.lowest();
    return 0.0;
}

}  // namespace

std::string describe_area(const model::AreaGraph& graph, AreaIndex area) {
    const auto& a = graph.area(area);
    std::string text = a.ref().str();
    if (!a.name.empty()) text += " (" + a.name + ")";
    return text;
}

void PassageGraph::prepare(const model::AreaGraph& area_graph, const costs::TraversalCosts& traversal_costs,
                           const CostModel& cost_model, bool passage_levels) {
    graph = &area_graph;
    costs = &traversal_costs;
    model = &cost_model;
    const std::size_t na = graph->areas().size(), np = graph->passages().size();
    table.assign(na, nullptr);
    blocked.assign(na, 0);
    dirty.assign(na, 0);
    stairs.assign(na, 0);
    for (const auto& area : graph->areas()) {
        stairs[area.index] = area.type == model::AreaType::stairs;
        if (area.is_leaf() && model::is_free_space(area.type)) table[area.index] = costs->find(area.index);
    }
    passage_blocked.assign(np, 0);
    crossing.assign(np, LocalPoint{});
    if (passage_levels) {
        z.assign(np, 0.0);
        level.assign(np, 0.0);
        for (const auto& p : graph->passages()) {
            level[p.index] = passage_level(*graph, p);
            z[p.index] = graph->elevation(level[p.index]);
        }
    }
    for (const auto* t : table) {
        if (!t) continue;
        for (std::size_t i = 0; i < t->size(); ++i) crossing[t->passages[i]] = t->crossing_points[i];
    }
}

Diagnostics PassageGraph::report_passages() const {
    Diagnostics diagnostics;
    for (const auto& p : graph->passages())
        if (auto d = passage_problem(p)) diagnostics.add(std::move(*d));
    return diagnostics;
}

// Why `passage` is a dead end for planning (a warning), or nullopt when it is usable.
std::optional<Diagnostic> PassageGraph::passage_problem(const model::Passage& p) const {
    const auto warn = [&](const char* code, std::string message) {
        return Diagnostic::warning(code, std::move(message))
            .about(p.ref().str())
            .in(graph->document().source_name, p.line);
    };
    // Called for every passage on each load: no heap block for the two sides.
    if (!p.from.resolved() || !p.to.resolved())
        return warn("plan.passage_dead_end", "passage " + p.ref().str() + " names no area at one end; it is a dead end");
    for (AreaIndex a : {p.from.target, p.to.target}) {
        const auto* t = table[a];
        if (!t)
            return warn("plan.passage_to_non_leaf", "passage " + p.ref().str() + " leads into " +
                                                        describe_area(*graph, a) +
                                                        ", which is not a free-space leaf; it is a dead end")
                .about(graph->area(a).ref().str());
        const auto i = t->position(p.index);
        if (i && !t->passage_status[*i].empty())
            return warn("plan.passage_unusable", "passage " + p.ref().str() + " cannot be used from " +
                                                     describe_area(*graph, a) + " (" + t->passage_status[*i] + ")")
                .about(graph->area(a).ref().str());
    }
    return std::nullopt;
}

void PassageGraph::evaluate_model() {
    const std::size_t na = graph->areas().size(), np = graph->passages().size();
    allowed.assign(na, false);
    for (AreaIndex a = 0; a < na; ++a) allowed[a] = table[a] && model->area_allowed(*graph, a);
    usable.assign(np, false);
    penalty.assign(np, 0.0);
    passage_seconds.assign(np, 0.0);
    const double radius = model->radius_m();
    for (const auto& p : graph->passages()) {
        const auto cost = model->passage_cost(*graph, p.index);
        if (!cost || p.points.size() < 2) continue;
        // A robot of radius R fits through a passage at least 2R wide (end to end).
        if (radius > 0 && std::hypot(p.points.back().x - p.points.front().x,
                                     p.points.back().y - p.points.front().y) < 2 * radius)
            continue;
        usable[p.index] = true;
        penalty[p.index] = std::max(0.0, *cost);
        passage_seconds[p.index] = model->passage_time(*graph, p.index);
    }
    lower_bound = std::max(0.0, model->lower_bound_per_metre());
}

namespace {

// The run of passage u through leaf `area` (u at position i of its table), made on its
// first edge: leaves come in ascending order, so u's lower leaf is its first run.
std::size_t run_slot(std::vector<EdgeRun>& runs, PassageIndex u, AreaIndex area, std::size_t i) {
    for (std::size_t k = 2 * std::size_t{u}; k < 2 * std::size_t{u} + 2; ++k) {
        if (runs[k].area == area) return k;
        if (runs[k].area == none) {
            runs[k].area = area;
            runs[k].i = static_cast<std::uint32_t>(i);
            return k;
        }
    }
    // Only a passage's two sides list it (costs::unique_passages).
    throw std::logic_error("passage " + std::to_string(u) + " is in the cost tables of more than two areas");
}

}  // namespace

void PassageGraph::build_edges(PlannerStats& stats) {
    const std::size_t np = graph->passages().size();
    std::vector<EdgeRun> slots(2 * np, EdgeRun{none, 0, 0, 0});
    std::vector<std::vector<PassageEdge>> out(2 * np);  // per run
    std::size_t leaf_count = 0;
    for (AreaIndex a = 0; a < table.size(); ++a) {
        const auto* t = table[a];
        if (!t) continue;
        ++leaf_count;
        if (!allowed[a]) continue;
        const std::size_t n = t->size();
        for (std::size_t i = 0; i < n; ++i) {
            const PassageIndex u = t->passages[i];
            if (!usable[u] || !t->passage_status[i].empty()) continue;
            for (std::size_t j = 0; j < n; ++j) {
                const PassageIndex v = t->passages[j];
                if (i == j || !usable[v] || !t->passage_status[j].empty()) continue;
                const auto h = t->cost(i, j);
                if (!h) continue;
                const double c = segment_cost(a, *h, z[v] - z[u]);
                if (!std::isfinite(c)) continue;
                out[run_slot(slots, u, a, i)].push_back({v, static_cast<std::uint32_t>(j), c + penalty[v]});
            }
        }
    }
    std::vector<PassageEdge> all;
    for (std::size_t k = 0; k < slots.size(); ++k) {
        slots[k].begin = static_cast<std::uint32_t>(all.size());
        all.insert(all.end(), out[k].begin(), out[k].end());
        slots[k].end = static_cast<std::uint32_t>(all.size());
    }
    runs = SharedArray<EdgeRun>(std::move(slots));
    edges = SharedArray<PassageEdge>(std::move(all));
    stats.leaf_areas = leaf_count;
    stats.edges = edges.size();
    stats.usable_passages = 0;
    for (std::size_t p = 0; p < np; ++p) stats.usable_passages += has_edges(p) ? 1 : 0;
}

void PassageGraph::build_dead_ends(bool skip_dead_ends) {
    const std::size_t np = graph->passages().size();
    dead_end.assign(np, 0);
    if (!skip_dead_ends) return;
    for (const auto& p : graph->passages()) {
        if (!usable[p.index]) continue;
        for (const auto* side : {&p.from, &p.to}) {
            if (!side->resolved()) continue;
            const AreaIndex b = side->target;
            const auto* t = table[b];
            if (!t || !allowed[b] || (p.from.target == p.to.target)) continue;
            std::size_t open = 0;
            bool has_p = false;
            for (std::size_t i = 0; i < t->size(); ++i) {
                if (!usable[t->passages[i]] || !t->passage_status[i].empty()) continue;
                ++open;
                has_p = has_p || t->passages[i] == p.index;
            }
            if (open == 1 && has_p) dead_end[p.index] = 1;
        }
    }
}

void PassageGraph::build_components() {
    // Union-find over leaves: two leaves are joined when a usable passage leads from one to
    // the other through the graph (an edge u→v in leaf a joins a to the sides of u and v).
    const std::size_t na = graph->areas().size();
    std::vector<std::uint32_t> up(na);
    std::iota(up.begin(), up.end(), 0u);
    const auto find = [&](std::uint32_t x) {
        while (up[x] != x) x = up[x] = up[up[x]];
        return x;
    };
    for (const auto& p : graph->passages()) {
        if (!usable[p.index] || !p.from.resolved() || !p.to.resolved()) continue;
        const AreaIndex a = p.from.target, b = p.to.target;
        if (!table[a] || !table[b] || !allowed[a] || !allowed[b]) continue;
        const auto pa = table[a]->position(p.index), pb = table[b]->position(p.index);
        if (!pa || !pb || !table[a]->passage_status[*pa].empty() || !table[b]->passage_status[*pb].empty())
            continue;
        up[find(a)] = find(b);
    }
    component.assign(na, none);
    component_size_of.assign(na, 0);
    for (AreaIndex a = 0; a < na; ++a)
        if (table[a]) ++component_size_of[component[a] = find(a)];
}

void PassageGraph::mark_dirty(AreaIndex area, int delta) {
    for (AreaIndex a = area; a != none; a = graph->area(a).parent) dirty[a] += delta;
}

}  // namespace osmag::planning
