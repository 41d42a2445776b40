// The part tree's own outputs (implicit): the free root's rigid-body state under fuselage/
// (position, velocities in ground and body axes, Euler angles, body rates, accelerations and load
// factor), every rotor hub's azimuth and speed, every hinge angle (rotor/NAME/blade[k]/flap_deg,
// ..., part/NAME/angle_deg), and the mass. Frames: ground NED (x north, y east, z down), body axes
// x forward, y right, z down; Euler angles 3-2-1 (psi, theta, phi) [Padfield, Helicopter Flight
// Dynamics, 2nd ed. 2007, 3.2.1].
#include "components/PartPaths.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Component.h"

#include <cmath>
#include <set>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

class Structure : public plugin::Component {
public:
    explicit Structure(const ModelDesc& m) : Component("fuselage"), m_model(&m) {}
    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        for (size_t i = 0; i < m_model->parts.size(); ++i) {
            const auto& p = m_model->parts[i];
            const BuiltPart& bp = *ctx.findPart(p.name);
            if (bp.isFree) m_root = bp.mobod;
            if (bp.isPin && p.role != HingeRole::Shaft && p.kind != PartKind::Hub) m_hinges.push_back({p.name, bp});
        }
        for (const auto& r : ctx.getRotors()) m_rotors.push_back(&r);
    }
    void bindProperties(plugin::PropertyBinder& b) override {
        if (m_root.isValid()) bindRoot(b);
        for (const auto* r : m_rotors) bindRotor(b.at("rotor/" + r->desc.name), *r);
        std::set<std::string> used;
        for (const auto& [name, bp] : m_hinges) {
            const PartDesc& p = *m_model->findPart(name);
            HingePath hp = hingePath(p);
            if (!used.insert(hp.prefix + "/" + hp.leaf).second) hp = {"part/" + p.name, "angle"};
            plugin::PropertyBinder hb = b.at(hp.prefix);
            const BuiltPart part = bp;
            hb.output(hp.leaf, "deg", "hinge angle of part " + p.name, [this, part](const State& s) { return part.getQ(*m_matter, s) * kRadToDeg; });
            hb.output(hp.leaf + "_rate", "deg/s", "hinge rate of part " + p.name,
                      [this, part](const State& s) { return part.getU(*m_matter, s) * kRadToDeg; }, {false});
            hb.at("").alias(oldHingeChannel(p), hb.fullName(hp.leaf, "deg"));
        }
        b.at("simulation").output("mass", "kg", "mass of everything that moves",
                                  [this](const State& s) { return m_matter->calcSystemMass(s); }, {false});
        b.at("simulation").output("kinetic_energy", "J", "kinetic energy of everything that moves",
                                  [this](const State& s) { return m_matter->calcKineticEnergy(s); }, {false});
        b.at("simulation").output("force_power", "W", "power of every applied force, torque and gravity: the rate of change of the kinetic energy when no motion is prescribed or constrained",
                                  [this](const State& s) { return forcePower(s); }, {false});
    }

private:
    /// Sum over bodies of the applied spatial force dotted with the body's spatial velocity, plus
    /// the mobility forces times the generalized speeds: the work-energy identity's right side
    /// (dKE/dt for a tree without constraints or prescribed motion) [W].
    double forcePower(const State& s) const {
        const auto& sys = SimTK::MultibodySystem::downcast(m_matter->getSystem());
        const auto& F = sys.getRigidBodyForces(s, SimTK::Stage::Dynamics);
        const auto& f = sys.getMobilityForces(s, SimTK::Stage::Dynamics);
        double p = ~f * s.getU();
        for (SimTK::MobilizedBodyIndex b(1); b < m_matter->getNumBodies(); ++b) {
            const SimTK::SpatialVec& V = m_matter->getMobilizedBody(b).getBodyVelocity(s);
            p += ~F[b][0] * V[0] + ~F[b][1] * V[1];
        }
        return p;
    }
    const MobilizedBody& root() const { return m_matter->getMobilizedBody(m_root); }
    SimTK::Vec3 euler(const State& s) const {
        return root().getBodyRotation(s).convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
    }
    void bindRoot(plugin::PropertyBinder& b);
    void bindRotor(plugin::PropertyBinder b, const plugin::RotorStructure& r) {
        const BuiltPart hub = r.hub;
        const std::string& n = r.desc.name;
        b.output("azimuth", "deg", "hub azimuth, 0..360", [this, hub](const State& s) {
            double a = std::fmod(hub.getQ(*m_matter, s), 2 * kPi);
            if (a < 0) a += 2 * kPi;
            return a * kRadToDeg;
        });
        b.output("revs", "", "whole revolutions turned", [this, hub](const State& s) { return std::floor(hub.getQ(*m_matter, s) / (2 * kPi)); });
        b.output("omega", "rad/s", "rotor speed", [this, hub](const State& s) { return hub.getU(*m_matter, s); });
        b.output("speed", "rpm", "rotor speed", [this, hub](const State& s) { return hub.getU(*m_matter, s) * kRadPerSecToRpm; });
        for (const char* k : {"azimuth_deg", "revs", "omega_rad_s"}) b.alias(n + "_" + k, k);
        b.alias(n + "_rpm", "speed_rpm");
    }

    const ModelDesc* m_model;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    MobilizedBodyIndex m_root;
    std::vector<std::pair<std::string, BuiltPart>> m_hinges;
    std::vector<const plugin::RotorStructure*> m_rotors;
};

void Structure::bindRoot(plugin::PropertyBinder& b) {
    const char* axis[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        b.output(axis[k], "m", std::string("position of the root's origin in ground, ") + axis[k] + " (NED)",
                 [this, k](const State& s) { return root().getBodyOriginLocation(s)[k]; });
        b.at("").alias(std::string(axis[k]) + "_m", std::string("fuselage/") + axis[k] + "_m");
    }
    b.output("height", "m", "height of the root's origin above z = 0", [this](const State& s) { return -root().getBodyOriginLocation(s)[2]; });
    b.at("").alias("height_m", "fuselage/height_m");
    const char* ned[] = {"vn", "ve", "vd"};
    for (int k = 0; k < 3; ++k) {
        b.output(ned[k], "m/s", "velocity of the root's origin in ground (north, east, down)",
                 [this, k](const State& s) { return root().getBodyOriginVelocity(s)[k]; });
        b.at("").alias(std::string(ned[k]) + "_m_s", std::string("fuselage/") + ned[k] + "_m_s");
    }
    const char* uvw[] = {"u", "v", "w"};
    for (int k = 0; k < 3; ++k)
        b.output(uvw[k], "m/s", "velocity of the root's origin in body axes",
                 [this, k](const State& s) { return (~root().getBodyRotation(s) * root().getBodyOriginVelocity(s))[k]; });
    const char* ang[] = {"phi", "theta", "psi"};
    for (int k = 0; k < 3; ++k) {
        b.output(ang[k], "deg", "Euler angle (3-2-1)", [this, k](const State& s) { return euler(s)[2 - k] * kRadToDeg; });
        b.at("").alias(std::string(ang[k]) + "_deg", std::string("fuselage/") + ang[k] + "_deg");
    }
    const char* pqr[] = {"p", "q", "r"};
    for (int k = 0; k < 3; ++k) {
        b.output(pqr[k], "deg/s", "angular velocity in body axes",
                 [this, k](const State& s) { return (~root().getBodyRotation(s) * root().getBodyAngularVelocity(s))[k] * kRadToDeg; });
        b.at("").alias(std::string(pqr[k]) + "_deg_s", std::string("fuselage/") + pqr[k] + "_deg_s");
    }
    const char* acc[] = {"ax", "ay", "az"};
    for (int k = 0; k < 3; ++k)
        b.output(acc[k], "m/s^2", "acceleration of the root's origin in body axes",
                 [this, k](const State& s) { return (~root().getBodyRotation(s) * root().getBodyOriginAcceleration(s))[k]; },
                 {false, Stage::Acceleration});
    // load factor: specific force along body -z over g (1 in steady level flight)
    b.output("nz", "", "normal load factor -(a - g)_z / g in body axes", [this](const State& s) {
        const SimTK::Vec3 f_G = root().getBodyOriginAcceleration(s) - SimTK::Vec3(0, 0, 9.80665);
        return -(~root().getBodyRotation(s) * f_G)[2] / 9.80665;
    }, {false, Stage::Acceleration});
}

void instantiate(const ModelDesc& m, plugin::ComponentList& out) { out.push_back(std::make_unique<Structure>(m)); }

} // namespace

plugin::ComponentKind structureKind() {
    plugin::ComponentKind k;
    k.tag = "(structure)";
    k.summary = "outputs of the part tree: the root's rigid-body state, hub azimuths and speeds, hinge angles";
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
