// Bailey-type rotors on the Simbody system (private: includes Simbody).
#pragma once
#include "aero/BaileyRotor.h"
#include "sim/Assembly.h"

namespace rotorsim {

struct BaileyRuntime {
    BaileyRotorDesc desc;
    aero::BaileyRotorParams params;
    SimTK::MobilizedBodyIndex body; ///< the parent part's body
    SimTK::Transform X_BH;          ///< hub frame in the body frame (z along the thrust)
    int driver = -1;                ///< index into Assembly::rotors
    int washRotor = -1;             ///< index into Assembly::rotors, -1 if none
    double theta0 = 0;              ///< collective when no flight controls own it [rad]
    double rho = 0;                 ///< air density of the model's atmosphere [kg/m^3]
};

/// Loads of a Bailey rotor at a state.
struct BaileyLoadsNow {
    double omega = 0;                        ///< [rad/s], in its direction of rotation
    double thrust = 0, Hforce = 0, Yforce = 0, torque = 0; ///< [N], aerodynamic torque the drive supplies [N m]
    double CT = 0, CQ = 0, CH = 0, CY = 0, mu = 0, lambdaClimb = 0, lambdaInduced = 0;
    double beta0 = 0, beta1c = 0, beta1s = 0; ///< flapping in hub axes (azimuth from hub x) [rad]
    double blockage = 0, theta0 = 0, psiDownwind = 0;
    double hubRoll = 0, hubPitch = 0;        ///< centre-spring moment on the hub, hub x and y [N m]
    SimTK::Vec3 force_G{0}, moment_G{0};     ///< on the parent body at the hub, ground frame
    double rho = 0;
};
BaileyLoadsNow calcBaileyLoads(const Assembly& a, const BaileyRuntime& b, const SimTK::State& s);

} // namespace rotorsim
