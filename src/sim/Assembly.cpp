#include "sim/Assembly.h"
#include "sim/Engines.h"
#include "sim/RotorAero.h"

#include "rotorsim/Error.h"

#include <cmath>

namespace rotorsim {

using namespace SimTK;

namespace {

SimTK::Vec3 toVec(const rotorsim::Vec3& v) { return SimTK::Vec3(v.x, v.y, v.z); }

/// Swashplate kinematics as a holonomic coordinate coupling:
///   f(psi_hub, theta) = theta - (theta0 + theta1s sin(psi) + theta1c cos(psi)) = 0,
///   psi = psi_hub + psi_blade0.
/// It depends on the hub's own coordinate, which a time-only Motion cannot.
class SwashplateCoupling : public SimTK::Function {
public:
    SwashplateCoupling(const RotorRuntime* rotor, double az0, double pitchSign)
        : m_rotor(rotor), m_az0(az0), m_sign(pitchSign) {}
    Real calcValue(const Vector& x) const override {
        const auto& c = m_rotor->controls;
        const double psi = x[0] + m_az0;
        return m_sign * x[1] - (c.theta0 + c.theta1s * std::sin(psi) + c.theta1c * std::cos(psi));
    }
    Real calcDerivative(const Array_<int>& d, const Vector& x) const override {
        const auto& c = m_rotor->controls;
        const double psi = x[0] + m_az0;
        const double s = std::sin(psi), co = std::cos(psi);
        if (d.size() == 1) return d[0] == 0 ? -(c.theta1s * co - c.theta1c * s) : m_sign;
        if (d.size() == 2 && d[0] == 0 && d[1] == 0) return c.theta1s * s + c.theta1c * co;
        if (d.size() == 3 && d[0] == 0 && d[1] == 0 && d[2] == 0) return c.theta1s * co - c.theta1c * s;
        return 0.0;
    }
    int getArgumentSize() const override { return 2; }
    int getMaxDerivativeOrder() const override { return 3; }

private:
    const RotorRuntime* m_rotor;
    double m_az0, m_sign;
};

} // namespace

SimTK::MassProperties toSimbody(const MassProperties& m) {
    if (m.mass <= 0) return SimTK::MassProperties(0, SimTK::Vec3(0), Inertia(0));
    const SimTK::Vec3 com = toVec(m.com);
    const Inertia central(SimTK::Vec3(m.Ixx, m.Iyy, m.Izz), SimTK::Vec3(m.Ixy, m.Ixz, m.Iyz));
    return SimTK::MassProperties(m.mass, com, central.shiftFromMassCenter(com, m.mass));
}

Assembly::Assembly(const ModelDesc& model, bool merge) : m_model(model), matter(system), forces(system) {
    forces.setNumberOfThreads(1);
    // a Bailey rotor has no bodies: its inertia, referred to the shaft of the rotor that drives it
    // (G^2 J: the same kinetic energy at the geared speed), goes on that rotor's hub. Half of it
    // also on each transverse axis, so that the hub stays a physical rigid body (Ixx + Iyy >= Izz).
    for (const auto& b : m_model.baileyRotors)
        for (const auto& r : m_model.rotors)
            if (r.name == b.drivenBy) {
                auto& m = m_model.updPart(r.hubPart)->mass;
                const double J = b.gearRatio * b.gearRatio * b.polarInertia;
                m.Izz += J;
                m.Ixx += J / 2;
                m.Iyy += J / 2;
            }
    const auto& ps = m_model.parts;
    parts.resize(ps.size());
    std::vector<std::vector<int>> children(ps.size());
    for (size_t i = 0; i < ps.size(); ++i)
        if (ps[i].parent != "ground") children[findPart(ps[i].parent)].push_back(static_cast<int>(i));
    auto isActivePin = [&](int i) {
        const auto& p = ps[i];
        return p.joint.type == JointType::Pin && !(p.kind == PartKind::Feathering && !p.featheringActive);
    };
    auto isZero = [](const rotorsim::Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; };
    std::vector<bool> done(ps.size(), false);
    for (size_t i = 0; i < ps.size(); ++i) {
        if (done[i]) continue;
        const auto& p = ps[i];
        MobilizedBody parent = matter.Ground();
        if (p.parent != "ground") parent = matter.updMobilizedBody(parts[findPart(p.parent)].mobod);
        const Transform X_PJ(rotationXYZ(p.joint.orientation), toVec(p.joint.location));
        const std::string& n = p.name;
        const bool welded = p.joint.type == JointType::Rigid ||
                            (p.kind == PartKind::Feathering && !p.featheringActive);
        if (p.joint.type == JointType::Free) {
            MobilizedBody::Free mb(parent, Transform(), Body::Rigid(toSimbody(p.mass)), Transform());
            parts[i].mobod = mb.getMobilizedBodyIndex();
            parts[i].isFree = true;
            for (const char* s : {"qw", "qx", "qy", "qz", "x", "y", "z"}) qNames.push_back(n + "." + s);
            for (const char* s : {"wx", "wy", "wz", "vx", "vy", "vz"}) uNames.push_back(n + "." + s);
            continue;
        }
        if (p.joint.type == JointType::Ground || welded) {
            MobilizedBody::Weld mb(parent, X_PJ, Body::Rigid(toSimbody(p.mass)), Transform());
            parts[i].mobod = mb.getMobilizedBodyIndex();
            continue;
        }
        // a chain of up to three coincident pins with mutually perpendicular axes,
        // every one but the last massless with a single child: one mobilizer
        std::vector<int> chain{static_cast<int>(i)};
        while (merge && chain.size() < 3) {
            const int last = chain.back();
            if (ps[last].mass.mass > 0 || children[last].size() != 1) break;
            const int c = children[last].front();
            if (!isActivePin(c) || !isZero(ps[c].joint.location) || !isZero(ps[c].joint.orientation)) break;
            const SimTK::Vec3 ac = toVec(ps[c].joint.axis);
            bool perpendicular = true;
            for (int k : chain) perpendicular = perpendicular && std::fabs(dot(toVec(ps[k].joint.axis), ac)) < 1e-12;
            if (!perpendicular) break;
            chain.push_back(c);
        }
        const int owner = chain.back();
        const Body::Rigid body(toSimbody(ps[owner].mass));
        const UnitVec3 e1(toVec(ps[chain[0]].joint.axis));
        MobilizedBodyIndex mbx;
        std::vector<double> sign(chain.size(), 1.0);
        if (chain.size() == 1) {
            const Rotation R_JF(e1, ZAxis);
            MobilizedBody::Pin mb(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
            mbx = mb.getMobilizedBodyIndex();
        } else {
            const UnitVec3 e2(toVec(ps[chain[1]].joint.axis));
            const UnitVec3 e3(cross(e1, e2));
            if (chain.size() == 3 && dot(e3, toVec(ps[chain[2]].joint.axis)) < 0) sign[2] = -1;
            Mat33 m;
            m.col(0) = SimTK::Vec3(e1);
            m.col(1) = SimTK::Vec3(e2);
            m.col(2) = SimTK::Vec3(e3);
            const Rotation R_JF(m, true);
            if (chain.size() == 2) {
                MobilizedBody::Universal mb(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
                mbx = mb.getMobilizedBodyIndex();
            } else {
                MobilizedBody::Gimbal mb(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
                mbx = mb.getMobilizedBodyIndex();
            }
        }
        for (size_t k = 0; k < chain.size(); ++k) {
            const int j = chain[k];
            BuiltPart& bp = parts[j];
            bp.mobod = mbx;
            bp.qIndex = static_cast<int>(k);
            bp.qSign = sign[k];
            bp.isPin = true;
            bp.ownsBody = j == owner;
            done[j] = true;
            qNames.push_back(ps[j].name + ".angle");
            uNames.push_back(ps[j].name + ".rate");
            const auto& sp = ps[j].joint.spring;
            if (sp.stiffness > 0 || sp.damping > 0 || sp.hasStops || !sp.damperForceVsRate.empty())
                pins.push_back(PinRuntime{bp, sp});
        }
    }

    for (const auto& rd : m_model.rotors) {
        RotorRuntime rt;
        rt.desc = rd;
        rt.controls = rd.controls;
        rt.driveTorque = rd.drive.torque;
        rt.speedRef = rd.speed;
        const int hubIdx = findPart(rd.hubPart);
        rt.hub = parts[hubIdx];
        rt.feathering.resize(rd.bladeCount);
        rt.azimuthOffset.assign(rd.bladeCount, 0.0);
        rotors.push_back(rt);
    }
    // constraints need stable pointers into rotors: add them after the vector is complete
    for (auto& rt : rotors) {
        const auto& rd = rt.desc;
        const int hubIdx = findPart(rd.hubPart);
        for (int k = 0; k < rd.bladeCount; ++k) {
            const std::string& fp = rd.featheringParts.size() > size_t(k) ? rd.featheringParts[k] : std::string();
            if (fp.empty()) continue;
            const int fi = findPart(fp);
            // azimuth of the blade at hub q = 0: direction of the feathering frame's x axis in the hub frame
            Transform X_HF;
            for (int j = fi; j != hubIdx && j >= 0;) {
                const auto& pj = m_model.parts[j];
                X_HF = Transform(rotationXYZ(pj.joint.orientation), toVec(pj.joint.location)) * X_HF;
                j = findPart(pj.parent);
            }
            const SimTK::Vec3 xdir = X_HF.R().x();
            rt.azimuthOffset[k] = rd.direction * std::atan2(xdir[1], xdir[0]);
            if (!parts[fi].isPin) continue; // feathering switched off
            rt.feathering[k] = parts[fi];
            if (rd.feathering == FeatheringMode::PitchLink) {
                const double I = calcInertiaOutboard(fi);
                const double wp = rd.speed > 0 ? 10 * rd.speed : 100.0; // pitch mode at 10/rev
                const double K = rd.pitchLinkStiffness > 0 ? rd.pitchLinkStiffness : I * wp * wp;
                const double C = rd.pitchLinkDamping >= 0 ? rd.pitchLinkDamping : 2 * 0.3 * std::sqrt(K * I);
                rt.linkStiffness.resize(rd.bladeCount, 0.0);
                rt.linkDamping.resize(rd.bladeCount, 0.0);
                rt.linkStiffness[k] = K;
                rt.linkDamping[k] = C;
                continue;
            }
            Array_<MobilizedBodyIndex> bodies{rt.hub.mobod, parts[fi].mobod};
            Array_<MobilizerQIndex> qs{MobilizerQIndex(rt.hub.qIndex), MobilizerQIndex(parts[fi].qIndex)};
            Constraint::CoordinateCoupler(matter, new SwashplateCoupling(&rt, rt.azimuthOffset[k], parts[fi].qSign),
                                          bodies, qs);
            ++m_numConstraints;
        }
        if (rd.drive.mode == DriveMode::Geared) {
            for (size_t k = 0; k < rotors.size(); ++k)
                if (rotors[k].desc.name == rd.drive.gearedTo) rt.gearedTo = static_cast<int>(k);
            if (rt.gearedTo < 0 || &rotors[rt.gearedTo] == &rt)
                throw ModelError(rd.sourceFile, rd.sourceLine, "drive", "geared drive names unknown rotor '" + rd.drive.gearedTo + "'");
            const double J = calcInertiaOutboard(hubIdx);
            const double w = 2.5 * std::max(rd.speed, 1.0); // shaft mode above the rotor speed
            rt.shaftJ = J;
            rt.shaftK = rd.drive.shaftStiffness > 0 ? rd.drive.shaftStiffness : J * w * w;
            rt.shaftC = rd.drive.shaftDamping >= 0 ? rd.drive.shaftDamping : 2 * 0.5 * std::sqrt(rt.shaftK * J);
            rt.psiDriven0 = m_model.parts[hubIdx].joint.initialAngle;
            rt.psiDriver0 = m_model.findPart(rotors[rt.gearedTo].desc.hubPart)->joint.initialAngle;
        }
        if (rd.drive.mode == DriveMode::PrescribedSpeed) {
            if (rt.hub.qIndex != 0 || !parts[hubIdx].ownsBody)
                throw ModelError(rd.sourceFile, rd.sourceLine, "rotor", "a prescribed-speed hub must be its own pin joint");
            Motion::Steady(matter.updMobilizedBody(rt.hub.mobod), rd.speed * 1.0);
        }
        (void)hubIdx;
    }

    if (m_model.settings.gravity != 0)
        Force::Gravity(forces, matter, UnitVec3(0, 0, 1), m_model.settings.gravity);
    addHingeForces(*this);
    addDriveForces(*this);
    addPitchLinkForces(*this);
    addRotorAerodynamics(*this);
    addGroundContacts(*this);
    addAirframeAerodynamics(*this);
    addBaileyRotors(*this);
    addEngines(*this);
    addFlightControls(*this);
    system.realizeTopology();
}

bool Assembly::calcX_AncestorPart(int ancestor, int part, Transform& X) const {
    const auto& ps = m_model.parts;
    X = Transform();
    int k = part;
    while (k >= 0 && k != ancestor) {
        X = Transform(rotationXYZ(ps[k].joint.orientation), toVec(ps[k].joint.location)) * X;
        k = ps[k].parent == "ground" ? -1 : findPart(ps[k].parent);
    }
    return k == ancestor;
}

// Inertia of part i and everything outboard of it about part i's pin axis
// (through its joint origin), all hinges at zero.
double Assembly::calcInertiaOutboard(int i) const {
    const auto& ps = m_model.parts;
    const SimTK::Vec3 axis = toVec(ps[i].joint.axis);
    double I = 0;
    for (size_t j = 0; j < ps.size(); ++j) {
        // is j in i's subtree? compose X_IJ on the way up
        Transform X_IJ;
        int k = static_cast<int>(j);
        while (k >= 0 && k != i) {
            X_IJ = Transform(rotationXYZ(ps[k].joint.orientation), toVec(ps[k].joint.location)) * X_IJ;
            k = ps[k].parent == "ground" ? -1 : findPart(ps[k].parent);
        }
        if (k != i) continue;
        const SimTK::MassProperties mp = toSimbody(ps[j].mass);
        if (mp.getMass() <= 0) continue;
        const SimTK::MassProperties inI = mp.calcTransformedMassProps(~X_IJ);
        I += ~axis * (inI.getUnitInertia() * inI.getMass()).toMat33() * axis;
    }
    return I;
}

int Assembly::findPart(const std::string& name) const {
    for (size_t i = 0; i < m_model.parts.size(); ++i)
        if (m_model.parts[i].name == name) return static_cast<int>(i);
    return -1;
}

State Assembly::makeInitialState() const {
    State s = system.getDefaultState();
    for (size_t i = 0; i < m_model.parts.size(); ++i) {
        const auto& p = m_model.parts[i];
        const auto& bp = parts[i];
        if (!bp.isPin) continue;
        const auto& mb = matter.getMobilizedBody(bp.mobod);
        mb.setOneQ(s, bp.qIndex, bp.qSign * p.joint.initialAngle);
        mb.setOneU(s, bp.qIndex, bp.qSign * p.joint.initialRate);
    }
    // pitch must start on the swashplate
    for (const auto& rt : rotors) {
        const double psiHub = rt.hub.getQ(matter, s);
        const double rate = rt.hub.getU(matter, s);
        for (size_t k = 0; k < rt.feathering.size(); ++k) {
            const auto& f = rt.feathering[k];
            if (!f.mobod.isValid()) continue;
            double th, dth;
            calcSwashplatePitch(rt.controls, psiHub + rt.azimuthOffset[k], th, dth);
            const auto& mb = matter.getMobilizedBody(f.mobod);
            mb.setOneQ(s, f.qIndex, f.qSign * th);
            mb.setOneU(s, f.qIndex, f.qSign * rate * dth);
        }
    }
    for (size_t i = 0; i < m_model.parts.size(); ++i) {
        if (!parts[i].isFree) continue;
        const auto& in = m_model.initial;
        const Rotation R_GB(BodyRotationSequence, in.euler.z, ZAxis, in.euler.y, YAxis, in.euler.x, XAxis);
        const auto& mb = matter.getMobilizedBody(parts[i].mobod);
        mb.setQToFitTransform(s, Transform(R_GB, toVec(in.position)));
        mb.setUToFitVelocity(s, SpatialVec(R_GB * toVec(in.angularVelocity), toVec(in.velocity)));
    }
    system.realize(s, Stage::Position);
    if (m_numConstraints > 0) system.project(s, 1e-10);
    system.realize(s, Stage::Velocity);
    initEngineStates(*this, s);
    initFlightControls(*this, s);
    system.realize(s, Stage::Velocity);
    return s;
}

State Assembly::changeMass(const std::string& part, const MassProperties& m, const State& old) {
    const int i = findPart(part);
    if (i < 0) throw UsageError("unknown part '" + part + "'");
    if (m.mass < 0 || !std::isfinite(m.mass)) throw UsageError("mass of '" + part + "' must be finite and not negative");
    if (!parts[i].ownsBody)
        throw UsageError("part '" + part + "' is a massless hinge merged into the mobilizer of the part outboard of it "
                         "(coincident hinges): change that part's mass instead");
    m_model.parts[i].mass = m;
    matter.updMobilizedBody(parts[i].mobod).setDefaultMassProperties(toSimbody(m));
    system.realizeTopology();
    State s = system.getDefaultState();
    s.setTime(old.getTime());
    s.updQ() = old.getQ();
    s.updU() = old.getU();
    if (old.getNZ() > 0) s.updZ() = old.getZ();
    system.realize(s, Stage::Velocity);
    return s;
}

} // namespace rotorsim
