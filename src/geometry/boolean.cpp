// The one translation unit with CGAL's Boolean set operations (slow to compile).
#include "osmag/geometry/boolean.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cmath>
#include <iterator>

#include "osmag/geometry/kernel.hpp"

namespace osmag::geometry {
namespace {

using ExactPolygon = CGAL::Polygon_2<ExactKernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<ExactKernel>;

// Boolean operations need simple, counter-clockwise outer boundaries.
std::optional<ExactPolygon> to_exact_polygon(const Ring& ring) {
    const Ring cleaned = without_consecutive_repeats(ring);
    if (!is_simple(cleaned)) return std::nullopt;
    ExactPolygon polygon;
    for (const auto& p : cleaned) polygon.push_back(ExactPoint(p.x, p.y));
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    return polygon;
}

Ring to_ring(const ExactPolygon& polygon) {
    Ring ring;
    ring.reserve(polygon.size());
    for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
        ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
    return ring;
}

template <class Operation>
BooleanResult run(const Ring& a, const Ring& b, Operation operation) {
    BooleanResult result;
    const auto pa = to_exact_polygon(a), pb = to_exact_polygon(b);
    if (!pa || !pb) return result;
    std::vector<ExactPolygonWithHoles> pieces;
    operation(*pa, *pb, std::back_inserter(pieces));
    result.computed = true;
    ExactKernel::FT total = 0;
    double largest = -1.0;
    for (const auto& piece : pieces) {
        ExactKernel::FT area = piece.outer_boundary().area();
        PolygonWithHoles out;
        out.rings.push_back(to_ring(piece.outer_boundary()));
        for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) {
            area += hole->area();  // holes are clockwise: negative area
            out.rings.push_back(to_ring(*hole));
        }
        total += area;
        const double piece_area = CGAL::to_double(area);
        if (piece_area > largest) {
            largest = piece_area;
            result.representative_point = interior_point(out.rings);
        }
        result.pieces.push_back(std::move(out));
    }
    result.area = CGAL::to_double(total);
    return result;
}

}  // namespace

double exact_area(const Ring& ring) {
    if (ring.size() < 3) return 0.0;
    const ExactPoint origin(ring[0].x, ring[0].y);
    ExactKernel::FT twice = 0;
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
        twice += CGAL::area(origin, ExactPoint(ring[i].x, ring[i].y), ExactPoint(ring[i + 1].x, ring[i + 1].y));
    }
    return std::abs(CGAL::to_double(twice));
}

BooleanResult intersection(const Ring& a, const Ring& b) {
    return run(a, b, [](const ExactPolygon& p, const ExactPolygon& q, auto out) { CGAL::intersection(p, q, out); });
}

BooleanResult difference(const Ring& a, const Ring& b) {
    return run(a, b, [](const ExactPolygon& p, const ExactPolygon& q, auto out) { CGAL::difference(p, q, out); });
}

}  // namespace osmag::geometry
