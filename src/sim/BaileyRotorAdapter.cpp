// Bailey-type rotors (aero/BaileyRotor.h) on the Simbody system: one
// Force::Custom for all of them. Each puts its aerodynamic force and moment on
// its parent body at the hub and the torque it absorbs, times the gear ratio,
// on the hub of the rotor that drives it (a mobility force between that hub
// and its parent, so the gearbox reaction is on the airframe). Power balance:
// the driving hub loses G Q Omega_driver = Q Omega; the airframe receives the
// air's moment -Q about the spin axis plus the internal gearbox pair.
#include "sim/BaileyRotorAdapter.h"

#include "aero/Atmosphere.h"
#include "rotorsim/Error.h"
#include "sim/BaileyParams.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

using namespace SimTK;

namespace {

class BaileyForce : public Force::Custom::Implementation {
public:
    explicit BaileyForce(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        for (const auto& b : m_a->bailey) {
            const BaileyLoadsNow L = calcBaileyLoads(*m_a, *b, s);
            const auto& mb = m_a->matter.getMobilizedBody(b->body);
            mb.applyForceToBodyPoint(s, b->X_BH.p(), L.force_G, bodyForces);
            mb.applyBodyTorque(s, L.moment_G, bodyForces);
            m_a->rotors[b->driver].hub.applyTorque(m_a->matter, s, -b->desc.gearRatio * L.torque, mobilityForces);
        }
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    const Assembly* m_a;
};

} // namespace

BaileyLoadsNow calcBaileyLoads(const Assembly& a, const BaileyRuntime& b, const State& s) {
    BaileyLoadsNow L;
    const auto& d = b.desc;
    const int dir = d.direction;
    L.omega = d.gearRatio * a.rotors[b.driver].hub.getU(a.matter, s);
    L.theta0 = b.theta0;
    if (a.fcs && a.fcs->baileyTail >= 0 && a.bailey[a.fcs->baileyTail].get() == &b) L.theta0 = s.getZ(a.fcsSubsystem)[3];
    const auto& mb = a.matter.getMobilizedBody(b.body);
    const Transform X_GH = mb.getBodyTransform(s) * b.X_BH;
    SimTK::Vec3 wind = a.calcWind();
    if (b.washRotor >= 0) wind += calcRotorWashAt(a, d.wash, b.washRotor, X_GH.p(), s);
    const SimTK::Vec3 vAir = ~X_GH.R() * (wind - mb.findStationVelocityInGround(s, b.X_BH.p())); // hub axes
    L.rho = b.rho;
    if (L.omega <= 1e-3 * d.speed) return L; // at rest: no rotor loads (the blades' own drag is not modelled)
    // a counter-clockwise frame (y mirrored for a clockwise rotor): azimuth runs with the rotation
    const double vx = vAir[0], vy = dir * vAir[1], vz = vAir[2];
    const double OR = L.omega * d.radius;
    aero::BaileyInputs in;
    in.omega = L.omega;
    in.rho = L.rho;
    in.mu = std::hypot(vx, vy) / OR;
    in.lambdaClimb = -vz / OR; // air coming down through the disc, against the thrust
    in.theta0 = L.theta0;
    // the hub's angular velocity (the parent body's) in hub axes, then in the counter-clockwise frame
    // (an axial vector: mirroring y turns x and z over) and in wind-hub axes
    const SimTK::Vec3 wH = ~X_GH.R() * mb.getBodyAngularVelocity(s);
    const double wx = dir * wH[0], wy = wH[1];
    const double pw = in.mu > 1e-9 ? std::atan2(vy, vx) : 0.0; // downwind direction in the ccw frame
    const double c = std::cos(pw), sn = std::sin(pw);
    in.hubRollRate = wx * c + wy * sn;
    in.hubPitchRate = -wx * sn + wy * c;
    const aero::BaileyResult r = aero::solveBailey(b.params, in);
    const double V = vAir.norm();
    L.blockage = d.blockageHover * std::max(0.0, 1 - V / d.blockageVanishSpeed);
    const double norm = L.rho * 3.14159265358979323846 * d.radius * d.radius * OR * OR;
    L.CT = r.CT * (1 - L.blockage);
    L.CQ = r.CQ; L.CH = r.CH; L.CY = r.CY;
    L.thrust = L.CT * norm;
    L.Hforce = r.CH * norm;
    L.Yforce = r.CY * norm;
    L.torque = r.CQ * norm * d.radius;
    L.mu = in.mu;
    L.lambdaClimb = in.lambdaClimb;
    L.lambdaInduced = r.lambdaInduced;
    L.beta0 = r.beta0;
    L.psiDownwind = pw;
    L.beta1c = r.beta1c * c - r.beta1s * sn;
    L.beta1s = r.beta1c * sn + r.beta1s * c;
    // forces in the ccw frame: T along z, H downwind, Y to the advancing side
    const SimTK::Vec3 Fc(L.Hforce * c - L.Yforce * sn, L.Hforce * sn + L.Yforce * c, L.thrust);
    // moments (pseudo-vector) in the ccw frame: the centre-spring hub moment (wind axes in the result)
    // and the air's torque -Q about the spin axis
    const double mxw = r.hubMomentX, myw = r.hubMomentY;
    const SimTK::Vec3 Mc(mxw * c - myw * sn, mxw * sn + myw * c, -L.torque);
    const SimTK::Vec3 F_H(Fc[0], dir * Fc[1], Fc[2]);
    const SimTK::Vec3 M_H = dir > 0 ? Mc : SimTK::Vec3(-Mc[0], Mc[1], -Mc[2]); // mirror of an axial vector
    L.hubRoll = M_H[0];
    L.hubPitch = M_H[1];
    L.force_G = X_GH.R() * F_H;
    L.moment_G = X_GH.R() * M_H;
    return L;
}

void addBaileyRotors(Assembly& a) {
    const auto& model = a.getModel();
    for (const auto& d : model.baileyRotors) {
        auto b = std::make_shared<BaileyRuntime>();
        b->desc = d;
        b->params = baileyParams(d);
        const int pi = a.findPart(d.parent);
        if (pi < 0 || !a.parts[pi].ownsBody)
            throw ModelError(d.sourceFile, d.sourceLine, "bailey_rotor", "parent '" + d.parent + "' is not a body of its own");
        b->body = a.parts[pi].mobod;
        b->X_BH = Transform(rotationXYZ(d.orientation), SimTK::Vec3(d.location.x, d.location.y, d.location.z));
        for (size_t k = 0; k < a.rotors.size(); ++k) {
            if (a.rotors[k].desc.name == d.drivenBy) b->driver = static_cast<int>(k);
            if (!d.wash.rotor.empty() && a.rotors[k].desc.name == d.wash.rotor) b->washRotor = static_cast<int>(k);
        }
        if (b->driver < 0)
            throw ModelError(d.sourceFile, d.sourceLine, "drive", "geared drive names unknown rotor '" + d.drivenBy + "'");
        if (!d.wash.rotor.empty() && (b->washRotor < 0 || !a.rotors[b->washRotor].aero))
            throw ModelError(d.sourceFile, d.sourceLine, "rotor_wash",
                             "rotor_wash names '" + d.wash.rotor + "', which is not a rotor with <aerodynamics>");
        b->theta0 = d.collective;
        const auto& atm = model.atmosphere;
        b->rho = aero::calcIsa(atm.altitude, atm.temperatureOffset).density;
        a.bailey.push_back(b);
    }
    if (!a.bailey.empty()) Force::Custom(a.forces, new BaileyForce(&a));
}

} // namespace rotorsim
