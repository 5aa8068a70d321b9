// Landmarks of the ALT heuristic (internal): the costs from a few landmark passages to
// every passage. By the triangle inequality d(L, goal) − d(L, v) is a lower bound of
// d(v, goal), and it is consistent; blocking only raises costs, so it stays a lower bound.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "passage_graph.hpp"

namespace osmag::planning {

class Landmarks {
public:
    /// Up to `count` landmarks by farthest-point selection in 3D over the crossing points of
    /// the passages with edges (landmarks on the map's rim), one Dijkstra each.
    void build(const PassageGraph& passages, std::size_t count);

    /// For the prepared planner file; load() checks the sizes against `passages`.
    void save(BinaryWriter& out) const;
    void load(BinaryReader& in, const PassageGraph& passages);

    std::size_t size() const noexcept { return landmarks_.size(); }
    bool empty() const noexcept { return landmarks_.empty(); }

    /// d(L, goal) for every landmark into `to_goal` (resized to size()), given the goal's
    /// passages and the cost from each of them to the goal.
    void goal_costs(const std::vector<std::pair<PassageIndex, double>>& goals, std::vector<double>& to_goal) const;

    /// The ALT lower bound of the cost from passage `node` to the goal, or `at_least` when
    /// that is larger.
    double bound(PassageIndex node, const std::vector<double>& to_goal, double at_least) const {
        const std::size_t nl = landmarks_.size();
        const double* row = cost_.data() + node * nl;
        for (std::size_t l = 0; l < nl; ++l) {
            const double goal = to_goal[l], to_node = row[l];
            // Both finite: a bound. Scaled down by 1e-12 so that rounding never overestimates.
            if (goal < infinity && to_node < infinity) at_least = std::max(at_least, (goal - to_node) * (1 - 1e-12));
        }
        return at_least;
    }

private:
    std::vector<PassageIndex> landmarks_;
    // A row of size() costs per passage, so that one bound reads one cache line; infinity
    // where unreachable. A loaded planner's views the prepared file (SharedArray).
    SharedArray<double> cost_;
};

}  // namespace osmag::planning
