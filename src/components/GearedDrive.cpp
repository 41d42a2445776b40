// <drive mode="geared" rotor="main"> of a rotor: driven from another rotor through
// a torsional shaft: tau = K e + C de/dt on this hub and -G tau on the driver,
// e = G (psi_driver - psi_driver0) - (psi - psi0) the shaft's twist. Without a given
// stiffness the shaft mode sits at kShaftModePerRev times the rotor's rated speed on
// the driven side's inertia, with damping ratio kShaftDampingRatio: a numerical
// choice, above the rotor's own 1/rev and lag dynamics so that the geared speed
// follows the driver closely, slow enough that an explicit step resolves it (a real
// tail-rotor drive shaft is stiffer; its own mode is outside this model).
#include "components/StepCheck.h"
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/plugin/Component.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

constexpr double kShaftModePerRev = 2.5;   ///< automatic shaft mode / rated rotor speed
constexpr double kShaftDampingRatio = 0.5; ///< automatic shaft damping ratio

class GearedDrive : public plugin::ForceComponent, public HubCoupling {
public:
    explicit GearedDrive(const RotorDesc& r) : ForceComponent("rotor/" + r.name), m_r(r) {}

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_rotor = ctx.findRotor(m_r.name);
        m_driver = ctx.findRotor(m_r.drive.gearedTo);
        if (!m_driver || m_driver == m_rotor)
            throw ModelError(m_r.sourceFile, m_r.sourceLine, "drive", "geared drive names unknown rotor '" + m_r.drive.gearedTo + "'");
        const double J = ctx.calcInertiaOutboard(m_r.hubPart);
        const double w = kShaftModePerRev * std::max(m_r.speed, 1.0);
        m_J = J;
        m_K0 = m_r.drive.shaftStiffness > 0 ? m_r.drive.shaftStiffness : J * w * w;
        m_C0 = m_r.drive.shaftDamping >= 0 ? m_r.drive.shaftDamping : 2 * kShaftDampingRatio * std::sqrt(m_K0 * J);
        const auto& model = ctx.getModel();
        m_model = &model;
        m_psi0 = model.findPart(m_r.hubPart)->joint.initialAngle;
        m_psiDriver0 = model.findPart(m_driver->desc.hubPart)->joint.initialAngle;
        addForce(ctx);
    }

    void bindProperties(plugin::PropertyBinder& b) override {
        plugin::PropertyBinder db = b.child("drive");
        m_K = db.parameter("shaft_stiffness", "N*m/rad", "torsional stiffness of the shaft from the driving rotor", m_K0, 1e-9, 1e15);
        m_C = db.parameter("shaft_damping", "N*m*s/rad", "damping of the shaft", m_C0, 0, 1e15);
        b.output("drive_torque", "N*m", "shaft torque on the hub", [this](const State& s) { return calcTorque(s); });
        b.alias(m_r.name + "_drive_torque_N_m", "drive_torque_N_m");
        db.output("twist", "rad", "shaft twist G (psi_driver - psi_driver0) - (psi - psi0)", [this](const State& s) { return calcTwist(s); }, {false});
    }

    double calcTwist(const State& s) const {
        return m_r.drive.gearRatio * (m_driver->hub.getQ(*m_matter, s) - m_psiDriver0) - (m_rotor->hub.getQ(*m_matter, s) - m_psi0);
    }
    double calcTorque(const State& s) const {
        const double G = m_r.drive.gearRatio;
        const double ed = G * m_driver->hub.getU(*m_matter, s) - m_rotor->hub.getU(*m_matter, s);
        return m_K.get(s) * calcTwist(s) + m_C.get(s) * ed;
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector& mobilityForces) const override {
        const double tau = calcTorque(s);
        m_driver->hub.applyTorque(*m_matter, s, -m_r.drive.gearRatio * tau, mobilityForces);
        m_rotor->hub.applyTorque(*m_matter, s, tau, mobilityForces);
    }
    double calcPotentialEnergy(const State& s) const override {
        const double e = calcTwist(s);
        return 0.5 * m_K.get(s) * e * e;
    }
    void checkStep(double dt, const State& s, std::vector<std::string>& w) const override {
        if (m_model->findPart(m_r.hubPart)->joint.type != JointType::Pin) return;
        const double Jd = hubAxisInertia(*m_model, m_driver->desc.hubPart);
        const double G = m_r.drive.gearRatio;
        couplingWarning(m_r.name, "the geared shaft's damping and stiffness", m_C.get(s) * (1 / std::max(m_J, 1e-9) + G * G / Jd), Jd,
                        dt, w);
    }

private:
    RotorDesc m_r;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::RotorStructure *m_rotor = nullptr, *m_driver = nullptr;
    const ModelDesc* m_model = nullptr;
    double m_J = 0, m_K0 = 0, m_C0 = 0, m_psi0 = 0, m_psiDriver0 = 0;
    plugin::ParamRef m_K, m_C;
};

void instantiate(const ModelDesc&, const RotorDesc& r, plugin::ComponentList& out) { out.push_back(std::make_unique<GearedDrive>(r)); }

void read(xml::Elem& d, plugin::ReadContext& ctx) {
    ctx.rotor->drive.mode = DriveMode::Geared;
    xml::readGearedDrive(d, ctx.rotor->drive);
    if (ctx.rotor->drive.gearedTo == ctx.rotor->name) d.fail("rotor '" + ctx.rotor->name + "' cannot be geared to itself");
}

} // namespace

plugin::ComponentKind gearedDriveKind() {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Drive;
    k.tag = "geared";
    k.summary = "driven from another rotor (attribute rotor) through a torsional shaft, speed ratio <gear_ratio>";
    k.snippet = R"(<drive mode="geared" rotor="main"><gear_ratio value="4.62"/></drive>)";
    k.settings = {
        {"@rotor", "", "required", "another compact rotor of the model", "the driving rotor; the reaction -gear_ratio x shaft torque acts on its hub"},
        {"gear_ratio", "", "required", "> 0", "this rotor's speed / the driving rotor's"},
        {"shaft_stiffness", "N*m/rad", "automatic: shaft mode at 2.5 x the rated speed on this rotor's inertia", "> 0 (leave out for automatic)",
         "torsional stiffness of the shaft (parameter drive/shaft_stiffness_N_m_rad)"},
        {"shaft_damping", "N*m*s/rad", "automatic: damping ratio 0.5", ">= 0 (leave out for automatic)", "damping of the shaft (parameter drive/shaft_damping_N_m_s_rad)"},
    };
    k.read = read;
    k.instantiateForRotor = instantiate;
    return k;
}

} // namespace rotorsim::components
