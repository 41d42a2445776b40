// <drive mode="prescribed|torque|governor|free"> of a rotor: the simple shaft drives.
//   prescribed  the hub turns at its rated speed exactly (a Simbody Motion: test stands, an ideal governor;
//               at position level, psi = psi0 + Omega t, when the blade pitch is prescribed too)
//   torque      a constant torque on the hub
//   governor    torque = base + gain (speed_ref - speed), limited to [0, max_torque]: a proportional governor
//   free        no torque: the rotor coasts (autorotation, run-down)
// Every drive binds rotor/NAME/drive_torque_N_m, the torque it puts on the hub.
#include "components/PrescribedRotor.h"
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/plugin/Component.h"

#include <algorithm>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

class PrescribedDrive : public plugin::Component {
public:
    explicit PrescribedDrive(const RotorDesc& r) : Component("rotor/" + r.name), m_r(r) {}
    void build(plugin::BuildContext& ctx) override {
        m_rotor = ctx.findRotor(m_r.name);
        m_matter = &ctx.updMatter();
        const BuiltPart* hub = ctx.findPart(m_r.hubPart);
        if (hub->qIndex != 0 || !hub->ownsBody)
            throw ModelError(m_r.sourceFile, m_r.sourceLine, "rotor", "a prescribed-speed hub must be its own pin joint");
        MobilizedBody& mb = ctx.updMatter().updMobilizedBody(hub->mobod);
        // with prescribed pitch the blades need the azimuth as a function of time: position level
        if (m_r.feathering == FeatheringMode::Prescribed) Motion::Custom(mb, new HubAngleMotion(calcHubAzimuth(ctx, m_r)));
        else Motion::Steady(mb, m_r.speed * 1.0);
    }
    void bindProperties(plugin::PropertyBinder& b) override {
        // the torque the motion needs: Simbody's prescribed-motion force (acceleration stage)
        b.output("drive_torque", "N*m", "torque the prescribed motion puts on the hub",
                 [this](const State& s) {
                     Vector f;
                     m_matter->findMotionForces(s, f);
                     const auto& mb = m_matter->getMobilizedBody(m_rotor->hub.mobod);
                     return m_rotor->hub.qSign * f[mb.getFirstUIndex(s) + m_rotor->hub.qIndex];
                 },
                 {false, Stage::Acceleration});
        b.alias(m_r.name + "_drive_torque_N_m", "drive_torque_N_m");
    }

private:
    RotorDesc m_r;
    const plugin::RotorStructure* m_rotor = nullptr;
    const SimbodyMatterSubsystem* m_matter = nullptr;
};

class TorqueDrive : public plugin::ForceComponent {
public:
    explicit TorqueDrive(const RotorDesc& r) : ForceComponent("rotor/" + r.name), m_r(r) {}
    void build(plugin::BuildContext& ctx) override {
        m_rotor = ctx.findRotor(m_r.name);
        m_matter = &ctx.updMatter();
        if (m_r.drive.mode != DriveMode::Free) addForce(ctx);
    }
    void bindProperties(plugin::PropertyBinder& b) override {
        const auto& d = m_r.drive;
        plugin::PropertyBinder db = b.child("drive");
        if (d.mode != DriveMode::Free) {
            m_torque = db.input("torque", "N*m", d.mode == DriveMode::Governor ? "governor base torque" : "drive torque", d.torque, -1e9, 1e9);
            b.alias(m_r.name + ".drive_torque", "drive/torque_N_m");
        }
        if (d.mode == DriveMode::Governor) {
            m_speedRef = db.input("speed_ref", "rad/s", "governor speed reference", m_r.speed, 0, 1e5);
            m_gain = db.parameter("gain", "N*m*s/rad", "governor gain", d.gain, 0, 1e12);
            m_max = db.parameter("max_torque", "N*m", "governor torque limit", std::min(d.maxTorque, 1e300), 1e-9, 1e300);
            b.alias(m_r.name + ".speed_ref", "drive/speed_ref_rad_s");
        }
        b.output("drive_torque", "N*m", "torque the drive puts on the hub", [this](const State& s) { return calcTorque(s); });
        b.alias(m_r.name + "_drive_torque_N_m", "drive_torque_N_m");
    }
    double calcTorque(const State& s) const {
        switch (m_r.drive.mode) {
        case DriveMode::ConstantTorque: return m_torque.get(s);
        case DriveMode::Governor: {
            const double tau = m_torque.get(s) + m_gain.get(s) * (m_speedRef.get(s) - m_rotor->hub.getU(*m_matter, s));
            return std::clamp(tau, 0.0, m_max.get(s));
        }
        default: return 0;
        }
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector& mobilityForces) const override {
        const double tau = calcTorque(s);
        if (tau != 0) m_rotor->hub.applyTorque(*m_matter, s, tau, mobilityForces);
    }

private:
    RotorDesc m_r;
    const plugin::RotorStructure* m_rotor = nullptr;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    plugin::ParamRef m_torque, m_speedRef, m_gain, m_max;
};

void instantiate(const ModelDesc&, const RotorDesc& r, plugin::ComponentList& out) {
    if (r.drive.mode == DriveMode::PrescribedSpeed) out.push_back(std::make_unique<PrescribedDrive>(r));
    else out.push_back(std::make_unique<TorqueDrive>(r));
}

template <DriveMode M>
void read(xml::Elem& d, plugin::ReadContext& ctx) {
    ctx.rotor->drive.mode = M;
    xml::readSimpleDrive(d, ctx.rotor->drive);
}

plugin::ComponentKind kind(const char* mode, void (*rd)(xml::Elem&, plugin::ReadContext&), const char* summary, bool factory) {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Drive;
    k.tag = mode;
    k.summary = summary;
    k.read = rd;
    (void)factory;
    k.instantiateForRotor = instantiate; // one factory for the four modes
    return k;
}

} // namespace

plugin::ComponentKind prescribedDriveKind() {
    plugin::ComponentKind k = kind("prescribed", read<DriveMode::PrescribedSpeed>, "the hub turns at the rotor's rated speed exactly", true);
    k.snippet = R"(<drive mode="prescribed"/>)";
    k.settings = {{"@mode", "", "required", "prescribed", "this mode takes no other setting: a <torque>, <gain> or <max_torque> would do nothing, so it is an error"}};
    return k;
}
plugin::ComponentKind torqueDriveKind() {
    plugin::ComponentKind k = kind("torque", read<DriveMode::ConstantTorque>, "a constant torque on the hub (<torque>)", false);
    k.snippet = R"(<drive mode="torque"><torque value="1500" unit="N*m"/></drive>)";
    k.settings = {
        {"torque", "N*m", "0", "any", "the constant torque on the hub (input rotor/NAME/drive/torque_N_m)"},
    };
    return k;
}
plugin::ComponentKind governorDriveKind() {
    plugin::ComponentKind k = kind("governor", read<DriveMode::Governor>,
                "proportional governor: torque = <torque> + <gain> (speed_ref - speed), limited to [0, <max_torque>]", false);
    k.snippet = R"(<drive mode="governor">
  <torque value="1000" unit="N*m"/>
  <gain value="2000" unit="N*m*s/rad"/>
  <max_torque value="3000" unit="N*m"/>
</drive>)";
    k.settings = {
        {"torque", "N*m", "0", "any", "base torque at the reference speed (input rotor/NAME/drive/torque_N_m)"},
        {"gain", "N*m*s/rad", "required", ">= 0", "torque per rad/s of speed error below the reference (the rotor's <speed>, input drive/speed_ref_rad_s)"},
        {"max_torque", "N*m", "unlimited", "> 0", "upper limit of the drive torque (the lower limit is 0)"},
    };
    return k;
}
plugin::ComponentKind freeDriveKind() {
    plugin::ComponentKind k = kind("free", read<DriveMode::Free>, "no drive torque: the rotor coasts", false);
    k.snippet = R"(<drive mode="free"/>)";
    k.settings = {{"@mode", "", "required", "free", "this mode takes no other setting: a <torque>, <gain> or <max_torque> would do nothing, so it is an error"}};
    return k;
}

} // namespace rotorsim::components
