// Clutter on rasterised floors, for the segmentation tests: tables in the rooms and
// speckle noise.
#pragma once

#include <cmath>
#include <cstdint>

#include "osmag/generation/occupancy_grid.hpp"
#include "osmag/model/area_graph.hpp"

namespace osmag::test {

// What a cluttered floor adds to a rasterised one: a table (1.0 m × 0.6 m, occupied) at
// the middle of every room, away from its door, and speckle: `speckle` of the free
// pixels turned occupied, chosen by a fixed linear congruential sequence.
struct Clutter {
    bool tables = false;
    double speckle = 0.0;
};

inline void add_clutter(generation::OccupancyGrid& grid, const model::AreaGraph& graph, double level,
                        const Clutter& clutter) {
    using generation::Cell;
    const double res = grid.resolution();
    if (clutter.tables)
        for (const auto& area : graph.areas()) {
            if (area.type != model::AreaType::room || !area.levels.contains(level)) continue;
            // The area's centroid (the door nodes on its boundary would pull a vertex mean).
            double twice = 0, cx = 0, cy = 0;
            for (std::size_t k = 0; k < area.polygon.size(); ++k) {
                const auto& a = area.polygon[k];
                const auto& b = area.polygon[(k + 1) % area.polygon.size()];
                const double cross = a.x * b.y - b.x * a.y;
                twice += cross, cx += (a.x + b.x) * cross, cy += (a.y + b.y) * cross;
            }
            cx /= 3 * twice, cy /= 3 * twice;
            const int i0 = int(std::floor((cx - 0.5 - grid.origin().x) / res));
            const int j0 = int(std::floor((cy - 0.3 - grid.origin().y) / res));
            for (int j = j0; j < j0 + int(std::lround(0.6 / res)); ++j)
                for (int i = i0; i < i0 + int(std::lround(1.0 / res)); ++i) grid.set(i, j, Cell::occupied);
        }
    if (clutter.speckle > 0) {
        std::uint64_t state = 12345;
        const std::size_t free = grid.count(Cell::free);
        const auto wanted = static_cast<std::size_t>(clutter.speckle * double(free));
        for (std::size_t made = 0; made < wanted;) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            const std::size_t c = std::size_t(state >> 33) % grid.cells().size();
            const int i = int(c % std::size_t(grid.width())), j = int(c / std::size_t(grid.width()));
            if (grid.at(i, j) == Cell::free) grid.set(i, j, Cell::occupied), ++made;
        }
    }
}

}  // namespace osmag::test
