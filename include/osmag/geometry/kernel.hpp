// The one place where the CGAL kernels are chosen. Input coordinates are doubles in the
// local frame, exact as given, so predicates on Epick are exact. Epeck is only for
// constructing new points (intersections, offsets, overlap areas).
// Include this header only from .cpp files of the geometry and later modules: CGAL is
// heavy to compile (see docs/architecture.md).
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace osmag::geometry {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = ExactKernel::Point_2;
using ExactSegment = ExactKernel::Segment_2;

}  // namespace osmag::geometry
