// Node consolidation across merged inputs: later nodes onto earlier ones within the snap
// distance, then nodes into other inputs' walls; every snap checked to keep rings simple.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "osmag/geometry/polygon.hpp"
#include "osmag/merge/merge.hpp"
#include "osmag/model/frame.hpp"
#include "osmag/model/levels.hpp"
#include "overlap_guard.hpp"

namespace osmag::merge {
namespace {

using io::ElementId;
using model::LocalPoint;

enum class Kind { other, area, passage };

Kind kind_of(const io::Way& way) {
    const auto type = way.tag("osmAG:type");
    if (!type) return Kind::other;
    return *type == "area" ? Kind::area : *type == "passage" ? Kind::passage : Kind::other;
}

class Consolidator {
public:
    Consolidator(MergeResult& result, const SnapOptions& options) : r_(result), doc_(result.document), snap_(options.snap_m) {
        const io::Node* root = nullptr;
        for (const auto& n : doc_.nodes)
            if (n.valid_coordinates && (n.attribute("root") || (n.tag("name") && *n.tag("name") == "root"))) root = &n;
        if (!root && !doc_.nodes.empty()) root = &doc_.nodes.front();
        const model::LocalFrame frame(root ? root->lat : 0.0, root ? root->lon : 0.0);
        for (std::size_t k = 0; k < doc_.nodes.size(); ++k) {
            const auto& n = doc_.nodes[k];
            if (n.valid_coordinates) at_[n.id] = frame.to_local(n.lat, n.lon);
        }
        for (std::size_t w = 0; w < doc_.ways.size(); ++w) {
            const Kind kind = kind_of(doc_.ways[w]);
            if (kind == Kind::other) continue;
            const auto text = doc_.ways[w].tag("level");
            const auto levels = text ? model::LevelSet::parse(*text) : std::nullopt;
            for (const auto id : doc_.ways[w].nodes) {
                ways_of_[id].push_back(w);
                auto& l = levels_[id];
                if (levels) l = model::LevelSet([&] {
                        std::vector<double> v = l.values();
                        v.insert(v.end(), levels->values().begin(), levels->values().end());
                        return v;
                    }());
            }
        }
    }

    SnapReport run() {
        if (!(snap_ > 0)) return report_;
        build_node_grid();
        guard_.emplace(doc_, at_, snap_);
        merge_nodes();
        insert_into_walls();
        remove_replaced();
        doc_.reindex();
        return report_;
    }

private:
    bool eligible(const io::Node& n) const { return n.tags.empty() && at_.count(n.id) && ways_of_.count(n.id); }

    bool compatible(ElementId a, ElementId b) const {
        const auto& la = levels_.at(a);
        const auto& lb = levels_.at(b);
        return (la.empty() && lb.empty()) || la.intersects(lb);
    }

    std::pair<long long, long long> cell(LocalPoint p) const {
        return {static_cast<long long>(std::floor(p.x / snap_)), static_cast<long long>(std::floor(p.y / snap_))};
    }

    double distance(ElementId a, ElementId b) const {
        const auto p = at_.at(a), q = at_.at(b);
        return std::hypot(p.x - q.x, p.y - q.y);
    }

    // The way's node list with `from` replaced by `to` (repeats next to each other dropped),
    // or nullopt when that leaves a degenerate or non-simple way.
    std::optional<std::vector<ElementId>> replaced(const io::Way& way, ElementId from, ElementId to) const {
        std::vector<ElementId> nodes;
        for (const auto id : way.nodes) {
            const ElementId v = id == from ? to : id;
            if (nodes.empty() || nodes.back() != v) nodes.push_back(v);
        }
        return checked(way, std::move(nodes));
    }

    std::optional<std::vector<ElementId>> checked(const io::Way& way, std::vector<ElementId> nodes) const {
        if (kind_of(way) == Kind::passage) {
            if (nodes.size() < 2) return std::nullopt;
            return nodes;
        }
        if (way.closed() && (nodes.size() < 4 || nodes.front() != nodes.back())) return std::nullopt;
        geometry::Ring ring;
        for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
            if (!at_.count(nodes[k])) return nodes;  // a node without coordinates: nothing to check
            ring.push_back(at_.at(nodes[k]));
        }
        if (way.closed() && !geometry::is_simple(ring)) return std::nullopt;
        return nodes;
    }

    void refuse(ElementId node, const std::string& why) {
        ++report_.refused;
        report_.refusals.push_back("node/" + std::to_string(node) + ": " + why);
    }

    void merge_nodes() {
        for (std::size_t k = 0; k < doc_.nodes.size(); ++k) {
            const auto& n = doc_.nodes[k];
            if (r_.node_input[k] == 0 || !eligible(n)) continue;
            const auto [cx, cy] = cell(at_.at(n.id));
            std::optional<std::size_t> best;
            for (long long dx = -1; dx <= 1; ++dx)
                for (long long dy = -1; dy <= 1; ++dy)
                    for (const std::size_t m : grid_[{cx + dx, cy + dy}]) {
                        const auto& other = doc_.nodes[m];
                        if (r_.node_input[m] >= r_.node_input[k] || replaced_.count(other.id) ||
                            !compatible(n.id, other.id) || distance(n.id, other.id) > snap_)
                            continue;
                        if (!best || distance(n.id, other.id) < distance(n.id, doc_.nodes[*best].id)) best = m;
                    }
            if (best) replace(n.id, doc_.nodes[*best].id);
        }
    }

    void replace(ElementId from, ElementId to) {
        WayChanges changes;
        for (const std::size_t w : ways_of_[from]) {
            auto nodes = replaced(doc_.ways[w], from, to);
            if (!nodes) return refuse(from, "joining it to node/" + std::to_string(to) + " would break way/" +
                                                std::to_string(doc_.ways[w].id));
            changes.emplace_back(w, std::move(*nodes));
        }
        if (const auto other = guard_->new_overlap(changes))
            return refuse(from, "joining it to node/" + std::to_string(to) + " would make an area overlap way/" +
                                    std::to_string(*other));
        for (auto& [w, nodes] : changes) doc_.ways[w].nodes = std::move(nodes);
        auto& target = ways_of_[to];
        target.insert(target.end(), ways_of_[from].begin(), ways_of_[from].end());
        ways_of_[from].clear();
        replaced_[from] = to;
        ++report_.merged;
    }

    // Each remaining node within snap of another input's area edge, strictly inside it;
    // never into a door (an edge that is a passage's), which would split the door in two.
    void insert_into_walls() {
        const auto doors = door_edges();
        const auto hits = wall_hits();
        for (std::size_t w = 0; w < doc_.ways.size(); ++w) {
            io::Way& way = doc_.ways[w];
            if (kind_of(way) != Kind::area || !way.closed()) continue;
            std::vector<ElementId> nodes{way.nodes.front()};
            std::optional<ElementId> first_inserted;
            for (std::size_t k = 0; k + 1 < way.nodes.size(); ++k) {
                const ElementId u = way.nodes[k], v = way.nodes[k + 1];
                const auto hit = hits.find({w, k});
                if (hit == hits.end()) {
                    nodes.push_back(v);
                    continue;
                }
                const auto& onto = hit->second;
                if (const auto door = doors.find(std::minmax(u, v)); !onto.empty() && door != doors.end()) {
                    refuse(onto.front(), "it lies in the door of passage way/" + std::to_string(door->second) + " (way/" +
                                             std::to_string(way.id) + ")");
                } else if (!onto.empty()) {
                    if (!first_inserted) first_inserted = onto.front();
                    nodes.insert(nodes.end(), onto.begin(), onto.end());
                }
                nodes.push_back(v);
            }
            if (!first_inserted) continue;
            auto ok = checked(way, nodes);
            if (!ok) {
                refuse(*first_inserted, "inserting nodes into way/" + std::to_string(way.id) + " would make it not simple");
            } else if (const auto other = guard_->new_overlap({{w, *ok}})) {
                refuse(*first_inserted, "inserting nodes into way/" + std::to_string(way.id) +
                                            " would make it overlap way/" + std::to_string(*other));
            } else {
                report_.inserted += ok->size() - way.nodes.size();
                way.nodes = std::move(*ok);
            }
        }
    }

    // Consecutive node pairs of passages (smaller id first) → the passage's way id.
    std::map<std::pair<ElementId, ElementId>, ElementId> door_edges() const {
        std::map<std::pair<ElementId, ElementId>, ElementId> doors;
        for (const auto& way : doc_.ways)
            if (kind_of(way) == Kind::passage)
                for (std::size_t k = 0; k + 1 < way.nodes.size(); ++k) doors[std::minmax(way.nodes[k], way.nodes[k + 1])] = way.id;
        return doors;
    }

    // Per area edge (way index, index of its first node): the nodes of other inputs to
    // insert into it, in order along it. Edges are found through a coarse grid of their
    // boxes grown by the snap, so each node looks in its own cell only.
    using EdgeKey = std::pair<std::size_t, std::size_t>;
    std::map<EdgeKey, std::vector<ElementId>> wall_hits() const {
        const double size = std::max(1.0, 4 * snap_);
        const auto coarse = [&](double v) { return static_cast<long long>(std::floor(v / size)); };
        std::unordered_map<long long, std::unordered_map<long long, std::vector<EdgeKey>>> edges;
        for (std::size_t w = 0; w < doc_.ways.size(); ++w) {
            const io::Way& way = doc_.ways[w];
            if (kind_of(way) != Kind::area || !way.closed()) continue;
            for (std::size_t k = 0; k + 1 < way.nodes.size(); ++k) {
                if (!at_.count(way.nodes[k]) || !at_.count(way.nodes[k + 1])) continue;
                const LocalPoint a = at_.at(way.nodes[k]), b = at_.at(way.nodes[k + 1]);
                const long long x0 = coarse(std::min(a.x, b.x) - snap_), x1 = coarse(std::max(a.x, b.x) + snap_);
                const long long y0 = coarse(std::min(a.y, b.y) - snap_), y1 = coarse(std::max(a.y, b.y) + snap_);
                if ((x1 - x0 + 1) * (y1 - y0 + 1) > 1000000) continue;  // a wall kilometres long: skip
                for (long long x = x0; x <= x1; ++x)
                    for (long long y = y0; y <= y1; ++y) edges[x][y].emplace_back(w, k);
            }
        }
        std::map<EdgeKey, std::vector<std::pair<double, ElementId>>> found;
        for (std::size_t k = 0; k < doc_.nodes.size(); ++k) {
            const auto& n = doc_.nodes[k];
            if (!eligible(n) || replaced_.count(n.id)) continue;
            const LocalPoint p = at_.at(n.id);
            const auto column = edges.find(coarse(p.x));
            if (column == edges.end()) continue;
            const auto cell = column->second.find(coarse(p.y));
            if (cell == column->second.end()) continue;
            for (const auto& [w, e] : cell->second)
                if (const auto t = position_on_edge(k, w, e)) found[{w, e}].emplace_back(*t, n.id);
        }
        std::map<EdgeKey, std::vector<ElementId>> out;
        for (auto& [edge, hits] : found) {
            std::sort(hits.begin(), hits.end());
            for (const auto& [t, id] : hits) out[edge].push_back(id);
        }
        return out;
    }

    // Where node k lies along edge e of way w (0 < t < 1), when it is to be inserted there:
    // another input's, on a level of both ends, within snap of the edge and farther than
    // snap from both ends, not already in the way.
    std::optional<double> position_on_edge(std::size_t k, std::size_t w, std::size_t e) const {
        const auto& n = doc_.nodes[k];
        const auto& nodes = doc_.ways[w].nodes;
        const ElementId u = nodes[e], v = nodes[e + 1];
        if (r_.node_input[k] == r_.way_input[w] || n.id == u || n.id == v) return std::nullopt;
        if (!compatible(n.id, u) || !compatible(n.id, v)) return std::nullopt;
        const LocalPoint a = at_.at(u), b = at_.at(v), p = at_.at(n.id);
        const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
        if (!(length2 > 0)) return std::nullopt;
        const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2;
        if (!(t > 0 && t < 1)) return std::nullopt;
        const double off = std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / std::sqrt(length2);
        if (off > snap_ || distance(n.id, u) <= snap_ || distance(n.id, v) <= snap_) return std::nullopt;
        if (std::find(nodes.begin(), nodes.end(), n.id) != nodes.end()) return std::nullopt;
        return t;
    }

    void remove_replaced() {
        std::vector<io::Node> kept;
        std::vector<std::size_t> kept_input;
        for (std::size_t k = 0; k < doc_.nodes.size(); ++k) {
            if (replaced_.count(doc_.nodes[k].id)) continue;
            kept.push_back(std::move(doc_.nodes[k]));
            kept_input.push_back(r_.node_input[k]);
        }
        // Layout slots index the element vectors: with nodes gone they would point at the
        // wrong ones, so the merged file takes JOSM's order instead.
        if (kept.size() != doc_.nodes.size()) doc_.layout.clear();
        doc_.nodes = std::move(kept);
        r_.node_input = std::move(kept_input);
    }

    void build_node_grid() {
        for (std::size_t k = 0; k < doc_.nodes.size(); ++k)
            if (eligible(doc_.nodes[k])) grid_[cell(at_.at(doc_.nodes[k].id))].push_back(k);
    }

    MergeResult& r_;
    io::Document& doc_;
    double snap_;
    SnapReport report_;
    std::unordered_map<ElementId, LocalPoint> at_;
    std::unordered_map<ElementId, std::vector<std::size_t>> ways_of_;
    std::unordered_map<ElementId, model::LevelSet> levels_;
    std::unordered_map<ElementId, ElementId> replaced_;
    std::optional<OverlapGuard> guard_;
    std::map<std::pair<long long, long long>, std::vector<std::size_t>> grid_;
};

}  // namespace

SnapReport consolidate_nodes(MergeResult& result, const SnapOptions& options) {
    return Consolidator(result, options).run();
}

}  // namespace osmag::merge
