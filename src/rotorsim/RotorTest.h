// rotorsim public API: an isolated-rotor test stand. Plain C++.
//
// The named rotor is taken off its aircraft and mounted on a fixed stand
// (wind-tunnel style): shaft vertical, tilted aft by the shaft angle, the hub
// driven at constant speed, the air moving aft at the tunnel speed. It runs
// until the blade motion repeats from one revolution to the next, then reports
// revolution-averaged coefficients (definitions in docs/aerodynamics.md).
#pragma once
#include "rotorsim/Model.h"

#include <string>

namespace rotorsim {

struct RotorTestOptions {
    std::string rotor;            ///< "" = the model's first rotor with aerodynamics
    double collective = 0;        ///< theta0 [rad]
    double cyclicSine = 0;        ///< theta1s [rad]
    double cyclicCosine = 0;      ///< theta1c [rad]
    double rotorSpeed = -1;       ///< [rad/s]; < 0: the rotor's rated speed
    double windSpeed = 0;         ///< tunnel speed [m/s]
    double shaftAngle = 0;        ///< shaft angle of attack, aft tilt positive [rad]
    std::string inflow;           ///< a registered inflow model to use instead of the model's; "" keeps it
    bool gravity = false;         ///< apply the model's gravity to the blades
    double height = -1;           ///< hub height above the ground [m]; < 0: far from any ground
    double dt = 0;                ///< 0: the model's step, at most 2 deg of azimuth
    /// How the blades follow the swashplate on the stand: Prescribed (default) makes the hub
    /// azimuth and each blade's pitch motions of time; Constraint holds the pitch by a constraint
    /// (the same pitch, slower: a constraint solve per evaluation); PitchLink a stiff spring (lags).
    FeatheringMode feathering = FeatheringMode::Prescribed;
    int maxRevolutions = 120;
    double tolerance = 1e-4;      ///< relative change of CT, and [rad] change of flapping, between revolutions
    /// Start the blades and the inflow at their equilibrium in the hub frame (a Newton solve, see
    /// docs/performance.md): in hover the periodic solution itself. false: from the model's own
    /// initial state (blades undeflected, no inflow), which needs many more revolutions.
    bool equilibriumStart = true;
};

struct RotorTestResult {
    double CT = 0, CQ = 0, CP = 0, CH = 0, CY = 0;
    double hubRoll = 0, hubPitch = 0;   ///< revolution-averaged moments on the stand, shaft axes [N m]
    double CMx = 0, CMy = 0;            ///< the same over rho A (Omega R)^2 R
    double beta0 = 0, beta1c = 0, beta1s = 0; ///< tip flapping: beta = beta0 + beta1c cos psi + beta1s sin psi [rad], psi from downwind
    double lambdaInduced = 0;           ///< mean induced inflow ratio at the blades (the inflow state times the ground-effect factor)
    double lambdaTotal = 0;             ///< climb + induced
    double mu = 0;
    double figureOfMerit = 0;           ///< |CT|^1.5 / (sqrt(2) CP), a hover measure; NaN where CT = 0 or CP <= 0
    double thrust = 0, torque = 0, power = 0; ///< [N], [N m], [W]
    int revolutions = 0;
    bool converged = false;
    bool closedForm = false;            ///< an analytic (<bailey_rotor>) rotor: closed-form averages, no time integration
};

/// Throws ModelError / UsageError on a model without an aerodynamic rotor. A <bailey_rotor>
/// named in opts.rotor is evaluated from its closed forms (no blockage, no rotor wash on the stand).
ROTORSIM_API RotorTestResult runRotorTest(const ModelDesc& model, const RotorTestOptions& opts);

} // namespace rotorsim
