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

struct Candidate {
    Int length2;
    std::size_t ring_a, corner;  // the leaf's end: ring and corner index
    GridCorner a, b;
    std::size_t ring_b;
    std::optional<EdgeRef> b_on;
    std::size_t b_index = 0;  // b is corner b_index of ring_b, or inside its edge b_index (b_on)
    std::optional<EdgeRef> a_on;  // a inside this edge of ring_a (a last resort), not at corner `corner`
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
    OpeningFinder(RegionBoundary& boundary, std::vector<RegionCut>& cuts, Int start_radius, Int min_pair_side)
        : boundary_(boundary), cuts_(cuts), start_radius_(std::max<Int>(start_radius, 1)),
          min_pair_side_(std::max<Int>(min_pair_side, 0)) {
        for (const RegionCut& cut : cuts_) used_.insert(corner_key(cut.a)), used_.insert(corner_key(cut.b));
    }

    std::size_t run() {
        std::size_t added = 0;
        const std::size_t rings = boundary_.rings().size();
        for (;;) {
            const RingGraphState state = ring_graph_state(rings, cuts_);
            if (state.connected && state.bridges.empty()) return added;
            const auto [leaf, bridge] = choose_leaf(state);
            if (!bridge) {
                if (const auto pair = best_pair(state.component, leaf)) {
                    add(pair->first);
                    add(pair->second);
                    added += 2;
                    continue;
                }
            }
            if (const auto c = best_candidate(state.component, leaf, bridge)) {
                add(*c);
                ++added;
            } else if (!drop_doorway_at(state.component, leaf)) {
                const auto last = from_edge_middles(state.component, leaf);
                if (!last) throw std::logic_error("segment_free_space: no free segment joins an obstacle to the rest of its region");
                add(*last);
                ++added;
            }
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
    // the square's half-side is the shortest free one there is. When the leaf hangs on a
    // bridge, an opening beside it wins over a shorter one elsewhere if found in the next
    // square too: from a corner next to the bridge's end on the leaf to the ring the bridge
    // reaches. The two then close off the gap between the obstacle's side and that ring (an
    // aisle between a rack and a wall; a sliver behind a table, merged or dropped later)
    // and leave the rest of the free space around the obstacle in one piece.
    std::optional<Candidate> best_candidate(const std::vector<std::size_t>& component, std::size_t leaf,
                                            std::optional<std::size_t> bridge) const {
        std::optional<Candidate> fallback;
        bool last_round = false;
        for (Int radius = start_radius_;; radius *= 4) {
            const bool everything = radius > boundary_.extent();
            std::vector<Candidate> candidates = collect(component, leaf, radius);
            std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
                return std::tie(x.length2, x.ring_a, x.corner, x.b.i, x.b.j) <
                       std::tie(y.length2, y.ring_a, y.corner, y.b.i, y.b.j);
            });
            for (const Candidate& c : candidates) {
                if (!everything && c.length2 > radius * radius) break;
                if (used_.count(corner_key(c.b)) || !free(c)) continue;
                if (!bridge || beside(component, leaf, cuts_[*bridge], c)) return c;
                if (!fallback) fallback = c;
            }
            if (fallback && last_round) return *fallback;
            last_round = fallback.has_value();
            if (everything) break;
        }
        return fallback;
    }

    // The last resort: the shortest free opening from the middle of one of the leaf's edges
    // (the lattice point nearest it) to the nearest free point of another ring.
    std::optional<Candidate> from_edge_middles(const std::vector<std::size_t>& component, std::size_t leaf) const {
        std::vector<Candidate> candidates;
        std::vector<std::pair<GridCorner, bool>> targets;
        const auto& rings = boundary_.rings();
        for (std::size_t r = 0; r < rings.size(); ++r) {
            if (component[r] != leaf) continue;
            for (std::size_t k = 0; k < rings[r]->size(); ++k) {
                const GridCorner u = boundary_.at(r, k), v = boundary_.at(r, k + 1);
                const Int dx = Int{v.i} - u.i, dy = Int{v.j} - u.j;
                const Int steps = std::gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
                if (steps < 2) continue;
                const GridCorner a{static_cast<int>(u.i + dx / steps * (steps / 2)),
                                   static_cast<int>(u.j + dy / steps * (steps / 2))};
                if (used_.count(corner_key(a))) continue;
                for (std::size_t s = 0; s < rings.size(); ++s) {
                    if (component[s] == leaf) continue;
                    for (std::size_t m = 0; m < rings[s]->size(); ++m) {
                        edge_targets(boundary_, s, m, a, targets);
                        for (const auto& [b, inside_edge] : targets)
                            candidates.push_back({distance2(a, b), r, k, a, b, s,
                                                  inside_edge ? std::optional<EdgeRef>(EdgeRef{s, m}) : std::nullopt, m,
                                                  EdgeRef{r, k}});
                    }
                }
            }
        }
        std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
            return std::tie(x.length2, x.ring_a, x.corner, x.b.i, x.b.j) <
                   std::tie(y.length2, y.ring_a, y.corner, y.b.i, y.b.j);
        });
        for (const Candidate& c : candidates)
            if (!used_.count(corner_key(c.b)) && free(c)) return c;
        return std::nullopt;
    }

    // The candidate lies in the free space: first the cheap tests at its two ends.
    bool free(const Candidate& c) const {
        if (c.a_on) {
            if (orient(boundary_.at(c.ring_a, c.a_on->k), boundary_.at(c.ring_a, c.a_on->k + 1), c.b) <= 0) return false;
        } else if (!boundary_.opens_into_free(c.ring_a, c.corner, c.b)) {
            return false;
        }
        if (c.b_on) {
            if (orient(boundary_.at(c.ring_b, c.b_index), boundary_.at(c.ring_b, c.b_index + 1), c.a) <= 0) return false;
        } else if (!boundary_.opens_into_free(c.ring_b, c.b_index, c.a)) {
            return false;
        }
        return boundary_.free_segment(c.a, c.b, c.b_on, c.a_on);
    }

    // Candidate c leaves a corner next to the bridge's end on the leaf and reaches the
    // bridge's other ring.
    bool beside(const std::vector<std::size_t>& component, std::size_t leaf, const RegionCut& bridge,
                const Candidate& c) const {
        const bool a_in_leaf = component[bridge.ring_a] == leaf;
        const std::size_t leaf_ring = a_in_leaf ? bridge.ring_a : bridge.ring_b;
        const std::size_t far_ring = a_in_leaf ? bridge.ring_b : bridge.ring_a;
        const GridCorner end = a_in_leaf ? bridge.a : bridge.b;
        if (c.ring_a != leaf_ring || c.ring_b != far_ring) return false;
        const std::size_t n = boundary_.rings()[leaf_ring]->size();
        return boundary_.at(leaf_ring, c.corner + 1) == end || boundary_.at(leaf_ring, c.corner + n - 1) == end;
    }

    // Every free corner of the leaf may lie in a pocket that a doorway cut closes off (a
    // notch of the obstacle itself): that cut goes, a loop on one ring first. False when no
    // doorway cut touches the leaf.
    bool drop_doorway_at(const std::vector<std::size_t>& component, std::size_t leaf) {
        std::optional<std::size_t> drop;
        for (std::size_t c = 0; c < cuts_.size(); ++c) {
            const RegionCut& cut = cuts_[c];
            if (cut.kind != CutKind::doorway || (component[cut.ring_a] != leaf && component[cut.ring_b] != leaf)) continue;
            if (!drop || (cut.ring_a == cut.ring_b && cuts_[*drop].ring_a != cuts_[*drop].ring_b)) drop = c;
        }
        if (!drop) return false;
        used_.erase(corner_key(cuts_[*drop].a));
        used_.erase(corner_key(cuts_[*drop].b));
        boundary_.remove_blocking_segment(cuts_[*drop].a, cuts_[*drop].b);
        cuts_.erase(cuts_.begin() + std::ptrdiff_t(*drop));
        ++dropped_;
        return true;
    }

    // An obstacle on its own gets two openings at once: from the two ends of one of its
    // sides, each the shortest free one from there, both to the same ring. Of its sides at
    // least min_pair_side long (or nearly its longest, for a small pillar), the one that
    // closes off the least free space (the side, the two openings, the far ring between
    // them): the gap is then as small as it can be (a sliver behind a table, merged or
    // dropped later; an aisle behind a rack) and the rest of the free space around the
    // obstacle stays in one piece. A short side would weld the obstacle to the wall through
    // a slit instead.
    std::optional<std::pair<Candidate, Candidate>> best_pair(const std::vector<std::size_t>& component,
                                                             std::size_t leaf) const {
        std::optional<std::pair<Candidate, Candidate>> best;
        Int best_twice = 0;
        const auto& rings = boundary_.rings();
        for (std::size_t r = 0; r < rings.size(); ++r) {
            if (component[r] != leaf) continue;
            const std::size_t n = rings[r]->size();
            Int longest2 = 0;
            for (std::size_t k = 0; k < n; ++k) longest2 = std::max(longest2, distance2(boundary_.at(r, k), boundary_.at(r, k + 1)));
            const Int wanted2 = std::min(min_pair_side_ * min_pair_side_, longest2 * 81 / 100);
            std::vector<std::optional<Candidate>> nearest(n);
            for (std::size_t k = 0; k < n; ++k) nearest[k] = nearest_from(component, leaf, r, k);
            for (std::size_t k = 0; k < n; ++k) {
                if (distance2(boundary_.at(r, k), boundary_.at(r, k + 1)) < wanted2) continue;
                const auto& x = nearest[k];
                const auto& y = nearest[(k + 1) % rings[r]->size()];
                if (!x || !y || x->ring_b != y->ring_b || x->b == y->b || segments_meet(x->a, x->b, y->a, y->b)) continue;
                const Int twice = closed_off_twice(*x, *y);
                if (twice > 0 && (!best || twice < best_twice)) best = std::make_pair(*x, *y), best_twice = twice;
            }
        }
        return best;
    }

    // Twice the area of the face left of the leaf's side x.a → y.a once openings x and y
    // exist: the side, opening y, the far ring forward from y.b to x.b, opening x back.
    Int closed_off_twice(const Candidate& x, const Candidate& y) const {
        const CornerRing& far = *boundary_.rings()[x.ring_b];
        const std::size_t n = far.size();
        std::vector<GridCorner> polygon{x.a, y.a, y.b};
        const auto ahead_on_edge = [&](GridCorner from, GridCorner to, std::size_t edge) {
            const GridCorner start = far[edge];
            return distance2(start, to) > distance2(start, from);
        };
        const bool same_edge = x.b_on && y.b_on && x.b_index == y.b_index;
        if (!(same_edge && ahead_on_edge(y.b, x.b, x.b_index))) {
            // From y.b's next corner on, up to x.b's corner (x.b itself, or its edge's start).
            std::size_t k = (y.b_index + 1) % n;
            for (std::size_t walked = 0; walked < n; ++walked, k = (k + 1) % n) {
                if (!x.b_on && k == x.b_index) break;
                polygon.push_back(far[k]);
                if (x.b_on && k == x.b_index) break;
            }
        }
        polygon.push_back(x.b);
        return twice_signed_area(polygon);
    }

    // The shortest free opening from corner k of ring r (unused) to a ring outside the leaf.
    std::optional<Candidate> nearest_from(const std::vector<std::size_t>& component, std::size_t leaf, std::size_t r,
                                          std::size_t k) const {
        if (used_.count(corner_key(boundary_.at(r, k)))) return std::nullopt;
        for (Int radius = start_radius_;; radius *= 4) {
            const bool everything = radius > boundary_.extent();
            std::vector<Candidate> candidates = collect(component, leaf, radius, std::make_pair(r, k));
            std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
                return std::tie(x.length2, x.b.i, x.b.j) < std::tie(y.length2, y.b.i, y.b.j);
            });
            for (const Candidate& c : candidates) {
                if (!everything && c.length2 > radius * radius) break;
                if (!used_.count(corner_key(c.b)) && free(c)) return c;
            }
            if (everything) return std::nullopt;
        }
    }

    // The candidates from the leaf's unused corners (or from one corner, `only`) to the
    // edges near them of rings outside the leaf.
    std::vector<Candidate> collect(const std::vector<std::size_t>& component, std::size_t leaf, Int radius,
                                   std::optional<std::pair<std::size_t, std::size_t>> only = std::nullopt) const {
        std::vector<Candidate> out;
        const auto& rings = boundary_.rings();
        if (only) {
            collect_from(component, leaf, radius, only->first, only->second, out);
            return out;
        }
        for (std::size_t r = 0; r < rings.size(); ++r)
            if (component[r] == leaf)
                for (std::size_t k = 0; k < rings[r]->size(); ++k) collect_from(component, leaf, radius, r, k, out);
        return out;
    }

    void collect_from(const std::vector<std::size_t>& component, std::size_t leaf, Int radius, std::size_t r,
                      std::size_t k, std::vector<Candidate>& out) const {
        const GridCorner a = boundary_.at(r, k);
        if (used_.count(corner_key(a))) return;
        std::vector<std::pair<GridCorner, bool>> targets;
        for (const EdgeRef edge : boundary_.edges_near(a, radius)) {
            if (component[edge.ring] == leaf) continue;
            edge_targets(boundary_, edge.ring, edge.k, a, targets);
            for (const auto& [b, inside_edge] : targets)
                out.push_back({distance2(a, b), r, k, a, b, edge.ring,
                               inside_edge ? std::optional<EdgeRef>(edge) : std::nullopt, edge.k, std::nullopt});
        }
    }

    void add(const Candidate& c) {
        cuts_.push_back({c.a, c.b, c.ring_a, c.ring_b, c.b_on, CutKind::opening, c.a_on});
        used_.insert(corner_key(c.a));
        used_.insert(corner_key(c.b));
        boundary_.add_blocking_segment(c.a, c.b);
    }

    RegionBoundary& boundary_;
    std::vector<RegionCut>& cuts_;
    Int start_radius_;
    Int min_pair_side_;
    std::unordered_set<std::uint64_t> used_;

public:
    std::size_t dropped_ = 0;  // doorway cuts given up for openings
};

}  // namespace

OpeningsAdded add_openings(RegionBoundary& boundary, std::vector<RegionCut>& cuts, Int start_radius,
                           Int min_pair_side) {
    OpeningFinder finder(boundary, cuts, start_radius, min_pair_side);
    const std::size_t added = finder.run();
    return {added, finder.dropped_};
}

}  // namespace osmag::generation::detail
