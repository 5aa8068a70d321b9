// Rewriting references between the three variants (osmAG:id, way id, name) and giving
// every area and passage a stable osmAG:id, so JOSM's renumbering can't break the map.
#pragma once

#include <string>

#include "osmag/core/diagnostic.hpp"
#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::model {

enum class RefStyle { way_id, name, osmag_id };

struct ConvertOptions {
    RefStyle style = RefStyle::osmag_id;
    /// Give every area and passage without one an `osmAG:id` (before rewriting references).
    /// Scheme: "a<way id>" for areas, "p<way id>" for passages ("a-177794", "p-179257"),
    /// with "_2", "_3" … appended while the text equals an existing osmAG:id (of any
    /// element), an area name or a reference text, so no existing reference changes meaning.
    /// Deterministic: the same document always gets the same ids.
    bool assign_ids = false;
};

struct ConvertReport {
    std::size_t rewritten = 0;     ///< references whose text changed
    std::size_t ids_assigned = 0;  ///< osmAG:id tags added
    /// References that could not be written in the style (dangling, ambiguous, a name that
    /// is not unique, an area without osmAG:id): kept as they were, with a diagnostic.
    Diagnostics diagnostics;
};

/// Rewrites osmAG:parent/from/to in `document` (which `graph` was built from) in `style`.
/// A reference is rewritten only when its new text resolves back (AreaGraph::resolve, from
/// the referrer's levels) to the same area; otherwise it is kept with a warning:
/// `convert.unresolved` (dangling or ambiguous), `convert.name_not_unique` (the target's
/// name picks another area or none uniquely), `convert.no_name`, `convert.no_osmag_id`
/// (target without id and assign_ids off), `convert.not_resolvable` (a way id or
/// osmAG:id text that another area's osmAG:id shadows). Rebuilding the graph from the
/// document afterwards gives the same resolved targets. The graph is not updated.
/// O(number of references · log n).
ConvertReport convert_references(io::Document& document, const AreaGraph& graph,
                                 const ConvertOptions& options);

}  // namespace osmag::model
