#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

#include "osmag/model/frame.hpp"

using osmag::model::GeoPoint;
using osmag::model::LocalFrame;
using osmag::model::LocalPoint;

namespace {
constexpr double root_lat = 31.17947960453, root_lon = 121.59139728492;
}

TEST_CASE("LocalFrame::to_local equals GeographicLib's ENU at height 0", "[model][frame]") {
    const LocalFrame frame(root_lat, root_lon);
    const GeographicLib::LocalCartesian reference(root_lat, root_lon, 0.0);
    CHECK(frame.origin().lat == root_lat);
    CHECK(frame.origin().lon == root_lon);
    const LocalPoint origin = frame.to_local(root_lat, root_lon);
    CHECK(std::abs(origin.x) < 1e-9);
    CHECK(std::abs(origin.y) < 1e-9);
    for (double dlat : {-0.09, -0.01, 0.0, 0.001, 0.05, 0.09}) {
        for (double dlon : {-0.1, -0.003, 0.0, 0.02, 0.1}) {
            double x, y, z;
            reference.Forward(root_lat + dlat, root_lon + dlon, 0.0, x, y, z);
            const LocalPoint p = frame.to_local(root_lat + dlat, root_lon + dlon);
            CHECK(std::abs(p.x - x) < 1e-3);
            CHECK(std::abs(p.y - y) < 1e-3);
        }
    }
}

TEST_CASE("LocalFrame::to_local matches geodesic distances near the origin", "[model][frame]") {
    // Within 1 km the tangent plane and the ellipsoid differ by < 1 mm horizontally
    // (R·θ³/6 ≈ 0.004 mm at 1 km), so a geodesic of 1000 m due east/north lands at x/y = 1000 m.
    const LocalFrame frame(root_lat, root_lon);
    const auto& geodesic = GeographicLib::Geodesic::WGS84();
    double lat = 0, lon = 0;
    geodesic.Direct(root_lat, root_lon, 0.0, 1000.0, lat, lon);
    LocalPoint north = frame.to_local(lat, lon);
    CHECK(std::abs(north.y - 1000.0) < 1e-3);
    CHECK(std::abs(north.x) < 1e-3);
    geodesic.Direct(root_lat, root_lon, 90.0, 1000.0, lat, lon);
    LocalPoint east = frame.to_local(lat, lon);
    // A geodesic starting due east stays (nearly) in the plane of the East axis and the
    // normal, so it runs along the x axis.
    CHECK(std::abs(east.x - 1000.0) < 1e-3);
    CHECK(std::abs(east.y) < 1e-3);
    // The parallel through the origin curves north of the East axis by x²·tan(lat)/(2N),
    // N the prime vertical radius: 0.0474 m at x = 1000 m here.
    const double n = 6378137.0 / std::sqrt(1 - 0.00669437999014 * std::pow(std::sin(root_lat * M_PI / 180), 2));
    const double dlon = 1000.0 / (n * std::cos(root_lat * M_PI / 180)) * 180 / M_PI;
    const LocalPoint parallel = frame.to_local(root_lat, root_lon + dlon);
    CHECK(std::abs(parallel.x - 1000.0) < 1e-3);
    const double expected_y = parallel.x * parallel.x * std::tan(root_lat * M_PI / 180) / (2 * n);
    CHECK(expected_y == Approx(0.0474).margin(0.0001));
    CHECK(std::abs(parallel.y - expected_y) < 1e-3);
}

TEST_CASE("LocalFrame::to_geo inverts to_local on the ellipsoid", "[model][frame]") {
    const LocalFrame frame(root_lat, root_lon);
    double worst = 0;
    for (double x = -10000; x <= 10000; x += 731.25) {
        for (double y = -10000; y <= 10000; y += 913.5) {
            const GeoPoint g = frame.to_geo({x, y});
            const LocalPoint back = frame.to_local(g.lat, g.lon);
            INFO("x " << x << " y " << y);
            // The bound is the resolution of the doubles themselves: one unit in the last
            // place of a longitude near 121.6° is 1.4e-14° = 1.3e-9 m here.
            CHECK(std::abs(back.x - x) < 2e-9);
            CHECK(std::abs(back.y - y) < 2e-9);
            worst = std::max(worst, std::hypot(back.x - x, back.y - y));
        }
    }
    CHECK(worst < 2e-9);
    for (double dlat : {-0.09, 0.0, 0.00001, 0.09}) {
        for (double dlon : {-0.1, 0.0, 0.0003, 0.1}) {
            const LocalPoint p = frame.to_local(root_lat + dlat, root_lon + dlon);
            const GeoPoint g = frame.to_geo(p);
            CHECK(std::abs(g.lat - (root_lat + dlat)) < 1e-9);
            CHECK(std::abs(g.lon - (root_lon + dlon)) < 1e-9);
        }
    }
}

TEST_CASE("LocalFrame copies and moves keep the origin", "[model][frame]") {
    const LocalFrame frame(10.0, 20.0);
    LocalFrame copy(frame);
    CHECK(copy.origin().lat == 10.0);
    LocalFrame assigned;
    CHECK(assigned.origin().lat == 0.0);
    assigned = copy;
    CHECK(assigned.origin().lon == 20.0);
    LocalFrame moved(std::move(copy));
    CHECK(moved.origin().lat == 10.0);
    const LocalPoint p = moved.to_local(10.001, 20.0);
    CHECK(p.y == Approx(110.6).margin(0.5));
    CHECK(p != LocalPoint{});
    CHECK(LocalPoint{1, 2} == LocalPoint{1, 2});
}
