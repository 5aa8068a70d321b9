// Bridges of the graph on a region's rings (Tarjan's low-link, iterative: a region may have
// thousands of holes).
#include <algorithm>
#include <numeric>
#include <utility>

#include "region_cuts.hpp"

namespace osmag::generation::detail {
namespace {

struct Adjacency {
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> out;  // (neighbour, cut)
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

RingGraphState ring_graph_state(std::size_t rings, const std::vector<RegionCut>& cuts) {
    Adjacency graph{std::vector<std::vector<std::pair<std::size_t, std::size_t>>>(rings)};
    for (std::size_t c = 0; c < cuts.size(); ++c)
        if (cuts[c].ring_a != cuts[c].ring_b) {
            graph.out[cuts[c].ring_a].emplace_back(cuts[c].ring_b, c);
            graph.out[cuts[c].ring_b].emplace_back(cuts[c].ring_a, c);
        }
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::vector<std::size_t> order(rings, none), low(rings, 0);
    std::vector<char> is_bridge(cuts.size(), 0);
    std::size_t counter = 0, roots = 0;
    struct Frame { std::size_t ring, via, next; };
    for (std::size_t start = 0; start < rings; ++start) {
        if (order[start] != none) continue;
        ++roots;
        std::vector<Frame> stack{{start, none, 0}};
        order[start] = low[start] = counter++;
        while (!stack.empty()) {
            Frame& top = stack.back();
            if (top.next < graph.out[top.ring].size()) {
                const auto [to, cut] = graph.out[top.ring][top.next++];
                if (cut == top.via) continue;
                if (order[to] == none) {
                    order[to] = low[to] = counter++;
                    stack.push_back({to, cut, 0});
                } else {
                    low[top.ring] = std::min(low[top.ring], order[to]);
                }
                continue;
            }
            const Frame done = top;
            stack.pop_back();
            if (stack.empty()) break;
            low[stack.back().ring] = std::min(low[stack.back().ring], low[done.ring]);
            if (low[done.ring] > order[stack.back().ring]) is_bridge[done.via] = 1;
        }
    }
    RingGraphState state;
    state.connected = roots <= 1;
    std::vector<std::size_t> parent(rings);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    for (std::size_t c = 0; c < cuts.size(); ++c) {
        if (is_bridge[c]) {
            state.bridges.push_back(c);
        } else if (cuts[c].ring_a != cuts[c].ring_b) {
            parent[find_root(parent, cuts[c].ring_a)] = find_root(parent, cuts[c].ring_b);
        }
    }
    state.component.resize(rings);
    for (std::size_t r = 0; r < rings; ++r) state.component[r] = find_root(parent, r);
    return state;
}

}  // namespace osmag::generation::detail
