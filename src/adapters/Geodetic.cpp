// WGS-84 conversions (Geodetic.h). The forward formula and the latitude iteration are the standard
// ones of B. Hofmann-Wellenhof, H. Lichtenegger, J. Collins, "GPS Theory and Practice", 5th ed.,
// Springer 2001, section 10.2.1 (ellipsoidal and Cartesian coordinates).
#include "adapters/Geodetic.h"

#include <cmath>

namespace rotorsim::adapters {

namespace {
constexpr double kE2 = kWgs84F * (2 - kWgs84F); // first eccentricity squared

double primeVerticalRadius(double latitude) {
    const double s = std::sin(latitude);
    return kWgs84A / std::sqrt(1 - kE2 * s * s);
}
} // namespace

Vec3 geodeticToEcef(const Geodetic& g) {
    const double N = primeVerticalRadius(g.latitude);
    const double cl = std::cos(g.latitude), sl = std::sin(g.latitude);
    return {(N + g.height) * cl * std::cos(g.longitude), (N + g.height) * cl * std::sin(g.longitude),
            (N * (1 - kE2) + g.height) * sl};
}

Geodetic ecefToGeodetic(const Vec3& r) {
    Geodetic g;
    g.longitude = std::atan2(r.y, r.x);
    const double p = std::hypot(r.x, r.y);
    double lat = std::atan2(r.z, p * (1 - kE2));
    for (int i = 0; i < 30; ++i) {
        const double N = primeVerticalRadius(lat);
        const double h = p * std::cos(lat) + (r.z + kE2 * N * std::sin(lat)) * std::sin(lat) - N;
        const double next = std::atan2(r.z, p * (1 - kE2 * N / (N + h)));
        const bool done = std::fabs(next - lat) < 1e-14;
        lat = next;
        if (done) break;
    }
    const double N = primeVerticalRadius(lat);
    g.latitude = lat;
    // valid at every latitude (no division by cos(lat))
    g.height = p * std::cos(lat) + (r.z + kE2 * N * std::sin(lat)) * std::sin(lat) - N;
    return g;
}

Geodetic groundToGeodetic(const Geodetic& origin, const Vec3& p) {
    const Vec3 o = geodeticToEcef(origin);
    const double sf = std::sin(origin.latitude), cf = std::cos(origin.latitude);
    const double sl = std::sin(origin.longitude), cl = std::cos(origin.longitude);
    // R_EG columns: north (-sf cl, -sf sl, cf), east (-sl, cl, 0), down (-cf cl, -cf sl, -sf)
    const Vec3 r{o.x - sf * cl * p.x - sl * p.y - cf * cl * p.z,
                 o.y - sf * sl * p.x + cl * p.y - cf * sl * p.z,
                 o.z + cf * p.x - sf * p.z};
    return ecefToGeodetic(r);
}

} // namespace rotorsim::adapters
