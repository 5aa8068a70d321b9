// osmag merge --building: a structure area over the merged floors, so that the floors of
// one building are children of its outline, as the format wants.
#include <CGAL/convex_hull_2.h>

#include <map>
#include <set>
#include <stdexcept>

#include "osmag/geometry/kernel.hpp"
#include "osmag/merge/merge.hpp"

namespace osmag::merge {
namespace {

bool is_floor(const model::Area& area) {
    return area.type == model::AreaType::structure && area.parent_ref.text.empty() && !area.levels.empty() &&
           area.closed && area.polygon.size() == area.node_ids.size();
}

std::string unique_osmag_id(const model::AreaGraph& graph, const std::string& name) {
    std::set<std::string> taken;
    for (const auto& a : graph.areas()) taken.insert(a.osmag_id);
    for (const auto& p : graph.passages()) taken.insert(p.osmag_id);
    std::string id = name;
    for (int k = 2; taken.count(id); ++k) id = name + "-" + std::to_string(k);
    return id;
}

}  // namespace

BuildingReport add_building(io::Document& document, const model::AreaGraph& graph, const std::string& name) {
    if (name.empty()) throw std::invalid_argument("the building needs a name");
    BuildingReport report;
    std::vector<geometry::Point> points;
    std::map<std::pair<double, double>, io::ElementId> node_at;  // the first node at each position
    std::vector<double> levels;
    std::vector<std::size_t> floor_ways;
    for (const auto& area : graph.areas()) {
        if (!is_floor(area)) continue;
        report.floors.push_back(area.way_id);
        floor_ways.push_back(area.way);
        levels.insert(levels.end(), area.levels.values().begin(), area.levels.values().end());
        for (std::size_t k = 0; k < area.polygon.size(); ++k) {
            points.emplace_back(area.polygon[k].x, area.polygon[k].y);
            node_at.emplace(std::make_pair(area.polygon[k].x, area.polygon[k].y), area.node_ids[k]);
        }
    }
    if (report.floors.empty())
        throw std::invalid_argument("no floor to put under building '" + name +
                                    "': no structure area has a level and no osmAG:parent");
    std::vector<geometry::Point> hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));  // counter-clockwise
    if (hull.size() < 3)
        throw std::invalid_argument("the floors of building '" + name + "' lie on one line: no outline");
    report.osmag_id = unique_osmag_id(graph, name);
    io::Way building;
    building.id = document.fresh_id();
    for (const auto& p : hull) building.nodes.push_back(node_at.at({p.x(), p.y()}));
    building.nodes.push_back(building.nodes.front());
    building.set_tag("osmAG:type", "area");
    building.set_tag("osmAG:areaType", "structure");
    building.set_tag("osmAG:id", report.osmag_id);
    building.set_tag("name", name);
    building.set_tag("level", model::LevelSet(levels).str());
    report.way_id = building.id;
    for (const std::size_t w : floor_ways) document.ways[w].set_tag("osmAG:parent", report.osmag_id);
    document.add_way(std::move(building));
    document.reindex();
    return report;
}

}  // namespace osmag::merge
