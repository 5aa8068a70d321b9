// The simple peer that a doorway-based segmentation must beat (issue #14; one of the
// methods Bormann et al., ICRA 2016, survey): the exact Euclidean distance transform of
// the free space, its regional maxima as markers, and a watershed flood from them in
// order of decreasing distance. Each basin becomes an area. It finds rooms, but every
// bump of the distance along a corridor (a door, a corner) starts a basin of its own.
// For the tests only: it shows what the precision of osmag generate is worth.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "osmag/generation/generate.hpp"

namespace osmag::test {

/// Squared Euclidean distance of every cell centre to the nearest non-free cell centre
/// (Felzenszwalb and Huttenlocher's two-pass lower envelope), 0 on non-free cells.
inline std::vector<double> squared_distance_transform(const generation::OccupancyGrid& grid) {
    const int w = grid.width(), h = grid.height();
    const double inf = 1e20;
    std::vector<double> d(std::size_t(w) * std::size_t(h));
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) d[std::size_t(j) * w + i] = grid.at(i, j) == generation::Cell::free ? inf : 0.0;
    const auto pass = [&](std::size_t start, std::size_t stride, int n) {
        std::vector<double> f(static_cast<std::size_t>(n)), z(static_cast<std::size_t>(n) + 1);
        std::vector<int> v(static_cast<std::size_t>(n));
        for (int q = 0; q < n; ++q) f[q] = d[start + std::size_t(q) * stride];
        const auto meet = [&](int q, int r) {  // where the parabolas rooted at q and r cross
            return ((f[q] + double(q) * q) - (f[r] + double(r) * r)) / (2.0 * q - 2.0 * r);
        };
        int k = 0;
        v[0] = 0, z[0] = -inf, z[1] = inf;
        for (int q = 1; q < n; ++q) {
            double s = meet(q, v[k]);
            while (s <= z[k]) s = meet(q, v[--k]);  // z[0] = -inf stops it
            ++k, v[k] = q, z[k] = s, z[k + 1] = inf;
        }
        k = 0;
        for (int q = 0; q < n; ++q) {
            while (z[k + 1] < q) ++k;
            d[start + std::size_t(q) * stride] = double(q - v[k]) * (q - v[k]) + f[v[k]];
        }
    };
    for (int j = 0; j < h; ++j) pass(std::size_t(j) * w, 1, w);
    for (int i = 0; i < w; ++i) pass(std::size_t(i), std::size_t(w), h);
    return d;
}

/// The h-maxima transform of the distance (in cells): the distance lowered by h and
/// rebuilt under itself by dilation (a max-min flood), so that every peak less than h
/// above the saddle joining it to a higher one melts into that one.
inline std::vector<double> h_maxima(const std::vector<double>& distance, int w, int h, double depth) {
    std::vector<double> rebuilt(distance.size());
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry> queue;
    for (std::size_t c = 0; c < distance.size(); ++c) {
        rebuilt[c] = std::max(0.0, distance[c] - depth);
        queue.push({rebuilt[c], c});
    }
    while (!queue.empty()) {
        const auto [value, c] = queue.top();
        queue.pop();
        if (value < rebuilt[c]) continue;
        const int ci = int(c % std::size_t(w)), cj = int(c / std::size_t(w));
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ni = ci + di, nj = cj + dj;
                if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
                const std::size_t n = std::size_t(nj) * std::size_t(w) + std::size_t(ni);
                const double up = std::min(value, distance[n]);
                if (up > rebuilt[n]) rebuilt[n] = up, queue.push({up, n});
            }
    }
    return rebuilt;
}

/// Basin labels (-1 outside the free space): markers are the 8-connected plateaus of the
/// h-maxima of the distance transform (`depth` cells) that no neighbour exceeds; every
/// other free cell joins the basin that floods it first, highest distance first
/// (4-connected).
inline std::vector<long> watershed_labels(const generation::OccupancyGrid& grid, double depth) {
    const int w = grid.width(), h = grid.height();
    auto d = squared_distance_transform(grid);
    for (auto& v : d) v = std::sqrt(v);
    d = h_maxima(d, w, h, depth);
    std::vector<long> label(d.size(), -1);
    const auto at = [&](int i, int j) { return std::size_t(j) * std::size_t(w) + std::size_t(i); };
    const auto is_peak = [&](int i, int j) {
        const double v = d[at(i, j)];
        if (v <= 0) return false;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ni = i + di, nj = j + dj;
                if (ni >= 0 && nj >= 0 && ni < w && nj < h && d[at(ni, nj)] > v) return false;
            }
        return true;
    };
    long basins = 0;
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry> flood;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            if (label[at(i, j)] >= 0 || !is_peak(i, j)) continue;
            std::vector<std::size_t> stack{at(i, j)};  // the plateau, one marker
            label[at(i, j)] = basins;
            while (!stack.empty()) {
                const std::size_t c = stack.back();
                stack.pop_back();
                flood.push({d[c], c});
                const int ci = int(c % std::size_t(w)), cj = int(c / std::size_t(w));
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di) {
                        const int ni = ci + di, nj = cj + dj;
                        if (ni < 0 || nj < 0 || ni >= w || nj >= h || label[at(ni, nj)] >= 0) continue;
                        if (d[at(ni, nj)] == d[c] && is_peak(ni, nj)) label[at(ni, nj)] = basins, stack.push_back(at(ni, nj));
                    }
            }
            ++basins;
        }
    while (!flood.empty()) {
        const std::size_t c = flood.top().second;
        flood.pop();
        const int ci = int(c % std::size_t(w)), cj = int(c / std::size_t(w));
        for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
            const int ni = ci + di, nj = cj + dj;
            if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
            const std::size_t n = at(ni, nj);
            if (label[n] >= 0 || grid.at(ni, nj) != generation::Cell::free) continue;
            label[n] = label[c];
            flood.push({d[n], n});
        }
    }
    return label;
}

/// The basins as a Segmentation (each basin's largest traced region, its outer ring; no
/// passages), ready for floor_document.
inline generation::Segmentation watershed_segmentation(const generation::OccupancyGrid& grid, double depth) {
    const auto label = watershed_labels(grid, depth);
    const long basins = label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
    // Each basin's bounding box (plus a cell), traced on its own.
    std::vector<std::array<int, 4>> box(std::size_t(basins), {grid.width(), grid.height(), -1, -1});
    for (std::size_t c = 0; c < label.size(); ++c) {
        if (label[c] < 0) continue;
        auto& b = box[std::size_t(label[c])];
        const int i = int(c % std::size_t(grid.width())), j = int(c / std::size_t(grid.width()));
        b = {std::min(b[0], i), std::min(b[1], j), std::max(b[2], i), std::max(b[3], j)};
    }
    generation::Segmentation seg;
    for (long basin = 0; basin < basins; ++basin) {
        const auto& b = box[std::size_t(basin)];
        const int i0 = b[0] - 1, j0 = b[1] - 1, w = b[2] - b[0] + 3, h = b[3] - b[1] + 3;
        generation::OccupancyGrid mask(w, h, grid.resolution(), {}, generation::Cell::occupied);
        for (int j = 1; j < h - 1; ++j)
            for (int i = 1; i < w - 1; ++i)
                if (label[std::size_t(j0 + j) * std::size_t(grid.width()) + std::size_t(i0 + i)] == basin)
                    mask.set(i, j, generation::Cell::free);
        const auto traced = generation::trace_free_space(mask);
        const generation::FreeRegion* largest = nullptr;
        for (const auto& region : traced.regions)
            if (!largest || region.cells > largest->cells) largest = &region;
        if (!largest) continue;
        generation::SegmentFace face;
        for (const auto c : largest->outer)
            face.ring.push_back({(c.i + i0) * generation::subpixel, (c.j + j0) * generation::subpixel});
        face.twice_area = generation::twice_signed_area(face.ring);
        seg.faces.push_back(std::move(face));
    }
    return seg;
}

}  // namespace osmag::test
