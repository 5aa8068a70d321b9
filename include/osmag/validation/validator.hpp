// `osmag validate`: exact-geometry checks of an osmAG map. Every problem becomes an
// osmag::Diagnostic with a stable dotted code (listed in docs/diagnostics.md), the
// elements involved, a location and what was measured. Yes/no decisions use exact
// predicates on the local-frame doubles; tolerances exist only where they are a choice of
// the map author (how far outside is "outside"), and the measured value is reported.
#pragma once

#include <string>
#include <vector>

#include "osmag/core/diagnostic.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::validation {

struct ValidationOptions {
    /// Which checks run, as glob patterns applied in order (split_patterns() splits "a,b"):
    /// "hierarchy.*" enables,
    /// "-graph.*" disables, "*" matches any run of characters. Empty, or a list starting
    /// with a "-" pattern, starts from all checks enabled; otherwise from none.
    std::vector<std::string> checks;
    /// A child vertex outside its parent by at most this much (metres) is a warning, beyond
    /// it an error.
    double outside_tolerance_m = 0.01;
    /// A passage node off an area boundary by at most this much is a warning, beyond it an
    /// error.
    double boundary_tolerance_m = 0.01;
    /// An overlap of at most this many m² (measured exactly) is reported one severity lower:
    /// siblings as a warning, unrelated areas as info. Needs measure_areas.
    double overlap_tolerance_m2 = 0.01;
    /// Distinct nodes of two areas on a common level (neither the other's ancestor) closer
    /// than this (metres) should be one node: area.near_duplicate_node. 0 disables.
    double duplicate_tolerance_m = 0.01;
    /// Compute exact areas (CGAL Boolean operations) for reports of overlaps and of parts
    /// outside a parent. Off: only the yes/no decisions and distances.
    bool measure_areas = true;
    /// At most this many self-intersections are listed per area (a count follows).
    std::size_t max_crossings_per_area = 10;
    /// Threads: the areas' shapes are prepared and the groups of checks run at once (0:
    /// every core). The diagnostics and their order do not depend on it.
    unsigned threads = 0;
};

/// Splits "a,b,-c" into patterns.
std::vector<std::string> split_patterns(const std::string& text);

/// Decides which codes a pattern list enables (see ValidationOptions::checks).
class CheckFilter {
public:
    explicit CheckFilter(std::vector<std::string> patterns = {});
    bool enabled(const std::string& code) const;

private:
    std::vector<std::string> patterns_;
    bool default_enabled_ = true;
};

/// True when `text` matches the glob `pattern` ('*' = any run of characters).
bool glob_match(const std::string& pattern, const std::string& text);

/// One entry of the check catalogue (docs/diagnostics.md lists the same).
struct CheckInfo {
    const char* code;
    Severity severity;  ///< usual severity (some codes drop to warning within a tolerance)
    const char* summary;
    bool from_loading;  ///< emitted by the reader or the model; re-derived only without them
};
/// Every code the validator can report, in documentation order.
const std::vector<CheckInfo>& check_catalog();

/// Runs the enabled checks on `graph`. Problems that model building reports
/// (reference.*, hierarchy.parent_cycle, hierarchy.self_parent, level.unparseable) and
/// osm.missing_node / osm.bad_coordinate for the nodes of osmAG ways are re-derived from
/// the graph and its document here, since they are not given (osm.duplicate_id and
/// osm.way_too_short need the reader's diagnostics: use the overload below).
/// Output sorted by source line, then code. Complexity: O(n log n + k) pair filtering
/// with bounding boxes, plus O(na * nb) exact work per candidate pair.
Diagnostics validate(const model::AreaGraph& graph, const ValidationOptions& options = {});

/// As above, but the diagnostics of reading and building (`load`) are taken as they are
/// (filtered by the check patterns) instead of being re-derived, so none is duplicated.
Diagnostics validate(const model::AreaGraph& graph, const Diagnostics& load,
                     const ValidationOptions& options = {});

}  // namespace osmag::validation
