// Flight controls on the Simbody system: the four actuator positions are Z
// variables of a custom subsystem. At Stage::Time (before constraints and
// forces read them) they become the rotor's swashplate controls; at
// Acceleration the actuator rates follow from the pilot positions and the
// feedback (body rates and attitudes of the root).
#include "sim/Assembly.h"
#include "sim/BaileyRotorAdapter.h"

#include "rotorsim/Error.h"
#include "sim/StateSubsystem.h"

namespace rotorsim {

using namespace SimTK;

namespace {

systems::FcsParams makeParams(const FlightControlsDesc& d) {
    systems::FcsParams p;
    p.lateral = {{-1, 1}, {-d.lateralRange, d.lateralRange}};
    p.longitudinal = {{-1, 1}, {d.longMin, d.longMax}};
    p.collective = {{0, 1}, {d.collMin, d.collMax}};
    p.pedal = {{-1, 1}, {d.pedalMin, d.pedalMax}};
    p.collectiveToTail = d.collectiveToTail;
    p.collectiveToLongitudinal = d.collectiveToLongitudinal;
    p.kp = d.kp; p.kq = d.kq; p.kr = d.kr; p.kphi = d.kphi; p.ktheta = d.ktheta; p.kpsi = d.kpsi;
    p.sasAuthority = d.authority;
    p.sasOn = d.sas; p.attitudeHoldOn = d.attitudeHold; p.headingHoldOn = d.headingHold; p.casOn = d.cas;
    p.actuatorTimeConstant = d.actuatorTimeConstant;
    p.actuatorRateLimit = d.actuatorRateLimit;
    return p;
}

} // namespace

systems::FcsInputs calcFcsInputs(const Assembly& a, const State& s) {
    systems::FcsInputs in = a.fcs->pilot;
    if (a.fcs->root.isValid()) {
        const auto& mb = a.matter.getMobilizedBody(a.fcs->root);
        const Rotation& R = mb.getBodyRotation(s);
        const SimTK::Vec3 w = ~R * mb.getBodyAngularVelocity(s);
        in.p = w[0]; in.q = w[1]; in.r = w[2];
        const SimTK::Vec3 e = R.convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
        in.psi = e[0]; in.theta = e[1]; in.phi = e[2];
    }
    return in;
}

void addFlightControls(Assembly& a) {
    const auto& d = a.getModel().flightControls;
    if (!d.enabled) return;
    auto f = std::make_shared<FcsRuntime>(FcsRuntime{systems::FlightControls(makeParams(d))});
    for (size_t k = 0; k < a.rotors.size(); ++k) {
        if (a.rotors[k].desc.name == d.rotor) f->rotor = static_cast<int>(k);
        if (a.rotors[k].desc.name == d.tailRotor) f->tailRotor = static_cast<int>(k);
    }
    for (size_t k = 0; k < a.bailey.size(); ++k)
        if (a.bailey[k]->desc.name == d.tailRotor) f->baileyTail = static_cast<int>(k);
    f->pilot.lateral = d.lateral;
    f->pilot.longitudinal = d.longitudinal;
    f->pilot.collective = d.collective;
    f->pilot.pedal = d.pedal;
    for (const auto& p : a.parts)
        if (p.isFree) f->root = p.mobod;
    a.fcs = f;
    const Assembly* ap = &a;
    StateSubsystem sub(
        a.system, "rotorsim flight controls",
        {[] { return 4; },
         // before constraints and forces read them, the actuators become the swashplate controls
         [ap](const State&, const Vector& z) {
             const auto& fc = *ap->fcs;
             ap->rotors[fc.rotor].controls = {z[0], z[1], z[2]};
             fc.tailPitch = z[3];
             if (fc.tailRotor >= 0) ap->rotors[fc.tailRotor].controls.theta0 = z[3];
         },
         [ap](const State& s, const Vector& z, Vector& zdot) {
             const auto rates = ap->fcs->model.calcActuatorRates({z[0], z[1], z[2], z[3]}, calcFcsInputs(*ap, s));
             for (int i = 0; i < 4; ++i) zdot[i] = rates[i];
         }});
    a.fcsSubsystem = sub.getMySubsystemIndex();
}

SwashplateControls calcControlsAt(const Assembly& a, const RotorRuntime& r, const State& s) {
    if (!a.fcs) return r.controls;
    const int k = static_cast<int>(&r - a.rotors.data());
    if (k != a.fcs->rotor && k != a.fcs->tailRotor) return r.controls;
    const Vector& z = s.getZ(a.fcsSubsystem);
    SwashplateControls c = r.controls;
    if (k == a.fcs->rotor) c = {z[0], z[1], z[2]};
    else c.theta0 = z[3];
    return c;
}

void initFlightControls(const Assembly& a, State& s) {
    if (!a.fcs) return;
    systems::FcsInputs in = a.fcs->pilot; // at rest: no rates
    const auto c = a.fcs->model.clampToRange(a.fcs->model.calcCommand(in));
    Vector& z = s.updZ(a.fcsSubsystem);
    for (int i = 0; i < 4; ++i) z[i] = c[i];
    auto& r = a.rotors[a.fcs->rotor];
    r.controls = {c[0], c[1], c[2]};
    a.fcs->tailPitch = c[3];
    if (a.fcs->tailRotor >= 0) a.rotors[a.fcs->tailRotor].controls.theta0 = c[3];
}

} // namespace rotorsim
