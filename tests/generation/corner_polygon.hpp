// Corner rings as CGAL polygons, for the segmentation tests' independent checks
// (simplicity, orientation) on Epick: integer coordinates are exact doubles.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include "osmag/generation/free_space.hpp"

namespace osmag::test {

using CornerKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CornerPolygon = CGAL::Polygon_2<CornerKernel>;

inline CornerPolygon corner_polygon(const generation::CornerRing& ring) {
    CornerPolygon p;
    for (const auto& c : ring) p.push_back({double(c.i), double(c.j)});
    return p;
}

}  // namespace osmag::test
