// ALT landmarks: farthest-point selection and one Dijkstra per landmark.
#include "landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

namespace osmag::planning {

namespace {

/// Dijkstra over the passage graph from `source`: the cost to every passage into `dist`.
void costs_from(const PassageGraph& passages, PassageIndex source, std::vector<double>& dist) {
    using Item = std::pair<double, PassageIndex>;
    std::fill(dist.begin(), dist.end(), infinity);
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    dist[source] = 0.0;
    heap.push({0.0, source});
    while (!heap.empty()) {
        const auto [d, u] = heap.top();
        heap.pop();
        if (d > dist[u]) continue;
        for (std::uint32_t e = passages.edges_begin(u); e < passages.edges_end(u); ++e) {
            const auto& edge = passages.edges[e];
            const double through = d + edge.cost;
            if (through < dist[edge.to]) {
                dist[edge.to] = through;
                heap.push({through, edge.to});
            }
        }
    }
}

}  // namespace

void Landmarks::build(const PassageGraph& passages, std::size_t count) {
    const std::size_t np = passages.graph->passages().size();
    landmarks_.clear();
    cost_ = {};
    std::vector<PassageIndex> candidates;
    for (PassageIndex p = 0; p < np; ++p)
        if (passages.has_edges(p)) candidates.push_back(p);
    count = std::min(count, candidates.size());
    if (count == 0) return;
    // Farthest-point selection in 3D over the crossing points: landmarks on the map's rim.
    const auto distance = [&](PassageIndex a, PassageIndex b) {
        const auto& crossing = passages.crossing;
        const double dx = crossing[a].x - crossing[b].x, dy = crossing[a].y - crossing[b].y,
                     dz = passages.z[a] - passages.z[b];
        return std::sqrt(dx * dx + dy * dy + dz * dz);
    };
    std::vector<double> nearest(candidates.size(), infinity);
    std::size_t pick = 0;
    for (std::size_t k = 1; k < candidates.size(); ++k)
        if (distance(candidates[k], candidates[0]) > distance(candidates[pick], candidates[0])) pick = k;
    std::vector<double> dist(np);
    std::vector<std::vector<double>> rows;  // per landmark, transposed at the end
    while (landmarks_.size() < count) {
        const PassageIndex landmark = candidates[pick];
        landmarks_.push_back(landmark);
        costs_from(passages, landmark, dist);
        rows.push_back(dist);
        pick = 0;
        for (std::size_t k = 0; k < candidates.size(); ++k) {
            nearest[k] = std::min(nearest[k], distance(candidates[k], landmark));
            if (nearest[k] > nearest[pick]) pick = k;
        }
        if (!(nearest[pick] > 0)) break;  // every candidate is a landmark's location
    }
    const std::size_t nl = landmarks_.size();
    std::vector<double> cost(np * nl, infinity);
    for (std::size_t l = 0; l < nl; ++l)
        for (std::size_t p = 0; p < np; ++p) cost[p * nl + l] = rows[l][p];
    cost_ = SharedArray<double>(std::move(cost));
}

void Landmarks::goal_costs(const std::vector<std::pair<PassageIndex, double>>& goals,
                           std::vector<double>& to_goal) const {
    const std::size_t nl = landmarks_.size();
    to_goal.resize(nl);
    for (std::size_t l = 0; l < nl; ++l) {
        double best = infinity;
        for (const auto& [p, cost] : goals) best = std::min(best, cost_[p * nl + l] + cost);
        to_goal[l] = best;
    }
}

}  // namespace osmag::planning
