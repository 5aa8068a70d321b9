// A read document together with its model: what most callers want from a file.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "osmag/core/diagnostic.hpp"
#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::model {

/// The raw document, the diagnostics of reading and building, and the area graph.
/// Held by unique_ptr and not movable, because the graph refers into the document.
struct Map {
    std::string path;         ///< file name (or source name) as given
    io::Document document;
    Diagnostics diagnostics;  ///< from reading (osm.*) and building the model
    AreaGraph graph;

    Map() = default;
    Map(const Map&) = delete;
    Map& operator=(const Map&) = delete;

    /// Reads `path` and builds its model. Throws io::ReadError when the file cannot be
    /// read or is not well-formed OSM XML; problems with the map become diagnostics.
    static std::unique_ptr<Map> load(const std::string& path, const BuildOptions& options = {});
    /// The same from text in memory; `source_name` names it in diagnostics.
    static std::unique_ptr<Map> from_string(std::string_view xml, const std::string& source_name = "<string>",
                                            const BuildOptions& options = {});
};

}  // namespace osmag::model
