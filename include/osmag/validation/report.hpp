// Serialising diagnostics for machines: JSON (docs/schemas/validate.schema.json) and a
// GeoJSON error layer in WGS84 for JOSM and QGIS. Reusable by every command.
#pragma once

#include <string>

#include "osmag/core/diagnostic.hpp"
#include "osmag/model/frame.hpp"

namespace osmag::validation {

struct ReportSummary {
    std::size_t errors = 0, warnings = 0, infos = 0;
};
ReportSummary summarise(const Diagnostics& diagnostics);

/// {"summary": {...}, "diagnostics": [{code, severity, elements, message, file, line,
/// location, values, <value name>: number ...}]}, pretty-printed with `indent` (-1: one line).
std::string to_json(const Diagnostics& diagnostics, int indent = 2);

/// A FeatureCollection: one feature per shape of each diagnostic (a Point at its location
/// when it has no shape; diagnostics without either are left out), geometry converted
/// with `frame.to_geo`, properties code, severity, message, elements, line and values.
std::string to_geojson(const Diagnostics& diagnostics, const model::LocalFrame& frame, int indent = 2);

}  // namespace osmag::validation
