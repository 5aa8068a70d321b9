// Doorway cuts: reflex corners paired with their mutual nearest reflex corner across free
// space, one cut per wall opening, no two cuts crossing.
#include "osmag/generation/doorways.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "region_boundary.hpp"
#include "wall_cuts.hpp"

namespace osmag::generation {
namespace {

using detail::Int;
using detail::orient;
using detail::segments_meet;
using detail::distance2;
using detail::RegionBoundary;

struct Corner {
    std::size_t ring;   // in the region's ring list (0: outer)
    std::size_t index;  // in that ring
    GridCorner at;
};

// Corner p (ring, index) ends a straight wall run that points away from q: following the
// ring from p one way or the other, the corners stay within `tolerance` of the line pq
// and reach `min_run` beyond p, away from q. The tolerance lets the run start behind a
// rounded or chamfered wall end.
bool ends_wall_run(const RegionBoundary& boundary, const Corner& p, GridCorner q, double min_run, double tolerance) {
    const std::size_t n = boundary.rings()[p.ring]->size();
    const double length = std::sqrt(double(distance2(p.at, q)));
    for (const std::size_t step : {std::size_t{1}, n - 1}) {
        for (std::size_t k = (p.index + step) % n, walked = 1; walked < n; k = (k + step) % n, ++walked) {
            const GridCorner o = boundary.at(p.ring, k);
            const double off = std::abs(double(orient(p.at, q, o))) / length;
            const double away =
                -double((Int{o.i} - p.at.i) * (Int{q.i} - p.at.i) + (Int{o.j} - p.at.j) * (Int{q.j} - p.at.j)) / length;
            if (off > tolerance || away < -tolerance) break;
            if (away >= min_run) return true;
        }
    }
    return false;
}

// Each reflex corner's nearest reflex corner across free space (-1: none within reach):
// within max_width_cells, or within max_wall_gap_cells when at least one of the two ends a
// straight wall run along the cut's line. One is enough: real doors open between a wall's
// end and a pillar or a cross wall whose faces do not continue the line (SIST_1's west
// wing); requiring both left those rooms merged with their corridor.
std::vector<long> nearest_partners(const RegionBoundary& boundary, const std::vector<Corner>& corners,
                                   const DoorwayOptions& options) {
    const double narrow = std::max(0.0, options.max_width_cells);
    const double reach = std::max(narrow, options.max_wall_gap_cells);
    const auto narrow2 = static_cast<Int>(std::floor(narrow * narrow));
    const auto reach2 = static_cast<Int>(std::floor(reach * reach));
    std::vector<std::size_t> by_i(corners.size());
    for (std::size_t k = 0; k < by_i.size(); ++k) by_i[k] = k;
    std::sort(by_i.begin(), by_i.end(), [&](std::size_t x, std::size_t y) {
        return std::make_tuple(corners[x].at.i, x) < std::make_tuple(corners[y].at.i, y);
    });
    std::vector<long> partner(corners.size(), -1);
    std::vector<Int> best(corners.size(), 0);
    const auto offer = [&](std::size_t x, std::size_t y, Int d2) {
        if (partner[x] < 0 || d2 < best[x] || (d2 == best[x] && long(y) < partner[x])) partner[x] = long(y), best[x] = d2;
    };
    for (std::size_t s = 0; s < by_i.size(); ++s) {
        const Corner& p = corners[by_i[s]];
        for (std::size_t t = s + 1; t < by_i.size() && Int{corners[by_i[t]].at.i} - p.at.i <= Int(reach); ++t) {
            const Corner& q = corners[by_i[t]];
            const Int d2 = distance2(p.at, q.at);
            if (d2 > reach2 || d2 == 0) continue;
            if (d2 > narrow2 &&
                !(ends_wall_run(boundary, p, q.at, options.min_wall_run_cells, options.wall_line_tolerance_cells) ||
                  ends_wall_run(boundary, q, p.at, options.min_wall_run_cells, options.wall_line_tolerance_cells)))
                continue;
            if (!boundary.free_segment(p.at, q.at)) continue;
            offer(by_i[s], by_i[t], d2);
            offer(by_i[t], by_i[s], d2);
        }
    }
    return partner;
}

bool adjacent(const RegionBoundary& boundary, const Corner& x, const Corner& y) {
    if (x.ring != y.ring) return false;
    const std::size_t n = boundary.rings()[x.ring]->size();
    return (x.index + 1) % n == y.index || (y.index + 1) % n == x.index;
}

struct Cut {
    std::size_t a, b;  // indexes into the region's reflex corners, a < b
    Int length2;
};

// Of two cuts across one wall opening (each end of one a boundary edge from an end of the
// other), the longer (then the later) goes; then each cut that crosses a kept shorter one.
std::vector<Cut> one_per_opening(const RegionBoundary& boundary, const std::vector<Corner>& corners,
                                 std::vector<Cut> cuts) {
    std::sort(cuts.begin(), cuts.end(),
              [](const Cut& x, const Cut& y) { return std::tie(x.length2, x.a, x.b) < std::tie(y.length2, y.a, y.b); });
    std::vector<Cut> kept;
    for (const Cut& cut : cuts) {
        const auto twin = [&](const Cut& other) {
            const Corner &p = corners[cut.a], &q = corners[cut.b], &r = corners[other.a], &s = corners[other.b];
            return (adjacent(boundary, p, r) && adjacent(boundary, q, s)) ||
                   (adjacent(boundary, p, s) && adjacent(boundary, q, r));
        };
        const auto crosses = [&](const Cut& other) {
            return segments_meet(corners[cut.a].at, corners[cut.b].at, corners[other.a].at, corners[other.b].at);
        };
        if (std::none_of(kept.begin(), kept.end(), [&](const Cut& other) { return twin(other) || crosses(other); }))
            kept.push_back(cut);
    }
    std::sort(kept.begin(), kept.end(), [](const Cut& x, const Cut& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
    return kept;
}

// Twice the signed area of the polygon ring[from], ..., ring[to] (ring order), closed by
// the cut back to ring[from]. With free space on the ring's left, a positive value is free
// space the cut closes off.
Int twice_side_area(const CornerRing& ring, std::size_t from, std::size_t to) {
    Int twice = 0;
    for (std::size_t k = from; k != to; k = (k + 1) % ring.size()) {
        const GridCorner a = ring[k], b = ring[(k + 1) % ring.size()];
        twice += Int{a.i} * b.j - Int{b.i} * a.j;
    }
    return twice + Int{ring[to].i} * ring[from].j - Int{ring[from].i} * ring[to].j;
}

// A cut between two corners of one ring closes off at least `min_cells` of free space on
// every side it closes off.
bool closes_enough(const RegionBoundary& boundary, const Corner& p, const Corner& q, double min_cells) {
    if (min_cells <= 0 || p.ring != q.ring) return true;
    const CornerRing& ring = *boundary.rings()[p.ring];
    for (const Int twice : {twice_side_area(ring, p.index, q.index), twice_side_area(ring, q.index, p.index)})
        if (twice > 0 && double(twice) < 2 * min_cells) return false;
    return true;
}

}  // namespace

std::vector<DoorwayCut> doorway_cuts(const SimplifiedFreeSpace& space, const DoorwayOptions& options) {
    std::vector<DoorwayCut> out;
    const double reach = std::max({0.0, options.max_width_cells, options.max_wall_gap_cells});
    for (std::size_t r = 0; r < space.regions.size(); ++r) {
        std::vector<const CornerRing*> rings{&space.regions[r].outer};
        for (const auto& hole : space.regions[r].holes) rings.push_back(&hole);
        const RegionBoundary boundary(std::move(rings), static_cast<int>(std::ceil(reach)));
        std::vector<Corner> corners;
        for (std::size_t ring = 0; ring < boundary.rings().size(); ++ring)
            for (std::size_t k = 0; k < boundary.rings()[ring]->size(); ++k)
                if (boundary.reflex(ring, k)) corners.push_back({ring, k, boundary.at(ring, k)});
        const auto partner = nearest_partners(boundary, corners, options);
        std::vector<Cut> mutual;
        for (std::size_t x = 0; x < corners.size(); ++x) {
            if (partner[x] <= long(x) || partner[std::size_t(partner[x])] != long(x)) continue;
            const Corner& q = corners[std::size_t(partner[x])];
            if (!closes_enough(boundary, corners[x], q, options.min_side_cells)) continue;
            mutual.push_back({x, std::size_t(partner[x]), distance2(corners[x].at, q.at)});
        }
        std::vector<DoorwayCut> region_cuts;
        for (const Cut& cut : one_per_opening(boundary, corners, std::move(mutual))) {
            DoorwayCut c;
            c.region = r;
            c.a = corners[cut.a].at;
            c.b = corners[cut.b].at;
            c.width_cells = std::sqrt(double(cut.length2));
            region_cuts.push_back(c);
        }
        const auto walls = detail::corner_wall_cuts(r, boundary, region_cuts, options);
        region_cuts.insert(region_cuts.end(), walls.begin(), walls.end());
        out.insert(out.end(), region_cuts.begin(), region_cuts.end());
    }
    return out;
}

}  // namespace osmag::generation
