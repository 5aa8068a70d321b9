#include "overlap_guard.hpp"

#include <algorithm>
#include <cmath>

namespace osmag::merge {
namespace {

constexpr long long max_cells_per_area = 256;

bool is_area(const io::Way& way) {
    const auto type = way.tag("osmAG:type");
    return type && *type == "area" && way.closed();
}

}  // namespace

OverlapGuard::OverlapGuard(const io::Document& document,
                           const std::unordered_map<io::ElementId, model::LocalPoint>& positions, double margin)
    : document_(document), positions_(positions), cell_size_(std::max(16.0, 4 * margin)) {
    for (std::size_t w = 0; w < document.ways.size(); ++w) {
        const io::Way& way = document.ways[w];
        if (!is_area(way)) continue;
        model::Box box;
        for (const auto id : way.nodes)
            if (const auto p = positions.find(id); p != positions.end()) box.add(p->second.x, p->second.y);
        if (box.empty()) continue;
        box = {box.min_x - margin, box.min_y - margin, box.max_x + margin, box.max_y + margin};
        boxes_[w] = box;
        const auto text = way.tag("level");
        if (const auto levels = text ? model::LevelSet::parse(*text) : std::nullopt) levels_[w] = *levels;
        const long long x0 = std::floor(box.min_x / cell_size_), x1 = std::floor(box.max_x / cell_size_);
        const long long y0 = std::floor(box.min_y / cell_size_), y1 = std::floor(box.max_y / cell_size_);
        if ((x1 - x0 + 1) * (y1 - y0 + 1) > max_cells_per_area) {
            large_.push_back(w);
            continue;
        }
        for (long long x = x0; x <= x1; ++x)
            for (long long y = y0; y <= y1; ++y) cells_[{x, y}].push_back(w);
    }
}

std::optional<geometry::Ring> OverlapGuard::ring(const std::vector<io::ElementId>& nodes) const {
    geometry::Ring ring;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const auto p = positions_.find(nodes[k]);
        if (p == positions_.end()) return std::nullopt;
        ring.push_back(p->second);
    }
    if (ring.size() < 3 || !geometry::is_simple(ring)) return std::nullopt;
    return ring;
}

std::vector<std::size_t> OverlapGuard::neighbours(std::size_t way) const {
    const auto found = boxes_.find(way);
    if (found == boxes_.end()) return {};
    const model::Box& box = found->second;
    std::vector<std::size_t> out = large_;
    const long long x0 = std::floor(box.min_x / cell_size_), x1 = std::floor(box.max_x / cell_size_);
    const long long y0 = std::floor(box.min_y / cell_size_), y1 = std::floor(box.max_y / cell_size_);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > max_cells_per_area) {  // a large area: every area
        for (const auto& entry : boxes_) out.push_back(entry.first);
    } else {
        for (long long x = x0; x <= x1; ++x)
            for (long long y = y0; y <= y1; ++y)
                if (const auto cell = cells_.find({x, y}); cell != cells_.end())
                    out.insert(out.end(), cell->second.begin(), cell->second.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](std::size_t other) { return other == way || !boxes_.at(other).intersects(box); }),
              out.end());
    return out;
}

bool OverlapGuard::levels_meet(std::size_t a, std::size_t b) const {
    const auto la = levels_.find(a), lb = levels_.find(b);
    if (la == levels_.end() || lb == levels_.end()) return la == levels_.end() && lb == levels_.end();
    return la->second.intersects(lb->second);
}

model::Box OverlapGuard::changed_region(const std::vector<io::ElementId>& before,
                                       const std::vector<io::ElementId>& after) const {
    // What moved: nodes in one list and not the other, with their neighbours there. A new
    // overlap lies in the region between the old and the new wall, inside this box.
    model::Box box;
    const auto add_changed = [&](const std::vector<io::ElementId>& ring, const std::vector<io::ElementId>& other) {
        if (ring.size() < 2) return;
        const std::size_t n = ring.size() - 1;  // closed: the last repeats the first
        for (std::size_t k = 0; k < n; ++k) {
            if (std::find(other.begin(), other.end(), ring[k]) != other.end()) continue;
            for (const std::size_t j : {(k + n - 1) % n, k, (k + 1) % n})
                if (const auto p = positions_.find(ring[j]); p != positions_.end()) box.add(p->second.x, p->second.y);
        }
    };
    add_changed(before, after);
    add_changed(after, before);
    return box;
}

std::optional<io::ElementId> OverlapGuard::new_overlap(const WayChanges& changes) const {
    const auto after = [&](std::size_t w) -> const std::vector<io::ElementId>& {
        for (const auto& [changed, nodes] : changes)
            if (changed == w) return nodes;
        return document_.ways[w].nodes;
    };
    for (const auto& [w, nodes] : changes) {
        if (!boxes_.count(w)) continue;
        const auto before_w = ring(document_.ways[w].nodes), after_w = ring(nodes);
        if (!before_w || !after_w) continue;
        const model::Box region = changed_region(document_.ways[w].nodes, nodes);
        for (const std::size_t other : neighbours(w)) {
            if (!levels_meet(w, other) || !boxes_.at(other).intersects(region)) continue;
            const auto before_o = ring(document_.ways[other].nodes), after_o = ring(after(other));
            if (!before_o || !after_o) continue;
            if (geometry::relate(*after_w, *after_o).interiors_overlap &&
                !geometry::relate(*before_w, *before_o).interiors_overlap)
                return document_.ways[other].id;
        }
    }
    return std::nullopt;
}

}  // namespace osmag::merge
