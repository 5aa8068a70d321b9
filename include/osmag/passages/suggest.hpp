// The authoring shortcut: give walls between chosen neighbours a passage way.
// Edits the raw Document (so everything else in the file is written back unchanged):
// a new `osmAG:type=passage` way of 2 nodes per chosen shared segment, with the nodes
// inserted into both area polygons where they are not already vertices of them.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/passages/shared_boundaries.hpp"

namespace osmag::passages {

struct SuggestOptions {
    /// Area kinds the two areas must be, in either order ("corridor", "room"); an area
    /// matches a kind when its `osmAG:areaType` or its `indoor` tag equals it, or the kind
    /// is "*". Empty: every pair.
    std::vector<std::string> between;
    /// Skip walls whose longest straight segment is shorter than this (metres).
    double min_width = 0.0;
    /// A centred opening of this width (metres) instead of the whole segment; a segment
    /// not longer than it gets the whole segment. Needs new nodes.
    std::optional<double> door_width;
    /// When set, a pair must also pass this test (`osmag merge --stitch`: areas from
    /// different inputs). Pairs it rejects count as skipped_filter.
    std::function<bool(AreaIndex, AreaIndex)> accept_pair;
};

/// Parses "corridor,room" into two kinds. A single kind "room" becomes {"room", "*"}: a
/// room and anything. Returns nullopt for more than two items or an empty one.
std::optional<std::vector<std::string>> parse_between(const std::string& text);

struct SuggestedPassage {
    io::ElementId way_id = 0;
    AreaIndex first = model::no_index;
    AreaIndex second = model::no_index;
    std::vector<io::ElementId> nodes;  ///< the two ends
    LocalPoint from, to;               ///< ends in the local frame (of the written nodes)
    double width = 0.0;                ///< metres
    std::string level;
};

struct SuggestReport {
    std::vector<SuggestedPassage> passages;
    std::size_t nodes_created = 0;    ///< new nodes (door openings)
    std::size_t nodes_inserted = 0;   ///< node references added to area ways
    std::size_t skipped_short = 0;    ///< walls below min_width
    std::size_t skipped_filter = 0;   ///< walls whose pair the filter rejected
    /// Walls that got a passage along the whole wall instead of a --door-width opening,
    /// because the rounded opening nodes would bend a declared passage running along the
    /// wall (of another pair), or an area along it could not be edited (not closed).
    std::size_t openings_widened = 0;
};

/// Adds a passage on every wall (SharedRun::is_wall()) of `analysis` whose pair matches
/// `options`, on the wall's longest straight segment. `graph` must be built from `document` and `analysis` from `graph`,
/// with the document unchanged since. New ids come from Document::fresh_id(), new
/// positions from graph.frame().to_geo(). The new ways carry osmAG:type=passage,
/// osmAG:from / osmAG:to (the area's osmAG:id when it has one that resolves back to it,
/// else its way id), level (the levels the two areas share) and osmAG:suggested=yes.
/// Afterwards `graph` no longer describes `document`: rebuild it. Document::reindex() is
/// called. O(total size of the ways edited + number of walls).
SuggestReport suggest_passages(io::Document& document, const model::AreaGraph& graph,
                               const SharedBoundaries& analysis, const SuggestOptions& options = {});

}  // namespace osmag::passages
