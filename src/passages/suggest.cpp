// Suggested passages: one new passage way per chosen wall, its two nodes made vertices of
// both area polygons. Edits are planned on the unchanged geometry first (edge indices of
// the original rings), then applied to each way once, so insertions never interfere.
#include "osmag/passages/suggest.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "osmag/geometry/kernel.hpp"
#include "osmag/geometry/polygon.hpp"
#include "shape.hpp"

namespace osmag::passages {
namespace {

using geometry::collinear;
using geometry::Ring;

std::optional<std::size_t> vertex_at(const detail::AreaShape& shape, LocalPoint p) {
    for (std::size_t k = 0; k < shape.ring.size(); ++k)
        if (shape.ring[k] == p) return k;
    return std::nullopt;
}

bool kind_matches(const std::string& kind, const model::Area& area, const io::Document& document) {
    if (kind == "*" || kind == area.type_text) return true;
    const auto indoor = document.ways[area.way].tag("indoor");
    return indoor && *indoor == kind;
}

bool pair_matches(const std::vector<std::string>& between, const model::Area& a, const model::Area& b,
                  const io::Document& document) {
    if (between.empty()) return true;
    const std::string& x = between[0];
    const std::string& y = between.size() > 1 ? between[1] : std::string("*");
    return (kind_matches(x, a, document) && kind_matches(y, b, document)) ||
           (kind_matches(x, b, document) && kind_matches(y, a, document));
}

// The reference text the map already uses for `area`, checked to resolve back to it.
std::string reference_to(const model::AreaGraph& graph, const model::Area& area) {
    const auto resolves = [&](const std::string& text) {
        return !text.empty() && graph.resolve(text, area.levels).target == area.index;
    };
    if (resolves(area.osmag_id)) return area.osmag_id;
    const auto& stats = graph.reference_stats();
    if (stats.name > stats.way_id && stats.name > stats.osmag_id && resolves(area.name)) return area.name;
    return std::to_string(area.way_id);
}

// Parameter of p along [a, b] (0 at a, 1 at b), for ordering insertions on one edge.
double parameter(LocalPoint a, LocalPoint b, LocalPoint p) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
}

struct Insertion {
    std::size_t edge;
    double t;
    io::ElementId node;
    friend bool operator<(const Insertion& x, const Insertion& y) {
        return std::tie(x.edge, x.t, x.node) < std::tie(y.edge, y.t, y.node);
    }
};

// A point a passage end or an opening needs on both boundaries, with its node.
struct Required {
    LocalPoint point;     ///< where the node is (after WGS84 rounding for new ones)
    LocalPoint ideal;     ///< where it was meant to be (on the segment's line)
    io::ElementId node;
};

// The edge of `shape` to insert `r` into: the one containing it exactly, or, for a new
// node that rounding moved off the line, the edge along the segment's line whose span
// holds the point it was meant to be at.
std::optional<std::size_t> edge_for(const detail::AreaShape& shape, const Required& r, LocalPoint from, LocalPoint to) {
    const std::size_t n = shape.ring.size();
    for (std::size_t j = 0; j < n; ++j) {
        const LocalPoint a = shape.ring[j], b = shape.ring[(j + 1) % n];
        if (r.point == r.ideal) {
            if (geometry::on_segment(a, b, r.point) && r.point != a && r.point != b) return j;
            continue;
        }
        if (!collinear(from, to, a) || !collinear(from, to, b)) continue;
        const double t = parameter(a, b, r.ideal);
        if (t > 0.0 && t < 1.0) return j;
    }
    return std::nullopt;
}

// True when an edge of the polyline `points` (closed: also last → first) runs along a
// stretch of positive length of [from, to]. Exact.
bool runs_along_segment(const std::vector<LocalPoint>& points, bool closed, LocalPoint from, LocalPoint to) {
    const std::size_t n = points.size();
    const bool use_x = from.x != to.x;
    const auto key = [use_x](LocalPoint p) { return use_x ? p.x : p.y; };
    const double lo = std::min(key(from), key(to)), hi = std::max(key(from), key(to));
    for (std::size_t j = 0; j + (closed ? 0 : 1) < n; ++j) {
        const LocalPoint a = points[j], b = points[(j + 1) % n];
        if (a == b || !collinear(from, to, a) || !collinear(from, to, b)) continue;
        if (std::max(lo, std::min(key(a), key(b))) < std::min(hi, std::max(key(a), key(b)))) return true;
    }
    return false;
}

}  // namespace

std::optional<std::vector<std::string>> parse_between(const std::string& text) {
    std::vector<std::string> kinds;
    std::string current;
    for (const char c : text + ",") {
        if (c != ',') {
            current += c;
            continue;
        }
        const auto begin = current.find_first_not_of(" \t"), end = current.find_last_not_of(" \t");
        if (begin == std::string::npos) return std::nullopt;
        kinds.push_back(current.substr(begin, end - begin + 1));
        current.clear();
    }
    if (kinds.empty() || kinds.size() > 2) return std::nullopt;
    if (kinds.size() == 1) kinds.push_back("*");
    return kinds;
}

namespace {

// One suggest_passages call: walls chosen pair by pair, the edits planned on the unchanged
// rings, then applied way by way.
class Suggester {
public:
    Suggester(io::Document& document, const model::AreaGraph& graph, const SuggestOptions& options)
        : document_(document), graph_(graph), options_(options) {}

    SuggestReport run(const SharedBoundaries& analysis) {
        for (const auto& pair : analysis.pairs)
            for (const auto& run : pair.runs)
                if (run.is_wall()) suggest_on_wall(pair, run);
        for (auto& [way_index, planned] : insertions_) apply_insertions(way_index, planned);
        for (auto& node : new_nodes_) document_.add_node(std::move(node));
        for (auto& way : new_ways_) document_.add_way(std::move(way));
        document_.reindex();
        return std::move(report_);
    }

private:
    struct Ends {
        Required first, second;  ///< the new passage's two nodes
    };

    const detail::AreaShape& shape_of(AreaIndex index) {
        auto it = shapes_.find(index);
        if (it == shapes_.end()) it = shapes_.emplace(index, detail::make_shape(graph_, index)).first;
        return it->second;
    }

    // The way must still be the one the graph was built from, closed, its nodes in place.
    bool editable(AreaIndex index) {
        const auto& area = graph_.area(index);
        const auto& shape = shape_of(index);
        if (!area.closed || !shape.usable || area.way >= document_.ways.size()) return false;
        const auto& way = document_.ways[area.way];
        if (way.id != area.way_id) return false;
        for (std::size_t k = 0; k < shape.nodes.size(); ++k)
            if (shape.positions[k] + 1 >= way.nodes.size() || way.nodes[shape.positions[k]] != shape.nodes[k])
                return false;
        return true;
    }

    // The node the boundary of either area of the pair has at p, if any.
    std::optional<io::ElementId> existing(const AreaPair& pair, LocalPoint p) {
        const auto& shape_a = shape_of(pair.first);
        const auto& shape_b = shape_of(pair.second);
        if (const auto k = vertex_at(shape_a, p)) return shape_a.nodes[*k];
        if (const auto k = vertex_at(shape_b, p)) return shape_b.nodes[*k];
        return std::nullopt;
    }

    // One passage per wall, on its longest straight segment.
    void suggest_on_wall(const AreaPair& pair, const SharedRun& run) {
        std::size_t longest = run.first_segment;
        for (std::size_t k = run.first_segment; k < run.first_segment + run.segment_count; ++k)
            if (pair.segments[k].length > pair.segments[longest].length) longest = k;
        const SharedSegment& segment = pair.segments[longest];
        if (!pair_matches(options_.between, graph_.area(pair.first), graph_.area(pair.second), document_) ||
            (options_.accept_pair && !options_.accept_pair(pair.first, pair.second))) {
            ++report_.skipped_filter;
            return;
        }
        if (segment.length < options_.min_width) {
            ++report_.skipped_short;
            return;
        }
        if (!editable(pair.first) || !editable(pair.second)) return;
        std::vector<AreaIndex> involved{pair.first, pair.second};
        const bool opening = options_.door_width && *options_.door_width > 0.0 &&
                             *options_.door_width < segment.length && opening_fits(pair, segment, involved);
        const auto f = existing(pair, segment.from), t = existing(pair, segment.to);
        if (!f || !t) return;  // unreachable: shared stretches end at input vertices
        Ends ends{{segment.from, segment.from, *f}, {segment.to, segment.to, *t}};
        std::vector<Required> required;  // along the segment
        if (opening) required = opening_points(pair, segment, involved, ends);
        else required = {ends.first, ends.second};
        for (const AreaIndex index : involved) plan_insertions(index, required, segment);
        add_passage_way(pair, ends);
    }

    // With an opening, every area whose boundary runs along this wall (the two neighbours,
    // and e.g. an outline or another level drawn on the same nodes) gets every vertex any
    // of them has on it, and the new nodes: the slightly rounded opening nodes then leave
    // them all with identical edges along the wall. False (the door is the whole wall,
    // `involved` the pair) when one of them cannot be edited or a declared passage runs
    // along the wall.
    bool opening_fits(const AreaPair& pair, const SharedSegment& segment, std::vector<AreaIndex>& involved) {
        bool opening = true;
        const geometry::Box box{std::min(segment.from.x, segment.to.x), std::min(segment.from.y, segment.to.y),
                                std::max(segment.from.x, segment.to.x), std::max(segment.from.y, segment.to.y)};
        for (const auto& other : graph_.areas()) {
            if (other.index == pair.first || other.index == pair.second) continue;
            const auto& shape = shape_of(other.index);
            if (!shape.usable || !shape.box.intersects(box)) continue;
            if (!runs_along_segment(shape.ring, true, segment.from, segment.to)) continue;
            involved.push_back(other.index);
            if (!editable(other.index)) opening = false;
        }
        // A declared passage along the wall (of another pair: a vertical link, a door to a
        // parent) would no longer lie on the kinked edges: keep it exact.
        for (const auto& passage : graph_.passages())
            if (opening && runs_along_segment(passage.points, false, segment.from, segment.to)) opening = false;
        if (!opening) {
            involved.resize(2);
            ++report_.openings_widened;
        }
        return opening;
    }

    // The points an opening of options_.door_width centred on the segment needs on every
    // involved boundary; `ends` become the opening's two nodes (new ones where no vertex is).
    std::vector<Required> opening_points(const AreaPair& pair, const SharedSegment& segment,
                                         const std::vector<AreaIndex>& involved, Ends& ends) {
        std::vector<Required> required;
        for (const AreaIndex index : involved) {
            const auto& shape = shape_of(index);
            for (std::size_t k = 0; k < shape.ring.size(); ++k)
                if (geometry::on_segment(segment.from, segment.to, shape.ring[k]))
                    required.push_back({shape.ring[k], shape.ring[k], shape.nodes[k]});
        }
        const double t = (segment.length - *options_.door_width) / (2.0 * segment.length);
        const geometry::ExactPoint f(segment.from.x, segment.from.y), g(segment.to.x, segment.to.y);
        for (const double s : {t, 1.0 - t}) {
            const geometry::ExactPoint m = f + (g - f) * s;
            const LocalPoint ideal{CGAL::to_double(m.x()), CGAL::to_double(m.y())};
            const auto geo = graph_.frame().to_geo(ideal);
            const LocalPoint placed = graph_.frame().to_local(geo.lat, geo.lon);
            Required r{placed, ideal, 0};
            if (const auto id = existing(pair, placed)) {
                r.node = *id;
                r.ideal = placed;
            } else {
                io::Node node;
                node.id = document_.fresh_id();
                node.lat = geo.lat;
                node.lon = geo.lon;
                new_nodes_.push_back(node);
                r.node = node.id;
                ++report_.nodes_created;
            }
            required.push_back(r);
            (s == t ? ends.first : ends.second) = r;
        }
        return required;
    }

    void plan_insertions(AreaIndex index, const std::vector<Required>& required, const SharedSegment& segment) {
        const auto& shape = shape_of(index);
        auto& planned = insertions_[graph_.area(index).way];
        for (const auto& r : required) {
            if (vertex_at(shape, r.point)) continue;
            const auto edge = edge_for(shape, r, segment.from, segment.to);
            if (!edge) continue;
            const LocalPoint p = shape.ring[*edge], q = shape.ring[(*edge + 1) % shape.ring.size()];
            planned.push_back({*edge, parameter(p, q, r.ideal), r.node});
        }
    }

    void add_passage_way(const AreaPair& pair, const Ends& ends) {
        io::Way way;
        way.id = document_.fresh_id();
        way.nodes = {ends.first.node, ends.second.node};
        way.set_tag("osmAG:type", "passage");
        way.set_tag("osmAG:from", reference_to(graph_, graph_.area(pair.first)));
        way.set_tag("osmAG:to", reference_to(graph_, graph_.area(pair.second)));
        way.set_tag("level", pair.levels.str());
        way.set_tag("osmAG:suggested", "yes");
        new_ways_.push_back(way);

        SuggestedPassage suggested;
        suggested.way_id = way.id;
        suggested.first = pair.first;
        suggested.second = pair.second;
        suggested.nodes = way.nodes;
        suggested.from = ends.first.point;
        suggested.to = ends.second.point;
        suggested.width =
            std::hypot(ends.second.point.x - ends.first.point.x, ends.second.point.y - ends.first.point.y);
        suggested.level = pair.levels.str();
        report_.passages.push_back(suggested);
    }

    // The planned nodes go into the way, each before the vertex that ends its edge.
    void apply_insertions(std::size_t way_index, std::vector<Insertion>& planned) {
        if (planned.empty()) return;
        std::sort(planned.begin(), planned.end());
        planned.erase(std::unique(planned.begin(), planned.end(),
                                  [](const Insertion& x, const Insertion& y) {
                                      return x.edge == y.edge && x.node == y.node;
                                  }),
                      planned.end());
        const auto index = graph_.find_area_by_way(document_.ways[way_index].id);
        const auto& shape = shape_of(*index);
        auto& way = document_.ways[way_index];
        const std::size_t n = shape.ring.size();
        // Edge j ends at vertex j + 1 (the closing node for the last edge): insert before it.
        std::map<std::size_t, std::vector<io::ElementId>> before;
        for (const auto& insertion : planned) {
            const std::size_t position =
                insertion.edge + 1 < n ? shape.positions[insertion.edge + 1] : way.nodes.size() - 1;
            before[position].push_back(insertion.node);
        }
        std::vector<io::ElementId> nodes;
        nodes.reserve(way.nodes.size() + planned.size());
        for (std::size_t k = 0; k < way.nodes.size(); ++k) {
            if (const auto it = before.find(k); it != before.end())
                nodes.insert(nodes.end(), it->second.begin(), it->second.end());
            nodes.push_back(way.nodes[k]);
        }
        report_.nodes_inserted += nodes.size() - way.nodes.size();
        way.nodes = std::move(nodes);
    }

    io::Document& document_;
    const model::AreaGraph& graph_;
    const SuggestOptions& options_;
    SuggestReport report_;
    std::map<AreaIndex, detail::AreaShape> shapes_;
    std::map<std::size_t, std::vector<Insertion>> insertions_;  // by way index
    std::vector<io::Node> new_nodes_;
    std::vector<io::Way> new_ways_;
};

}  // namespace

SuggestReport suggest_passages(io::Document& document, const model::AreaGraph& graph,
                               const SharedBoundaries& analysis, const SuggestOptions& options) {
    return Suggester(document, graph, options).run(analysis);
}

}  // namespace osmag::passages
