// Exact overlap and difference areas of simple polygons (CGAL Boolean set operations on
// the exact-constructions kernel). Used to *report* how much of a child lies outside its
// parent and how big an overlap is; whether there is an overlap at all is decided by the
// predicates in polygon.hpp. All CGAL code sits in src/geometry/boolean.cpp.
#pragma once

#include <optional>
#include <vector>

#include "osmag/geometry/polygon.hpp"

namespace osmag::geometry {

/// A polygon with holes: rings[0] is the outer boundary (counter-clockwise), the others
/// are holes (clockwise). Coordinates rounded from the exact result.
struct PolygonWithHoles {
    std::vector<Ring> rings;
};

struct BooleanResult {
    /// False when an input was not simple: nothing was computed.
    bool computed = false;
    /// Total area in m², the exact value rounded once to double.
    double area = 0.0;
    std::vector<PolygonWithHoles> pieces;
    /// A point strictly inside the largest piece, when there is one.
    std::optional<LocalPoint> representative_point;
};

/// Area of a simple ring in m², computed exactly and rounded once (orientation ignored).
/// O(n).
double exact_area(const Ring& ring);

/// a ∩ b. Preconditions: none (non-simple input gives computed == false).
/// O((n + k) log n) for n vertices and k crossings.
BooleanResult intersection(const Ring& a, const Ring& b);

/// a \ b (the part of a outside b). Same conventions as intersection().
BooleanResult difference(const Ring& a, const Ring& b);

}  // namespace osmag::geometry
