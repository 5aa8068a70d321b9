// Point location: grid per level, exact containment, snapping, the nearest leaf.
#include "point_locator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace osmag::planning {

namespace {

std::string format_m(double value) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << value;
    return s.str();
}

bool outside_box(const geometry::Box& box, LocalPoint p, double margin = 0.0) {
    return p.x < box.min_x - margin || p.x > box.max_x + margin || p.y < box.min_y - margin ||
           p.y > box.max_y + margin;
}

/// A point inside (or on) the ring near `p`: the nearest boundary point pushed inward by
/// growing steps until the exact test accepts it. nullopt when none is found.
std::optional<LocalPoint> snap_inside(const std::vector<LocalPoint>& ring, LocalPoint p) {
    const std::size_t n = ring.size();
    if (n < 3) return std::nullopt;
    std::size_t best_edge = 0;
    double best = infinity;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = geometry::distance_to_segment(ring[i], ring[(i + 1) % n], p);
        if (d < best) best = d, best_edge = i;
    }
    const LocalPoint a = ring[best_edge], b = ring[(best_edge + 1) % n];
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    LocalPoint q = a;
    if (len > 0) {
        const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (len * len), 0.0, 1.0);
        q = {a.x + t * dx, a.y + t * dy};
    }
    // Interior on the left of a counter-clockwise ring's edges.
    const double sign = geometry::signed_area(ring) >= 0 ? 1.0 : -1.0;
    const double nx = len > 0 ? -dy / len * sign : 0.0, ny = len > 0 ? dx / len * sign : 0.0;
    if (geometry::locate(ring, q) != geometry::PointLocation::outside) return q;
    for (double step = 1e-12; step <= 1e-6; step *= 4) {
        const LocalPoint c{q.x + nx * step, q.y + ny * step};
        if (geometry::locate(ring, c) != geometry::PointLocation::outside) return c;
    }
    return std::nullopt;
}

}  // namespace

std::size_t PointLocator::LevelIndex::clamp_column(double x) const {
    const double c = std::floor((x - box.min_x) / cell);
    return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(columns - 1)));
}

std::size_t PointLocator::LevelIndex::clamp_row(double y) const {
    const double r = std::floor((y - box.min_y) / cell);
    return static_cast<std::size_t>(std::clamp(r, 0.0, static_cast<double>(rows - 1)));
}

void PointLocator::build(const PassageGraph& passages) {
    measure(*passages.graph);
    index(passages);
}

void PointLocator::measure(const model::AreaGraph& graph) {
    graph_ = &graph;
    const std::size_t na = graph_->areas().size();
    size_m2_.assign(na, 0.0);
    area_box_.assign(na, geometry::Box{});
    for (const auto& area : graph_->areas()) {
        if (area.polygon.size() >= 3) size_m2_[area.index] = std::abs(geometry::signed_area(area.polygon));
        area_box_[area.index] = geometry::bounding_box(area.polygon);
    }
}

void PointLocator::index(const PassageGraph& passages) {
    std::map<double, std::vector<AreaIndex>> by_level;
    std::vector<AreaIndex> without_level;
    for (AreaIndex a = 0; a < passages.table.size(); ++a) {
        if (!passages.table[a] || graph_->area(a).polygon.size() < 3) continue;
        const auto& levels = graph_->area(a).levels;
        if (levels.empty()) without_level.push_back(a);
        for (double l : levels.values()) by_level[l].push_back(a);
    }
    level_index_.clear();
    for (const auto& [l, members] : by_level) level_index_.emplace(l, make_index(members));
    levelless_ = make_index(without_level);
}

PointLocator::LevelIndex PointLocator::make_index(const std::vector<AreaIndex>& members) const {
    LevelIndex index;
    index.members = members;
    for (AreaIndex a : members) {
        const auto& box = area_box_[a];
        if (index.box.empty()) index.box = box;
        index.box.min_x = std::min(index.box.min_x, box.min_x);
        index.box.min_y = std::min(index.box.min_y, box.min_y);
        index.box.max_x = std::max(index.box.max_x, box.max_x);
        index.box.max_y = std::max(index.box.max_y, box.max_y);
    }
    if (members.empty()) return index;
    const double w = std::max(index.box.max_x - index.box.min_x, 1e-9);
    const double h = std::max(index.box.max_y - index.box.min_y, 1e-9);
    // About one area per cell on average.
    index.cell = std::max(std::sqrt(w * h / static_cast<double>(members.size())), 1e-6);
    index.columns = std::min<std::size_t>(static_cast<std::size_t>(w / index.cell) + 1, 4096);
    index.rows = std::min<std::size_t>(static_cast<std::size_t>(h / index.cell) + 1, 4096);
    index.cell = std::max(w / static_cast<double>(index.columns), h / static_cast<double>(index.rows)) * (1 + 1e-12);
    // Two passes over the members' cells: count, then place (members stay in order).
    const auto for_each_cell = [&](AreaIndex a, auto&& visit) {
        const auto& box = area_box_[a];
        for (std::size_t r = index.clamp_row(box.min_y); r <= index.clamp_row(box.max_y); ++r)
            for (std::size_t c = index.clamp_column(box.min_x); c <= index.clamp_column(box.max_x); ++c)
                visit(r * index.columns + c);
    };
    index.cell_begin.assign(index.columns * index.rows + 1, 0);
    for (AreaIndex a : members) for_each_cell(a, [&](std::size_t k) { ++index.cell_begin[k + 1]; });
    for (std::size_t k = 1; k < index.cell_begin.size(); ++k) index.cell_begin[k] += index.cell_begin[k - 1];
    index.cell_members.resize(index.cell_begin.back());
    std::vector<std::size_t> next(index.cell_begin.begin(), index.cell_begin.end() - 1);
    for (AreaIndex a : members) for_each_cell(a, [&](std::size_t k) { index.cell_members[next[k]++] = a; });
    return index;
}

LocatedPoint PointLocator::locate(const PlacePoint& point, double snap_distance_m) const {
    LocatedPoint result;
    const LocalPoint p{point.x, point.y};
    const auto found_level = level_index_.find(point.level);
    const LevelIndex* level = found_level != level_index_.end() ? &found_level->second : nullptr;
    double best_size = infinity;
    if (level) find_containing(*level, p, best_size, result);
    find_containing(levelless_, p, best_size, result);
    result.point = p;
    if (result.found) return result;
    if (snap_distance_m > 0 && snap(level, p, snap_distance_m, result)) return result;
    describe_miss(level, point, result);
    return result;
}

void PointLocator::find_containing(const LevelIndex& index, LocalPoint p, double& best_size,
                                   LocatedPoint& result) const {
    if (index.members.empty() || outside_box(index.box, p)) return;
    for (AreaIndex a : index.in_cell(index.clamp_row(p.y), index.clamp_column(p.x))) {
        const auto& area = graph_->area(a);
        if (outside_box(area_box_[a], p)) continue;
        const auto side = geometry::locate(area.polygon, p);
        if (side == geometry::PointLocation::outside) continue;
        const bool better = size_m2_[a] < best_size ||
                            (size_m2_[a] == best_size && area.way_id < graph_->area(result.area).way_id);
        if (better) {
            best_size = size_m2_[a];
            result.found = true;
            result.area = a;
            result.on_boundary = side == geometry::PointLocation::on_boundary;
        }
    }
}

void PointLocator::gather_near(const LevelIndex& index, LocalPoint p, double tolerance,
                               std::vector<std::pair<double, AreaIndex>>& near) const {
    if (index.members.empty() || outside_box(index.box, p, tolerance)) return;
    for (std::size_t r = index.clamp_row(p.y - tolerance); r <= index.clamp_row(p.y + tolerance); ++r)
        for (std::size_t c = index.clamp_column(p.x - tolerance); c <= index.clamp_column(p.x + tolerance); ++c)
            for (AreaIndex a : index.in_cell(r, c)) {
                const double d = geometry::distance_to_boundary(graph_->area(a).polygon, p);
                if (d <= tolerance) near.push_back({d, a});
            }
}

bool PointLocator::snap(const LevelIndex* level, LocalPoint p, double tolerance, LocatedPoint& result) const {
    std::vector<std::pair<double, AreaIndex>> near;
    if (level) gather_near(*level, p, tolerance, near);
    gather_near(levelless_, p, tolerance, near);
    std::sort(near.begin(), near.end(), [&](const auto& x, const auto& y) {
        if (x.first != y.first) return x.first < y.first;
        if (size_m2_[x.second] != size_m2_[y.second]) return size_m2_[x.second] < size_m2_[y.second];
        return graph_->area(x.second).way_id < graph_->area(y.second).way_id;
    });
    for (const auto& [d, a] : near) {
        if (const auto inside = snap_inside(graph_->area(a).polygon, p)) {
            result.found = true;
            result.area = a;
            result.point = *inside;
            result.snapped = true;
            result.on_boundary = geometry::locate(graph_->area(a).polygon, *inside) == geometry::PointLocation::on_boundary;
            return true;
        }
    }
    return false;
}

void PointLocator::describe_miss(const LevelIndex* level, const PlacePoint& point, LocatedPoint& result) const {
    const LocalPoint p{point.x, point.y};
    double best = infinity;
    const auto nearest = [&](const LevelIndex& index) {
        for (AreaIndex a : index.members) {
            const double d = geometry::distance_to_boundary(graph_->area(a).polygon, p);
            if (d < best) best = d, result.nearest = a;
        }
    };
    if (level) nearest(*level);
    nearest(levelless_);
    std::ostringstream m;
    m << "(" << format_m(point.x) << ", " << format_m(point.y) << ") on level "
      << model::level_to_string(point.level) << " is in no free-space area";
    if (result.nearest != none)
        m << "; the nearest is " << describe_area(*graph_, result.nearest) << " at " << format_m(best) << " m";
    else
        m << "; the map has no free-space area on that level";
    result.nearest_distance_m = result.nearest != none ? best : 0.0;
    result.message = m.str();
}

}  // namespace osmag::planning
