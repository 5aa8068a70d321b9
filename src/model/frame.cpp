#include "osmag/model/frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <vector>

namespace osmag::model {

struct LocalFrame::Impl {
    GeoPoint origin;
    GeographicLib::LocalCartesian projection;
    Impl(double lat, double lon) : origin{lat, lon}, projection(lat, lon, 0.0) {}
};

LocalFrame::LocalFrame(double origin_lat, double origin_lon)
    : impl_(std::make_unique<Impl>(origin_lat, origin_lon)) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
    if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
    return *this;
}
// A moved-from frame may only be assigned to or destroyed (origin() still answers).
LocalFrame::LocalFrame(LocalFrame&& other) noexcept : impl_(std::move(other.impl_)) {}
LocalFrame& LocalFrame::operator=(LocalFrame&& other) noexcept {
    impl_.swap(other.impl_);
    return *this;
}

GeoPoint LocalFrame::origin() const noexcept { return impl_ ? impl_->origin : GeoPoint{}; }

LocalPoint LocalFrame::to_local(double lat, double lon) const {
    double x = 0, y = 0, z = 0;
    impl_->projection.Forward(lat, lon, 0.0, x, y, z);
    return {x, y};
}

GeoPoint LocalFrame::to_geo(LocalPoint p) const {
    // The point on the ellipsoid (h = 0) whose East/North components are (x, y) has some
    // up component z. Reverse(x, y, z) returns its height h(z), with dh/dz = cos of the
    // angle between the two verticals (1 - 1e-6 at 10 km), so z <- z - h converges to
    // machine precision in two or three steps.
    double lat = 0, lon = 0, h = 0, z = 0;
    for (int iteration = 0; iteration < 20; ++iteration) {
        impl_->projection.Reverse(p.x, p.y, z, lat, lon, h);
        if (!std::isfinite(h) || std::abs(h) < 1e-10) break;
        z -= h;
    }
    // Reverse's own rounding leaves ~1e-9 m; Newton steps on to_local itself remove it.
    // M's first two columns map an East/North step at the point to the origin's frame;
    // the radii of curvature turn metres into degrees.
    const double a = GeographicLib::Constants::WGS84_a(), f = GeographicLib::Constants::WGS84_f();
    const double e2 = f * (2 - f), degree = GeographicLib::Math::degree();
    // The residual is itself rounded (about one unit in the last place of geocentric
    // coordinates, ~1e-9 m), so keep the best of a few steps.
    GeoPoint best{lat, lon};
    double best_residual = HUGE_VAL;
    std::vector<double> m(9);
    for (int iteration = 0; iteration < 4; ++iteration) {
        double x = 0, y = 0, up = 0;
        impl_->projection.Forward(lat, lon, 0.0, x, y, up, m);
        const double dx = p.x - x, dy = p.y - y;
        const double residual = std::hypot(dx, dy);
        if (!(residual < best_residual)) break;
        best = {lat, lon};
        best_residual = residual;
        if (residual == 0) break;
        // [dx dy] = [[m0 m1] [m3 m4]] · [east north]
        const double det = m[0] * m[4] - m[1] * m[3];
        if (det == 0 || !std::isfinite(det)) break;
        const double east = (m[4] * dx - m[1] * dy) / det, north = (m[0] * dy - m[3] * dx) / det;
        const double sin_lat = std::sin(lat * degree), w = 1 - e2 * sin_lat * sin_lat;
        const double prime_vertical = a / std::sqrt(w), meridional = a * (1 - e2) / (w * std::sqrt(w));
        lat += north / meridional / degree;
        lon += east / (prime_vertical * std::cos(lat * degree)) / degree;
    }
    return best;
}

}  // namespace osmag::model
