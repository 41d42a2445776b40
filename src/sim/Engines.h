// Engines and drive train of a rotor: states (Z) in a custom subsystem, hub
// torque through one Force::Custom. Private header (Simbody).
#pragma once
#include "sim/Assembly.h"

namespace rotorsim {

/// Per engine: fuel flow Wf, gas generator speed Ng (both normalised), the
/// lead-lag torque state x [N m] and the power turbine speed w_t [rad/s];
/// per rotor: the governor's integral I.
struct EngineSystemRuntime {
    EngineSystemDesc desc;
    int zStart = 0;     ///< first state in the engine subsystem
    int nStates = 0;    ///< 4 per engine + 1
    mutable double lastHubTorque = 0;
};

struct EngineOutputs {
    double wfCmd = 0, wf = 0, ng = 0, turbineSpeed = 0, turbineTorque = 0, clutchTorque = 0;
};

void addEngines(Assembly& a);
/// Engines declared running start at a mid-power point with turbines at the rotor's speed.
void initEngineStates(const Assembly& a, SimTK::State& s);
/// One engine's outputs at a state (realized through Velocity).
EngineOutputs calcEngine(const Assembly& a, const RotorRuntime& r, int engine, const SimTK::State& s);
/// Torque the drive train puts on the hub [N m].
double calcEngineHubTorque(const Assembly& a, const RotorRuntime& r, const SimTK::State& s);

} // namespace rotorsim
