// A map without its inter-floor passages, for the link-floors tests (tests/merge and
// tests/cli): what link_floors must put back.
#pragma once

#include <algorithm>
#include <set>

#include "osmag/io/document.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::test {

/// The way ids of the passages whose two areas share no level.
inline std::set<io::ElementId> floor_links(const model::AreaGraph& graph) {
    std::set<io::ElementId> out;
    for (const auto& p : graph.passages())
        if (p.from.resolved() && p.to.resolved() &&
            !graph.area(p.from.target).levels.intersects(graph.area(p.to.target).levels))
            out.insert(p.way_id);
    return out;
}

/// `document` (from which `graph` was built) without those passages.
inline io::Document without_floor_links(const io::Document& document, const model::AreaGraph& graph) {
    const auto links = floor_links(graph);
    io::Document out = document;
    out.ways.erase(std::remove_if(out.ways.begin(), out.ways.end(), [&](const io::Way& w) { return links.count(w.id) > 0; }),
                   out.ways.end());
    out.layout.clear();
    out.reindex();
    return out;
}

}  // namespace osmag::test
