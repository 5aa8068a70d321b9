// Splitting each region along its doorway cuts and around its obstacles, merging small
// faces, and telling rooms from corridors.
#include "osmag/generation/segment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "faces.hpp"
#include "region_cuts.hpp"

namespace osmag::generation {
namespace {

using detail::RegionCut;
using detail::TracedFaces;

// Length over width of the rectangle with the face's area and perimeter (1 when no
// rectangle has them: a shape rounder than a square).
double equivalent_aspect(double area, double perimeter) {
    const double half = perimeter / 2, disc = half * half - 4 * area;
    if (!(disc > 0) || area <= 0) return 1.0;
    const double length = (half + std::sqrt(disc)) / 2, width = (half - std::sqrt(disc)) / 2;
    return width > 0 ? length / width : 1.0;
}

bool below_minimum(const detail::TracedFace& face, const SegmentOptions& options) {
    return double(face.twice_area) < 2 * options.min_area_cells * subpixel * subpixel;
}

// How many other faces share a cut with face f.
std::size_t neighbours(const TracedFaces& traced, std::size_t f) {
    std::vector<std::size_t> others;
    for (const std::size_t c : traced.faces[f].cuts)
        others.push_back(traced.cut_left[c] == f ? traced.cut_right[c] : traced.cut_left[c]);
    std::sort(others.begin(), others.end());
    return std::size_t(std::unique(others.begin(), others.end()) - others.begin());
}

class RegionSplitter {
public:
    RegionSplitter(const SimplifiedRegion& region, const SegmentOptions& options) : options_(options) {
        scaled_.push_back(scaled(region.outer));
        for (const auto& hole : region.holes) scaled_.push_back(scaled(hole));
        for (const auto& ring : scaled_) rings_.push_back(&ring);
        for (std::size_t r = 0; r < rings_.size(); ++r)
            for (const GridCorner c : *rings_[r]) ring_of_.emplace(detail::corner_key(c), r);
    }

    /// Adds a doorway cut (in pixel corners); a cut at a point that already ends one is
    /// left out.
    void add_doorway(const DoorwayCut& doorway) {
        const GridCorner a = scaled(doorway.a), b = scaled(doorway.b);
        const auto ra = ring_of_.find(detail::corner_key(a));
        const auto rb = doorway.b_inside_edge ? ring_of_.end() : ring_of_.find(detail::corner_key(b));
        if (ra == ring_of_.end() || (!doorway.b_inside_edge && rb == ring_of_.end()) ||
            (doorway.b_inside_edge && (doorway.b_ring >= rings_.size() || doorway.b_edge >= rings_[doorway.b_ring]->size())))
            throw std::logic_error("segment_free_space: a doorway cut does not end on its region's boundary");
        for (const RegionCut& cut : cuts_)
            if (cut.a == a || cut.a == b || cut.b == a || cut.b == b) return;
        if (doorway.b_inside_edge)
            cuts_.push_back({a, b, ra->second, doorway.b_ring, detail::EdgeRef{doorway.b_ring, doorway.b_edge},
                             CutKind::doorway, std::nullopt});
        else
            cuts_.push_back({a, b, ra->second, rb->second, std::nullopt, CutKind::doorway, std::nullopt});
    }

    TracedFaces split(SegmentReport& report) {
        detail::RegionBoundary boundary(rings_, 16 * subpixel);
        for (const RegionCut& cut : cuts_) boundary.add_blocking_segment(cut.a, cut.b);
        const auto openings = detail::add_openings(boundary, cuts_, 4 * subpixel,
                                                    detail::Int(options_.min_pair_side_cells * subpixel));
        report.openings_added += openings.added;
        report.doorways_dropped += openings.doorways_dropped;
        for (;;) {
            TracedFaces traced = detail::trace_faces(rings_, cuts_);
            if (!merge_smallest(traced)) return traced;
            ++report.faces_merged;
        }
    }

    const std::vector<RegionCut>& cuts() const { return cuts_; }

private:
    // Removes the cut that merges the smallest face below the minimum into a neighbour:
    // the longest of its cuts whose removal keeps every face simple. False when none does.
    bool merge_smallest(const TracedFaces& traced) {
        std::vector<std::size_t> small;
        for (std::size_t f = 0; f < traced.faces.size(); ++f)
            if (below_minimum(traced.faces[f], options_)) small.push_back(f);
        std::stable_sort(small.begin(), small.end(), [&](std::size_t x, std::size_t y) {
            return traced.faces[x].twice_area < traced.faces[y].twice_area;
        });
        for (const std::size_t f : small) {
            std::vector<std::size_t> options = traced.faces[f].cuts;
            std::stable_sort(options.begin(), options.end(), [&](std::size_t x, std::size_t y) {
                return detail::distance2(cuts_[x].a, cuts_[x].b) > detail::distance2(cuts_[y].a, cuts_[y].b);
            });
            for (const std::size_t c : options)
                if (removable(c)) {
                    cuts_.erase(cuts_.begin() + std::ptrdiff_t(c));
                    return true;
                }
        }
        return false;
    }

    bool removable(std::size_t c) const {
        if (cuts_[c].ring_a == cuts_[c].ring_b) return true;
        std::vector<RegionCut> rest = cuts_;
        rest.erase(rest.begin() + std::ptrdiff_t(c));
        const auto state = detail::ring_graph_state(rings_.size(), rest);
        return state.connected && state.bridges.empty();
    }

    static GridCorner scaled(GridCorner c) { return {c.i * subpixel, c.j * subpixel}; }
    static CornerRing scaled(const CornerRing& ring) {
        CornerRing out;
        for (const GridCorner c : ring) out.push_back(scaled(c));
        return out;
    }

    const SegmentOptions& options_;
    std::vector<CornerRing> scaled_;
    std::vector<const CornerRing*> rings_;
    std::unordered_map<std::uint64_t, std::size_t> ring_of_;
    std::vector<RegionCut> cuts_;
};

// Appends the region's faces and cuts. A face that could not be merged (every cut of it
// is needed to keep the others simple), smaller than drop_area_cells and with at most one
// neighbour (a sliver between a table and a wall) is dropped with its cuts, like a free
// speck: its free space belongs to no area. Larger ones, and those that join two or more
// neighbours, stay.
void append_region(std::size_t region, const RegionSplitter& splitter, const TracedFaces& traced,
                   const SegmentOptions& options, Segmentation& out) {
    constexpr std::size_t dropped = static_cast<std::size_t>(-1);
    const std::size_t first = out.faces.size();
    std::vector<std::size_t> index(traced.faces.size(), dropped);
    for (std::size_t t = 0; t < traced.faces.size(); ++t) {
        const auto& face = traced.faces[t];
        const double cells = double(face.twice_area) / (2.0 * subpixel * subpixel);
        if (cells < options.drop_area_cells && neighbours(traced, t) <= 1) {
            ++out.report.small_faces_dropped;
            out.report.small_face_cells_dropped += cells;
            continue;
        }
        if (below_minimum(face, options)) ++out.report.small_faces_kept;
        SegmentFace f;
        f.region = region;
        f.ring = face.ring;
        f.twice_area = face.twice_area;
        f.aspect = equivalent_aspect(double(face.twice_area) / 2, face.perimeter);
        index[t] = out.faces.size();
        out.faces.push_back(std::move(f));
    }
    const auto& cuts = splitter.cuts();
    std::vector<std::size_t> passages(out.faces.size(), 0);
    for (std::size_t c = 0; c < cuts.size(); ++c) {
        const std::size_t left = index[traced.cut_left[c]], right = index[traced.cut_right[c]];
        if (left == dropped || right == dropped) continue;
        out.cuts.push_back({left, right, cuts[c].a, cuts[c].b, cuts[c].kind});
        ++passages[left], ++passages[right];
    }
    for (std::size_t f = first; f < out.faces.size(); ++f) {
        auto& face = out.faces[f];
        const bool corridor = face.aspect >= options.corridor_min_aspect && passages[f] >= options.corridor_min_passages;
        face.kind = corridor ? FaceKind::corridor : FaceKind::room;
    }
}

}  // namespace

Segmentation segment_free_space(const SimplifiedFreeSpace& space, const std::vector<DoorwayCut>& cuts,
                                const SegmentOptions& options) {
    Segmentation out;
    out.report.doorway_cuts = cuts.size();
    for (std::size_t r = 0; r < space.regions.size(); ++r) {
        RegionSplitter splitter(space.regions[r], options);
        for (const DoorwayCut& cut : cuts)
            if (cut.region == r) splitter.add_doorway(cut);
        const TracedFaces traced = splitter.split(out.report);
        append_region(r, splitter, traced, options, out);
    }
    std::sort(out.cuts.begin(), out.cuts.end(), [](const SegmentCut& x, const SegmentCut& y) {
        const auto lo = [](const SegmentCut& c) { return std::min(c.face_left, c.face_right); };
        const auto hi = [](const SegmentCut& c) { return std::max(c.face_left, c.face_right); };
        return std::make_tuple(lo(x), hi(x), x.a.j, x.a.i) < std::make_tuple(lo(y), hi(y), y.a.j, y.a.i);
    });
    return out;
}

}  // namespace osmag::generation
