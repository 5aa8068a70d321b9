// Corner–wall doorway cuts: clearance minima of the medial axis between a reflex corner and
// a wall edge, found exactly (the foot of the perpendicular, the empty disc on the cut).
#include "wall_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <tuple>

namespace osmag::generation::detail {
namespace {

using Wide = __int128;

struct Candidate {
    std::size_t ring, k;  // the corner
    GridCorner p, q;
    EdgeRef edge;         // q lies inside it
    Int length2;
};

bool incident(const RegionBoundary& boundary, std::size_t ring, std::size_t k, EdgeRef e) {
    const std::size_t n = boundary.rings()[ring]->size();
    return e.ring == ring && (e.k == k || e.k == (k + n - 1) % n);
}

// The lattice point of edge e nearest the foot of the perpendicular from p, when the foot
// lies strictly inside e, p on its free side, within reach, and the point within half a
// cell of the foot.
std::optional<GridCorner> foot_point(const RegionBoundary& boundary, EdgeRef e, GridCorner p, double reach) {
    const GridCorner a = boundary.at(e.ring, e.k), b = boundary.at(e.ring, e.k + 1);
    const Int dx = Int{b.i} - a.i, dy = Int{b.j} - a.j, length2 = dx * dx + dy * dy;
    const Int along = (Int{p.i} - a.i) * dx + (Int{p.j} - a.j) * dy, side = orient(a, b, p);
    if (along <= 0 || along >= length2 || side <= 0) return std::nullopt;
    if (Wide{side} * side > Wide(std::floor(reach * reach)) * length2) return std::nullopt;
    const Int steps = std::gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
    const double t = double(along) / double(length2) * double(steps);
    const Int n = static_cast<Int>(std::llround(t));
    if (n < 1 || n > steps - 1) return std::nullopt;
    if (std::abs(t - double(n)) * std::sqrt(double(length2)) / double(steps) > 0.5) return std::nullopt;
    return GridCorner{static_cast<int>(a.i + dx / steps * n), static_cast<int>(a.j + dy / steps * n)};
}

// No boundary segment but `skip` comes strictly inside the disc with diameter pq: its
// midpoint is a point of the medial axis with clearance |pq| / 2. Exact, in doubled
// coordinates and 128-bit products.
bool empty_disc(const RegionBoundary& boundary, GridCorner p, GridCorner q, EdgeRef skip) {
    const Int mx = Int{p.i} + q.i, my = Int{p.j} + q.j;  // doubled midpoint
    const Int r2 = distance2(p, q);                        // doubled radius, squared
    const GridCorner mid{static_cast<int>(mx / 2), static_cast<int>(my / 2)};
    const Int reach = static_cast<Int>(std::ceil(std::sqrt(double(r2)) / 2)) + 2;
    for (const EdgeRef e : boundary.edges_near(mid, reach)) {
        if (e == skip) continue;
        const GridCorner a = boundary.at(e.ring, e.k), b = boundary.at(e.ring, e.k + 1);
        const Int ax = 2 * Int{a.i}, ay = 2 * Int{a.j}, bx = 2 * Int{b.i}, by = 2 * Int{b.j};
        const Int ux = bx - ax, uy = by - ay, vx = mx - ax, vy = my - ay;
        const Int dot = ux * vx + uy * vy, length2 = ux * ux + uy * uy;
        Wide inside;  // > 0: the segment's nearest point to the midpoint is inside the disc
        if (dot <= 0) {
            inside = Wide{r2} - (Wide{vx} * vx + Wide{vy} * vy);
        } else if (dot >= length2) {
            const Int wx = mx - bx, wy = my - by;
            inside = Wide{r2} - (Wide{wx} * wx + Wide{wy} * wy);
        } else {
            const Wide cross = Wide{ux} * vy - Wide{uy} * vx;
            inside = Wide{r2} * length2 - cross * cross;
        }
        if (inside > 0) return false;
    }
    return true;
}

// Twice the signed area of the ring's chain from corner `from` to edge e's start, then q.
Int twice_chain_area(const CornerRing& ring, std::size_t from, std::size_t to, GridCorner q) {
    std::vector<GridCorner> polygon;
    for (std::size_t k = from;; k = (k + 1) % ring.size()) {
        polygon.push_back(ring[k]);
        if (k == to) break;
    }
    polygon.push_back(q);
    return twice_signed_area(polygon);
}

bool closes_enough(const RegionBoundary& boundary, const Candidate& c, double min_side) {
    if (min_side <= 0 || c.edge.ring != c.ring) return true;
    const CornerRing& ring = *boundary.rings()[c.ring];
    const std::size_t n = ring.size();
    const Int one = twice_chain_area(ring, c.k, c.edge.k, c.q);
    const Int other = twice_chain_area(ring, (c.edge.k + 1) % n, c.k, c.q);  // from q on: q, ring[m+1] … ring[k]
    for (const Int twice : {one, other})
        if (twice > 0 && double(twice) < 2 * min_side) return false;
    return true;
}

// The clearance grows beyond the cut on both sides: neither edge at the corner runs along
// the wall (within 10° of parallel to it) for the cut's width or more. Along such an edge
// the free space stays as narrow as the cut: a long narrow room, not a doorway. A wall's
// end face (its thickness) is shorter.
bool widens_on_both_sides(const RegionBoundary& boundary, const Candidate& c) {
    const double ux = double(c.q.i) - c.p.i, uy = double(c.q.j) - c.p.j, width = std::hypot(ux, uy);
    const std::size_t n = boundary.rings()[c.ring]->size();
    for (const std::size_t k : {(c.k + 1) % n, (c.k + n - 1) % n}) {
        const GridCorner o = boundary.at(c.ring, k);
        const double ex = double(o.i) - c.p.i, ey = double(o.j) - c.p.j, length = std::hypot(ex, ey);
        if (length >= width && std::abs(ex * ux + ey * uy) <= 0.17 * length * width) return false;
    }
    return true;
}

bool adjacent_corner(const RegionBoundary& boundary, const Candidate& c, GridCorner other) {
    const std::size_t n = boundary.rings()[c.ring]->size();
    return boundary.at(c.ring, c.k + 1) == other || boundary.at(c.ring, c.k + n - 1) == other;
}

std::optional<Candidate> nearest_wall(const RegionBoundary& boundary, std::size_t ring, std::size_t k,
                                      const DoorwayOptions& options) {
    const GridCorner p = boundary.at(ring, k);
    std::optional<Candidate> best;
    for (const EdgeRef e : boundary.edges_near(p, static_cast<Int>(std::ceil(options.max_width_cells)) + 1)) {
        if (incident(boundary, ring, k, e)) continue;
        const auto q = foot_point(boundary, e, p, options.max_width_cells);
        if (!q) continue;
        const Int length2 = distance2(p, *q);
        if (double(length2) > options.max_width_cells * options.max_width_cells) continue;
        if (!best || length2 < best->length2) best = Candidate{ring, k, p, *q, e, length2};
    }
    return best;
}

}  // namespace

std::vector<DoorwayCut> corner_wall_cuts(std::size_t region, const RegionBoundary& boundary,
                                         const std::vector<DoorwayCut>& kept, const DoorwayOptions& options) {
    std::vector<Candidate> candidates;
    const auto& rings = boundary.rings();
    for (std::size_t ring = 0; ring < rings.size(); ++ring)
        for (std::size_t k = 0; k < rings[ring]->size(); ++k) {
            const GridCorner p = boundary.at(ring, k);
            if (!boundary.reflex(ring, k) ||
                std::any_of(kept.begin(), kept.end(), [&](const DoorwayCut& c) { return c.a == p || c.b == p; }))
                continue;
            const auto c = nearest_wall(boundary, ring, k, options);
            if (c && widens_on_both_sides(boundary, *c) && boundary.free_segment(c->p, c->q, c->edge) &&
                empty_disc(boundary, c->p, c->q, c->edge) && closes_enough(boundary, *c, options.min_side_cells))
                candidates.push_back(*c);
        }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
        return std::tie(x.length2, x.ring, x.k) < std::tie(y.length2, y.ring, y.k);
    });
    std::vector<DoorwayCut> out;
    for (const Candidate& c : candidates) {
        const auto clashes = [&](const DoorwayCut& other) {
            if (segments_meet(c.p, c.q, other.a, other.b)) return true;
            // The twin: the same opening seen from the wall's other face.
            for (const auto& [near, far] : {std::make_pair(other.a, other.b), std::make_pair(other.b, other.a)})
                if (adjacent_corner(boundary, c, near) &&
                    std::sqrt(double(distance2(far, c.q))) <= std::sqrt(double(distance2(near, c.p))) + 1.0)
                    return true;
            return false;
        };
        if (std::any_of(kept.begin(), kept.end(), clashes) || std::any_of(out.begin(), out.end(), clashes)) continue;
        DoorwayCut cut;
        cut.region = region;
        cut.a = c.p;
        cut.b = c.q;
        cut.width_cells = std::sqrt(double(c.length2));
        cut.b_inside_edge = true;
        cut.b_ring = c.edge.ring;
        cut.b_edge = c.edge.k;
        out.push_back(cut);
    }
    return out;
}

}  // namespace osmag::generation::detail
