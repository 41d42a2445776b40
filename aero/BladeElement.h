// Blade-element section loads. Plain C++ (no Simbody).
//
// Section frame: e_LE along the chord towards the leading edge at zero
// twist, z normal to it (up the shaft at zero pitch). The caller gives the
// air velocity relative to the section, resolved as
//   UT = -(w . e_LE)  (positive: air arriving at the leading edge),
//   UP = -(w . z)     (positive: air passing down through the disc),
// in the section frame of the pitched blade, so the blade's pitch is already
// in them. Angle of attack alpha = twist + atan2(-UP, UT), full range, so
// reversed flow (UT < 0) reads the table near +/-180 deg.
// Spanwise flow: independence principle. The radial component is left out of
// the angle of attack, the dynamic pressure and the drag. Lift is normal to
// the in-plane relative velocity (UT, UP), drag along it.
#pragma once
#include "aero/Airfoil.h"

namespace rotorsim::aero {

struct SectionInput {
    double UT = 0, UP = 0;      ///< [m/s]
    double chord = 0;           ///< [m]
    double twist = 0;           ///< built-in twist, nose-up positive [rad]
    double density = 1.225;     ///< [kg/m^3]
    double soundSpeed = 340.29; ///< [m/s]
    double liftFactor = 1;      ///< tip loss: multiplies cl (0 outboard of B R for the factor model)
    const Airfoil* airfoil = nullptr;
};

struct SectionLoads {
    double fLE = 0, fZ = 0; ///< force per unit span along e_LE and z [N/m]
    double mPitch = 0;      ///< pitching moment per unit span, nose-up [N m/m]
    double alpha = 0, mach = 0, cl = 0, cd = 0;
};

SectionLoads calcSectionLoads(const SectionInput& in);

} // namespace rotorsim::aero
