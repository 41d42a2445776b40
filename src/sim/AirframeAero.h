// Airframe aerodynamics runtime (private, Simbody).
#pragma once
#include "aero/BodyAero.h"
#include "sim/Assembly.h"

namespace rotorsim {

struct AeroBodyRuntime {
    std::string name;
    aero::BodyAero model;
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BS; ///< surface frame in the body frame
    AeroBodyDesc::RotorWash wash;
    int washRotor = -1;    ///< index into Assembly::rotors, -1 if none
    double rho = 0;        ///< air density of the model's atmosphere [kg/m^3]
};

inline const std::string& b_name(const AeroBodyRuntime& b) { return b.name; }

} // namespace rotorsim
