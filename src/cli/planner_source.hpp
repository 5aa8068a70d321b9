// The planner of `plan` and `table`: built from an osmAG map, or loaded from a prepared
// planner file (`osmag prepare`), recognised by its magic bytes whatever its name.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::cli {

struct PlannerSource {
    std::unique_ptr<model::Map> map;  ///< a prepared file's map holds only its ways (tags)
    std::unique_ptr<planning::Planner> planner;
};

/// From the XML: `profile` (empty: pedestrian) and `options`. From a prepared file: its
/// own profile, unless `profile` names one (then they must match), with the query fields
/// of `options`; checked against the map it was prepared from when that is still there
/// (a warning on stderr when it is not). nullopt after "osmag COMMAND: what is wrong" on
/// stderr (the caller exits 2). Throws io::ReadError for an unreadable map and
/// CLI::ValidationError for --origin with a prepared file.
std::optional<PlannerSource> load_planner(const MapOptions& map, const std::string& profile,
                                          const planning::PlannerOptions& options, const std::string& command);

}  // namespace osmag::cli
