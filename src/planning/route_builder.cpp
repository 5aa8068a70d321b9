// A found route: legs from the search's parents, merged, refined, and the 3D path.
#include "route_builder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "refine.hpp"
#include "osmag/geometry/polyline.hpp"

namespace osmag::planning {

namespace {

/// Appends the 3D points of a leg: level changes at the middle (elevator-like) or along
/// the whole leg (stairs).
void append_leg_points(const Leg& leg, double level_enter, double level_exit, bool stairs,
                       std::vector<PathPoint>& out) {
    const auto push = [&](LocalPoint p, double z, double level) {
        PathPoint q{p.x, p.y, z, level};
        if (!out.empty() && out.back().x == q.x && out.back().y == q.y && out.back().z == q.z) return;
        out.push_back(q);
    };
    const auto& pts = leg.points;
    if (pts.empty()) return;
    const double total = geometry::polyline_length(pts);
    if (leg.z_enter == leg.z_exit) {
        for (const auto& p : pts) push(p, leg.z_enter, level_enter);
        return;
    }
    if (stairs && total > 0) {
        double run = 0.0;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            if (k > 0) run += std::hypot(pts[k].x - pts[k - 1].x, pts[k].y - pts[k - 1].y);
            const double t = run / total;
            push(pts[k], leg.z_enter + t * (leg.z_exit - leg.z_enter), t < 0.5 ? level_enter : level_exit);
        }
        return;
    }
    // Elevator-like: ride at the point halfway along the leg.
    double run = 0.0;
    bool rode = false;
    push(pts[0], leg.z_enter, level_enter);
    for (std::size_t k = 1; k < pts.size(); ++k) {
        const double step = std::hypot(pts[k].x - pts[k - 1].x, pts[k].y - pts[k - 1].y);
        if (!rode && run + step >= total / 2) {
            const double t = step > 0 ? (total / 2 - run) / step : 0.0;
            const LocalPoint mid{pts[k - 1].x + t * (pts[k].x - pts[k - 1].x),
                                 pts[k - 1].y + t * (pts[k].y - pts[k - 1].y)};
            push(mid, leg.z_enter, level_enter);
            push(mid, leg.z_exit, level_exit);
            rode = true;
        }
        push(pts[k], rode ? leg.z_exit : leg.z_enter, rode ? level_exit : level_enter);
        run += step;
    }
    if (!rode) push(pts.back(), leg.z_exit, level_exit);
}

class RouteBuilder {
public:
    RouteBuilder(const PlannerCore& core, SearchState& state, const QueryEnd& start, const QueryEnd& goal)
        : core_(core), passages_(core.passages), state_(state), start_(start), goal_(goal) {}

    /// The legs of the route the search found, from the start to the goal.
    std::vector<Leg> legs(std::uint32_t goal_node) const {
        const auto steps = walk_back(goal_node);
        // steps: start (or direct), then edges/summaries, then goal.
        std::vector<Leg> legs;
        if (steps.front().via == Via::direct) {
            legs.push_back(direct_leg());
            return legs;
        }
        const auto hops = hops_of(steps);
        legs.reserve(hops.size() + 2);
        legs.push_back(start_leg(steps.front().a));
        for (const auto& hop : hops) legs.push_back(hop_leg(hop));
        legs.push_back(goal_leg(steps.back().a));
        return legs;
    }

    /// A route may pass through a passage whose crossing point it reaches and leaves within
    /// the same area (inter-floor passages of one well can share their nodes, so such hops
    /// tie with the direct one): merge those legs, the passage is not crossed.
    /// The merged leg is the shortest path between its ends (not through the crossing point).
    std::vector<Leg> merge_within_areas(std::vector<Leg> legs) const {
        std::vector<Leg> merged;
        merged.reserve(legs.size());
        std::vector<bool> joined;
        for (auto& leg : legs) {
            if (!merged.empty() && merged.back().area == leg.area) {
                auto& before = merged.back();
                before.points.insert(before.points.end(), leg.points.begin() + (leg.points.empty() ? 0 : 1),
                                     leg.points.end());
                before.exit = leg.exit;
                before.exit_site = leg.exit_site;
                before.z_exit = leg.z_exit;
                joined.back() = true;
                continue;
            }
            merged.push_back(std::move(leg));
            joined.push_back(false);
        }
        for (std::size_t k = 0; k < merged.size(); ++k) {
            if (!joined[k]) continue;
            auto path = core_.cells.path(merged[k].area, merged[k].enter_site, merged[k].exit_site);
            if (!path.empty()) merged[k].points = std::move(path);
        }
        return merged;
    }

    /// Unrefined length from the legs, then refinement, then time and the 3D path from the
    /// final legs.
    void finish(std::vector<Leg> legs, PlanResult& result) const {
        double climbed = 0.0, length = 0.0;
        for (const auto& leg : legs) {
            climbed += std::abs(leg.z_exit - leg.z_enter);
            const double h = geometry::polyline_length(leg.points), rise = leg.z_exit - leg.z_enter;
            length += passages_.stairs[leg.area] ? std::hypot(h, rise) : h + std::abs(rise);
        }
        result.climbed_m = climbed;
        result.unrefined_length_m = length;
        if (core_.options.refine && legs.size() > 1 && core_.model->radius_m() == 0.0) refine(legs, result);
        double time = 0.0;
        for (const auto& leg : legs) {
            time += core_.model->segment_time(*core_.graph, leg.area,
                                              {geometry::polyline_length(leg.points), leg.z_exit - leg.z_enter});
            if (leg.exit != none) time += passages_.passage_seconds[leg.exit];
        }
        result.time_s = time;
        for (const auto& leg : legs) {
            if (result.areas.empty() || result.areas.back() != leg.area) result.areas.push_back(leg.area);
            if (leg.exit != none) result.passages.push_back(leg.exit);
            const double level_enter = leg.enter != none ? passages_.level[leg.enter] : start_.level;
            const double level_exit = leg.exit != none ? passages_.level[leg.exit] : goal_.level;
            append_leg_points(leg, level_enter, level_exit, passages_.stairs[leg.area] != 0, result.path);
        }
        result.length_m = geometry::polyline_length_3d(result.path);
        result.legs = std::move(legs);
    }

private:
    const PlannerCore& core_;
    const PassageGraph& passages_;
    SearchState& state_;
    const QueryEnd& start_;
    const QueryEnd& goal_;

    /// The parents from the start (or the direct link) to the goal.
    std::vector<Parent> walk_back(std::uint32_t goal_node) const {
        std::vector<Parent> steps;
        for (std::uint32_t x = goal_node;;) {
            const Parent& p = state_.parent[x];
            steps.push_back(p);
            if (p.via == Via::start || p.via == Via::direct) break;
            x = p.node;
        }
        std::reverse(steps.begin(), steps.end());
        return steps;
    }

    /// The hops between the start's and the goal's step, table entries expanded.
    std::vector<Hop> hops_of(const std::vector<Parent>& steps) const {
        std::vector<Hop> hops;
        for (std::size_t k = 1; k + 1 < steps.size(); ++k) {
            const auto& s = steps[k];
            if (s.via == Via::edge) {
                const auto& e = passages_.edges[s.a];
                const EdgeRun& run = passages_.run_of(s.node, s.a);
                hops.push_back({run.area, run.i, e.j, s.node, e.to});
            } else if (s.via == Via::summary) {
                core_.hierarchy.expand(passages_, s.a, s.b, s.c, hops);
            }
        }
        return hops;
    }

    Leg direct_leg() const {
        Leg leg;
        leg.area = start_.area;
        leg.points = *state_.direct_path;
        leg.z_enter = start_.z;
        leg.z_exit = goal_.z;
        leg.enter_site = geometry::Site::point(start_.point);
        leg.exit_site = geometry::Site::point(goal_.point);
        return leg;
    }

    /// From the start point to passage position `first` of the start area.
    Leg start_leg(std::size_t first) const {
        Leg leg;
        leg.area = start_.area;
        leg.exit = start_.table->passages[first];
        leg.points = *state_.start_join.paths[first];
        leg.enter_site = geometry::Site::point(start_.point);
        leg.exit_site = start_.table->crossing_sites[first];
        leg.z_enter = start_.z;
        leg.z_exit = passages_.z[leg.exit];
        return leg;
    }

    Leg hop_leg(const Hop& hop) const {
        const auto* t = passages_.table[hop.area];
        Leg leg;
        leg.area = hop.area;
        leg.enter = hop.enter;
        leg.exit = hop.exit;
        leg.enter_site = t->crossing_sites[hop.i];
        leg.exit_site = t->crossing_sites[hop.j];
        if (t->has_paths()) leg.points = t->path(hop.i, hop.j);
        else leg.points = core_.cells.path(hop.area, leg.enter_site, leg.exit_site, hop.i, hop.j);
        leg.z_enter = passages_.z[leg.enter];
        leg.z_exit = passages_.z[leg.exit];
        return leg;
    }

    /// From passage position `last` of the goal area to the goal point.
    Leg goal_leg(std::size_t last) const {
        Leg leg;
        leg.area = goal_.area;
        leg.enter = goal_.table->passages[last];
        leg.points = *state_.goal_join.paths[last];
        std::reverse(leg.points.begin(), leg.points.end());
        leg.enter_site = goal_.table->crossing_sites[last];
        leg.exit_site = geometry::Site::point(goal_.point);
        leg.z_enter = passages_.z[leg.enter];
        leg.z_exit = goal_.z;
        return leg;
    }

    void refine(std::vector<Leg>& legs, PlanResult& result) const {
        const auto& costs = core_.costs;
        const auto& cells = core_.cells;
        refine_corridor(
            *core_.graph, legs, [&costs](AreaIndex a) { return costs.free_space(a); },
            core_.options.funnel ? ConvexCellsOf([&cells](AreaIndex a) { return cells.cells(a); }) : ConvexCellsOf(),
            &result.refinement);
    }
};

}  // namespace

void build_route(const PlannerCore& core, SearchState& state, std::uint32_t goal_node, const QueryEnd& start,
                 const QueryEnd& goal, PlanResult& result) {
    const RouteBuilder builder(core, state, start, goal);
    builder.finish(builder.merge_within_areas(builder.legs(goal_node)), result);
}

}  // namespace osmag::planning
