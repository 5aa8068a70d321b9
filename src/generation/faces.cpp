// Face tracing on a region's plane graph: from each free half-edge, turn at every vertex to
// the neighbour just clockwise of the one we came from.
#include "faces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace osmag::generation::detail {
namespace {

constexpr std::size_t none = static_cast<std::size_t>(-1);

struct Vertex {
    GridCorner at;
    std::size_t next = none, prev = none;  // along its ring
    std::size_t cut = none;                // the cut ending here
    std::size_t partner = none;            // that cut's other end
};

// Which of the three sectors the direction d lies in, turning counter-clockwise from r:
// 0 in (0, π), 1 at π, 2 in (π, 2π).
int sector(Int rx, Int ry, Int dx, Int dy) noexcept {
    const Int cross = rx * dy - ry * dx;
    if (cross > 0) return 0;
    if (cross < 0) return 2;
    return 1;  // opposite: the same direction would be an overlapping edge
}

class Graph {
public:
    Graph(const std::vector<const CornerRing*>& rings, const std::vector<RegionCut>& cuts) {
        build_rings(rings, cuts);
        for (std::size_t c = 0; c < cuts.size(); ++c) {
            const std::size_t a = index_.at(corner_key(cuts[c].a)), b = index_.at(corner_key(cuts[c].b));
            if (vertices_[a].cut != none || vertices_[b].cut != none)
                throw std::logic_error("segment_free_space: a corner ends two cuts");
            vertices_[a].cut = vertices_[b].cut = c;
            vertices_[a].partner = b;
            vertices_[b].partner = a;
            cut_a_.push_back(cuts[c].a);
        }
    }

    TracedFaces trace(std::size_t cut_count) const {
        TracedFaces out;
        out.cut_left.assign(cut_count, none);
        out.cut_right.assign(cut_count, none);
        std::vector<char> ring_done(vertices_.size(), 0), cut_done(vertices_.size(), 0);
        for (std::size_t v = 0; v < vertices_.size(); ++v) {
            if (!ring_done[v]) out.faces.push_back(walk(v, vertices_[v].next, ring_done, cut_done, out));
            if (vertices_[v].cut != none && !cut_done[v])
                out.faces.push_back(walk(v, vertices_[v].partner, ring_done, cut_done, out));
        }
        return out;
    }

private:
    void build_rings(const std::vector<const CornerRing*>& rings, const std::vector<RegionCut>& cuts) {
        for (std::size_t r = 0; r < rings.size(); ++r) {
            const CornerRing& ring = *rings[r];
            std::vector<std::vector<GridCorner>> inside(ring.size());
            for (const RegionCut& cut : cuts) {
                if (cut.b_on && cut.b_on->ring == r) inside[cut.b_on->k].push_back(cut.b);
                if (cut.a_on && cut.a_on->ring == r) inside[cut.a_on->k].push_back(cut.a);
            }
            const std::size_t first = vertices_.size();
            for (std::size_t k = 0; k < ring.size(); ++k) {
                add_vertex(ring[k]);
                auto& points = inside[k];
                const GridCorner a = ring[k];
                std::sort(points.begin(), points.end(),
                          [&](GridCorner x, GridCorner y) { return distance2(a, x) < distance2(a, y); });
                for (const GridCorner p : points) add_vertex(p);
            }
            for (std::size_t v = first; v < vertices_.size(); ++v) {
                const std::size_t next = v + 1 < vertices_.size() ? v + 1 : first;
                vertices_[v].next = next;
                vertices_[next].prev = v;
            }
        }
    }

    void add_vertex(GridCorner at) {
        if (!index_.emplace(corner_key(at), vertices_.size()).second)
            throw std::logic_error("segment_free_space: a corner lies on two rings");
        vertices_.push_back({at});
    }

    // The edge leaving v after arriving from u: the neighbour whose direction is the last
    // one counter-clockwise from u's (the first clockwise).
    std::size_t turn(std::size_t u, std::size_t v) const {
        const Vertex& here = vertices_[v];
        const Int rx = Int{vertices_[u].at.i} - here.at.i, ry = Int{vertices_[u].at.j} - here.at.j;
        std::size_t best = none;
        for (const std::size_t w : {here.next, here.partner, here.prev}) {
            if (w == none || w == u) continue;
            if (best == none || ccw_after(rx, ry, vertices_[best].at, vertices_[w].at, here.at)) best = w;
        }
        return best;
    }

    // Direction v → w comes later counter-clockwise from r than v → x.
    static bool ccw_after(Int rx, Int ry, GridCorner x, GridCorner w, GridCorner v) {
        const Int xx = Int{x.i} - v.i, xy = Int{x.j} - v.j, wx = Int{w.i} - v.i, wy = Int{w.j} - v.j;
        const int sx = sector(rx, ry, xx, xy), sw = sector(rx, ry, wx, wy);
        if (sx != sw) return sw > sx;
        return xx * wy - xy * wx > 0;
    }

    TracedFace walk(std::size_t from, std::size_t to, std::vector<char>& ring_done, std::vector<char>& cut_done,
                    TracedFaces& out) const {
        TracedFace face;
        const std::size_t face_index = out.faces.size();
        const std::size_t start_from = from, start_to = to;
        do {
            const Vertex& f = vertices_[from];
            if (f.next == to) {
                ring_done[from] = 1;
            } else if (f.partner == to) {
                cut_done[from] = 1;
                const bool forward = f.at == cut_a_[f.cut];
                (forward ? out.cut_left : out.cut_right)[f.cut] = face_index;
                face.cuts.push_back(f.cut);
            } else {
                throw std::logic_error("segment_free_space: a face runs along the obstacle side of a wall");
            }
            face.ring.push_back(f.at);
            const std::size_t next = turn(from, to);
            from = to;
            to = next;
            if (face.ring.size() > vertices_.size()) throw std::logic_error("segment_free_space: a face does not close");
        } while (from != start_from || to != start_to);
        finish(face);
        return face;
    }

    static void finish(TracedFace& face) {
        double perimeter = 0;
        const std::size_t n = face.ring.size();
        for (std::size_t k = 0; k < n; ++k) perimeter += std::sqrt(double(distance2(face.ring[k], face.ring[(k + 1) % n])));
        face.twice_area = twice_signed_area(face.ring);
        face.perimeter = perimeter;
        const auto lowest = std::min_element(face.ring.begin(), face.ring.end(), [](GridCorner x, GridCorner y) {
            return std::tie(x.j, x.i) < std::tie(y.j, y.i);
        });
        std::rotate(face.ring.begin(), lowest, face.ring.end());
        std::sort(face.cuts.begin(), face.cuts.end());
        face.cuts.erase(std::unique(face.cuts.begin(), face.cuts.end()), face.cuts.end());
    }

    std::vector<Vertex> vertices_;
    std::vector<GridCorner> cut_a_;  // each cut's a end
    std::unordered_map<std::uint64_t, std::size_t> index_;
};

void check_simple(const TracedFace& face) {
    if (face.twice_area <= 0)
        throw std::logic_error("segment_free_space: a face is not counter-clockwise (an obstacle without openings)");
    std::vector<std::uint64_t> keys;
    for (const GridCorner c : face.ring) keys.push_back(corner_key(c));
    std::sort(keys.begin(), keys.end());
    if (std::adjacent_find(keys.begin(), keys.end()) != keys.end())
        throw std::logic_error("segment_free_space: a face visits a corner twice");
}

}  // namespace

TracedFaces trace_faces(const std::vector<const CornerRing*>& rings, const std::vector<RegionCut>& cuts) {
    const Graph graph(rings, cuts);
    TracedFaces traced = graph.trace(cuts.size());
    for (const TracedFace& face : traced.faces) check_simple(face);
    // Renumber the faces by first corner, so the order does not depend on vertex order.
    std::vector<std::size_t> order(traced.faces.size());
    for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        const GridCorner a = traced.faces[x].ring.front(), b = traced.faces[y].ring.front();
        return std::tie(a.j, a.i) < std::tie(b.j, b.i);
    });
    std::vector<std::size_t> rank(order.size());
    TracedFaces sorted;
    for (std::size_t f = 0; f < order.size(); ++f) {
        rank[order[f]] = f;
        sorted.faces.push_back(std::move(traced.faces[order[f]]));
    }
    for (const std::size_t f : traced.cut_left) sorted.cut_left.push_back(f == none ? none : rank[f]);
    for (const std::size_t f : traced.cut_right) sorted.cut_right.push_back(f == none ? none : rank[f]);
    return sorted;
}

}  // namespace osmag::generation::detail
