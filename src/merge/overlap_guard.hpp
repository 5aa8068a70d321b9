// Refuses snaps that would make two areas overlap: node consolidation moves walls by up to
// the snap distance, and a wall moved into a neighbour is a new overlap. Areas on levels
// that meet (or both without a level) are compared, before and after a change, with the
// exact geometry::relate.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "osmag/geometry/polygon.hpp"
#include "osmag/io/document.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::merge {

/// New node lists for ways of the document, by way index.
using WayChanges = std::vector<std::pair<std::size_t, std::vector<io::ElementId>>>;

class OverlapGuard {
public:
    /// `positions`: every node's local position; `margin`: how far a wall may still move
    /// (the snap distance), so that neighbours are found from the boxes of the input.
    /// The guard keeps references to `document` and `positions`: both must outlive it.
    OverlapGuard(const io::Document& document, const std::unordered_map<io::ElementId, model::LocalPoint>& positions,
                 double margin);

    /// An area (way id) that one of the changed areas would overlap after `changes` and
    /// does not overlap now, or nullopt. Reads the document's current node lists as the
    /// state before. O(Σ changed · neighbours · na · nb).
    std::optional<io::ElementId> new_overlap(const WayChanges& changes) const;

private:
    using Cell = std::pair<long long, long long>;
    std::optional<geometry::Ring> ring(const std::vector<io::ElementId>& nodes) const;
    std::vector<std::size_t> neighbours(std::size_t way) const;
    bool levels_meet(std::size_t a, std::size_t b) const;
    model::Box changed_region(const std::vector<io::ElementId>& before, const std::vector<io::ElementId>& after) const;

    const io::Document& document_;
    const std::unordered_map<io::ElementId, model::LocalPoint>& positions_;
    double cell_size_;
    std::unordered_map<std::size_t, model::Box> boxes_;  ///< areas, by way index, grown by the margin
    std::unordered_map<std::size_t, model::LevelSet> levels_;
    std::map<Cell, std::vector<std::size_t>> cells_;
    std::vector<std::size_t> large_;  ///< areas covering too many cells: always candidates
};

}  // namespace osmag::merge
