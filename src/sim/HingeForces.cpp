// Force adapters for hinges and rotor drives. One Force::Custom loops over
// every sprung hinge (no Simbody force per hinge); one over every rotor drive.
#include "sim/Assembly.h"

#include "rotorsim/Error.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

using namespace SimTK;

namespace {

/// Hinge torque on the child about the joint axis [N m]:
///   -k (q - q0) - c qdot - arm * F(arm * qdot) + stop torque,
/// F the tabulated damper force vs stroke rate, odd-extended when the table
/// starts at zero rate. Stops: -ks (q - limit) - cs qdot while beyond a limit.
class HingeForceImpl : public Force::Custom::Implementation {
public:
    explicit HingeForceImpl(const Assembly* a) : m_a(a) {}

    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        const auto& matter = m_a->matter;
        const Vector& Q = s.getQ();
        const Vector& U = s.getU();
        for (const auto& p : m_a->pins) {
            if (p.qi < 0) {
                const auto& mb = matter.getMobilizedBody(p.joint.mobod);
                p.qi = mb.getFirstQIndex(s) + p.joint.qIndex;
                p.ui = mb.getFirstUIndex(s) + p.joint.qIndex;
            }
            const double sg = p.joint.qSign;
            const double q = sg * Q[p.qi], u = sg * U[p.ui];
            const auto& sp = p.spring;
            double tau = -sp.stiffness * (q - sp.restAngle) - sp.damping * u;
            if (!sp.damperForceVsRate.empty()) tau -= sp.damperArm * damperForce(sp, sp.damperArm * u);
            if (sp.hasStops) {
                if (q > sp.upperStop) tau -= sp.stopStiffness * (q - sp.upperStop) + sp.stopDamping * u;
                else if (q < sp.lowerStop) tau -= sp.stopStiffness * (q - sp.lowerStop) + sp.stopDamping * u;
            }
            mobilityForces[p.ui] += sg * tau;
        }
    }

    Real calcPotentialEnergy(const State& s) const override {
        double pe = 0;
        for (const auto& p : m_a->pins) {
            const double q = p.joint.getQ(m_a->matter, s);
            const auto& sp = p.spring;
            pe += 0.5 * sp.stiffness * (q - sp.restAngle) * (q - sp.restAngle);
            if (sp.hasStops) {
                if (q > sp.upperStop) pe += 0.5 * sp.stopStiffness * (q - sp.upperStop) * (q - sp.upperStop);
                else if (q < sp.lowerStop) pe += 0.5 * sp.stopStiffness * (q - sp.lowerStop) * (q - sp.lowerStop);
            }
        }
        return pe;
    }

    static double damperForce(const HingeSpring& sp, double rate) {
        const auto& t = sp.damperForceVsRate;
        if (t.x.front() >= 0) { // table for rates >= 0: odd extension
            const double f = t.eval(std::fabs(rate));
            return rate >= 0 ? f : -f;
        }
        return t.eval(rate);
    }

private:
    const Assembly* m_a;
};

/// Twist of a geared shaft: G (psi_driver - psi_driver0) - (psi_driven - psi_driven0) [rad].
double shaftTwist(const Assembly& a, const RotorRuntime& r, const State& s) {
    const auto& d = a.rotors[r.gearedTo];
    return r.desc.drive.gearRatio * (d.hub.getQ(a.matter, s) - r.psiDriver0) - (r.hub.getQ(a.matter, s) - r.psiDriven0);
}

/// Drive torque on each rotor hub: constant, or a proportional governor
/// torque = base + gain (speed_ref - speed), limited to [0, max].
class DriveForceImpl : public Force::Custom::Implementation {
public:
    explicit DriveForceImpl(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        for (const auto& r : m_a->rotors) {
            double tau = 0;
            switch (r.desc.drive.mode) {
            case DriveMode::Geared: {
                // torsional shaft from the driving rotor: tau on this hub, -G tau on the driver
                const auto& d = m_a->rotors[r.gearedTo];
                const double G = r.desc.drive.gearRatio;
                const double e = shaftTwist(*m_a, r, s);
                const double ed = G * d.hub.getU(m_a->matter, s) - r.hub.getU(m_a->matter, s);
                tau = r.shaftK * e + r.shaftC * ed;
                d.hub.applyTorque(m_a->matter, s, -G * tau, mobilityForces);
                break;
            }
            case DriveMode::ConstantTorque: tau = r.driveTorque; break;
            case DriveMode::Governor:
                tau = r.driveTorque + r.desc.drive.gain * (r.speedRef - r.hub.getU(m_a->matter, s));
                tau = std::clamp(tau, 0.0, r.desc.drive.maxTorque);
                break;
            default: break;
            }
            r.lastDriveTorque = tau;
            if (tau != 0) r.hub.applyTorque(m_a->matter, s, tau, mobilityForces);
        }
    }
    Real calcPotentialEnergy(const State& s) const override {
        double pe = 0;
        for (const auto& r : m_a->rotors) {
            if (r.desc.drive.mode != DriveMode::Geared) continue;
            const double e = shaftTwist(*m_a, r, s);
            pe += 0.5 * r.shaftK * e * e;
        }
        return pe;
    }

private:
    const Assembly* m_a;
};

/// Pitch-link stretch of blade k, e = theta - theta_c(psi), and dtheta_c/dpsi.
double pitchLinkStretch(const Assembly& a, const RotorRuntime& r, const SwashplateControls& ctl, double psiHub,
                        size_t k, const State& s, double& dthdpsi) {
    double th;
    calcSwashplatePitch(ctl, psiHub + r.azimuthOffset[k], th, dthdpsi);
    return r.feathering[k].getQ(a.matter, s) - th;
}

/// Pitch links: a spring-damper between the commanded pitch theta_c(psi) and
/// the blade pitch theta, e = theta - theta_c(psi). Generalized forces from
/// V = K e^2 / 2 and the dissipation C edot^2 / 2:
///   on theta: -(K e + C edot);  on the hub azimuth psi: +(K e + C edot) dtheta_c/dpsi,
/// so the swashplate does no work of its own: the system stays conservative.
class PitchLinkImpl : public Force::Custom::Implementation {
public:
    explicit PitchLinkImpl(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<SimTK::Vec3>&, Vector& mobilityForces) const override {
        for (const auto& r : m_a->rotors) {
            if (r.linkStiffness.empty()) continue;
            const auto& matter = m_a->matter;
            const double psiHub = r.hub.getQ(matter, s), rate = r.hub.getU(matter, s);
            const SwashplateControls ctl = calcControlsAt(*m_a, r, s);
            double hubTorque = 0;
            for (size_t k = 0; k < r.feathering.size(); ++k) {
                const auto& f = r.feathering[k];
                if (!f.mobod.isValid() || r.linkStiffness[k] <= 0) continue;
                double dth;
                const double e = pitchLinkStretch(*m_a, r, ctl, psiHub, k, s, dth);
                const double edot = f.getU(matter, s) - dth * rate;
                const double load = r.linkStiffness[k] * e + r.linkDamping[k] * edot;
                f.applyTorque(matter, s, -load, mobilityForces);
                hubTorque += load * dth;
            }
            if (hubTorque != 0) r.hub.applyTorque(matter, s, hubTorque, mobilityForces);
        }
    }
    Real calcPotentialEnergy(const State& s) const override {
        double pe = 0;
        for (const auto& r : m_a->rotors) {
            if (r.linkStiffness.empty()) continue;
            const double psiHub = r.hub.getQ(m_a->matter, s);
            const SwashplateControls ctl = calcControlsAt(*m_a, r, s);
            for (size_t k = 0; k < r.feathering.size(); ++k) {
                if (!r.feathering[k].mobod.isValid() || r.linkStiffness[k] <= 0) continue;
                double dth;
                const double e = pitchLinkStretch(*m_a, r, ctl, psiHub, k, s, dth);
                pe += 0.5 * r.linkStiffness[k] * e * e;
            }
        }
        return pe;
    }

private:
    const Assembly* m_a;
};

/// All ground contacts of the aircraft in one adapter.
class GroundContactImpl : public Force::Custom::Implementation {
public:
    explicit GroundContactImpl(const Assembly* a) : m_a(a) {}
    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<SimTK::Vec3>&, Vector&) const override {
        for (const auto& c : m_a->contacts) {
            const SimTK::Vec3 F = calcContactForce(*m_a, c, s);
            if (F != SimTK::Vec3(0)) m_a->matter.getMobilizedBody(c.body).applyForceToBodyPoint(s, c.p_BC, F, bodyForces);
        }
    }
    Real calcPotentialEnergy(const State& s) const override {
        double pe = 0;
        for (const auto& c : m_a->contacts) {
            const double d = m_a->matter.getMobilizedBody(c.body).findStationLocationInGround(s, c.p_BC)[2] -
                             m_a->getModel().atmosphere.groundLevel;
            if (d > 0) pe += 0.5 * c.desc.stiffness * d * d;
        }
        return pe;
    }

private:
    const Assembly* m_a;
};

} // namespace

SimTK::Vec3 calcContactForce(const Assembly& a, const ContactRuntime& c, const State& s) {
    const auto& mb = a.matter.getMobilizedBody(c.body);
    const SimTK::Vec3 p = mb.findStationLocationInGround(s, c.p_BC);
    const double d = p[2] - a.getModel().atmosphere.groundLevel; // penetration (z down)
    if (d <= 0) return SimTK::Vec3(0);
    const SimTK::Vec3 v = mb.findStationVelocityInGround(s, c.p_BC);
    const double fn = std::max(0.0, c.desc.stiffness * d + c.desc.damping * v[2]);
    SimTK::Vec3 F(0, 0, -fn);
    // friction in the ground plane
    const SimTK::Vec3 vt(v[0], v[1], 0);
    auto coulomb = [&](const SimTK::Vec3& dir, double mu) {
        const double vd = dot(vt, dir);
        return -mu * fn * vd / std::max(std::fabs(vd), c.desc.slipVelocity) * dir;
    };
    if (c.desc.wheel) {
        // rolling along the part's x axis projected on the ground, side force across it
        SimTK::Vec3 ex = mb.getBodyRotation(s).x();
        ex[2] = 0;
        const double n = ex.norm();
        if (n > 1e-9) {
            ex /= n;
            const SimTK::Vec3 ey(-ex[1], ex[0], 0);
            F += coulomb(ex, c.desc.rolling) + coulomb(ey, c.desc.friction);
        }
    } else {
        const double vn = vt.norm();
        if (vn > 0) F += -c.desc.friction * fn * vt / std::max(vn, c.desc.slipVelocity);
    }
    return F;
}

void addGroundContacts(Assembly& a) {
    const auto& model = a.getModel();
    for (size_t i = 0; i < model.parts.size(); ++i)
        for (const auto& cd : model.parts[i].contacts) {
            ContactRuntime c;
            c.desc = cd;
            c.body = a.parts[i].mobod;
            c.p_BC = SimTK::Vec3(cd.location.x, cd.location.y, cd.location.z);
            c.part = model.parts[i].name;
            if (!a.parts[i].ownsBody)
                throw ModelError(model.parts[i].sourceFile, cd.sourceLine, "contact",
                                 "contact '" + cd.name + "' is on a massless hinge merged into another body: put it on a body part");
            a.contacts.push_back(c);
        }
    if (!a.contacts.empty()) Force::Custom(a.forces, new GroundContactImpl(&a));
}

void addPitchLinkForces(Assembly& a) {
    bool any = false;
    for (const auto& r : a.rotors) any = any || !r.linkStiffness.empty();
    if (any) Force::Custom(a.forces, new PitchLinkImpl(&a));
}

void addHingeForces(Assembly& a) {
    if (!a.pins.empty()) Force::Custom(a.forces, new HingeForceImpl(&a));
}

void addDriveForces(Assembly& a) {
    bool any = false;
    for (const auto& r : a.rotors)
        any = any || r.desc.drive.mode == DriveMode::ConstantTorque || r.desc.drive.mode == DriveMode::Governor ||
              r.desc.drive.mode == DriveMode::Geared;
    if (any) Force::Custom(a.forces, new DriveForceImpl(&a));
}

} // namespace rotorsim
