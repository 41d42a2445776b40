// A rotor whose hub turns at a constant prescribed speed and whose blade pitch is prescribed
// (FeatheringMode::Prescribed, the test stand): the hub azimuth psi(t) = psi0 + Omega t and each
// blade's commanded pitch theta_k(t) = theta0 + theta1s sin psi_k + theta1c cos psi_k
// [Padfield, Helicopter Flight Dynamics, 2nd ed. 2007, eq. 3.2 ff.] are known functions of time,
// so both are Simbody motions at position level: the hub and feathering coordinates leave the
// dynamics, and no constraint is solved. Private header (Simbody).
#pragma once
#include "rotorsim/Model.h"
#include "rotorsim/plugin/Component.h"

#include <Simbody.h>

namespace rotorsim::components {

/// Hub azimuth of a prescribed-speed rotor: psi(t) = psi0 + omega t, the hub's own
/// (unsigned) coordinate; the hub must be its own pin (one q, sign +1).
struct HubAzimuth {
    double psi0 = 0;  ///< [rad] at t = 0: the hub joint's initial angle
    double omega = 0; ///< [rad/s] the rotor's rated speed
    double at(double t) const { return psi0 + omega * t; }
};

/// The hub azimuth of rotor \p r as the prescribed drive holds it.
inline HubAzimuth calcHubAzimuth(const plugin::BuildContext& ctx, const RotorDesc& r) {
    HubAzimuth a;
    a.omega = r.speed;
    for (const auto& p : ctx.getModel().parts)
        if (p.name == r.hubPart) a.psi0 = p.joint.initialAngle;
    return a;
}

/// q = psi0 + omega t on a one-q mobilizer (the hub), with its exact derivatives.
class HubAngleMotion : public SimTK::Motion::Custom::Implementation {
public:
    explicit HubAngleMotion(const HubAzimuth& a) : m_a(a) {}
    Implementation* clone() const override { return new HubAngleMotion(*this); }
    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override { q[0] = m_a.at(s.getTime()); }
    void calcPrescribedPositionDot(const SimTK::State&, int, SimTK::Real* qd) const override { qd[0] = m_a.omega; }
    void calcPrescribedPositionDotDot(const SimTK::State&, int, SimTK::Real* qdd) const override { qdd[0] = 0; }

private:
    HubAzimuth m_a;
};

} // namespace rotorsim::components
