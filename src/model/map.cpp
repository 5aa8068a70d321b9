#include "osmag/model/map.hpp"

#include "osmag/io/reader.hpp"

namespace osmag::model {
namespace {

std::unique_ptr<Map> build(io::ReadResult read, const std::string& path, const BuildOptions& options) {
    auto map = std::make_unique<Map>();
    map->path = path;
    map->document = std::move(read.document);
    map->diagnostics = std::move(read.diagnostics);
    map->graph = AreaGraph::build(map->document, map->diagnostics, options);
    return map;
}

}  // namespace

std::unique_ptr<Map> Map::load(const std::string& path, const BuildOptions& options) {
    return build(io::read_file(path), path, options);
}

std::unique_ptr<Map> Map::from_string(std::string_view xml, const std::string& source_name,
                                      const BuildOptions& options) {
    return build(io::read_string(xml, source_name), source_name, options);
}

}  // namespace osmag::model
