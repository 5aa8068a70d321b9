// The hierarchy's boundary tables, built bottom-up, and their expansion into leaf hops.
#include "hierarchy.hpp"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace osmag::planning {

namespace {

/// Per area, the usable passages joining a descendant leaf of it to a leaf outside it
/// (unsorted, possibly repeated).
std::vector<std::vector<PassageIndex>> boundary_passages(const PassageGraph& passages) {
    const auto& graph = *passages.graph;
    const std::size_t na = graph.areas().size();
    std::vector<std::vector<PassageIndex>> boundary(na);
    std::vector<std::uint32_t> mark(na, 0);
    std::uint32_t tick = 0;
    // Every ancestor of `inner` that is no ancestor of `outer` has p on its boundary.
    const auto add = [&](PassageIndex p, AreaIndex inner, AreaIndex outer) {
        ++tick;
        for (AreaIndex x = graph.area(outer).parent; x != none; x = graph.area(x).parent) mark[x] = tick;
        for (AreaIndex x = graph.area(inner).parent; x != none; x = graph.area(x).parent)
            if (mark[x] != tick) boundary[x].push_back(p);
    };
    for (const auto& p : graph.passages()) {
        if (!passages.usable[p.index] || !p.from.resolved() || !p.to.resolved()) continue;
        const AreaIndex a = p.from.target, b = p.to.target;
        const auto& table = passages.table;
        if (!table[a] || !table[b] || !passages.allowed[a] || !passages.allowed[b] || a == b) continue;
        if (!passages.has_edges(p.index)) continue;
        add(p.index, a, b);
        add(p.index, b, a);
    }
    return boundary;
}

/// Post-order over the forest (children before parents).
std::vector<AreaIndex> post_order(const model::AreaGraph& graph) {
    std::vector<AreaIndex> order;
    std::vector<std::pair<AreaIndex, std::size_t>> stack;
    for (AreaIndex root : graph.roots()) {
        stack.push_back({root, 0});
        while (!stack.empty()) {
            auto& [a, k] = stack.back();
            const auto& children = graph.area(a).children;
            if (k < children.size()) {
                const AreaIndex c = children[k++];
                stack.push_back({c, 0});
            } else {
                order.push_back(a);
                stack.pop_back();
            }
        }
    }
    return order;
}

/// The graph one level below a non-leaf area: its leaf children's edges and its non-leaf
/// children's tables, over the passages they reach (the area's boundary passages first).
/// Reused from area to area.
class ChildGraph {
public:
    explicit ChildGraph(std::size_t passage_count) : local_(passage_count, none) {}

    void build(const PassageGraph& passages, const Hierarchy& hierarchy, const model::Area& area,
               const std::vector<PassageIndex>& boundary) {
        for (PassageIndex p : nodes_) local_[p] = none;
        nodes_.clear();
        adjacency_.clear();
        for (PassageIndex p : boundary) node_of(p);
        for (AreaIndex c : area.children) {
            if (passages.graph->area(c).is_leaf()) add_leaf(passages, c);
            else add_table(hierarchy.summary(c), c);
        }
    }

    /// Dijkstra from boundary passage i: the costs to every boundary passage into row i of
    /// `s.cost`, the routes into routes[i · nb + j].
    void route_from(std::size_t i, Summary& s, std::vector<std::vector<Summary::Step>>& routes) {
        const std::size_t nb = s.boundary.size(), nn = nodes_.size();
        dist_.assign(nn, infinity);
        prev_.assign(nn, none);
        prev_edge_.assign(nn, nullptr);
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        dist_[i] = 0.0;  // boundary passages were numbered first
        queue.push({0.0, static_cast<std::uint32_t>(i)});
        while (!queue.empty()) {
            const auto [d, u] = queue.top();
            queue.pop();
            if (d > dist_[u]) continue;
            for (const auto& e : adjacency_[u]) {
                const double nd = d + e.cost;
                if (nd < dist_[e.to]) {
                    dist_[e.to] = nd;
                    prev_[e.to] = u;
                    prev_edge_[e.to] = &e;
                    queue.push({nd, e.to});
                }
            }
        }
        for (std::size_t j = 0; j < nb; ++j) {
            if (i == j || !std::isfinite(dist_[j])) continue;
            s.cost[i * nb + j] = dist_[j];
            auto& route = routes[i * nb + j];
            for (std::uint32_t x = static_cast<std::uint32_t>(j); x != i; x = prev_[x])
                route.push_back({nodes_[x], prev_edge_[x]->via, prev_edge_[x]->i, prev_edge_[x]->j});
            std::reverse(route.begin(), route.end());
        }
        if (std::isfinite(dist_[i])) s.cost[i * nb + i] = 0.0;
    }

private:
    struct LocalEdge {
        std::uint32_t to;
        AreaIndex via;
        std::uint32_t i, j;
        double cost;
    };
    std::vector<std::uint32_t> local_;  // per passage: its node, or none
    std::vector<PassageIndex> nodes_;
    std::vector<std::vector<LocalEdge>> adjacency_;
    std::vector<double> dist_;
    std::vector<std::uint32_t> prev_;
    std::vector<const LocalEdge*> prev_edge_;

    std::uint32_t node_of(PassageIndex p) {
        if (local_[p] == none) {
            local_[p] = static_cast<std::uint32_t>(nodes_.size());
            nodes_.push_back(p);
            adjacency_.emplace_back();
        }
        return local_[p];
    }

    void add_leaf(const PassageGraph& passages, AreaIndex c) {
        if (!passages.table[c] || !passages.allowed[c]) return;
        const auto* t = passages.table[c];
        for (std::size_t i = 0; i < t->size(); ++i) {
            const PassageIndex u = t->passages[i];
            const EdgeRun* runs = passages.runs_of(u);
            for (const EdgeRun* run = runs; run != runs + 2; ++run) {
                if (run->area != c) continue;
                for (std::uint32_t e = run->begin; e < run->end; ++e) {
                    const auto& edge = passages.edges[e];
                    const auto lu = node_of(u), lv = node_of(edge.to);
                    adjacency_[lu].push_back({lv, c, run->i, edge.j, edge.cost});
                }
            }
        }
    }

    void add_table(const Summary& cs, AreaIndex c) {
        const std::size_t nc = cs.boundary.size();
        for (std::size_t i = 0; i < nc; ++i)
            for (std::size_t j = 0; j < nc; ++j) {
                if (i == j || !std::isfinite(cs.cost[i * nc + j])) continue;
                const auto lu = node_of(cs.boundary[i]), lv = node_of(cs.boundary[j]);
                adjacency_[lu].push_back(
                    {lv, c, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), cs.cost[i * nc + j]});
            }
    }
};

}  // namespace

void Hierarchy::build(const PassageGraph& passages, PlannerStats& stats) {
    const auto& graph = *passages.graph;
    slot_.assign(graph.areas().size(), no_summary);
    summaries_.clear();
    for (const auto& area : graph.areas()) {
        if (area.is_leaf()) continue;
        slot_[area.index] = static_cast<std::uint32_t>(summaries_.size());
        summaries_.emplace_back();  // all before the tables: references into them stay valid
    }
    stats.hierarchy_areas = 0;
    stats.boundary_pairs = 0;
    auto boundary = boundary_passages(passages);
    ChildGraph children(graph.passages().size());
    for (AreaIndex m : post_order(graph)) {
        const auto& area = graph.area(m);
        if (area.is_leaf()) continue;
        auto& s = summaries_[slot_[m]];
        auto& b = boundary[m];
        std::sort(b.begin(), b.end());
        b.erase(std::unique(b.begin(), b.end()), b.end());
        s.boundary = b;
        s.valid = true;
        ++stats.hierarchy_areas;
        const std::size_t nb = b.size();
        s.cost.assign(nb * nb, infinity);
        s.offset.assign(nb * nb + 1, 0);
        if (nb == 0) continue;
        children.build(passages, *this, area, b);
        std::vector<std::vector<Summary::Step>> routes(nb * nb);
        for (std::size_t i = 0; i < nb; ++i) children.route_from(i, s, routes);
        for (std::size_t k = 0; k < nb * nb; ++k) {
            s.offset[k] = static_cast<std::uint32_t>(s.hops.size());
            s.hops.insert(s.hops.end(), routes[k].begin(), routes[k].end());
            if (std::isfinite(s.cost[k])) ++stats.boundary_pairs;
        }
        s.offset[nb * nb] = static_cast<std::uint32_t>(s.hops.size());
    }
}

void Hierarchy::expand(const PassageGraph& passages, AreaIndex area, std::size_t i, std::size_t j,
                       std::vector<Hop>& hops) const {
    const auto& s = summary(area);
    const std::size_t nb = s.boundary.size();
    const std::size_t k = i * nb + j;
    PassageIndex from = s.boundary[i];
    for (std::uint32_t h = s.offset[k]; h < s.offset[k + 1]; ++h) {
        const auto& step = s.hops[h];
        if (passages.table[step.via]) hops.push_back({step.via, step.i, step.j, from, step.to});
        else expand(passages, step.via, step.i, step.j, hops);
        from = step.to;
    }
}

}  // namespace osmag::planning
