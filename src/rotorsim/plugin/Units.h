// Unit parsing for model files: a unit string is a product/quotient of base
// units with integer powers ("N*m*s/rad", "kg*m^2", "ft", "deg"). It is
// converted once, on reading, to SI and radians.
#pragma once
#include "rotorsim/Export.h"
#include <array>
#include <string>

namespace rotorsim::units {

/// Exponents of mass, length, time, angle and temperature.
struct Dim {
    std::array<int, 5> e{0, 0, 0, 0, 0};
    bool operator==(const Dim& o) const { return e == o.e; }
    bool operator!=(const Dim& o) const { return e != o.e; }
};

struct Parsed {
    double scale = 1; ///< multiply a value in this unit to get SI/radians
    Dim dim;
};

/// Parse a unit string. Returns false (and a reason) if a token is unknown.
ROTORSIM_API bool parseUnit(const std::string& unit, Parsed& out, std::string& why);

/// The largest magnitude a model-file quantity of dimension \p d may have in SI (docs/model-format.md,
/// "Physical ranges"): no quantity of an aircraft comes near it, and products of up to three such
/// values stay finite, so an overflow cannot defeat a later check (an inertia's triangle inequality).
ROTORSIM_API double maxMagnitude(const Dim& d);

/// Human-readable dimension, e.g. "torque per angle (N*m/rad)".
ROTORSIM_API std::string describe(const Dim& d);

// Dimensions used by the model reader.
inline constexpr Dim dim(int m, int l, int t, int a, int k = 0) { return Dim{{m, l, t, a, k}}; }
inline const Dim kDimless = dim(0, 0, 0, 0);
inline const Dim kLength = dim(0, 1, 0, 0);
inline const Dim kMass = dim(1, 0, 0, 0);
inline const Dim kTime = dim(0, 0, 1, 0);
inline const Dim kAngle = dim(0, 0, 0, 1);
inline const Dim kAngularRate = dim(0, 0, -1, 1);
inline const Dim kVelocity = dim(0, 1, -1, 0);
inline const Dim kAccel = dim(0, 1, -2, 0);
inline const Dim kInertia = dim(1, 2, 0, 0);
inline const Dim kFirstMoment = dim(1, 1, 0, 0);
inline const Dim kTorque = dim(1, 2, -2, 0);
inline const Dim kForce = dim(1, 1, -2, 0);
inline const Dim kRotStiffness = dim(1, 2, -2, -1);
inline const Dim kRotDamping = dim(1, 2, -1, -1);
inline const Dim kMassPerLength = dim(1, -1, 0, 0);
inline const Dim kBendingStiffness = dim(1, 3, -2, 0); // N m^2
inline const Dim kForcePerVelocity = dim(1, 0, -1, 0);
inline const Dim kPerAngle = dim(0, 0, 0, -1);
inline const Dim kPerAngle2 = dim(0, 0, 0, -2);
inline const Dim kTemperature = dim(0, 0, 0, 0, 1);

} // namespace rotorsim::units
