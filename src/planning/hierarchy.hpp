// The hierarchy (internal): per non-leaf area, its boundary passages and the costs between
// them, each with its child-level route, so that the search can jump across an area that
// holds neither end of the route (docs/planning.md, "Hierarchy").
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "passage_graph.hpp"

namespace osmag::planning {

/// One step of a route inside one leaf area, between two passages (positions in its table).
struct Hop {
    AreaIndex area;
    std::size_t i, j;
    PassageIndex enter, exit;  // the passages at positions i and j
};

/// The boundary table of one non-leaf area.
struct Summary {
    bool valid = false;
    std::vector<PassageIndex> boundary;  // sorted
    std::vector<double> cost;            // |B|², infinity when unreachable
    // The child-level route of each pair: steps [offset[k], offset[k+1]) of `hops`.
    struct Step {
        PassageIndex to;     // passage reached
        AreaIndex via;       // child area used
        std::uint32_t i, j;  // the step's ends in via's cost table (leaf) or summary boundary
    };
    std::vector<std::uint32_t> offset;
    std::vector<Step> hops;
    /// Position of `p` in `boundary`, or boundary.size() when it is not there.
    std::size_t position(PassageIndex p) const {
        const auto it = std::lower_bound(boundary.begin(), boundary.end(), p);
        return (it != boundary.end() && *it == p) ? static_cast<std::size_t>(it - boundary.begin())
                                                  : boundary.size();
    }
};

class Hierarchy {
public:
    /// Boundary passages of every non-leaf area, then their tables bottom-up from the
    /// children's: a Dijkstra from each boundary passage over the child-level graph (leaf
    /// children's edges, non-leaf children's tables). Counts into `stats`.
    void build(const PassageGraph& passages, PlannerStats& stats);

    /// For the prepared planner file; load() checks every step against `passages` and
    /// the other summaries, so that expand() stays inside them.
    void save(BinaryWriter& out) const;
    void load(BinaryReader& in, const PassageGraph& passages);

    bool empty() const noexcept { return slot_.empty(); }
    /// The area's summary: an invalid, empty one for a leaf. Precondition: !empty() and
    /// `area` is the graph's. O(1).
    const Summary& summary(AreaIndex area) const {
        const std::uint32_t k = slot_[area];
        return k == no_summary ? leaf_ : summaries_[k];
    }
    /// Appends the leaf hops of the route from boundary passage i to j of `area`.
    void expand(const PassageGraph& passages, AreaIndex area, std::size_t i, std::size_t j,
                std::vector<Hop>& hops) const;

private:
    static constexpr std::uint32_t no_summary = ~std::uint32_t{0};
    // On the 100,240-area campus 4,221 areas have children: the leaves' summaries would be
    // 10 MB of empty tables to build, write and read.
    std::vector<std::uint32_t> slot_;  ///< per area: its summary in summaries_, or no_summary
    std::vector<Summary> summaries_;   ///< the non-leaves', in area order
    Summary leaf_;                     ///< what a leaf has: none
};

}  // namespace osmag::planning
