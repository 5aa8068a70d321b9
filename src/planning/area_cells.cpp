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
    way_ids_.assign(na, 0);
    if (reused) *reused = 0;
    if (passages.model->radius_m() != 0.0) return 0;
    // Which earlier cells each area may take: those of its way, claimed once (a way id
    // the map repeats gets them for its first area only).
    std::vector<AreaIndex> source(na, model::no_index);
    if (previous) {
        std::unordered_map<io::ElementId, AreaIndex> before;
        for (AreaIndex a = 0; a < previous->tables_.size(); ++a)
            if (previous->tables_[a]) before.emplace(previous->way_ids_[a], a);
        for (AreaIndex area = 0; area < na; ++area) {
            const auto old = before.find(passages.graph->area(area).way_id);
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
        built += tables_[area] != nullptr;
        if (reused) *reused += taken[area];
    }
    return built;
}

std::optional<AreaCells::Input> AreaCells::input_of(AreaIndex area) const {
    const auto* table = passages_->table[area];
    if (!table) return std::nullopt;
    const auto outline = passages_->costs->free_space_outline(area);
    if (!outline || !outline->simple) return std::nullopt;
    // The passages' nodes stay vertices, so that a door is one edge.
    Input input{*outline->ring, {}};
    for (const PassageIndex p : table->passages)
        for (const auto& point : passages_->graph->passage(p).points) input.keep.push_back(point);
    return input;
}

void AreaCells::remember_inputs() {
    inputs_.assign(tables_.size(), {});
    for (AreaIndex area = 0; area < tables_.size(); ++area)
        if (tables_[area])
            if (auto input = input_of(area)) inputs_[area] = std::move(*input);
}

bool AreaCells::build_area(AreaIndex area, AreaCells* previous, AreaIndex source) {
    const auto& graph = *passages_->graph;
    const auto* table = passages_->table[area];
    auto input = input_of(area);
    if (!input) return false;
    std::unique_ptr<geometry::ConvexCells> cells;
    bool taken = false;
    if (source != model::no_index && source < previous->inputs_.size() && previous->inputs_[source].ring == input->ring &&
        previous->inputs_[source].keep == input->keep) {
        cells = std::move(previous->tables_[source]);
        taken = true;
    } else {
        cells = std::make_unique<geometry::ConvexCells>(input->ring, input->keep);
    }
    if (!cells->valid()) return taken;
    auto& cells_of_sites = crossing_cell_[area];
    cells_of_sites.assign(table->size(), -1);
    for (std::size_t i = 0; i < table->size(); ++i) {
        if (!table->passage_status[i].empty()) continue;
        if (const auto c = cells->locate(table->crossing_sites[i])) cells_of_sites[i] = static_cast<std::int32_t>(*c);
    }
    tables_[area] = std::move(cells);
    way_ids_[area] = graph.area(area).way_id;
    return taken;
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
