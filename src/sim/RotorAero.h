// Blade-element rotor aerodynamics on the Simbody tree: one Force::Custom per
// rotor computes every station of every blade in one pass from the State and
// applies the loads to the segment bodies; a custom subsystem owns the inflow
// states (continuous Z variables). Private header (Simbody).
#pragma once
#include "aero/Airfoil.h"
#include "aero/Atmosphere.h"
#include "sim/Assembly.h"

#include <memory>
#include <vector>

namespace rotorsim {

struct AeroStation {
    BuiltPart body;        ///< the segment body carrying the station
    SimTK::Vec3 p_BS;      ///< station point in that body's frame [m]
    double r = 0, dr = 0;  ///< radius from the shaft and width [m]
    double rInner = 0;     ///< inner edge of its strip [m] (the station sits at the strip's area-mid radius for equal annuli)
    double chord = 0, twist = 0;
    const aero::Airfoil* airfoil = nullptr;
    int blade = 0;
};

/// Revolution-independent loads of one rotor at one state, in shaft axes S
/// (z up the shaft, x towards azimuth zero = aft, y = z x x).
struct RotorLoadsNow {
    double thrust = 0, Hforce = 0, Yforce = 0; ///< [N] thrust up the shaft; H along +x_S (aft); Y along the advancing side
    double torque = 0;                         ///< aerodynamic torque the drive must supply [N m]
    double Mx = 0, My = 0;                     ///< aerodynamic moments about the hub centre, shaft axes [N m]
    double CT = 0, CS = 0, CC = 0;             ///< thrust and its first-harmonic moments (Pitt-Peters forcing)
    double mu = 0, lambdaClimb = 0, omega = 0;
    double psiDownwind = 0;                    ///< azimuth of the downwind direction [rad]
    double lambda0 = 0, lambdaS = 0, lambdaC = 0;
    double groundEffect = 1;       ///< factor on the induced velocity at the blades
    double height = 0;             ///< hub above the ground plane [m]
    std::vector<double> annulusC;  ///< annulus model: thrust of each annulus over its area, rho (Omega R)^2 units
    std::vector<double> annulusF;  ///< annulus model: Prandtl factor of each annulus (blade mean)
};

struct RotorAeroRuntime {
    RotorAeroDesc desc;
    std::vector<std::unique_ptr<aero::Airfoil>> airfoils;
    std::vector<AeroStation> stations;
    std::vector<std::pair<BuiltPart, SimTK::Vec3>> tips; ///< per blade: body and tip point
    SimTK::MobilizedBodyIndex hubParent;
    SimTK::Transform X_PJ;        ///< hub joint frame J (= shaft frame S) in the hub's parent body
    double radius = 0, area = 0, ratedSpeed = 0;
    int blades = 0, direction = 1;
    aero::AtmosphereState air{};
    int zStart = 0, nStates = 0;  ///< this rotor's inflow states in the inflow subsystem
    int stationsPerBlade = 0;
    std::vector<double> annulusR, annulusW; ///< r/R and width of each annulus
    mutable RotorLoadsNow last;   ///< from the latest force evaluation (read by the inflow subsystem)
};

/// Build the stations and runtime of every aerodynamic rotor, add the force
/// adapters and the inflow subsystem.
void addRotorAerodynamics(Assembly& a);

/// Loads at a state (realized through Velocity); applies them to
/// bodyForces when given.
RotorLoadsNow calcRotorAero(const Assembly& a, const RotorRuntime& r, const SimTK::State& s,
                            SimTK::Vector_<SimTK::SpatialVec>* bodyForces);

/// The rotor's wake as the airframe sees it, from the inflow state and the hub's
/// motion only (no blade pass): cheap enough for every surface at every evaluation.
struct RotorWakeState {
    SimTK::Transform X_GS;
    double lambda0 = 0, mu = 0, lambdaClimb = 0, omegaR = 0, skew = 0; ///< skew chi [rad], 0 in hover
    double psiDownwind = 0;
};
RotorWakeState calcRotorWake(const Assembly& a, const RotorRuntime& r, const SimTK::State& s);

/// Shaft frame S in ground.
SimTK::Transform calcShaftFrame(const Assembly& a, const RotorAeroRuntime& ar, const SimTK::State& s);

} // namespace rotorsim
