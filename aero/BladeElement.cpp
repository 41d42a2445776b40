#include "aero/BladeElement.h"

#include <cmath>

namespace rotorsim::aero {

SectionLoads calcSectionLoads(const SectionInput& in) {
    SectionLoads out;
    const double U2 = in.UT * in.UT + in.UP * in.UP;
    if (U2 <= 0 || !in.airfoil) return out;
    const double U = std::sqrt(U2);
    out.alpha = in.twist + std::atan2(-in.UP, in.UT);
    out.mach = U / in.soundSpeed;
    const SectionCoefficients c = in.airfoil->calc(out.alpha, out.mach);
    out.cl = c.cl * in.liftFactor;
    out.cd = c.cd;
    const double q = 0.5 * in.density * U2;
    // drag along the relative air velocity (-UT, -UP)/U, lift normal to it: (-UP, UT)/U
    const double dLE = -in.UT / U, dZ = -in.UP / U;
    const double lLE = -in.UP / U, lZ = in.UT / U;
    out.fLE = q * in.chord * (out.cl * lLE + out.cd * dLE);
    out.fZ = q * in.chord * (out.cl * lZ + out.cd * dZ);
    out.mPitch = q * in.chord * in.chord * c.cm;
    return out;
}

} // namespace rotorsim::aero
