// area.near_duplicate_node: distinct nodes of two areas on a common level that lie within
// the duplicate tolerance of each other. Neighbouring areas should share one node; two
// nodes a fraction of a millimetre apart leave a sliver or a gap that no exact predicate
// forgives (JOSM reports them as duplicated nodes).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "checks.hpp"

namespace osmag::validation::detail {
namespace {

struct Vertex {
    geometry::LocalPoint point;
    io::ElementId node;
    model::AreaIndex area;
};

struct CellHash {
    std::size_t operator()(const std::pair<long long, long long>& cell) const noexcept {
        return std::hash<long long>()(cell.first) * 1000003u ^ std::hash<long long>()(cell.second);
    }
};

bool share_level(const model::Area& a, const model::Area& b) {
    return a.levels.empty() || b.levels.empty() || a.levels.intersects(b.levels);
}

}  // namespace

void check_near_duplicate_nodes(Context& c) {
    const double tolerance = c.options.duplicate_tolerance_m;
    if (!c.on("area.near_duplicate_node") || !(tolerance > 0.0)) return;
    const auto& graph = c.graph;

    std::vector<Vertex> vertices;
    for (const auto& area : graph.areas()) {
        for (const io::ElementId node : area.node_ids) {
            if (const auto p = graph.node_point(node)) vertices.push_back({*p, node, area.index});
        }
    }
    // Hash grid with cells of the tolerance: close pairs are in neighbouring cells.
    // O(n) expected for maps whose vertices are not all within one tolerance.
    std::unordered_map<std::pair<long long, long long>, std::vector<std::size_t>, CellHash> cells;
    auto cell_of = [tolerance](const geometry::LocalPoint& p) {
        return std::make_pair(static_cast<long long>(std::floor(p.x / tolerance)),
                              static_cast<long long>(std::floor(p.y / tolerance)));
    };
    for (std::size_t i = 0; i < vertices.size(); ++i) cells[cell_of(vertices[i].point)].push_back(i);

    // One diagnostic per node pair, with the first pair of areas that makes it a problem.
    std::map<std::pair<io::ElementId, io::ElementId>, std::pair<std::size_t, std::size_t>> found;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vertex& v = vertices[i];
        const auto [cx, cy] = cell_of(v.point);
        for (long long dx = -1; dx <= 1; ++dx) {
            for (long long dy = -1; dy <= 1; ++dy) {
                const auto it = cells.find({cx + dx, cy + dy});
                if (it == cells.end()) continue;
                for (const std::size_t j : it->second) {
                    if (j <= i) continue;
                    const Vertex& u = vertices[j];
                    if (u.node == v.node || u.area == v.area) continue;
                    if (std::hypot(u.point.x - v.point.x, u.point.y - v.point.y) > tolerance) continue;
                    const auto& a = graph.area(v.area);
                    const auto& b = graph.area(u.area);
                    if (!share_level(a, b) || c.is_ancestor(v.area, u.area) || c.is_ancestor(u.area, v.area)) continue;
                    const auto key = std::minmax(v.node, u.node);
                    found.emplace(std::make_pair(key.first, key.second), std::make_pair(i, j));
                }
            }
        }
    }
    for (const auto& [nodes, pair] : found) {
        const Vertex& v = vertices[pair.first];
        const Vertex& u = vertices[pair.second];
        const double distance = std::hypot(u.point.x - v.point.x, u.point.y - v.point.y);
        const auto& a = graph.area(v.area);
        auto d = c.make("area.near_duplicate_node", Severity::warning,
                        "nodes " + node_ref(v.node) + " and " + node_ref(u.node) + " are " + metres(distance) +
                            " apart: " + c.describe_area(v.area) + " and " + c.describe_area(u.area) +
                            " should share one node there (merge them)",
                        {node_ref(v.node), node_ref(u.node), c.area_ref(v.area), c.area_ref(u.area)},
                        std::min(a.line, graph.area(u.area).line));
        d.location = Location{v.point.x, v.point.y, a.level_text};
        d.values.emplace_back("distance_m", distance);
        d.shapes.push_back(line_shape({v.point, u.point}));
        c.add(std::move(d));
    }
}

}  // namespace osmag::validation::detail
