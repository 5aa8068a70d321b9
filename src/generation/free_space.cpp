// Free space on pixel corners: clean the mask (fill small enclosed obstacles, undo pinches,
// drop specks), label the regions, then follow each boundary edge by edge.
#include "osmag/generation/free_space.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace osmag::generation {
namespace {

// Directions of boundary edges; the free cell lies on an edge's left.
enum Direction : std::uint8_t { east = 0, north = 1, west = 2, south = 3 };
constexpr std::uint8_t no_edge = 255;
constexpr std::array<int, 4> step_i{1, 0, -1, 0};
constexpr std::array<int, 4> step_j{0, 1, 0, -1};

class Mask {
public:
    Mask(int width, int height, std::vector<std::uint8_t>& cells) : width_(width), height_(height), cells_(cells) {}

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    std::size_t size() const noexcept { return cells_.size(); }
    std::size_t index(int i, int j) const noexcept {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i);
    }
    bool inside(int i, int j) const noexcept { return i >= 0 && j >= 0 && i < width_ && j < height_; }
    /// Outside the grid is not free.
    bool free(int i, int j) const noexcept { return inside(i, j) && cells_[index(i, j)] != 0; }
    void set(std::size_t index, bool is_free) noexcept { cells_[index] = is_free ? 1 : 0; }
    bool free_at(std::size_t index) const noexcept { return cells_[index] != 0; }

private:
    int width_;
    int height_;
    std::vector<std::uint8_t>& cells_;
};

using CellList = std::vector<std::pair<int, int>>;

struct FloodResult {
    std::size_t cells = 0;
    bool border = false;  ///< a cell on the grid's edge
};

// Visits the component of cell (si, sj): the cells of the same freedom (4- or 8-connected)
// whose label is `from`, relabelled `to` (from != to) and passed to `visit` as they are
// reached. `stack` is scratch. O(component).
template <class Visit>
FloodResult flood(const Mask& mask, int si, int sj, bool eight, std::vector<std::int32_t>& labels, std::int32_t from,
                  std::int32_t to, CellList& stack, Visit&& visit) {
    const bool is_free = mask.free(si, sj);
    const int w = mask.width(), h = mask.height();
    FloodResult result;
    stack.assign(1, {si, sj});
    labels[mask.index(si, sj)] = to;
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        ++result.cells;
        if (i == 0 || j == 0 || i == w - 1 || j == h - 1) result.border = true;
        visit(i, j);
        for (int dj = -1; dj <= 1; ++dj) {
            for (int di = -1; di <= 1; ++di) {
                if ((di == 0 && dj == 0) || (!eight && di != 0 && dj != 0)) continue;
                const int ni = i + di, nj = j + dj;
                if (!mask.inside(ni, nj)) continue;
                const std::size_t n = mask.index(ni, nj);
                if (labels[n] != from || mask.free_at(n) != is_free) continue;
                labels[n] = to;
                stack.emplace_back(ni, nj);
            }
        }
    }
    return result;
}

// Enclosed obstacles (8-connected, not touching the border) below `min_cells` become free.
void fill_small_obstacles(Mask& mask, std::size_t min_cells, std::vector<std::int32_t>& labels, CellList& stack,
                          FreeSpaceReport& report) {
    if (min_cells == 0) return;
    const auto nothing = [](int, int) {};
    for (int j = 0; j < mask.height(); ++j) {
        for (int i = 0; i < mask.width(); ++i) {
            const std::size_t at = mask.index(i, j);
            if (labels[at] != -1 || mask.free_at(at)) continue;
            const auto found = flood(mask, i, j, true, labels, -1, 0, stack, nothing);
            if (found.border || found.cells >= min_cells) continue;
            // Made free and labelled -1 again: the region labelling visits them next.
            flood(mask, i, j, true, labels, 0, -1, stack, [&](int ci, int cj) { mask.set(mask.index(ci, cj), true); });
            ++report.obstacles_filled;
            report.obstacle_cells_filled += found.cells;
        }
    }
}

// The window of k cells along a row or a column at each cell: with `all`, whether the k
// cells starting there lie inside the grid and are all set (erosion); otherwise whether
// any of the k cells ending there is set (dilation).
struct Window {
    int k;
    bool all;
    std::uint8_t value(int count, int start, int n) const noexcept {
        return all ? (start + k <= n && count == k) : count > 0;
    }
};

// The window along every row, in place. O(cells).
void row_pass(std::vector<std::uint8_t>& bits, int w, int h, Window window, std::vector<std::uint8_t>& line) {
    line.resize(static_cast<std::size_t>(w));
    const int k = window.k;
    for (int j = 0; j < h; ++j) {
        std::uint8_t* row = bits.data() + std::size_t(j) * std::size_t(w);
        std::copy(row, row + w, line.begin());
        int count = 0;  // set cells in the current window
        if (window.all) {
            for (int i = w - 1; i >= 0; --i) {  // window [i, i + k)
                count += line[std::size_t(i)] - (i + k < w ? line[std::size_t(i + k)] : 0);
                row[i] = window.value(count, i, w);
            }
        } else {
            for (int i = 0; i < w; ++i) {  // window (i − k, i]
                count += line[std::size_t(i)] - (i >= k ? line[std::size_t(i - k)] : 0);
                row[i] = window.value(count, 0, w);
            }
        }
    }
}

// The window along every column, in place, a row at a time (cache-friendly): a count per
// column and a ring of the last k rows as they were (of min(k, h) rows: with k > h no row
// ever leaves the window). O(cells), at most the grid again of scratch.
void column_pass(std::vector<std::uint8_t>& bits, int w, int h, Window window) {
    const int k = std::min(window.k, h);
    const auto width = std::size_t(w);
    std::vector<int> count(width, 0);
    std::vector<std::uint8_t> ring(std::size_t(k) * width, 0);
    for (int step = 0; step < h; ++step) {
        // Erosion runs downwards (window [j, j + k)), dilation upwards (window (j − k, j]).
        const int j = window.all ? h - 1 - step : step;
        std::uint8_t* row = bits.data() + std::size_t(j) * width;
        std::uint8_t* saved = ring.data() + std::size_t(j % k) * width;  // the row k steps back
        const bool drop = step >= window.k;
        for (std::size_t i = 0; i < width; ++i) {
            count[i] += row[i] - (drop ? saved[i] : 0);
            saved[i] = row[i];
            row[i] = window.value(count[i], j, h);
        }
    }
}

// The morphological opening of the free mask by a k × k square: a free cell stays free
// when some k × k block of free cells holds it. Spurs and cracks narrower than k cells
// (laser rays into unknown space, gaps between racks no robot fits through) become
// obstacle; any free space that is a union of such blocks, a wall's staircase included,
// is unchanged. Separable: erosion by rows then columns, dilation likewise. O(cells), one
// byte a cell of scratch.
void prune_spurs(std::vector<std::uint8_t>& cells, int w, int h, int k, FreeSpaceReport& report) {
    if (k <= 1) return;
    std::vector<std::uint8_t> bits(cells), line;
    for (const bool all : {true, false}) {
        row_pass(bits, w, h, Window{k, all}, line);
        column_pass(bits, w, h, Window{k, all});
    }
    for (std::size_t at = 0; at < cells.size(); ++at)
        if (cells[at] != 0 && bits[at] == 0) cells[at] = 0, ++report.spur_cells_pruned;
}

int free_neighbours(const Mask& mask, int i, int j) {
    int count = 0;
    for (int d = 0; d < 4; ++d) count += mask.free(i + step_i[d], j + step_j[d]) ? 1 : 0;
    return count;
}

// The 2 × 2 block with lower-left cell (i, j), when it is a pinch: the free cell to clear
// (of its two free cells, the one with fewer free neighbours; the upper one on a tie).
std::optional<std::pair<int, int>> pinch_cell(const Mask& mask, int i, int j) {
    if (i < 0 || j < 0 || i + 1 >= mask.width() || j + 1 >= mask.height()) return std::nullopt;
    const bool a = mask.free(i, j), b = mask.free(i + 1, j), c = mask.free(i, j + 1), d = mask.free(i + 1, j + 1);
    std::pair<int, int> lower, upper;
    if (a && d && !b && !c) lower = {i, j}, upper = {i + 1, j + 1};
    else if (b && c && !a && !d) lower = {i + 1, j}, upper = {i, j + 1};
    else return std::nullopt;
    return free_neighbours(mask, lower.first, lower.second) < free_neighbours(mask, upper.first, upper.second) ? lower
                                                                                                              : upper;
}

// Clears one free cell of every pinch. A cleared cell can make a pinch of a block around
// it, so those four blocks are checked again at once (a small work list); terminates, as
// each step clears a free cell.
void clear_pinches(Mask& mask, FreeSpaceReport& report) {
    std::vector<std::pair<int, int>> blocks;
    for (int j = 0; j + 1 < mask.height(); ++j) {
        for (int i = 0; i + 1 < mask.width(); ++i) {
            if (!pinch_cell(mask, i, j)) continue;
            blocks.assign(1, {i, j});
            while (!blocks.empty()) {
                const auto [bi, bj] = blocks.back();
                blocks.pop_back();
                const auto cell = pinch_cell(mask, bi, bj);
                if (!cell) continue;
                mask.set(mask.index(cell->first, cell->second), false);
                ++report.pinch_cells_cleared;
                for (int dj = -1; dj <= 0; ++dj)
                    for (int di = -1; di <= 0; ++di) blocks.emplace_back(cell->first + di, cell->second + dj);
            }
        }
    }
}

// Labels every free cell with its region's number (regions numbered in cell order; -1
// elsewhere) and counts the regions' cells; regions below `min_cells` become obstacles
// first (specks). `labels` comes in -1 on every free cell.
void label_regions(Mask& mask, std::size_t min_cells, std::vector<std::int32_t>& labels, CellList& stack,
                   std::vector<FreeRegion>& regions, FreeSpaceReport& report) {
    constexpr std::int32_t dropped = -2;
    const auto nothing = [](int, int) {};
    for (int j = 0; j < mask.height(); ++j) {
        for (int i = 0; i < mask.width(); ++i) {
            const std::size_t at = mask.index(i, j);
            if (labels[at] != -1 || !mask.free_at(at)) continue;
            const auto number = static_cast<std::int32_t>(regions.size());
            const auto found = flood(mask, i, j, false, labels, -1, number, stack, nothing);
            if (found.cells < min_cells) {
                flood(mask, i, j, false, labels, number, dropped, stack,
                      [&](int ci, int cj) { mask.set(mask.index(ci, cj), false); });
                ++report.regions_dropped;
                report.region_cells_dropped += found.cells;
                continue;
            }
            regions.emplace_back();
            regions.back().cells = found.cells;
        }
    }
}

// The boundary edge leaving every corner (no_edge when none), free cells on the left.
std::vector<std::uint8_t> boundary_edges(const Mask& mask) {
    const int w = mask.width(), h = mask.height();
    const std::size_t corners_wide = static_cast<std::size_t>(w) + 1;
    std::vector<std::uint8_t> out((static_cast<std::size_t>(h) + 1) * corners_wide, no_edge);
    const auto leave = [&](int ci, int cj, Direction d) {
        auto& slot = out[static_cast<std::size_t>(cj) * corners_wide + static_cast<std::size_t>(ci)];
        if (slot != no_edge) throw std::logic_error("trace_free_space: two boundary edges leave one corner");
        slot = d;
    };
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            if (!mask.free(i, j)) continue;
            if (!mask.free(i, j - 1)) leave(i, j, east);
            if (!mask.free(i + 1, j)) leave(i + 1, j, north);
            if (!mask.free(i, j + 1)) leave(i + 1, j + 1, west);
            if (!mask.free(i - 1, j)) leave(i, j + 1, south);
        }
    }
    return out;
}

// The cell on the left of the edge leaving `corner` in direction d.
std::pair<int, int> cell_left_of(GridCorner corner, std::uint8_t d) {
    switch (d) {
        case east: return {corner.i, corner.j};
        case north: return {corner.i - 1, corner.j};
        case west: return {corner.i - 1, corner.j - 1};
        default: return {corner.i, corner.j - 1};
    }
}

// Follows the ring through `start` (its lowest, then leftmost corner, so a turning one),
// consuming its edges; keeps the turning corners.
CornerRing follow_ring(GridCorner start, std::vector<std::uint8_t>& out, std::size_t corners_wide) {
    CornerRing ring;
    GridCorner at = start;
    std::uint8_t previous = no_edge;
    do {
        auto& slot = out[static_cast<std::size_t>(at.j) * corners_wide + static_cast<std::size_t>(at.i)];
        const std::uint8_t d = slot;
        if (d == no_edge) throw std::logic_error("trace_free_space: a boundary ring does not close");
        slot = no_edge;
        if (d != previous) ring.push_back(at);
        previous = d;
        at = {at.i + step_i[d], at.j + step_j[d]};
    } while (at != start);
    return ring;
}

}  // namespace

std::int64_t twice_signed_area(const CornerRing& ring) noexcept {
    std::int64_t twice = 0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
        const GridCorner a = ring[k], b = ring[(k + 1) % ring.size()];
        twice += std::int64_t{a.i} * b.j - std::int64_t{b.i} * a.j;
    }
    return twice;
}

std::int64_t signed_area_cells(const CornerRing& ring) noexcept { return twice_signed_area(ring) / 2; }

FreeSpace trace_free_space(const OccupancyGrid& grid, const FreeSpaceOptions& options) {
    const std::uint64_t cells = std::uint64_t(grid.width()) * std::uint64_t(grid.height());
    if (cells > options.max_cells)
        throw GridError("grid", std::to_string(grid.width()) + " × " + std::to_string(grid.height()) +
                                    " cells are more than the " + std::to_string(options.max_cells) +
                                    " free space is traced on; use a coarser resolution");
    FreeSpace space;
    space.width = grid.width();
    space.height = grid.height();
    space.free.resize(grid.cells().size());
    for (std::size_t k = 0; k < space.free.size(); ++k) space.free[k] = grid.cells()[k] == Cell::free ? 1 : 0;
    Mask mask(space.width, space.height, space.free);
    std::vector<std::int32_t> label(space.free.size(), -1);
    CellList stack;
    fill_small_obstacles(mask, options.min_obstacle_cells, label, stack, space.report);
    prune_spurs(space.free, space.width, space.height, options.min_spur_cells, space.report);
    clear_pinches(mask, space.report);
    std::fill(label.begin(), label.end(), -1);
    label_regions(mask, options.min_region_cells, label, stack, space.regions, space.report);
    auto out = boundary_edges(mask);
    const std::size_t corners_wide = static_cast<std::size_t>(space.width) + 1;
    std::vector<bool> has_outer(space.regions.size(), false);
    for (std::size_t at = 0; at < out.size(); ++at) {
        if (out[at] == no_edge) continue;
        const GridCorner start{static_cast<int>(at % corners_wide), static_cast<int>(at / corners_wide)};
        const auto [ci, cj] = cell_left_of(start, out[at]);
        const auto region = static_cast<std::size_t>(label[mask.index(ci, cj)]);
        CornerRing ring = follow_ring(start, out, corners_wide);
        if (signed_area_cells(ring) > 0) {
            if (has_outer[region]) throw std::logic_error("trace_free_space: a region with two outer rings");
            has_outer[region] = true;
            space.regions[region].outer = std::move(ring);
        } else {
            space.regions[region].holes.push_back(std::move(ring));
        }
    }
    return space;
}

model::LocalPoint corner_point(const OccupancyGrid& grid, GridCorner corner) noexcept {
    return grid.map_point(corner.i * grid.resolution(), corner.j * grid.resolution());
}

}  // namespace osmag::generation
