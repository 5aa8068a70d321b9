// The prepared planner (`osmag prepare`, OSRM's extract → routed): a planner's
// precomputation — the area graph, the traversal costs, the passage graph, landmarks,
// hierarchy and convex cells — in one versioned binary file that loads in a fraction of
// the time it takes to build from the XML, with checksums of the source map and of the
// profile and options it was built for. Format and compatibility rules: docs/planning.md,
// "The prepared planner file".
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "osmag/model/map.hpp"
#include "osmag/planning/planner.hpp"
#include "osmag/planning/profile.hpp"

namespace osmag::planning {

/// The layout version this osmag writes and reads; any other is refused (2: robots with a
/// radius; 3: no build times; 4: edge runs; 5: packed tags; 6: the passages in GPAS;
/// 7: the edges and cells aligned, to be viewed in place; 8: the cost tables in chunks).
inline constexpr std::uint32_t prepared_format_version = 8;

/// A file that cannot serve as this planner, and why.
class PreparedError : public std::runtime_error {
public:
    enum class Kind {
        unreadable,    ///< the file cannot be opened or read
        not_prepared,  ///< not a prepared planner file (no magic bytes)
        version,       ///< another format version (or byte order)
        truncated,     ///< shorter than its header says
        corrupt,       ///< checksum or structure wrong
        stale,         ///< the source map changed since it was prepared
        mismatch,      ///< prepared for another profile or other options
        unsupported,   ///< this planner cannot be prepared (a cost model not a profile's)
    };
    PreparedError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    Kind kind() const noexcept { return kind_; }

private:
    Kind kind_;
};

/// What a prepared file says about itself (its INFO section).
struct PreparedInfo {
    std::uint32_t format_version = prepared_format_version;
    std::string osmag_version;  ///< of the osmag that wrote it
    /// The map it was prepared from: its absolute path then, its size and the XXH3 of its
    /// bytes.
    std::string source_path;
    std::uint64_t source_size = 0, source_checksum = 0;
    Profile profile;          ///< the cost model's profile
    PlannerOptions options;   ///< as built (only the precomputation's fields matter)
    model::BuildOptions build;
    /// XXH3 of the profile, the precomputation's options and the build options: equal
    /// checksums, equal planners.
    std::uint64_t options_checksum = 0;
    std::uint64_t payload_size = 0, payload_checksum = 0;
};

/// XXH3 of what a prepared planner depends on besides the map: every field of `profile`,
/// the precomputation's fields of `options` (hierarchy, landmarks, skip_dead_ends,
/// store_paths_max_passages) and `build` (origin, default floor height).
std::uint64_t prepared_options_checksum(const Profile& profile, const PlannerOptions& options,
                                        const model::BuildOptions& build);

struct LoadPreparedOptions {
    /// The map file the planner must come from: its checksum must equal the recorded one,
    /// else PreparedError::stale. Empty: see check_recorded_source.
    std::string source_map;
    /// With no source_map: check against PreparedInfo::source_path when that file exists
    /// (PreparedPlanner::source_checked tells whether it did).
    bool check_recorded_source = false;
    /// When set, a file prepared for another profile is refused (PreparedError::mismatch).
    std::optional<Profile> profile;
    /// When set, a file built with other precomputation options (hierarchy, landmarks,
    /// skip_dead_ends, store_paths_max_passages) is refused (PreparedError::mismatch).
    std::optional<PlannerOptions> expect_options;
    /// When set, the loaded planner's query options (refine, snap_distance_m, lazy_joins,
    /// funnel, threads) come from it; else they are as when it was saved.
    std::optional<PlannerOptions> query_options;
    /// false skips the payload checksum: only for fuzzing the structure checks behind it.
    bool verify_checksum = true;
    /// Back the large loaded tables with 2 MiB pages (HugePageAdvice): fewer, larger page
    /// faults. Measured on a VM whose host takes free memory back (free page reporting),
    /// the 100,240-area campus loaded in 168–223 ms while the host still backed the pages
    /// and in 338–513 ms when it did not, against 225–264 ms without (in the same hour);
    /// so it is off unless asked for (a machine whose free memory stays backed should gain).
    bool huge_pages = false;
    /// Leave the largest tables in the file's mapping instead of copying them (the cost
    /// matrices, crossings and reasons, the passage graph's edges, the landmarks' rows, the
    /// convex cells: less fresh memory written, docs/planning.md has the figures; several
    /// processes loading one file share those pages). The
    /// planner, and any costs::AreaCosts copied from it, then keep the file mapped: the
    /// file must not be rewritten or truncated in place while they live (a truncated
    /// mapping is SIGBUS, a rewritten one changed tables, unchecked). `osmag prepare`
    /// writes a new file and renames it over the old, which is safe; `cp` and `scp` onto
    /// the path are not (copy beside it, then `mv`). Off by default, as OSRM's `--mmap`.
    /// Planner::load_prepared_bytes ignores it (its bytes need not outlive the call).
    bool in_place = false;
};

/// A loaded prepared planner and what it plans on. The map's document holds only the ways
/// (ids, tags, source lines: what cost models read), without nodes, relations or layout;
/// its graph is the one the planner was built on (polygons, node ids and points included).
struct PreparedPlanner {
    PreparedInfo info;
    std::unique_ptr<model::Map> map;
    std::unique_ptr<Planner> planner;  ///< plans on map->graph
    /// Whether the source map was checksummed (LoadPreparedOptions::source_map, or the
    /// recorded one found).
    bool source_checked = false;
};

/// Whether `path` starts with the prepared file's magic bytes (false when unreadable).
bool is_prepared_file(const std::string& path);
/// The header and INFO section only (no payload check). Throws PreparedError.
PreparedInfo read_prepared_info(const std::string& path);

}  // namespace osmag::planning
