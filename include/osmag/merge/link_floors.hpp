// Linking floors (`osmag link-floors`, docs/merge.md): stairs and elevator areas of
// consecutive levels whose footprints overlap get the inter-floor passage of the 2025
// standard's convention: from the lower floor's area to the upper's, `level` the upper
// floor's, its two nodes a wall the two areas share (the same nodes on both boundaries).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::merge {

struct LinkOptions {
    /// Two footprints are one shaft when their exact overlap is at least this share of
    /// the smaller one.
    double min_overlap = 0.5;
    /// A pair that shares no wall but has a wall each whose ends lie within this many
    /// metres of each other (two floors generated or drawn apart): the upper area's two
    /// nodes are replaced by the lower's, in every way that uses them, so the two share
    /// that wall. Only walls that no other leaf on the two levels uses; the upper ring must
    /// stay simple. 0: never.
    double snap_m = 0.05;
};

struct FloorLink {
    model::AreaIndex lower = model::no_index;
    model::AreaIndex upper = model::no_index;
    io::ElementId way_id = 0;        ///< the passage added
    io::ElementId nodes[2] = {0, 0};
    bool snapped = false;  ///< the upper area's wall was joined to the lower's (LinkOptions::snap_m)
};

struct LinkReport {
    std::vector<FloorLink> added;
    std::size_t existing = 0;  ///< pairs already linked: left as they are
    /// Pairs whose footprints overlap but share no wall (no two consecutive nodes in both
    /// rings) and have none within snap_m: not linked.
    std::vector<std::pair<model::AreaIndex, model::AreaIndex>> no_shared_wall;
    /// Stairs and elevator areas (or areas named like one) with no partner on the level
    /// above or below.
    std::vector<model::AreaIndex> unpaired;
};

/// Adds the missing inter-floor passages to `document`, from which `graph` was built.
/// A vertical area is a leaf of type stairs or elevator on exactly one level; it pairs
/// with one of the same type on the next level up (the map's levels in order) whose exact
/// footprint overlap (CGAL) reaches min_overlap of the smaller footprint. Of the walls the
/// two share, the passage takes one that no other leaf area on those levels uses (not a
/// door, not a wall to a neighbour), then the longest. The passage refers to the areas by
/// `osmAG:id` where it is unique, else by way id, and gets the `osmAG:id`
/// "LOWER-UPPER" when both have one. Nodes replaced by a snap are removed from the
/// document (its layout is then cleared: the file is written in JOSM's order).
/// O(v² (n log n)) for v vertical areas per level.
LinkReport link_floors(io::Document& document, const model::AreaGraph& graph, const LinkOptions& options = {});

}  // namespace osmag::merge
