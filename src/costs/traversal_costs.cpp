#include "osmag/costs/traversal_costs.hpp"

#include "traversal_costs_impl.hpp"

#include "osmag/core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "osmag/geometry/offset.hpp"
#include "osmag/geometry/polyline.hpp"

namespace osmag::costs {

using geometry::PointLocation;
using geometry::polyline_length;
using geometry::PolygonShortestPaths;
using geometry::Site;

std::optional<std::size_t> AreaCosts::position(PassageIndex passage) const noexcept {
    for (std::size_t i = 0; i < passages.size(); ++i)
        if (passages[i] == passage) return i;
    return std::nullopt;
}

namespace {

struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    std::size_t edge = 0;
    double t = 0.0;
};

/// The boundary point nearest to p (in doubles: for reports and snapping, not decisions).
Nearest nearest_on_ring(const std::vector<LocalPoint>& ring, LocalPoint p) {
    Nearest best;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const LocalPoint a = ring[i], b = ring[(i + 1) % ring.size()];
        const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
        const double t = std::clamp(l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.0, 0.0, 1.0);
        const double d = std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
        if (d < best.distance) best = {d, i, t};
    }
    return best;
}

/// The documented crossing point: the midpoint of a two-node passage; for longer ones the
/// middle node (odd count) or the midpoint of the middle segment (even count).
Site crossing_site(const std::vector<LocalPoint>& points) {
    const std::size_t n = points.size();
    if (n % 2 == 1) return Site::point(points[n / 2]);
    return Site::midpoint(points[n / 2 - 1], points[n / 2]);
}

std::string describe(const model::Area& area) {
    std::string text = area.ref().str();
    if (!area.name.empty()) text += " (" + area.name + ")";
    return text;
}

std::string format_metres(double value) {
    std::ostringstream s;
    if (value < 0.01) {
        s.precision(2);
        s << std::scientific << value;
    } else {
        s.precision(3);
        s << std::fixed << value;
    }
    return s.str();
}

}  // namespace

std::vector<PassageIndex> unique_passages(const model::Area& area) {
    std::vector<PassageIndex> result;
    for (PassageIndex p : area.passages)
        if (std::find(result.begin(), result.end(), p) == result.end()) result.push_back(p);
    return result;
}

bool is_unique_passages(const std::vector<PassageIndex>& passages, const model::Area& area) noexcept {
    std::size_t matched = 0;
    for (auto p = area.passages.begin(); p != area.passages.end(); ++p) {
        if (std::find(area.passages.begin(), p, *p) != p) continue;  // seen before
        if (matched == passages.size() || passages[matched] != *p) return false;
        ++matched;
    }
    return matched == passages.size();
}


namespace {

const std::string& reason_table(std::size_t k) {
    static const std::string table[] = {"",
                                        reason::passage_outside_area,
                                        reason::passage_degenerate,
                                        reason::passage_too_narrow,
                                        reason::passage_blocked,
                                        reason::degenerate_area,
                                        reason::offset_failed,
                                        reason::not_connected};
    if (k >= std::size(table)) throw std::out_of_range("osmag::costs: no reason numbered " + std::to_string(k));
    return table[k];
}

}  // namespace

const std::string& reason_text(std::uint8_t number) { return reason_table(number); }

std::uint8_t reason_number(std::string_view code) {
    for (std::uint8_t k = 0; k < 8; ++k)
        if (reason_table(k) == code) return k;
    throw std::invalid_argument("osmag::costs: '" + std::string(code) + "' is not a reason of costs");
}

const std::string& AreaCosts::why_unreachable(std::size_t i, std::size_t j) const {
    return reason_text(reasons.at(i * size() + j));
}

Key TraversalCosts::Impl::key_of(const model::AreaGraph& graph, const model::Area& area, const CostOptions& options) {
    Key key{bits(options.radius), bits(options.snap_distance), static_cast<std::uint64_t>(area.way_id),
            area.polygon.size()};
    for (const auto& p : area.polygon) {
        key.push_back(bits(p.x));
        key.push_back(bits(p.y));
    }
    for (PassageIndex index : unique_passages(area)) {
        const auto& passage = graph.passage(index);
        key.push_back(static_cast<std::uint64_t>(passage.way_id));
        key.push_back(passage.points.size());
        for (const auto& p : passage.points) {
            key.push_back(bits(p.x));
            key.push_back(bits(p.y));
        }
    }
    return key;
}

Key TraversalCosts::Impl::cache_key(const model::AreaGraph& graph, const model::Area& area,
                                    const CostOptions& options) {
    Key key = key_of(graph, area, options);
    key.push_back(std::min<std::size_t>(options.store_paths_max_passages, ~std::uint64_t{0}));
    return key;
}

namespace {

/// The costs of one area, step by step: the polygon checked, each passage's crossing point
/// placed, the planners built (the polygon, or its offset by the radius), every pair
/// solved, and why each missing pair is missing.
class AreaCostBuilder {
public:
    AreaCostBuilder(const model::AreaGraph& graph, const model::Area& area, const CostOptions& options)
        : graph_(graph), area_(area), options_(options), area_ref_(area.ref().str()),
          result_(std::make_shared<AreaResult>()), polygon_(area.polygon) {}

    ComputedArea build() {
        start();
        check_polygon();
        for (std::size_t i = 0; i < n_; ++i) place_crossing(i);
        if (polygon_.valid() && options_.radius > 0) {
            shrink_by_radius();
        } else if (polygon_.valid()) {
            for (std::size_t i = 0; i < n_; ++i)
                if (c_.passage_status[i].empty()) site_planner_[i] = 0;
            result_->planners.push_back(std::move(polygon_));
        }
        for (std::size_t k = 0; k < result_->planners.size(); ++k) solve_pairs(k);
        if (store_paths_) c_.paths = std::make_shared<const std::vector<std::vector<LocalPoint>>>(std::move(paths_));
        explain_missing_pairs();
        if (options_.radius == 0 && result_->planners.size() == 1) result_->drop_planner(area_.polygon);
        c_.crossing_points = SharedArray<LocalPoint>(std::move(points_));
        c_.crossing_sites = SharedArray<Site>(std::move(sites_));
        c_.matrix = SharedArray<double>(std::move(matrix_));
        c_.reasons = SharedArray<std::uint8_t>(std::move(reasons_));
        result_->site_planner = SharedArray<int>(std::move(site_planner_));
        return {std::move(result_), std::move(c_)};
    }

private:
    void start() {
        c_.area = area_.index;
        c_.passages = unique_passages(area_);
        n_ = c_.passages.size();
        points_.resize(n_);
        c_.passage_status.assign(n_, {});
        matrix_.assign(n_ * n_, std::numeric_limits<double>::infinity());
        store_paths_ = n_ <= options_.store_paths_max_passages;
        if (store_paths_) paths_.assign(n_ * n_, {});
        reasons_.assign(n_ * n_, 0);
        sites_.resize(n_);
        site_planner_.assign(n_, -1);
    }

    void add_problem(const char* code, Severity severity, std::string message, std::vector<std::string> elements,
                     std::optional<LocalPoint> at = std::nullopt,
                     std::vector<std::pair<std::string, double>> values = {}) {
        auto d = Diagnostic::make(severity, code, std::move(message))
                     .about(std::move(elements))
                     .in(graph_.document().source_name, area_.line);
        if (at) d.at(Location{at->x, at->y, area_.level_text});
        d.values = std::move(values);
        c_.problems.add(std::move(d));
    }

    void check_polygon() {
        if (!polygon_.valid()) {
            add_problem(reason::degenerate_area, Severity::error,
                        "area " + describe(area_) + " has fewer than three distinct vertices or no area: no costs",
                        {area_ref_});
        } else if (!polygon_.is_simple()) {
            add_problem("costs.area_not_simple", Severity::warning,
                        "area " + describe(area_) +
                            " is not a simple polygon: costs use its even-odd region, pinch points joining the parts",
                        {area_ref_});
        }
    }

    // Passage i's crossing point (snapped onto the boundary when just outside it), or the
    // reason it cannot be used.
    void place_crossing(std::size_t i) {
        const auto& passage = graph_.passage(c_.passages[i]);
        const std::string passage_ref = passage.ref().str();
        if (passage.points.size() < 2) {
            c_.passage_status[i] = reason::passage_degenerate;
            if (!passage.points.empty()) points_[i] = passage.points.front();
            add_problem(reason::passage_degenerate, Severity::warning,
                        "passage " + passage_ref + " has fewer than two points: it cannot be crossed",
                        {passage_ref, area_ref_});
            return;
        }
        Site site = crossing_site(passage.points);
        sites_[i] = site;
        points_[i] = site.approximate();
        if (!polygon_.valid()) {
            c_.passage_status[i] = reason::degenerate_area;
            return;
        }
        if (polygon_.locate(site) == PointLocation::outside) site = snap_crossing(i, passage_ref);
        if (polygon_.locate(site) == PointLocation::outside) {
            const double distance = nearest_on_ring(polygon_.ring(), points_[i]).distance;
            c_.passage_status[i] = reason::passage_outside_area;
            add_problem(reason::passage_outside_area, Severity::warning,
                        "the crossing point of passage " + passage_ref + " is " + format_metres(distance) +
                            " m outside area " + describe(area_) + ": its pairs are unreachable",
                        {passage_ref, area_ref_}, points_[i], {{"distance_m", distance}});
            return;
        }
        if (options_.radius > 0) {
            const double width = polyline_length(passage.points);
            if (width < 2 * options_.radius) {
                c_.passage_status[i] = reason::passage_too_narrow;
                add_problem(reason::passage_too_narrow, Severity::warning,
                            "passage " + passage_ref + " is " + format_metres(width) +
                                " m wide, narrower than twice the radius: impassable",
                            {passage_ref, area_ref_}, points_[i],
                            {{"width_m", width}, {"radius_m", options_.radius}});
            }
        }
    }

    // Moves an outside crossing point within the snap distance onto the boundary; returns
    // the site as it is then.
    Site snap_crossing(std::size_t i, const std::string& passage_ref) {
        const auto& ring = polygon_.ring();
        const auto nearest = nearest_on_ring(ring, points_[i]);
        const double distance = nearest.distance;
        if (distance > options_.snap_distance) return sites_[i];
        // a + t (b − a) is exactly on the edge for t in [0, 1].
        const Site site = Site::on_segment(ring[nearest.edge], ring[(nearest.edge + 1) % ring.size()], nearest.t);
        sites_[i] = site;
        points_[i] = site.approximate();
        add_problem("costs.crossing_point_snapped", Severity::info,
                    "the crossing point of passage " + passage_ref + " was " + format_metres(distance) +
                        " m outside area " + describe(area_) + ": moved onto its boundary",
                    {passage_ref, area_ref_}, points_[i], {{"distance_m", distance}});
        return site;
    }

    // The planners are the components of the area shrunk by the radius (doorways kept
    // open); each usable crossing point goes to the component that holds it.
    void shrink_by_radius() {
        std::vector<std::pair<LocalPoint, LocalPoint>> doorways;
        for (std::size_t i = 0; i < n_; ++i) {
            if (!c_.passage_status[i].empty()) continue;
            const auto& points = graph_.passage(c_.passages[i]).points;
            for (std::size_t k = 1; k < points.size(); ++k) doorways.emplace_back(points[k - 1], points[k]);
        }
        const auto components = geometry::interior_offset(polygon_.ring(), doorways, options_.radius);
        if (!components) {
            add_problem(reason::offset_failed, Severity::error,
                        "area " + describe(area_) + " could not be shrunk by the radius (with its doorways it is " +
                            "not a simple polygon): no costs",
                        {area_ref_});
            for (auto& status : c_.passage_status)
                if (status.empty()) status = reason::offset_failed;
            return;
        }
        for (const auto& ring : *components) result_->planners.emplace_back(ring);
        result_->rings = *components;
        for (std::size_t i = 0; i < n_; ++i)
            if (c_.passage_status[i].empty()) assign_planner(i);
    }

    void assign_planner(std::size_t i) {
        const Site at = Site::point(points_[i]);
        for (std::size_t k = 0; k < result_->planners.size(); ++k) {
            if (result_->planners[k].locate(at) != PointLocation::outside) {
                site_planner_[i] = static_cast<int>(k);
                sites_[i] = at;
                return;
            }
        }
        const auto& passage = graph_.passage(c_.passages[i]);
        c_.passage_status[i] = reason::passage_blocked;
        add_problem(reason::passage_blocked, Severity::warning,
                    "passage " + passage.ref().str() + " cannot be reached by a robot of radius " +
                        format_metres(options_.radius) + " m in area " + describe(area_),
                    {passage.ref().str(), area_ref_}, points_[i], {{"radius_m", options_.radius}});
    }

    // All pairs of the crossing points planner k holds.
    void solve_pairs(std::size_t k) {
        std::vector<std::size_t> members;
        std::vector<Site> sites;
        for (std::size_t i = 0; i < n_; ++i) {
            if (site_planner_[i] == static_cast<int>(k)) {
                members.push_back(i);
                sites.push_back(sites_[i]);
            }
        }
        if (members.empty()) return;
        const auto all = result_->planners[k].all_pairs(sites);
        const std::size_t m = members.size();
        for (std::size_t a = 0; a < m; ++a) {
            for (std::size_t b = 0; b < m; ++b) {
                const auto& path = all[a * m + b];
                if (!path) continue;
                const std::size_t cell = members[a] * n_ + members[b];
                matrix_[cell] = path->length;
                if (store_paths_) paths_[cell] = path->points;
            }
        }
    }

    // A missing pair takes the status of its first unusable passage, else not_connected
    // (reported once per unordered pair).
    void explain_missing_pairs() {
        for (std::size_t i = 0; i < n_; ++i) {
            for (std::size_t j = 0; j < n_; ++j) {
                const std::size_t cell = i * n_ + j;
                if (!std::isinf(matrix_[cell])) continue;
                const std::string& why = !c_.passage_status[i].empty()   ? c_.passage_status[i]
                                         : !c_.passage_status[j].empty() ? c_.passage_status[j]
                                                                         : not_connected_;
                reasons_[cell] = reason_number(why);
                if (i < j && why == reason::not_connected) {
                    const auto& pi = graph_.passage(c_.passages[i]);
                    const auto& pj = graph_.passage(c_.passages[j]);
                    add_problem(reason::not_connected, Severity::warning,
                                "no path inside area " + describe(area_) + " joins passages " + pi.ref().str() +
                                    " and " + pj.ref().str(),
                                {pi.ref().str(), pj.ref().str(), area_ref_});
                }
            }
        }
    }

    const std::string not_connected_ = reason::not_connected;
    const model::AreaGraph& graph_;
    const model::Area& area_;
    const CostOptions& options_;
    const std::string area_ref_;
    std::shared_ptr<AreaResult> result_;
    AreaCosts c_;
    // c_'s arrays while they are filled (AreaCosts holds them immutable).
    std::vector<LocalPoint> points_;
    std::vector<Site> sites_;
    std::vector<double> matrix_;
    std::vector<std::uint8_t> reasons_;
    std::vector<int> site_planner_;  // result_'s, likewise
    PolygonShortestPaths polygon_;
    std::size_t n_ = 0;
    bool store_paths_ = false;
    std::vector<std::vector<LocalPoint>> paths_;
};

}  // namespace

ComputedArea TraversalCosts::Impl::compute_area(const model::AreaGraph& graph, const model::Area& area,
                                               const CostOptions& options) {
    return AreaCostBuilder(graph, area, options).build();
}

void TraversalCosts::Impl::key_loaded_results() {
    if (!unkeyed) return;
    for (std::size_t k = 0; k < results.size(); ++k) {
        // Made non-const by load (allocate_shared); the update has the costs to itself.
        const_cast<AreaResult&>(*results[k]).own_rings();
        cache.emplace(cache_key(*unkeyed, unkeyed->area(areas[k].area), options), results[k]);
    }
    unkeyed = nullptr;
}

void TraversalCosts::Impl::run(const model::AreaGraph& graph, const CostOptions& new_options, bool reuse) {
    if (reuse) key_loaded_results();
    decltype(cache) next_cache;
    // A result's costs live in its view (one copy): a reused result's come from its old view.
    std::vector<AreaCosts> old_areas = std::move(areas);
    std::unordered_map<const AreaResult*, std::size_t> old_view;
    if (reuse)
        for (std::size_t k = 0; k < results.size(); ++k) old_view.emplace(results[k].get(), k);
    areas.clear();
    results.clear();
    slot_of_area.assign(graph.areas().size(), no_slot);
    stats = {};
    // The areas' keys and cached results first, then the missing ones on the threads
    // (independent of each other), then the views in area order: the same result on any
    // number of threads.
    struct Slot {
        const model::Area* area;
        Key key;
        std::shared_ptr<const AreaResult> result;
        AreaCosts view;
    };
    std::vector<Slot> slots;
    std::vector<std::size_t> missing;
    for (const auto& area : graph.areas()) {
        if (!area.is_leaf() || !model::is_free_space(area.type)) continue;
        Key key = cache_key(graph, area, new_options);
        std::shared_ptr<const AreaResult> result;
        if (reuse) {
            const auto found = cache.find(key);
            if (found != cache.end()) result = found->second;
        }
        AreaCosts reused_view;
        if (!result) missing.push_back(slots.size());
        else reused_view = old_areas[old_view.at(result.get())];
        slots.push_back({&area, std::move(key), std::move(result), std::move(reused_view)});
    }
    parallel_for(missing.size(), new_options.threads, [&](std::size_t k) {
        Slot& slot = slots[missing[k]];
        auto computed = compute_area(graph, *slot.area, new_options);
        slot.view = std::move(computed.costs);
        slot.result = std::move(computed.result);
    });
    stats.recomputed = missing.size();
    stats.reused = slots.size() - missing.size();
    for (auto& [area_pointer, key, result, view] : slots) {
        const model::Area& area = *area_pointer;
        view.area = area.index;            // indices may differ in a new graph
        view.passages = unique_passages(area);
        slot_of_area[area.index] = static_cast<std::uint32_t>(areas.size());
        areas.push_back(std::move(view));
        results.push_back(result);
        next_cache.emplace(std::move(key), std::move(result));
    }
    cache = std::move(next_cache);
    options = new_options;
    for (const auto& c : areas) {
        ++stats.areas;
        const std::size_t n = c.size();
        if (n >= 2) ++stats.areas_with_pairs;
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                ++stats.pairs;
                if (c.cost(i, j)) continue;
                ++stats.unreachable_pairs;
                ++stats.unreachable_by_reason[c.why_unreachable(i, j)];
            }
        }
    }
}

TraversalCosts::TraversalCosts() : impl_(std::make_unique<Impl>()) {}
TraversalCosts::~TraversalCosts() = default;
TraversalCosts::TraversalCosts(TraversalCosts&&) noexcept = default;
TraversalCosts& TraversalCosts::operator=(TraversalCosts&&) noexcept = default;

void TraversalCosts::compute(const model::AreaGraph& graph, const CostOptions& options) {
    impl_->run(graph, options, false);
}

std::size_t TraversalCosts::update(const model::AreaGraph& graph, const CostOptions& options) {
    impl_->run(graph, options, true);
    return impl_->stats.recomputed;
}

const CostOptions& TraversalCosts::options() const noexcept { return impl_->options; }
const std::vector<AreaCosts>& TraversalCosts::areas() const noexcept { return impl_->areas; }
const CostStats& TraversalCosts::stats() const noexcept { return impl_->stats; }

const AreaCosts* TraversalCosts::find(AreaIndex area) const noexcept {
    const std::uint32_t* k = impl_->slot(area);
    return k ? &impl_->areas[*k] : nullptr;
}

const AreaCosts& TraversalCosts::of(AreaIndex area) const {
    const AreaCosts* c = find(area);
    if (!c) throw std::out_of_range("osmag::costs: area " + std::to_string(area) + " has no cost table");
    return *c;
}

std::vector<std::optional<geometry::PolygonPath>> TraversalCosts::from_point(AreaIndex area, LocalPoint point) const {
    const AreaResult& result = impl_->result_of(area);
    const auto& sites = of(area).crossing_sites;
    const std::size_t n = sites.size();
    std::vector<std::optional<geometry::PolygonPath>> paths(n);
    const Site from = Site::point(point);
    for (std::size_t k = 0; k < result.planner_count(); ++k) {
        // With one planner, shortest_paths itself answers "outside" with no paths.
        if (result.planner_count() > 1 && result.planner(k).locate(from) == PointLocation::outside) continue;
        std::vector<std::size_t> members;
        std::vector<Site> targets;
        for (std::size_t i = 0; i < n; ++i) {
            if (result.site_planner[i] == static_cast<int>(k)) {
                members.push_back(i);
                targets.push_back(sites[i]);
            }
        }
        auto found_paths = result.planner(k).shortest_paths(from, targets);
        for (std::size_t m = 0; m < members.size(); ++m) paths[members[m]] = std::move(found_paths[m]);
        break;
    }
    return paths;
}

std::shared_ptr<const void> TraversalCosts::table_handle(AreaIndex area) const {
    const std::uint32_t* k = impl_->slot(area);
    return k ? impl_->results[*k] : nullptr;
}

const AreaResult& TraversalCosts::Impl::result_of(AreaIndex area) const {
    const std::uint32_t* k = slot(area);
    if (!k) throw std::out_of_range("osmag::costs: area " + std::to_string(area) + " has no cost table");
    return *results[*k];
}

std::vector<LocalPoint> TraversalCosts::path(AreaIndex area, std::size_t i, std::size_t j) const {
    const AreaResult& result = impl_->result_of(area);
    const AreaCosts& c = of(area);
    const std::size_t n = c.size();
    if (i >= n || j >= n) throw std::out_of_range("osmag::costs: passage position out of range");
    if (c.paths) return (*c.paths)[i * n + j];
    if (std::isinf(c.matrix[i * n + j])) return {};
    const int k = result.site_planner[i];
    const auto& planner = result.planner(static_cast<std::size_t>(k));
    const auto found = planner.shortest_path(c.crossing_sites[i], c.crossing_sites[j]);
    return found ? found->points : std::vector<LocalPoint>{};
}

std::optional<geometry::PolygonPath> TraversalCosts::shortest_path(AreaIndex area, const Site& from,
                                                                   const Site& to) const {
    const AreaResult& result = impl_->result_of(area);
    if (result.planner_count() == 1) return result.planner(0).shortest_path(from, to);
    for (std::size_t k = 0; k < result.planner_count(); ++k)
        if (result.planner(k).locate(from) != PointLocation::outside) return result.planner(k).shortest_path(from, to);
    return std::nullopt;
}

const geometry::PolygonShortestPaths* TraversalCosts::free_space(AreaIndex area) const {
    const AreaResult& result = impl_->result_of(area);
    return result.planner_count() == 1 ? &result.planner(0) : nullptr;
}

std::optional<FreeSpaceOutline> TraversalCosts::free_space_outline(AreaIndex area) const {
    return impl_->result_of(area).outline_of_free_space();
}

}  // namespace osmag::costs
