// Tables of places for batch queries: `osmag plan --queries` (a start and a goal a row)
// and `osmag table --points` (one place a row). A header line names the columns; each
// place is `PREFIXx,PREFIXy,PREFIXlevel` (metres in the map's local frame) or
// `PREFIXlat,PREFIXlon,PREFIXlevel` (WGS84, taken into the frame); an `id` column is
// echoed; other columns are ignored. Blank lines and lines starting with '#' are skipped.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "osmag/model/frame.hpp"
#include "osmag/planning/planner.hpp"

namespace osmag::interop {

/// A table that cannot be used, with "FILE:LINE: column NAME: what" (or "FILE: what").
class PlacesError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PlacesLimits {
    std::size_t max_bytes = std::size_t(1) << 30;
    std::size_t max_rows = 10'000'000;
};

struct PlaceRow {
    int line = 0;
    std::string id;                              ///< the `id` column, empty without one
    std::vector<planning::PlacePoint> places;    ///< one per prefix, in the prefixes' order
};

/// Parses `text` (named `name` in errors). Numbers must be finite (std::from_chars),
/// latitudes within ±90, longitudes within ±180. Throws PlacesError on the first problem:
/// a missing column, a row without a field, a bad number, a limit exceeded. O(length).
std::vector<PlaceRow> parse_places_csv(std::string_view text, const std::string& name, const model::LocalFrame& frame,
                                       const std::vector<std::string>& prefixes, const PlacesLimits& limits = {});

/// The same from a file; PlacesError when it cannot be read or is over the byte limit.
std::vector<PlaceRow> read_places_csv(const std::string& path, const model::LocalFrame& frame,
                                      const std::vector<std::string>& prefixes, const PlacesLimits& limits = {});

}  // namespace osmag::interop
