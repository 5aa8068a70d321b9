// Random polygons for the geometry tests (earcut.hpp-style invariant tests).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "osmag/model/frame.hpp"

namespace osmag::test {

/// A star-shaped (hence simple) polygon with integer vertices around (0, 0): long thin
/// spikes and deep notches give many reflex vertices and long diagonal edges, and the
/// integer grid gives exact collinearities.
inline std::vector<model::LocalPoint> random_star(std::mt19937& rng, int vertices) {
    std::uniform_real_distribution<double> radius(5.0, 60.0);
    std::vector<model::LocalPoint> ring;
    for (int i = 0; i < vertices; ++i) {
        const double angle = 2 * M_PI * i / vertices;
        const double r = radius(rng);
        ring.push_back({std::round(r * std::cos(angle)), std::round(r * std::sin(angle))});
    }
    return ring;
}

}  // namespace osmag::test
