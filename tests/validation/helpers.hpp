// Loading a map and validating it, for the validation tests.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "osmag/io/reader.hpp"
#include "osmag/model/area_graph.hpp"
#include "osmag/validation/validator.hpp"

namespace osmag::test {

struct Validated {
    io::Document document;
    Diagnostics load;
    model::AreaGraph graph;
    Diagnostics diagnostics;
};

inline std::unique_ptr<Validated> validate_file(const std::string& path,
                                                const validation::ValidationOptions& options = {}) {
    auto read = io::read_file(path);
    auto result = std::unique_ptr<Validated>(new Validated{std::move(read.document), std::move(read.diagnostics), {}, {}});
    result->graph = model::AreaGraph::build(result->document, result->load);
    result->diagnostics = validation::validate(result->graph, result->load, options);
    return result;
}

inline std::map<std::string, std::size_t> code_counts(const Diagnostics& diagnostics) {
    std::map<std::string, std::size_t> counts;
    for (const auto& d : diagnostics) ++counts[d.code];
    return counts;
}

inline std::vector<const Diagnostic*> with_code(const Diagnostics& diagnostics, const std::string& code) {
    std::vector<const Diagnostic*> found;
    for (const auto& d : diagnostics)
        if (d.code == code) found.push_back(&d);
    return found;
}

}  // namespace osmag::test
