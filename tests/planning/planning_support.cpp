#include "planning_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "osmag/costs/traversal_costs.hpp"
#include "osmag/geometry/polygon.hpp"
#include "osmag/geometry/shortest_path.hpp"
#include "osmag/io/reader.hpp"

namespace osmag::test {

namespace {
std::unique_ptr<Map> build(io::ReadResult read) {
    auto map = std::unique_ptr<Map>(new Map{std::move(read.document), std::move(read.diagnostics), {}});
    map->graph = model::AreaGraph::build(map->document, map->diagnostics);
    return map;
}

const model::LocalFrame& builder_frame() {
    static const model::LocalFrame frame(31.0, 121.0);
    return frame;
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

geometry::Site crossing_site(const std::vector<model::LocalPoint>& points) {
    const std::size_t n = points.size();
    if (n % 2 == 1) return geometry::Site::point(points[n / 2]);
    return geometry::Site::midpoint(points[n / 2 - 1], points[n / 2]);
}
}  // namespace

std::unique_ptr<Map> load_map_file(const std::string& path) { return build(io::read_file(path)); }
std::unique_ptr<Map> load_map_string(const std::string& xml) { return build(io::read_string(xml, "<test>")); }

void MapBuilder::share(double x, double y) { shared_[{std::llround(x * 1000), std::llround(y * 1000)}] = true; }

long long MapBuilder::node(double x, double y, int layer) {
    if (shared_.count({std::llround(x * 1000), std::llround(y * 1000)})) layer = -1000;
    const auto key = std::make_tuple(layer, std::llround(x * 1000), std::llround(y * 1000));
    const auto found = nodes_.find(key);
    if (found != nodes_.end()) return found->second;
    const long long id = next_node_--;
    nodes_.emplace(key, id);
    node_list_.push_back({id, {x, y}});
    return id;
}

long long MapBuilder::area(const std::vector<std::pair<double, double>>& ring, int layer, const Tags& tags) {
    std::ostringstream w;
    const long long id = next_way_--;
    w << "  <way id='" << id << "'>\n";
    std::vector<long long> ids;
    for (const auto& [x, y] : ring) ids.push_back(node(x, y, layer));
    ids.push_back(ids.front());
    for (long long n : ids) w << "    <nd ref='" << n << "'/>\n";
    w << "    <tag k='osmAG:type' v='area'/>\n";
    for (const auto& [k, v] : tags) w << "    <tag k='" << k << "' v='" << v << "'/>\n";
    w << "  </way>\n";
    ways_.push_back(w.str());
    return id;
}

long long MapBuilder::passage(std::pair<double, double> a, std::pair<double, double> b, int layer_a, int layer_b,
                              const Tags& tags) {
    std::ostringstream w;
    const long long id = next_way_--;
    w << "  <way id='" << id << "'>\n";
    w << "    <nd ref='" << node(a.first, a.second, layer_a) << "'/>\n";
    w << "    <nd ref='" << node(b.first, b.second, layer_b) << "'/>\n";
    w << "    <tag k='osmAG:type' v='passage'/>\n";
    for (const auto& [k, v] : tags) w << "    <tag k='" << k << "' v='" << v << "'/>\n";
    w << "  </way>\n";
    ways_.push_back(w.str());
    return id;
}

std::string MapBuilder::xml(bool reverse_ways) const {
    std::ostringstream o;
    o << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='test'>\n";
    o << "  <node id='-1' lat='31' lon='121' root='true'><tag k='name' v='root'/></node>\n";
    for (const auto& [id, p] : node_list_) {
        const auto geo = builder_frame().to_geo({p.first, p.second});
        o << "  <node id='" << id << "' lat='" << number(geo.lat) << "' lon='" << number(geo.lon) << "'/>\n";
    }
    if (reverse_ways)
        for (auto w = ways_.rbegin(); w != ways_.rend(); ++w) o << *w;
    else
        for (const auto& w : ways_) o << w;
    o << "</osm>\n";
    return o.str();
}

model::LocalPoint crossing_point(const model::Passage& passage) { return crossing_site(passage.points).approximate(); }

namespace {

// The checks of path_problems, leg by leg.
class PathChecker {
public:
    PathChecker(const model::AreaGraph& graph, const planning::PlanResult& result) : graph_(graph), result_(result) {}

    std::vector<std::string> run(const planning::PlacePoint& start, const planning::PlacePoint& goal) {
        const auto near = [](model::LocalPoint p, const planning::PlacePoint& q) {
            return std::hypot(p.x - q.x, p.y - q.y) <= 1e-4;
        };
        if (!near(result_.start.point, start)) problems_.push_back("the route starts far from the start");
        if (!near(result_.goal.point, goal)) problems_.push_back("the route ends far from the goal");
        if (result_.legs.empty()) return {"a found route without legs"};
        for (std::size_t k = 0; k < result_.legs.size(); ++k) {
            const auto& leg = result_.legs[k];
            const auto& area = graph_.area(leg.area);
            const std::string name = "leg " + std::to_string(k) + " in " + area.ref().str();
            if (!area.is_leaf() || !model::is_free_space(area.type)) problems_.push_back(name + ": not a free-space leaf");
            if (leg.points.empty()) {
                problems_.push_back(name + ": no points");
                continue;
            }
            check_inside(k, name);
            if (k > 0) check_join(k, name);
        }
        return problems_;
    }

private:
    const model::AreaGraph& graph_;
    const planning::PlanResult& result_;
    std::vector<std::string> problems_;
    std::map<model::AreaIndex, std::unique_ptr<geometry::PolygonShortestPaths>> polygons_;

    // A crossing the costs snapped onto a wall of the area (its midpoint was a few
    // millimetres outside, costs.crossing_point_snapped): exactly on an edge of the ring,
    // within the costs' snap distance of the passage.
    bool snapped_onto_wall(const model::Passage& passage, const geometry::Site& site, model::AreaIndex area) const {
        const auto& ring = graph_.area(area).polygon;
        bool edge = false;
        for (std::size_t i = 0; i < ring.size() && !edge; ++i) {
            const auto& u = ring[i];
            const auto& v = ring[(i + 1) % ring.size()];
            edge = (site.a == u && site.b == v) || (site.a == v && site.b == u);
        }
        if (!edge || !(site.t >= 0.0 && site.t <= 1.0)) return false;
        double distance = std::numeric_limits<double>::infinity();
        for (std::size_t k = 1; k < passage.points.size(); ++k)
            distance = std::min(distance, geometry::distance_to_segment(passage.points[k - 1], passage.points[k],
                                                                        site.approximate()));
        return distance <= costs::CostOptions{}.snap_distance;
    }

    // A leg's end on a passage: exactly on one of the passage's segments (a point of the
    // segment given by its two nodes and a parameter, or a double that lies on it), or the
    // passage's crossing point. Its rounding must be the leg's first / last point.
    geometry::Site site_on_passage(model::PassageIndex p, const geometry::Site& site, model::LocalPoint point,
                                   std::size_t leg) {
        const auto& passage = graph_.passage(p);
        if (!(site.approximate() == point))
            problems_.push_back("leg " + std::to_string(leg) + ": its end point is not its exact crossing rounded");
        if (site.is_point()) {
            const model::LocalPoint q = site.approximate();
            if (q == crossing_point(passage)) return crossing_site(passage.points);
            bool on = false;
            for (std::size_t k = 1; k < passage.points.size(); ++k)
                on = on || geometry::on_segment(passage.points[k - 1], passage.points[k], q);
            if (!on)
                problems_.push_back("leg " + std::to_string(leg) + " meets passage " + passage.ref().str() +
                                    " off the passage line");
            return geometry::Site::point(q);
        }
        bool on = site.t >= 0.0 && site.t <= 1.0;
        bool segment = false;
        for (std::size_t k = 1; k < passage.points.size(); ++k)
            segment = segment || (site.a == passage.points[k - 1] && site.b == passage.points[k]) ||
                      (site.b == passage.points[k - 1] && site.a == passage.points[k]);
        if ((!on || !segment) && !snapped_onto_wall(passage, site, result_.legs[leg].area)) {
            std::ostringstream m;
            m.precision(17);
            m << "leg " << leg << " meets passage " << passage.ref().str() << " at a point not on the passage: ("
              << site.a.x << ", " << site.a.y << ") (" << site.b.x << ", " << site.b.y << ") t " << site.t;
            for (const auto& q : passage.points) m << " node (" << q.x << ", " << q.y << ")";
            problems_.push_back(m.str());
        }
        return site;
    }

    // Leg k's points as exact sites, each segment inside the closed polygon of its area.
    void check_inside(std::size_t k, const std::string& name) {
        const auto& leg = result_.legs[k];
        auto& polygon = polygons_[leg.area];
        if (!polygon) polygon = std::make_unique<geometry::PolygonShortestPaths>(graph_.area(leg.area).polygon);
        std::vector<geometry::Site> sites;
        for (std::size_t i = 0; i < leg.points.size(); ++i) {
            const auto p = leg.points[i];
            if (i == 0 && k == 0) {
                if (!(p == result_.start.point)) problems_.push_back(name + ": does not begin at the start");
                sites.push_back(geometry::Site::point(p));
            } else if (i == 0) {
                sites.push_back(site_on_passage(leg.enter, leg.enter_site, p, k));
            } else if (i + 1 == leg.points.size() && k + 1 == result_.legs.size()) {
                if (!(p == result_.goal.point)) problems_.push_back(name + ": does not end at the goal");
                sites.push_back(geometry::Site::point(p));
            } else if (i + 1 == leg.points.size()) {
                sites.push_back(site_on_passage(leg.exit, leg.exit_site, p, k));
            } else {
                sites.push_back(geometry::Site::point(p));
            }
        }
        if (sites.size() == 1 && polygon->locate(sites[0]) == geometry::PointLocation::outside)
            problems_.push_back(name + ": its point is outside the area");
        for (std::size_t i = 1; i < sites.size(); ++i)
            if (!polygon->visible(sites[i - 1], sites[i])) {
                const auto a = sites[i - 1].approximate(), b = sites[i].approximate();
                problems_.push_back(name + ": segment " + std::to_string(i) + " of " + std::to_string(sites.size() - 1) +
                                    " leaves the area: (" + number(a.x) + ", " + number(a.y) + ") to (" + number(b.x) +
                                    ", " + number(b.y) + ")");
            }
    }

    // Leg k starts where leg k - 1 ends, through the passage that joins their areas.
    void check_join(std::size_t k, const std::string& name) {
        const auto& leg = result_.legs[k];
        const auto& before = result_.legs[k - 1];
        if (before.exit != leg.enter || leg.enter == model::no_index) {
            problems_.push_back(name + ": is not entered by the passage the previous leg leaves by");
            return;
        }
        const auto& passage = graph_.passage(leg.enter);
        const bool joins = (passage.from.target == before.area && passage.to.target == leg.area) ||
                           (passage.to.target == before.area && passage.from.target == leg.area);
        if (!joins) problems_.push_back(name + ": passage " + passage.ref().str() + " does not join the two areas");
        const auto& a = before.exit_site;
        const auto& b = leg.enter_site;
        // The costs may have snapped the crossing onto each area's wall (a passage drawn
        // a few millimetres off the shared boundary): the route steps across the doorway
        // between the two, within the snap distance of the passage each.
        const bool step_across = snapped_onto_wall(passage, a, before.area) || snapped_onto_wall(passage, b, leg.area);
        const auto gap = std::hypot(before.points.back().x - leg.points.front().x,
                                    before.points.back().y - leg.points.front().y);
        if (step_across) {
            if (!(gap <= 2 * costs::CostOptions{}.snap_distance))
                problems_.push_back(name + ": steps " + number(gap) + " m across passage " + passage.ref().str());
            return;
        }
        if (!(before.points.back() == leg.points.front()))
            problems_.push_back(name + ": does not begin where the previous leg ends");
        if (!(a.a == b.a && a.b == b.b && a.t == b.t) && !(a.is_point() && b.is_point()))
            problems_.push_back(name + ": its exact entry is not the previous leg's exact exit");
    }
};

}  // namespace

std::vector<std::string> path_problems(const model::AreaGraph& graph, const planning::PlanResult& result,
                                       const planning::PlacePoint& start, const planning::PlacePoint& goal) {
    if (!result.found) return {};
    return PathChecker(graph, result).run(start, goal);
}

planning::PlacePoint random_place(const model::AreaGraph& graph, const planning::Planner& planner, std::mt19937& random) {
    for (;;) {
        const auto& area = graph.area(graph.leaves()[random() % graph.leaves().size()]);
        if (area.polygon.size() < 3 || area.levels.empty()) continue;
        const auto u = area.polygon[random() % area.polygon.size()];
        const auto v = area.polygon[random() % area.polygon.size()];
        const planning::PlacePoint p{u.x + 0.3 * (v.x - u.x), u.y + 0.3 * (v.y - u.y), area.levels.lowest()};
        if (planner.locate(p).found) return p;
    }
}


}  // namespace osmag::test
