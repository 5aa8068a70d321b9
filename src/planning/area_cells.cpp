// Convex cells per free-space leaf, and paths inside one leaf.
#include "area_cells.hpp"

#include "osmag/core/parallel.hpp"

#include <optional>
#include <unordered_map>
#include <utility>

namespace osmag::planning {

std::size_t AreaCells::build(const PassageGraph& passages, AreaCells* previous, std::size_t* reused, unsigned threads) {
    passages_ = &passages;
    const std::size_t na = passages.graph->areas().size();
    tables_.clear();
    tables_.resize(na);
    crossing_cell_.assign(na, {});
    sources_.assign(na, nullptr);
    if (reused) *reused = 0;
    if (passages.model->radius_m() != 0.0) return 0;
    // Which earlier cells each area may take: those cut from the very cost table it has
    // now (update() reused it: same way, polygon, passage points and options, so the same
    // free space and kept points), claimed once.
    std::vector<AreaIndex> source(na, model::no_index);
    if (previous) {
        std::unordered_map<const void*, AreaIndex> before;
        for (AreaIndex a = 0; a < previous->tables_.size(); ++a)
            if (previous->tables_[a]) before.emplace(previous->sources_[a].get(), a);
        for (AreaIndex area = 0; area < na; ++area) {
            const auto handle = passages.costs->table_handle(area);
            const auto old = handle ? before.find(handle.get()) : before.end();
            if (old == before.end()) continue;
            source[area] = old->second;
            before.erase(old);
        }
    }
    // Areas are independent and each writes its own slots: the same cells on any number
    // of threads.
    std::vector<char> taken(na, 0);
    parallel_for(na, threads, [&](std::size_t area) {
        taken[area] = build_area(static_cast<AreaIndex>(area), previous, source[area]);
    });
    std::size_t built = 0;
    for (AreaIndex area = 0; area < na; ++area) {
        built += tables_[area].has_value();
        if (reused) *reused += taken[area];
    }
    return built;
}

bool AreaCells::build_area(AreaIndex area, AreaCells* previous, AreaIndex source) {
    const auto& graph = *passages_->graph;
    const auto* table = passages_->table[area];
    if (!table) return false;
    std::optional<geometry::ConvexCells> cells;
    const bool taken = source != model::no_index;
    if (taken) {
        cells = std::move(previous->tables_[source]);
        previous->tables_[source].reset();
    } else {
        const auto outline = passages_->costs->free_space_outline(area);
        if (!outline || !outline->simple) return false;
        // The passages' nodes stay vertices, so that a door is one edge.
        std::vector<LocalPoint> keep;
        for (const PassageIndex p : table->passages)
            for (const auto& point : graph.passage(p).points) keep.push_back(point);
        cells.emplace(*outline->ring, keep);
    }
    if (!cells->valid()) return taken;
    locate_crossings(area, *cells);
    tables_[area] = std::move(cells);
    sources_[area] = passages_->costs->table_handle(area);
    return taken;
}

void AreaCells::locate_crossings(AreaIndex area, const geometry::ConvexCells& cells) {
    const auto* table = passages_->table[area];
    auto& cells_of_sites = crossing_cell_[area];
    cells_of_sites.assign(table->size(), -1);
    for (std::size_t i = 0; i < table->size(); ++i) {
        if (!table->passage_status[i].empty()) continue;
        if (const auto c = cells.locate(table->crossing_sites[i])) cells_of_sites[i] = static_cast<std::int32_t>(*c);
    }
}

std::vector<LocalPoint> AreaCells::path(AreaIndex area, const geometry::Site& from, const geometry::Site& to,
                                        std::size_t i, std::size_t j) const {
    // Through the area's convex cells when it has them (a few portals), else the
    // visibility graph.
    if (const auto* area_cells = passages_->model->radius_m() == 0.0 ? cells(area) : nullptr) {
        const std::int32_t known_from = i != npos ? crossing_cell_[area][i] : -1;
        const std::int32_t known_to = j != npos ? crossing_cell_[area][j] : -1;
        const auto a = known_from >= 0 ? std::optional<std::uint32_t>(known_from) : area_cells->locate(from);
        const auto b = known_to >= 0 ? std::optional<std::uint32_t>(known_to) : area_cells->locate(to);
        if (a && b)
            if (auto points = area_cells->shortest_path(from, *a, to, *b)) return std::move(*points);
    }
    const auto& costs = *passages_->costs;
    if (i != npos && j != npos) return costs.path(area, i, j);
    if (auto path = costs.shortest_path(area, from, to)) return std::move(path->points);
    return {};
}

}  // namespace osmag::planning
