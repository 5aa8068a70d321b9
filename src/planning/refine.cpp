// Path refinement: coordinate descent over the crossing parameters of the corridor.
//
// Simple polygons are CAT(0): the geodesic distance between points moving on two segments
// is jointly convex, so the corridor length is convex in the crossing parameters and a
// one-dimensional search per passage, repeated, converges. Crossing points must lie exactly
// on their passage (the checker and the exact visibility tests demand it), which a point
// constructed in doubles does only on axis-parallel passages; elsewhere the candidates are
// the points that are exactly on it.
#include "refine.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "osmag/geometry/polygon.hpp"

namespace osmag::planning {

namespace {

using geometry::Site;

struct Crossing {
    PassageIndex passage = model::no_index;
    LocalPoint a, b;        // passage end nodes
    bool movable = false;   // a two-node passage
    bool axis_parallel = false;
    Site site;              // current crossing
};

Site midpoint_site(const model::Passage& p) {
    const std::size_t n = p.points.size();
    if (n % 2 == 1) return Site::point(p.points[n / 2]);
    return Site::midpoint(p.points[n / 2 - 1], p.points[n / 2]);
}

}  // namespace

std::size_t refine_corridor(const model::AreaGraph& graph, std::vector<Leg>& legs, const PolygonOf& polygon_of) {
    const std::size_t k = legs.size();
    if (k < 2) return 0;
    constexpr double infinity = std::numeric_limits<double>::infinity();
    // Ends: start, crossings 1..k-1, goal.
    std::vector<Site> ends(k + 1);
    std::vector<Crossing> crossings(k + 1);
    ends[0] = Site::point(legs.front().points.front());
    ends[k] = Site::point(legs.back().points.back());
    for (std::size_t m = 1; m < k; ++m) {
        const auto& p = graph.passage(legs[m].enter);
        auto& c = crossings[m];
        c.passage = p.index;
        c.site = midpoint_site(p);
        if (!(c.site.approximate() == legs[m].points.front())) c.site = Site::point(legs[m].points.front());
        if (p.points.size() == 2 && !(p.points[0] == p.points[1])) {
            c.movable = true;
            c.a = p.points[0];
            c.b = p.points[1];
            c.axis_parallel = c.a.x == c.b.x || c.a.y == c.b.y;
        }
        ends[m] = c.site;
    }
    const auto geodesic = [&](std::size_t leg, const Site& from, const Site& to) {
        const auto path = polygon_of(legs[leg].area).shortest_path(from, to);
        return path ? path->length : infinity;
    };
    std::vector<double> piece(k);
    for (std::size_t m = 0; m < k; ++m) piece[m] = geodesic(m, ends[m], ends[m + 1]);
    std::size_t moved = 0;
    std::vector<bool> changed(k + 1, false);
    for (int sweep = 0; sweep < 4; ++sweep) {
        bool improved = false;
        for (std::size_t m = 1; m < k; ++m) {
            auto& c = crossings[m];
            if (!c.movable) continue;
            double best = piece[m - 1] + piece[m];
            if (!std::isfinite(best)) continue;
            std::optional<Site> best_site;
            double best_before = 0, best_after = 0;
            const auto at = [&](double t) {
                return LocalPoint{c.a.x + t * (c.b.x - c.a.x), c.a.y + t * (c.b.y - c.a.y)};
            };
            const auto evaluate = [&](const Site& s) {
                const double before = geodesic(m - 1, ends[m - 1], s);
                if (!std::isfinite(before)) return infinity;
                const double after = geodesic(m, s, ends[m + 1]);
                const double total = before + after;
                if (total < best - 1e-12 * std::max(1.0, best)) {
                    best = total;
                    best_site = s;
                    best_before = before;
                    best_after = after;
                }
                return total;
            };
            const auto exact_candidate = [&](double t) -> std::optional<Site> {
                if (t <= 0) return Site::point(c.a);
                if (t >= 1) return Site::point(c.b);
                const LocalPoint q = at(t);
                if (geometry::on_segment(c.a, c.b, q)) return Site::point(q);
                return std::nullopt;
            };
            if (c.axis_parallel) {
                // Golden-section search on [0, 1]: the length is convex in t.
                const double ratio = (std::sqrt(5.0) - 1) / 2;
                double lo = 0, hi = 1;
                double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
                double f1 = evaluate(*exact_candidate(x1)), f2 = evaluate(*exact_candidate(x2));
                for (int step = 0; step < 40 && hi - lo > 1e-9; ++step) {
                    if (f1 <= f2) {
                        hi = x2, x2 = x1, f2 = f1;
                        x1 = hi - ratio * (hi - lo);
                        f1 = evaluate(*exact_candidate(x1));
                    } else {
                        lo = x1, x1 = x2, f1 = f2;
                        x2 = lo + ratio * (hi - lo);
                        f2 = evaluate(*exact_candidate(x2));
                    }
                }
                evaluate(Site::point(c.a));
                evaluate(Site::point(c.b));
            } else {
                for (int e = 0; e <= 8; ++e)
                    if (const auto s = exact_candidate(e / 8.0)) evaluate(*s);
            }
            if (best_site) {
                c.site = *best_site;
                ends[m] = c.site;
                piece[m - 1] = best_before;
                piece[m] = best_after;
                changed[m] = true;
                improved = true;
            }
        }
        if (!improved) break;
    }
    // Rebuild the legs whose ends moved.
    for (std::size_t m = 0; m < k; ++m) {
        if (!changed[m] && !changed[m + 1]) continue;
        const auto path = polygon_of(legs[m].area).shortest_path(ends[m], ends[m + 1]);
        if (!path) continue;  // cannot happen: its length was finite
        legs[m].points = path->points;
    }
    for (std::size_t m = 1; m < k; ++m) moved += changed[m];
    return moved;
}

}  // namespace osmag::planning
