// Inter-floor passages between stairs and elevator areas stacked on consecutive levels.
#include "osmag/merge/link_floors.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "osmag/geometry/boolean.hpp"
#include "osmag/geometry/polygon.hpp"
#include "osmag/model/levels.hpp"

namespace osmag::merge {
namespace {

using model::Area;
using model::AreaGraph;
using model::AreaIndex;

bool vertical_type(const Area& area) {
    return area.type == model::AreaType::stairs || area.type == model::AreaType::elevator;
}

bool named_vertical(const Area& area) {
    std::string name = area.name;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* word : {"elevator", "lift", "stair"})
        if (name.find(word) != std::string::npos) return true;
    return false;
}

class Linker {
public:
    Linker(io::Document& document, const AreaGraph& graph, const LinkOptions& options)
        : doc_(document), graph_(graph), options_(options) {
        for (const auto& area : graph.areas())
            if (area.is_leaf())
                for (const auto id : area.node_ids) areas_at_node_[id].insert(area.index);
        for (const auto& passage : graph.passages())
            if (passage.from.resolved() && passage.to.resolved())
                linked_.insert(std::minmax(passage.from.target, passage.to.target));
    }

    LinkReport run() {
        LinkReport report;
        const auto& levels = graph_.levels();
        std::set<AreaIndex> paired;
        for (std::size_t k = 0; k + 1 < levels.size(); ++k)
            for (const AreaIndex lower : vertical_on(levels[k]))
                for (const AreaIndex upper : vertical_on(levels[k + 1])) {
                    if (graph_.area(lower).type != graph_.area(upper).type || !same_shaft(lower, upper)) continue;
                    paired.insert(lower), paired.insert(upper);
                    if (linked_.count(std::minmax(lower, upper))) {
                        ++report.existing;
                    } else if (const auto wall = shared_wall(lower, upper, levels[k], levels[k + 1])) {
                        report.added.push_back(add_passage(lower, upper, *wall, levels[k + 1]));
                    } else if (const auto joined = snap_wall(lower, upper, levels[k], levels[k + 1])) {
                        report.added.push_back(add_passage(lower, upper, *joined, levels[k + 1]));
                        report.added.back().snapped = true;
                    } else {
                        report.no_shared_wall.emplace_back(lower, upper);
                    }
                }
        for (const auto& area : graph_.areas())
            if (area.is_leaf() && (vertical_type(area) || named_vertical(area)) && !paired.count(area.index) &&
                !linked_to_other_level(area.index))
                report.unpaired.push_back(area.index);
        remove_replaced();
        doc_.reindex();
        return report;
    }

private:
    std::vector<AreaIndex> vertical_on(double level) const {
        std::vector<AreaIndex> out;
        for (const AreaIndex a : graph_.areas_on_level(level)) {
            const Area& area = graph_.area(a);
            if (area.is_leaf() && vertical_type(area) && area.levels.size() == 1) out.push_back(a);
        }
        return out;
    }

    bool same_shaft(AreaIndex a, AreaIndex b) const {
        const auto overlap = geometry::intersection(graph_.area(a).polygon, graph_.area(b).polygon);
        if (!overlap.computed) return false;
        const double smaller = std::min(geometry::exact_area(graph_.area(a).polygon),
                                        geometry::exact_area(graph_.area(b).polygon));
        return smaller > 0 && overlap.area >= options_.min_overlap * smaller;
    }

    bool linked_to_other_level(AreaIndex a) const {
        for (const auto& passage : graph_.passages()) {
            const AreaIndex other = passage.other(a);
            if (other != model::no_index && !graph_.area(other).levels.intersects(graph_.area(a).levels)) return true;
        }
        return false;
    }

    // Two consecutive nodes of `lower` that are consecutive in `upper` too; of those, one
    // that no other leaf on the two levels uses, then the longest.
    std::optional<std::pair<io::ElementId, io::ElementId>> shared_wall(AreaIndex lower, AreaIndex upper, double level0,
                                                                       double level1) const {
        const Area& a = graph_.area(lower);
        const Area& b = graph_.area(upper);
        std::set<std::pair<io::ElementId, io::ElementId>> upper_edges;
        for (std::size_t k = 0; k < b.node_ids.size(); ++k)
            upper_edges.insert(std::minmax(b.node_ids[k], b.node_ids[(k + 1) % b.node_ids.size()]));
        std::optional<std::pair<io::ElementId, io::ElementId>> best;
        std::pair<bool, double> best_score{false, 0.0};
        for (std::size_t k = 0; k < a.node_ids.size() && a.polygon.size() == a.node_ids.size(); ++k) {
            const std::size_t next = (k + 1) % a.node_ids.size();
            const auto edge = std::make_pair(a.node_ids[k], a.node_ids[next]);
            if (!upper_edges.count(std::minmax(edge.first, edge.second))) continue;
            const bool alone = only_these(edge.first, lower, upper, level0, level1) &&
                               only_these(edge.second, lower, upper, level0, level1);
            const double length = std::hypot(a.polygon[next].x - a.polygon[k].x, a.polygon[next].y - a.polygon[k].y);
            const std::pair<bool, double> score{alone, length};
            if (!best || score > best_score) best = edge, best_score = score;
        }
        return best;
    }

    // No shared wall: a wall of `lower` and one of `upper`, each used by no other leaf on
    // the two levels, whose ends lie within snap_m of each other; the upper wall's nodes
    // are replaced by the lower's. The longest such wall, if the upper ring stays simple.
    std::optional<std::pair<io::ElementId, io::ElementId>> snap_wall(AreaIndex lower, AreaIndex upper, double level0,
                                                                     double level1) {
        const Area& a = graph_.area(lower);
        const Area& b = graph_.area(upper);
        if (!(options_.snap_m > 0) || a.polygon.size() != a.node_ids.size() || b.polygon.size() != b.node_ids.size())
            return std::nullopt;
        const auto near = [&](model::LocalPoint p, model::LocalPoint q) {
            return std::hypot(p.x - q.x, p.y - q.y) <= options_.snap_m;
        };
        const auto alone = [&](io::ElementId id) { return only_these(id, lower, upper, level0, level1); };
        std::optional<std::pair<std::size_t, std::size_t>> best;  // edge k of a, edge m of b
        double best_length = 0;
        for (std::size_t k = 0; k < a.node_ids.size(); ++k) {
            const std::size_t k1 = (k + 1) % a.node_ids.size();
            if (!alone(a.node_ids[k]) || !alone(a.node_ids[k1])) continue;
            for (std::size_t m = 0; m < b.node_ids.size(); ++m) {
                const std::size_t m1 = (m + 1) % b.node_ids.size();
                if (!alone(b.node_ids[m]) || !alone(b.node_ids[m1])) continue;
                if (!near(a.polygon[k], b.polygon[m]) || !near(a.polygon[k1], b.polygon[m1])) continue;
                const double length = std::hypot(a.polygon[k1].x - a.polygon[k].x, a.polygon[k1].y - a.polygon[k].y);
                if (length > 2 * options_.snap_m && (!best || length > best_length)) best = {{k, m}}, best_length = length;
            }
        }
        if (!best) return std::nullopt;
        const auto [k, m] = *best;
        const std::size_t k1 = (k + 1) % a.node_ids.size(), m1 = (m + 1) % b.node_ids.size();
        geometry::Ring moved = b.polygon;
        moved[m] = a.polygon[k], moved[m1] = a.polygon[k1];
        if (!geometry::is_simple(moved)) return std::nullopt;
        replace_node(b.node_ids[m], a.node_ids[k]);
        replace_node(b.node_ids[m1], a.node_ids[k1]);
        return std::make_pair(a.node_ids[k], a.node_ids[k1]);
    }

    void replace_node(io::ElementId from, io::ElementId to) {
        if (from == to) return;
        for (auto& way : doc_.ways) std::replace(way.nodes.begin(), way.nodes.end(), from, to);
        replaced_.insert(from);
    }

    void remove_replaced() {
        if (replaced_.empty()) return;
        doc_.nodes.erase(std::remove_if(doc_.nodes.begin(), doc_.nodes.end(),
                                        [&](const io::Node& n) { return replaced_.count(n.id) && n.tags.empty(); }),
                         doc_.nodes.end());
        doc_.layout.clear();  // layout slots index the element vectors, which changed
    }

    bool only_these(io::ElementId node, AreaIndex a, AreaIndex b, double level0, double level1) const {
        const auto found = areas_at_node_.find(node);
        if (found == areas_at_node_.end()) return true;
        for (const AreaIndex other : found->second) {
            if (other == a || other == b) continue;
            const auto& levels = graph_.area(other).levels;
            if (levels.contains(level0) || levels.contains(level1)) return false;
        }
        return true;
    }

    std::string reference(AreaIndex a) const {
        const Area& area = graph_.area(a);
        if (!area.osmag_id.empty() && graph_.find_areas_by_osmag_id(area.osmag_id).size() == 1) return area.osmag_id;
        return std::to_string(area.way_id);
    }

    FloorLink add_passage(AreaIndex lower, AreaIndex upper, std::pair<io::ElementId, io::ElementId> wall, double level) {
        io::Way way;
        way.id = doc_.fresh_id();
        way.nodes = {wall.first, wall.second};
        way.set_tag("osmAG:type", "passage");
        const std::string from = reference(lower), to = reference(upper);
        if (from == graph_.area(lower).osmag_id && to == graph_.area(upper).osmag_id)
            way.set_tag("osmAG:id", from + "-" + to);
        way.set_tag("osmAG:from", from);
        way.set_tag("osmAG:to", to);
        way.set_tag("level", model::level_to_string(level));
        if (const auto height = doc_.ways[graph_.area(upper).way].tag("height")) way.set_tag("height", *height);
        FloorLink link{lower, upper, way.id, {wall.first, wall.second}};
        doc_.add_way(std::move(way));
        return link;
    }

    io::Document& doc_;
    const AreaGraph& graph_;
    const LinkOptions& options_;
    std::map<io::ElementId, std::set<AreaIndex>> areas_at_node_;
    std::set<std::pair<AreaIndex, AreaIndex>> linked_;
    std::set<io::ElementId> replaced_;
};

}  // namespace

LinkReport link_floors(io::Document& document, const model::AreaGraph& graph, const LinkOptions& options) {
    return Linker(document, graph, options).run();
}

}  // namespace osmag::merge
