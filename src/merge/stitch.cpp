// osmag merge --stitch: passages on the walls that pieces share once their nodes are
// consolidated, by the same rules as `osmag passages --suggest`.
#include <unordered_map>

#include "osmag/merge/merge.hpp"
#include "osmag/passages/shared_boundaries.hpp"

namespace osmag::merge {

StitchReport stitch_seams(MergeResult& result, passages::SuggestOptions options) {
    io::Document& document = result.document;
    StitchReport report;
    report.graph = std::make_unique<model::AreaGraph>(model::AreaGraph::build(document, report.build_diagnostics));
    const model::AreaGraph& graph = *report.graph;
    std::unordered_map<io::ElementId, std::size_t> input_of_way;
    for (std::size_t w = 0; w < document.ways.size(); ++w) input_of_way.emplace(document.ways[w].id, result.way_input[w]);
    const auto input_of = [&](model::AreaIndex a) { return input_of_way.at(graph.area(a).way_id); };
    const auto user_filter = std::move(options.accept_pair);
    options.accept_pair = [&](model::AreaIndex a, model::AreaIndex b) {
        return input_of(a) != input_of(b) && (!user_filter || user_filter(a, b));
    };
    const std::size_t old_nodes = document.nodes.size(), old_ways = document.ways.size();
    report.suggested = passages::suggest_passages(document, graph, passages::analyse(graph), options);
    // New ways and nodes are appended: they belong to the input of the pair's first area.
    std::unordered_map<io::ElementId, std::size_t> input_of_new;
    for (const auto& added : report.suggested.passages) {
        input_of_new[added.way_id] = input_of(added.first);
        for (const auto node : added.nodes) input_of_new.emplace(node, input_of(added.first));
    }
    for (std::size_t w = old_ways; w < document.ways.size(); ++w)
        result.way_input.push_back(input_of_new.count(document.ways[w].id) ? input_of_new.at(document.ways[w].id) : 0);
    for (std::size_t n = old_nodes; n < document.nodes.size(); ++n)
        result.node_input.push_back(input_of_new.count(document.nodes[n].id) ? input_of_new.at(document.nodes[n].id) : 0);
    return report;
}

}  // namespace osmag::merge
