// Openings around obstacles: cuts from a hole's corners to the nearest free points of other
// rings, added until the rings and cuts leave no face with a hole and no bridge.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <unordered_set>

#include "region_cuts.hpp"

namespace osmag::generation::detail {
namespace {

std::uint64_t key(GridCorner c) noexcept {
    return (std::uint64_t(std::uint32_t(c.i)) << 32) | std::uint32_t(c.j);
}

struct Candidate {
    Int length2;
    std::size_t ring_a, corner;  // the leaf's end: ring and corner index
    GridCorner a, b;
    std::size_t ring_b;
    std::optional<EdgeRef> b_on;
};

// The lattice points of edge (ring, k) nearest the foot of the perpendicular from p, and
// the edge's first corner (its last is the next edge's first).
void edge_targets(const RegionBoundary& boundary, std::size_t ring, std::size_t k, GridCorner p,
                  std::vector<std::pair<GridCorner, bool>>& out) {
    const GridCorner a = boundary.at(ring, k), b = boundary.at(ring, k + 1);
    const Int dx = Int{b.i} - a.i, dy = Int{b.j} - a.j;
    const Int steps = std::gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
    out.clear();
    out.emplace_back(a, false);
    const double t = double((Int{p.i} - a.i) * dx + (Int{p.j} - a.j) * dy) / double(dx * dx + dy * dy) * double(steps);
    for (const double s : {std::floor(t), std::ceil(t)}) {
        if (!(s >= 1 && s <= double(steps - 1))) continue;
        const Int n = static_cast<Int>(s);
        const GridCorner q{static_cast<int>(a.i + dx / steps * n), static_cast<int>(a.j + dy / steps * n)};
        if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return o.first == q; })) out.emplace_back(q, true);
    }
}

class OpeningFinder {
public:
    OpeningFinder(RegionBoundary& boundary, std::vector<RegionCut>& cuts) : boundary_(boundary), cuts_(cuts) {
        for (const RegionCut& cut : cuts_) used_.insert(key(cut.a)), used_.insert(key(cut.b));
    }

    std::size_t run() {
        std::size_t added = 0;
        const std::size_t rings = boundary_.rings().size();
        for (;;) {
            const RingGraphState state = ring_graph_state(rings, cuts_);
            if (state.connected && state.bridges.empty()) return added;
            const auto [leaf, bridge] = choose_leaf(state);
            add(best_candidate(state.component, leaf, bridge));
            ++added;
        }
    }

private:
    // The leaf 2-edge-connected component (at most one bridge) holding the lowest ring,
    // other than the outer ring's, and the bridge that attaches it (if any).
    std::pair<std::size_t, std::optional<std::size_t>> choose_leaf(const RingGraphState& state) const {
        const std::size_t rings = state.component.size();
        std::vector<std::size_t> bridges_at(rings, 0);
        for (const std::size_t c : state.bridges)
            ++bridges_at[state.component[cuts_[c].ring_a]], ++bridges_at[state.component[cuts_[c].ring_b]];
        for (std::size_t r = 1; r < rings; ++r) {
            const std::size_t label = state.component[r];
            if (label == state.component[0] || bridges_at[label] > 1) continue;
            std::optional<std::size_t> bridge;
            for (const std::size_t c : state.bridges)
                if (state.component[cuts_[c].ring_a] == label || state.component[cuts_[c].ring_b] == label) bridge = c;
            return {label, bridge};
        }
        throw std::logic_error("segment_free_space: the ring graph has no leaf component");
    }

    // Searches squares of growing size around the leaf's corners: a candidate found within
    // the square's half-side is the shortest free one there is. One that points away from
    // the bridge wins over a shorter one that does not, if found in the next square too.
    Candidate best_candidate(const std::vector<std::size_t>& component, std::size_t leaf,
                             std::optional<std::size_t> bridge) const {
        Int away_x = 0, away_y = 0;
        if (bridge) {
            const RegionCut& b = cuts_[*bridge];
            const bool a_in_leaf = component[b.ring_a] == leaf;
            const GridCorner from = a_in_leaf ? b.a : b.b, to = a_in_leaf ? b.b : b.a;
            away_x = Int{to.i} - from.i, away_y = Int{to.j} - from.j;
        }
        std::optional<Candidate> fallback;
        bool last_round = false;
        for (Int radius = 16;; radius *= 4) {
            const bool everything = radius >= (Int{1} << 31);
            std::vector<Candidate> candidates = collect(component, leaf, radius);
            std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
                return std::tie(x.length2, x.ring_a, x.corner, x.b.i, x.b.j) <
                       std::tie(y.length2, y.ring_a, y.corner, y.b.i, y.b.j);
            });
            for (const Candidate& c : candidates) {
                if (!everything && c.length2 > radius * radius) break;
                if (used_.count(key(c.b)) || !boundary_.free_segment(c.a, c.b, c.b_on)) continue;
                const Int dot = (Int{c.b.i} - c.a.i) * away_x + (Int{c.b.j} - c.a.j) * away_y;
                if (!bridge || dot < 0) return c;
                if (!fallback) fallback = c;
            }
            if (fallback && last_round) return *fallback;
            last_round = fallback.has_value();
            if (everything) break;
        }
        if (fallback) return *fallback;
        throw std::logic_error("segment_free_space: no free segment joins an obstacle to the rest of its region");
    }

    std::vector<Candidate> collect(const std::vector<std::size_t>& component, std::size_t leaf, Int radius) const {
        std::vector<Candidate> out;
        std::vector<std::pair<GridCorner, bool>> targets;
        const auto& rings = boundary_.rings();
        for (std::size_t r = 0; r < rings.size(); ++r) {
            if (component[r] != leaf) continue;
            for (std::size_t k = 0; k < rings[r]->size(); ++k) {
                const GridCorner a = boundary_.at(r, k);
                if (used_.count(key(a))) continue;
                for (const EdgeRef edge : boundary_.edges_near(a, radius)) {
                    if (component[edge.ring] == leaf) continue;
                    edge_targets(boundary_, edge.ring, edge.k, a, targets);
                    for (const auto& [b, inside_edge] : targets)
                        out.push_back({distance2(a, b), r, k, a, b, edge.ring,
                                       inside_edge ? std::optional<EdgeRef>(edge) : std::nullopt});
                }
            }
        }
        return out;
    }

    void add(const Candidate& c) {
        cuts_.push_back({c.a, c.b, c.ring_a, c.ring_b, c.b_on, CutKind::opening});
        used_.insert(key(c.a));
        used_.insert(key(c.b));
        boundary_.add_blocking_segment(c.a, c.b);
    }

    RegionBoundary& boundary_;
    std::vector<RegionCut>& cuts_;
    std::unordered_set<std::uint64_t> used_;
};

}  // namespace

std::size_t add_openings(RegionBoundary& boundary, std::vector<RegionCut>& cuts) {
    return OpeningFinder(boundary, cuts).run();
}

}  // namespace osmag::generation::detail
