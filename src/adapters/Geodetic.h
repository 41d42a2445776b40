// WGS-84 geodetic coordinates for the FlightGear output (docs/adapters.md). Internal.
//
// The ground frame G (x north, y east, z down) is the local tangent frame of the ellipsoid at its
// origin: a point p_G of G is at ECEF r_origin + R_EG p_G, R_EG's columns the north, east and down
// unit vectors at the origin.
#pragma once
#include "adapters/Adapters.h"
#include "rotorsim/Model.h"

namespace rotorsim::adapters {

/// WGS-84 defining parameters [NIMA TR8350.2, "Department of Defense World Geodetic System 1984",
/// 3rd ed., 2000, table 3.1]: semi-major axis a [m] and flattening f.
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;

/// Earth-centred, Earth-fixed position of a geodetic point [m].
Vec3 geodeticToEcef(const Geodetic& g);
/// The inverse (fixed-point iteration on the latitude; converged to 1e-14 rad, not for points within
/// 1 km of the Earth's axis).
Geodetic ecefToGeodetic(const Vec3& r);
/// The geodetic position of a point given in G (NED from \p origin) [m].
Geodetic groundToGeodetic(const Geodetic& origin, const Vec3& p_G);

} // namespace rotorsim::adapters
