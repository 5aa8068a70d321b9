// Many-to-many cost tables (Planner::table): the ends located and joined to their areas'
// passages once, then one Dijkstra over the passage graph per source, every destination
// read off the settled passages. The sums follow plan()'s: the start join plus the
// passage's penalty, the edges, the goal join; or the direct path inside one area.
#include <algorithm>
#include <cmath>
#include <queue>

#include "table.hpp"

#include "osmag/core/parallel.hpp"
#include "osmag/geometry/polyline.hpp"
#include "search.hpp"

namespace osmag::planning {
namespace {

/// Cost, 3D length and time of a path piece (or of a path up to a passage).
struct Step {
    double cost = infinity, length = 0.0, time = 0.0;
};

/// A table end located and joined: per position of its area's cost table, the join
/// between the point and that passage's crossing point (penalties not included).
struct TableEnd {
    LocatedPoint located;
    const char* reason = nullptr;  ///< why it cannot be used, else nullptr
    AreaIndex area = none;
    LocalPoint point;
    double z = 0.0;
    std::vector<Step> join;
};

class TableBuilder {
public:
    explicit TableBuilder(const PlannerCore& core) : core_(core), passages_(core.passages) {}

    TableEnd end(const PlacePoint& place, bool source) const {
        TableEnd e;
        e.located = core_.locator.locate(place, core_.options.snap_distance_m);
        if (!e.located.found) {
            e.reason = source ? reason::start_outside : reason::goal_outside;
            return e;
        }
        e.area = e.located.area;
        if (!passages_.area_usable(e.area)) {
            e.reason = source ? reason::start_forbidden : reason::goal_forbidden;
            return e;
        }
        e.point = e.located.point;
        e.z = core_.graph->elevation(place.level);
        const SearchStateLease state;
        const Search search(core_, *state);
        Join join;
        search.prepare_join(join, e.area, e.point);
        const auto* table = passages_.table[e.area];
        e.join.resize(table->size());
        for (std::size_t i = 0; i < table->size(); ++i) {
            const PassageIndex p = table->passages[i];
            if (!passages_.passage_open(p) || !table->passage_status[i].empty()) continue;
            const auto& path = search.measure(join, i);
            if (!path) continue;
            const double h = geometry::polyline_length(*path);
            e.join[i] = source ? piece(e.area, h, passages_.z[p] - e.z) : piece(e.area, h, e.z - passages_.z[p]);
        }
        return e;
    }

    /// The row of `source`: one Dijkstra, then each destination.
    void row(const TableEnd& source, const std::vector<TableEnd>& destinations, TableCell* out) const {
        std::vector<Step> best;
        bool seeded = false;
        if (!source.reason) seeded = search_from(source, best);
        for (std::size_t d = 0; d < destinations.size(); ++d) out[d] = cell(source, destinations[d], best, seeded);
    }

private:
    const PlannerCore& core_;
    const PassageGraph& passages_;

    Step piece(AreaIndex area, double horizontal, double rise) const {
        const double cost = passages_.segment_cost(area, horizontal, rise);
        if (!std::isfinite(cost)) return {};
        const double length = passages_.stairs[area] ? std::hypot(horizontal, rise) : horizontal + std::abs(rise);
        return {cost, length, core_.model->segment_time(*core_.graph, area, {horizontal, rise})};
    }

    // Dijkstra from the source's joins; false when no passage could be entered.
    bool search_from(const TableEnd& source, std::vector<Step>& best) const {
        best.assign(core_.graph->passages().size(), Step{});
        using Item = std::pair<double, PassageIndex>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        const auto* table = passages_.table[source.area];
        for (std::size_t i = 0; i < table->size(); ++i) {
            const Step& j = source.join[i];
            if (!std::isfinite(j.cost)) continue;
            const PassageIndex p = table->passages[i];
            const Step at{j.cost + passages_.penalty[p], j.length, j.time + passages_.passage_seconds[p]};
            if (at.cost < best[p].cost) best[p] = at, queue.push({at.cost, p});
        }
        const bool seeded = !queue.empty();
        while (!queue.empty()) {
            const auto [cost, u] = queue.top();
            queue.pop();
            if (cost > best[u].cost) continue;
            const EdgeRun* runs = passages_.runs_of(u);
            for (const EdgeRun* run = runs; run != runs + 2; ++run) {
                if (run->begin == run->end || passages_.blocked[run->area]) continue;
                for (std::uint32_t e = run->begin; e < run->end; ++e) {
                    const PassageEdge& edge = passages_.edges[e];
                    if (passages_.passage_blocked[edge.to]) continue;
                    const double next = cost + edge.cost;
                    if (!(next < best[edge.to].cost)) continue;
                    const double h = *passages_.table[run->area]->cost(run->i, edge.j);
                    const Step leg = piece(run->area, h, passages_.z[edge.to] - passages_.z[u]);
                    best[edge.to] = {next, best[u].length + leg.length,
                                     best[u].time + leg.time + passages_.passage_seconds[edge.to]};
                    queue.push({next, edge.to});
                }
            }
        }
        return seeded;
    }

    TableCell cell(const TableEnd& source, const TableEnd& goal, const std::vector<Step>& best, bool seeded) const {
        TableCell c;
        if (source.reason || goal.reason) {
            c.reason = source.reason ? source.reason : goal.reason;
            return c;
        }
        Step result;
        if (source.area == goal.area) result = direct(source, goal);
        const auto* table = passages_.table[goal.area];
        for (std::size_t i = 0; i < table->size() && !best.empty(); ++i) {
            const Step& at = best[table->passages[i]];
            const Step& join = goal.join[i];
            const double cost = at.cost + join.cost;
            if (cost < result.cost) result = {cost, at.length + join.length, at.time + join.time};
        }
        if (!std::isfinite(result.cost)) {
            c.reason = !seeded && source.area != goal.area ? reason::start_isolated : reason::no_route;
            return c;
        }
        c.found = true;
        c.reason = reason::found;
        c.cost = result.cost, c.length_m = result.length, c.time_s = result.time;
        return c;
    }

    Step direct(const TableEnd& source, const TableEnd& goal) const {
        const auto path = core_.costs.shortest_path(source.area, geometry::Site::point(source.point),
                                                    geometry::Site::point(goal.point));
        if (!path) return {};
        return piece(source.area, path->length, goal.z - source.z);
    }
};

}  // namespace

CostTable cost_table(const PlannerCore& core, const std::vector<PlacePoint>& sources,
                     const std::vector<PlacePoint>& destinations, unsigned threads) {
    const TableBuilder builder(core);
    std::vector<TableEnd> from, to;
    for (const auto& p : sources) from.push_back(builder.end(p, true));
    for (const auto& p : destinations) to.push_back(builder.end(p, false));
    CostTable out;
    out.cells.resize(sources.size() * destinations.size());
    parallel_for(sources.size(), thread_count(threads),
                 [&](std::size_t s) { builder.row(from[s], to, out.cells.data() + s * destinations.size()); });
    for (auto& e : from) out.sources.push_back(std::move(e.located));
    for (auto& e : to) out.destinations.push_back(std::move(e.located));
    return out;
}

}  // namespace osmag::planning
