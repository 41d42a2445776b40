// Airframe aerodynamics: fuselage, horizontal tail, fin or any lifting body,
// each at its own reference point with its own axes. Plain C++ (no Simbody).
//
// Surface axes (x forward, y right, z down). With the velocity of the surface
// relative to the local air u, v, w (u > 0 in forward flight):
//   alpha = atan2(w, u)  over -180..180 deg,  beta = atan2(v, sqrt(u^2 + w^2)) over -90..90 deg,
// and q = rho V^2 / 2. Every coefficient is the sum of its tables, each a
// function of alpha or of beta (e.g. GenHel's basic D/q(alpha) plus the
// increment dD/q(psi), psi = -beta):
//   drag D, side force Y and lift L in wind axes (drag along the relative
//   wind, lift normal to it in the surface x-z plane, side force normal to both),
//   rolling, pitching and yawing moments in surface axes,
//   force = q S C, moment = q S l C (S = l = 1 gives dimensional "/q" tables).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace rotorsim::aero {

enum class BodyCoefficient { Drag, Side, Lift, Roll, Pitch, Yaw };
enum class BodyVariable { Alpha, Beta };

struct BodyTable {
    BodyCoefficient coefficient = BodyCoefficient::Drag;
    BodyVariable variable = BodyVariable::Alpha;
    std::vector<double> x, y; ///< x [rad] ascending; linear interpolation, clamped at the ends
    double eval(double v) const;
};

struct BodyAeroLoads {
    std::array<double, 3> force{};  ///< surface axes [N]
    std::array<double, 3> moment{}; ///< surface axes, about the reference point [N m]
    double alpha = 0, beta = 0, q = 0; ///< the flow angles and dynamic pressure the tables saw (after interference)
};

/// Interference of the fuselage at a tail surface (GenHel style): the local flow angles are
/// turned by a downwash angle eps(alpha) and a sidewash angle sigma(beta) (alpha' = alpha - eps,
/// beta' = beta - sigma), and the dynamic pressure is scaled by ratios eta(alpha), eta(beta);
/// every table is indexed by the surface's own flow angles before the correction. Empty tables: none.
struct BodyInterference {
    BodyTable qRatioVsAlpha, qRatioVsBeta; ///< y: q_surface / q [-]
    BodyTable downwashVsAlpha;             ///< y: eps [rad]
    BodyTable sidewashVsBeta;              ///< y: sigma [rad]
};

class BodyAero {
public:
    BodyAero(std::vector<BodyTable> tables, double area, double length, BodyInterference interference = {})
        : m_tables(std::move(tables)), m_area(area), m_length(length), m_interference(std::move(interference)) {}
    /// Loads from the surface's velocity relative to the air (u, v, w) [m/s], surface axes.
    BodyAeroLoads calc(double u, double v, double w, double density) const;
    /// The summed coefficients at (alpha, beta), in the order Drag, Side, Lift, Roll, Pitch, Yaw.
    std::array<double, 6> calcCoefficients(double alpha, double beta) const;

private:
    std::vector<BodyTable> m_tables;
    double m_area, m_length;
    BodyInterference m_interference;
};

} // namespace rotorsim::aero
