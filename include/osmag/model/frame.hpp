// The local metric frame: an East-North-Up tangent plane at the root node on the WGS84
// ellipsoid, ellipsoidal height 0 (GeographicLib::LocalCartesian). x east, y north, metres.
// Coordinates become doubles in this frame once, at load; geometry predicates then work
// on these doubles exactly.
#pragma once

#include <memory>

namespace osmag::model {

struct LocalPoint {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const LocalPoint& a, const LocalPoint& b) noexcept {
        return a.x == b.x && a.y == b.y;
    }
    friend bool operator!=(const LocalPoint& a, const LocalPoint& b) noexcept { return !(a == b); }
};

struct GeoPoint {
    double lat = 0.0;
    double lon = 0.0;
};

class LocalFrame {
public:
    /// Frame with its origin at (lat, lon), height 0. Precondition: |lat| <= 90.
    LocalFrame(double origin_lat = 0.0, double origin_lon = 0.0);
    ~LocalFrame();
    LocalFrame(const LocalFrame&);
    LocalFrame& operator=(const LocalFrame&);
    LocalFrame(LocalFrame&&) noexcept;
    LocalFrame& operator=(LocalFrame&&) noexcept;

    GeoPoint origin() const noexcept;
    /// WGS84 → local (the up component of ENU is dropped: points lie on the ellipsoid).
    LocalPoint to_local(double lat, double lon) const;
    /// Local → WGS84, the exact inverse of to_local for points on the tangent plane.
    GeoPoint to_geo(LocalPoint p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace osmag::model
