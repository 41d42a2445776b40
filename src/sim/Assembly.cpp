#include "sim/Assembly.h"

#include "rotorsim/Flight.h"

#include "rotorsim/Error.h"
#include "rotorsim/plugin/Registry.h"

#include <cmath>

namespace rotorsim {

using namespace SimTK;
using plugin::rotationXYZ;
using plugin::toSimbody;
using plugin::toSimTK;

Assembly::Assembly(const ModelDesc& model, bool merge) : m_model(model), matter(system), forces(system) {
    forces.setNumberOfThreads(1);
    compSub = std::make_unique<framework::ComponentSubsystem>(system, &components);
    buildTree(merge);
    buildRotorStructures();
    buildComponents();
    hostLoads = new HostLoads(matter); // owned by the Force handle
    Force::Custom(forces, hostLoads);
    forceNames.push_back("host loads");
    addHubHolds();
    system.realizeTopology();
}

void Assembly::addHubHolds() {
    for (const auto& r : rotors) {
        hubHolds.emplace_back();
        MobilizedBody& hub = matter.updMobilizedBody(r.hub.mobod);
        int sharing = 0; // a hub merged with coincident hinges into one mobilizer has more than one u
        for (const auto& p : parts) sharing += p.mobod == r.hub.mobod ? 1 : 0;
        if (!r.hub.isPin || hub.hasMotion() || sharing != 1) continue;
        hubHolds.back() = Motion::Steady(hub, 0.0);
        hubHolds.back().setDisabledByDefault(true);
    }
}

namespace {
bool isZero(const rotorsim::Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

/// The registered drive kind of a rotor: its <drive mode>, also for a description built in C++.
std::string driveKindTag(const RotorDrive& d) {
    switch (d.mode) {
    case DriveMode::PrescribedSpeed: return "prescribed";
    case DriveMode::ConstantTorque: return "torque";
    case DriveMode::Governor: return "governor";
    case DriveMode::Free: return "free";
    case DriveMode::Engines: return "engines";
    case DriveMode::Geared: return "geared";
    case DriveMode::Custom: return d.kind;
    }
    return d.kind;
}

/// A slider joint: Simbody's Slider translates along its F frame's x, so F (in the parent) and M (in
/// the part) are J and P turned to put x along the axis; P keeps J's orientation.
MobilizedBodyIndex addSlider(MobilizedBody& parent, const Transform& X_PJ, const PartDesc& p) {
    const Rotation R_JF(UnitVec3(toSimTK(p.joint.axis)), XAxis);
    MobilizedBody::Slider mb(parent, X_PJ * Transform(R_JF), Body::Rigid(toSimbody(p.mass)), Transform(R_JF));
    return mb.getMobilizedBodyIndex();
}
} // namespace

// The part tree: a Free root (or a Weld to ground), Welds for rigid parts, a Slider per slider
// joint, a Pin per hinge; a chain of up to three coincident, mutually perpendicular pins whose
// inner parts are massless with one child becomes one Universal or Gimbal mobilizer (same
// dynamics, fewer bodies); a feathering pin with a prescribed pitch stays a Pin of its own.
void Assembly::buildTree(bool merge) {
    const auto& ps = m_model.parts;
    parts.resize(ps.size());
    std::vector<std::vector<int>> children(ps.size());
    for (size_t i = 0; i < ps.size(); ++i)
        if (ps[i].parent != "ground") children[findPart(ps[i].parent)].push_back(static_cast<int>(i));
    auto isActivePin = [&](int i) {
        const auto& p = ps[i];
        return p.joint.type == JointType::Pin && !(p.kind == PartKind::Feathering && !p.featheringActive);
    };
    // a prescribed pitch is a motion of the feathering pin alone: never merged with other hinges
    auto isPrescribedPitch = [&](int i) {
        if (ps[i].kind != PartKind::Feathering) return false;
        for (const auto& r : m_model.rotors)
            if (r.name == ps[i].rotor) return r.feathering == FeatheringMode::Prescribed;
        return false;
    };
    std::vector<bool> done(ps.size(), false);
    for (size_t i = 0; i < ps.size(); ++i) {
        if (done[i]) continue;
        const auto& p = ps[i];
        MobilizedBody parent = matter.Ground();
        if (p.parent != "ground") parent = matter.updMobilizedBody(parts[findPart(p.parent)].mobod);
        const Transform X_PJ(rotationXYZ(p.joint.orientation), toSimTK(p.joint.location));
        const std::string& n = p.name;
        const bool welded = p.joint.type == JointType::Rigid || (p.kind == PartKind::Feathering && !p.featheringActive);
        if (p.joint.type == JointType::Free) {
            MobilizedBody::Free mb(parent, Transform(), Body::Rigid(toSimbody(p.mass)), Transform());
            parts[i].mobod = mb.getMobilizedBodyIndex();
            parts[i].isFree = true;
            rootPart = static_cast<int>(i);
            rootHold = std::make_unique<RootHold>(matter, mb);
            for (const char* s : {"qw", "qx", "qy", "qz", "x", "y", "z"}) qNames.push_back(n + "." + s);
            for (const char* s : {"wx", "wy", "wz", "vx", "vy", "vz"}) uNames.push_back(n + "." + s);
            continue;
        }
        if (p.joint.type == JointType::Ground || welded) {
            MobilizedBody::Weld mb(parent, X_PJ, Body::Rigid(toSimbody(p.mass)), Transform());
            parts[i].mobod = mb.getMobilizedBodyIndex();
            continue;
        }
        if (p.joint.type == JointType::Slider) {
            parts[i].mobod = addSlider(parent, X_PJ, p);
            qNames.push_back(n + ".position");
            uNames.push_back(n + ".velocity");
            continue;
        }
        std::vector<int> chain{static_cast<int>(i)};
        while (merge && chain.size() < 3 && !isPrescribedPitch(chain.front())) {
            const int last = chain.back();
            if (ps[last].mass.mass > 0 || children[last].size() != 1) break;
            const int c = children[last].front();
            if (!isActivePin(c) || isPrescribedPitch(c) || !isZero(ps[c].joint.location) || !isZero(ps[c].joint.orientation)) break;
            const SimTK::Vec3 ac = toSimTK(ps[c].joint.axis);
            bool perpendicular = true;
            for (int k : chain) perpendicular = perpendicular && std::fabs(dot(toSimTK(ps[k].joint.axis), ac)) < 1e-12;
            if (!perpendicular) break;
            chain.push_back(c);
        }
        const int owner = chain.back();
        const Body::Rigid body(toSimbody(ps[owner].mass));
        const UnitVec3 e1(toSimTK(ps[chain[0]].joint.axis));
        MobilizedBodyIndex mbx;
        std::vector<double> sign(chain.size(), 1.0);
        if (chain.size() == 1) {
            const Rotation R_JF(e1, ZAxis);
            MobilizedBody::Pin mb(parent, X_PJ * Transform(R_JF), body, Transform(R_JF));
            mbx = mb.getMobilizedBodyIndex();
        } else {
            const UnitVec3 e2(toSimTK(ps[chain[1]].joint.axis));
            const UnitVec3 e3(cross(e1, e2));
            if (chain.size() == 3 && dot(e3, toSimTK(ps[chain[2]].joint.axis)) < 0) sign[2] = -1;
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
        }
    }
}

// Hub, feathering hinges, azimuth of each blade, and the blade bodies with the radius of their
// frame origins, for every rotor of the description.
void Assembly::buildRotorStructures() {
    for (const auto& rd : m_model.rotors) {
        RotorRuntime rt;
        rt.desc = rd;
        const int hubIdx = findPart(rd.hubPart);
        const auto& hubDesc = m_model.parts[hubIdx];
        rt.hub = parts[hubIdx];
        rt.hubParent = parts[findPart(hubDesc.parent)].mobod;
        rt.X_PJ = Transform(rotationXYZ(hubDesc.joint.orientation), toSimTK(hubDesc.joint.location));
        rt.feathering.resize(rd.bladeCount);
        rt.azimuthOffset.assign(rd.bladeCount, 0.0);
        rt.bladeBodies.resize(rd.bladeCount);
        for (int k = 0; k < rd.bladeCount; ++k) {
            const std::string& fp = rd.featheringParts.size() > size_t(k) ? rd.featheringParts[k] : std::string();
            if (fp.empty()) continue;
            const int fi = findPart(fp);
            Transform X_HF;
            calcX_AncestorPart(hubIdx, fi, X_HF);
            const SimTK::Vec3 xdir = X_HF.R().x(); // the blade's direction at hub q = 0
            rt.azimuthOffset[k] = rd.direction * std::atan2(xdir[1], xdir[0]);
            if (parts[fi].isPin) rt.feathering[k] = parts[fi];
        }
        for (size_t i = 0; i < m_model.parts.size(); ++i) {
            const auto& p = m_model.parts[i];
            if (p.rotor != rd.name || p.blade < 0 || p.blade >= rd.bladeCount) continue;
            if (!parts[i].ownsBody || p.mass.mass <= 0) continue;
            Transform X_HP;
            if (!calcX_AncestorPart(hubIdx, static_cast<int>(i), X_HP)) continue;
            const SimTK::Vec3 pH = X_HP.p();
            rt.bladeBodies[p.blade].push_back({p.name, parts[i], std::sqrt(pH[0] * pH[0] + pH[1] * pH[1])});
        }
        for (auto& bb : rt.bladeBodies)
            std::stable_sort(bb.begin(), bb.end(), [](const plugin::BladeBody& x, const plugin::BladeBody& y) { return x.r0 < y.r0; });
        rotors.push_back(rt);
    }
}

// The registry's kinds make the components of this description, in registration order; each
// builds itself, then connects to the others, then binds its properties.
void Assembly::buildComponents() {
    const auto kinds = plugin::Registry::global().list();
    bool drivesMade = false;
    for (const auto& kind : kinds) {
        if (kind.instantiate) kind.instantiate(m_model, components);
        if (!kind.instantiateForRotor || drivesMade) continue;
        drivesMade = true;
        for (const auto& r : m_model.rotors)
            for (const auto& k : kinds)
                if (k.scope == plugin::Scope::Drive && k.instantiateForRotor && k.tag == driveKindTag(r.drive))
                    k.instantiateForRotor(m_model, r, components);
    }
    plugin::BuildContext ctx(*this);
    for (auto& c : components) c->build(ctx);
    for (auto& c : components) c->connect(ctx);
    for (auto& c : components) {
        plugin::PropertyBinder b(props, *compSub, c->getPath());
        const int first = compSub->getNumParams();
        c->bindProperties(b);
        compSub->setParameterOwner(first, c.get());
    }
    props.resolveAliases();
    const auto& set = m_model.settings;
    if (set.slowDivisor > 1) compSub->selectSlowGroups(set.slowGroups, set.slowDivisor, m_model.sourceFile, set.slowSourceLine);
}

plugin::Component* Assembly::findComponent(const std::string& path) const {
    for (const auto& c : components)
        if (c->getPath() == path) return c.get();
    return nullptr;
}

bool Assembly::calcX_AncestorPart(int ancestor, int part, Transform& X) const {
    const auto& ps = m_model.parts;
    X = Transform();
    int k = part;
    while (k >= 0 && k != ancestor) {
        X = Transform(rotationXYZ(ps[k].joint.orientation), toSimTK(ps[k].joint.location)) * X;
        k = ps[k].parent == "ground" ? -1 : findPart(ps[k].parent);
    }
    return k == ancestor;
}

// Inertia of part i and everything outboard of it about part i's pin axis
// (through its joint origin), all hinges at zero.
double Assembly::calcInertiaOutboard(int i) const {
    const auto& ps = m_model.parts;
    const SimTK::Vec3 axis = toSimTK(ps[i].joint.axis);
    double I = 0;
    for (size_t j = 0; j < ps.size(); ++j) {
        Transform X_IJ;
        if (!calcX_AncestorPart(i, static_cast<int>(j), X_IJ)) continue;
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
    for (size_t i = 0; i < m_model.parts.size(); ++i) {
        const auto& p = m_model.parts[i];
        if (p.joint.type != JointType::Slider) continue;
        const auto& mb = matter.getMobilizedBody(parts[i].mobod);
        mb.setOneQ(s, 0, p.joint.initialAngle); // a slider's displacement [m]
        mb.setOneU(s, 0, p.joint.initialRate);  // and velocity [m/s]
    }
    for (size_t i = 0; i < m_model.parts.size(); ++i) {
        if (!parts[i].isFree) continue;
        const auto& in = m_model.initial;
        const auto& qv = in.quaternion;
        const Rotation R_GB = in.hasQuaternion ? Rotation(Quaternion(Vec4(qv[0], qv[1], qv[2], qv[3])))
                                               : Rotation(BodyRotationSequence, in.euler.z, ZAxis, in.euler.y, YAxis, in.euler.x, XAxis);
        SimTK::Vec3 v_G = toSimTK(in.velocity);
        if (in.velocityForm == RootInitial::Velocity::Body) v_G = R_GB * toSimTK(in.bodyVelocity);
        if (in.velocityForm == RootInitial::Velocity::Airspeed) {
            const SimTK::Vec3 zyx = R_GB.convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
            v_G = R_GB * toSimTK(calcBodyVelocity(in.airspeed, in.flightPath, in.sideslip, zyx[2], zyx[1]));
        }
        const auto& mb = matter.getMobilizedBody(parts[i].mobod);
        mb.setQToFitTransform(s, Transform(R_GB, toSimTK(in.position)));
        mb.setUToFitVelocity(s, SpatialVec(R_GB * toSimTK(in.angularVelocity), v_G));
    }
    system.realize(s, Stage::Velocity);
    for (const auto& c : components) c->initializeState(s);
    system.realize(s, Stage::Position);
    if (hasConstraints()) system.project(s, 1e-10);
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
    return adoptState(old);
}

State Assembly::adoptState(const State& old) const {
    State s = system.getDefaultState();
    s.setTime(old.getTime());
    s.updQ() = old.getQ();
    s.updU() = old.getU();
    if (old.getNZ() > 0) s.updZ() = old.getZ();
    compSub->copyDiscreteVariables(old, s); // inputs, parameters, turbulence state
    if (rootHold && rootHold->isHeld(old)) rootHold->hold(system, s, rootHold->getParams(old));
    for (const auto& h : hubHolds) {
        if (h.isEmptyHandle() || h.isDisabled(old)) continue;
        h.setRate(s, h.getOneRate(old, MobilizerUIndex(0)));
        h.enable(s);
    }
    system.realize(s, Stage::Velocity);
    return s;
}

} // namespace rotorsim
