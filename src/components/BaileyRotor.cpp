// <bailey_rotor>: a rotor as closed-form blade-element integrals (aero/BaileyRotor.h) with no
// blade bodies [Bailey, NACA Report 716, 1941; tail rotor of the NLR real-time blade-element design, 4.2.4].
// Its aerodynamic force and moment act on its parent body at the hub; the torque it absorbs,
// times the gear ratio, on the hub of the rotor that drives it (a mobility force between that hub
// and its parent, so the gearbox reaction is on the airframe). Power balance: the driving hub
// loses G Q Omega_driver = Q Omega; the airframe receives the air's moment -Q about the spin axis
// plus the internal gearbox pair. Its inertia, referred to the driving shaft (G^2 J: the same
// kinetic energy at the geared speed), goes on the driving rotor's hub, half of it also on each
// transverse axis so the hub stays a physical rigid body (Ixx + Iyy >= Izz).
#include "aero/BaileyRotor.h"
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Component.h"
#include "sim/BaileyParams.h"
#include "components/RotorWash.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

class BaileyRotor : public plugin::ForceComponent, public plugin::PitchControlled, public plugin::LoadsReporter {
public:
    explicit BaileyRotor(const BaileyRotorDesc& d) : ForceComponent("rotor/" + d.name), m_d(d), m_params(baileyParams(d)) {}

    struct Loads {
        double omega = 0, thrust = 0, Hforce = 0, Yforce = 0, torque = 0;
        double CT = 0, CQ = 0, CH = 0, CY = 0, mu = 0, lambdaClimb = 0, lambdaInduced = 0;
        double beta0 = 0, beta1c = 0, beta1s = 0, blockage = 0, theta0 = 0, psiDownwind = 0;
        double hubRoll = 0, hubPitch = 0;
        SimTK::Vec3 force_G{0}, moment_G{0};
    };

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_body = ctx.findBody(m_d.parent, m_d.sourceFile, m_d.sourceLine, "bailey_rotor");
        m_X_BH = Transform(plugin::rotationXYZ(m_d.orientation), plugin::toSimTK(m_d.location));
        m_driver = ctx.findRotor(m_d.drivenBy);
        if (!m_driver) throw ModelError(m_d.sourceFile, m_d.driveLine, "drive", "geared drive names unknown rotor '" + m_d.drivenBy + "'");
        MassProperties J;
        const double G2J = m_d.gearRatio * m_d.gearRatio * m_d.polarInertia;
        J.Izz = G2J;
        J.Ixx = G2J / 2;
        J.Iyy = G2J / 2;
        ctx.addPartMass(m_driver->desc.hubPart, J);
        addForce(ctx);
    }
    void connect(plugin::BuildContext& ctx) override {
        m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
        if (!m_d.wash.rotor.empty()) {
            m_wash = ctx.findInterface<plugin::WakeSource>("rotor/" + m_d.wash.rotor);
            if (!m_wash)
                throw ModelError(m_d.sourceFile, m_d.sourceLine, "rotor_wash",
                                 "rotor_wash names '" + m_d.wash.rotor + "', which is not a rotor with <aerodynamics>");
        }
    }
    void bindProperties(plugin::PropertyBinder& b) override;
    void realizeTopology(State& s, SubsystemIndex sub) const override { m_loads.allocate(s, sub); }
    // multi-rate: its loads (and the torque it takes from the driving rotor) may be sampled at the slow rate
    const char* getSlowGroup() const override { return "tail_rotor"; }
    bool hasSlowForce() const override { return true; }

    const Loads& getLoads(const State& s) const { return m_loads.get(s, [&](Loads& L) { calcLoads(s, L); }); }
    void calcLoads(const State& s, Loads& L) const;

    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector& mobilityForces) const override {
        const Loads& L = getLoads(s);
        const auto& mb = m_matter->getMobilizedBody(m_body);
        mb.applyForceToBodyPoint(s, m_X_BH.p(), L.force_G, bodyForces);
        mb.applyBodyTorque(s, L.moment_G, bodyForces);
        m_driver->hub.applyTorque(*m_matter, s, -m_d.gearRatio * L.torque, mobilityForces);
    }

    SwashplateControls calcControls(const State& s) const override {
        return {m_source ? m_source(s).theta0 : m_theta0.get(s), 0, 0};
    }
    void takeControls(const std::string& owner, std::function<SwashplateControls(const State&)> source) override {
        m_owner = owner;
        m_source = std::move(source);
    }

    RotorLoads calcRotorLoads(const State& s) const override {
        const Loads& L = getLoads(s);
        RotorLoads out;
        out.thrust = L.thrust; out.Hforce = L.Hforce; out.Yforce = L.Yforce;
        out.torque = L.torque; out.power = L.torque * L.omega;
        out.CT = L.CT; out.CQ = L.CQ; out.CP = L.CQ; out.CH = L.CH; out.CY = L.CY;
        out.mu = L.mu; out.lambdaClimb = L.lambdaClimb; out.lambda0 = L.lambdaInduced; out.omega = L.omega;
        out.psiDownwind = L.psiDownwind;
        out.hubRoll = L.hubRoll; // centre hinge: the hub carries the force and the spring moment
        out.hubPitch = L.hubPitch;
        out.hubForceZ = L.thrust;
        return out;
    }
    bool hasBladeBodies() const override { return false; }

private:
    BaileyRotorDesc m_d;
    aero::BaileyRotorParams m_params;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    MobilizedBodyIndex m_body;
    Transform m_X_BH;
    const plugin::RotorStructure* m_driver = nullptr;
    const plugin::AtmosphereModel* m_atm = nullptr;
    const plugin::WakeSource* m_wash = nullptr;
    plugin::ParamRef m_theta0, m_liftSlope, m_cd0, m_blockage;
    std::string m_owner;
    std::function<SwashplateControls(const State&)> m_source;
    plugin::Cache<Loads> m_loads;
};


void BaileyRotor::calcLoads(const State& s, Loads& L) const {
    L = Loads{};
    const int dir = m_d.direction;
    L.omega = m_d.gearRatio * m_driver->hub.getU(*m_matter, s);
    L.theta0 = calcControls(s).theta0;
    const auto& mb = m_matter->getMobilizedBody(m_body);
    const Transform X_GH = mb.getBodyTransform(s) * m_X_BH;
    SimTK::Vec3 wind = m_atm->calcWind(s);
    if (m_wash) wind += calcWashVelocity(m_wash->calcWake(s), m_d.wash, X_GH.p(), nullptr);
    const SimTK::Vec3 vAir = ~X_GH.R() * (wind - mb.findStationVelocityInGround(s, m_X_BH.p())); // hub axes
    const double rho = m_atm->calcAir(s).density;
    if (L.omega <= 1e-3 * m_d.speed) return; // at rest: no rotor loads (the blades' own drag is not modelled)
    // a counter-clockwise frame (y mirrored for a clockwise rotor): azimuth runs with the rotation
    const double vx = vAir[0], vy = dir * vAir[1], vz = vAir[2];
    const double OR = L.omega * m_d.radius;
    aero::BaileyInputs in;
    in.omega = L.omega;
    in.rho = rho;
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
    aero::BaileyRotorParams p = m_params;
    const auto& P = m_liftSlope.values(s);
    p.liftSlope = m_liftSlope.in(P);
    p.cd0 = m_cd0.in(P);
    const aero::BaileyResult r = aero::solveBailey(p, in);
    L.blockage = m_blockage.in(P) * std::max(0.0, 1 - vAir.norm() / m_d.blockageVanishSpeed);
    const double norm = rho * kPi * m_d.radius * m_d.radius * OR * OR;
    L.CT = r.CT * (1 - L.blockage);
    L.CQ = r.CQ; L.CH = r.CH; L.CY = r.CY;
    L.thrust = L.CT * norm;
    L.Hforce = r.CH * norm;
    L.Yforce = r.CY * norm;
    L.torque = r.CQ * norm * m_d.radius;
    L.mu = in.mu;
    L.lambdaClimb = in.lambdaClimb;
    L.lambdaInduced = r.lambdaInduced;
    L.beta0 = r.beta0;
    L.psiDownwind = pw;
    L.beta1c = r.beta1c * c - r.beta1s * sn;
    L.beta1s = r.beta1c * sn + r.beta1s * c;
    // forces in the ccw frame: T along z, H downwind, Y to the advancing side; moments (pseudo-vector):
    // the centre-spring hub moment (wind axes in the result) and the air's torque -Q about the spin axis
    const SimTK::Vec3 Fc(L.Hforce * c - L.Yforce * sn, L.Hforce * sn + L.Yforce * c, L.thrust);
    const double mxw = r.hubMomentX, myw = r.hubMomentY;
    const SimTK::Vec3 Mc(mxw * c - myw * sn, mxw * sn + myw * c, -L.torque);
    const SimTK::Vec3 F_H(Fc[0], dir * Fc[1], Fc[2]);
    const SimTK::Vec3 M_H = dir > 0 ? Mc : SimTK::Vec3(-Mc[0], Mc[1], -Mc[2]); // mirror of an axial vector
    L.hubRoll = M_H[0];
    L.hubPitch = M_H[1];
    L.force_G = X_GH.R() * F_H;
    L.moment_G = X_GH.R() * M_H;
}

void BaileyRotor::bindProperties(plugin::PropertyBinder& b) {
    const std::string& n = m_d.name;
    if (m_source)
        b.owned("theta0", "rad", "collective pitch at the root (from " + m_owner + ")",
                [this](const State& s) { return calcControls(s).theta0; },
                "belongs to " + m_owner + ": move fcs/pedal");
    else
        m_theta0 = b.input("theta0", "rad", "collective pitch at the root, before delta3", m_d.collective, -kPi, kPi);
    b.alias(n + ".theta0", "theta0_rad");
    m_liftSlope = b.parameter("lift_slope", "1/rad", "section lift-curve slope", m_d.liftSlope, 1e-6, 100);
    m_cd0 = b.parameter("profile_drag", "", "section profile-drag coefficient", m_d.cd0, 0, 10);
    m_blockage = b.parameter("blockage_hover", "", "fin blockage: thrust fraction lost in hover", m_d.blockageHover, 0, 0.999);
    auto out = [&](const char* name, const char* unit, const char* what, double Loads::*f, double scale, const char* old) {
        b.output(name, unit, what, [this, f, scale](const State& s) { return getLoads(s).*f * scale; });
        b.alias(n + old, b.fullName(name, unit).substr(b.getPrefix().size() + 1));
    };
    out("omega", "rad/s", "rotor speed", &Loads::omega, 1, "_omega_rad_s");
    out("speed", "rpm", "rotor speed", &Loads::omega, kRadPerSecToRpm, "_rpm");
    out("thrust", "N", "thrust along the hub z axis", &Loads::thrust, 1, "_thrust_N");
    out("aero_torque", "N*m", "aerodynamic torque the drive supplies", &Loads::torque, 1, "_aero_torque_N_m");
    out("ct", "", "thrust coefficient (after blockage)", &Loads::CT, 1, "_CT_1");
    out("mu", "", "advance ratio", &Loads::mu, 1, "_mu_1");
    out("lambda0", "", "induced inflow ratio", &Loads::lambdaInduced, 1, "_lambda0_1");
    out("beta0", "deg", "coning", &Loads::beta0, kRadToDeg, "_beta0_deg");
    out("beta1c", "deg", "longitudinal flapping (hub axes, azimuth from hub x)", &Loads::beta1c, kRadToDeg, "_beta1c_deg");
    out("beta1s", "deg", "lateral flapping (hub axes)", &Loads::beta1s, kRadToDeg, "_beta1s_deg");
    out("collective", "deg", "collective pitch used", &Loads::theta0, kRadToDeg, "_theta0_deg");
    out("blockage", "", "fin blockage fraction", &Loads::blockage, 1, "_blockage_1");
    b.output("aero_power", "W", "aerodynamic power", [this](const State& s) { const auto& L = getLoads(s); return L.torque * L.omega; });
}

void read(xml::Elem& e, plugin::ReadContext& ctx) {
    BaileyRotorDesc d = xml::readBaileyRotor(e);
    for (const auto& o : ctx.model.baileyRotors)
        if (o.name == d.name) e.fail("duplicate rotor name '" + d.name + "'");
    ctx.model.baileyRotors.push_back(d);
}

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    for (const auto& d : m.baileyRotors) out.push_back(std::make_unique<BaileyRotor>(d));
}

} // namespace

plugin::ComponentKind baileyRotorKind() {
    plugin::ComponentKind k;
    k.tag = "bailey_rotor";
    k.summary = "an analytic (Bailey-type) rotor with no blade bodies, geared to a driving rotor: a tail rotor";
    k.snippet = R"(<bailey_rotor name="tail" parent="fuselage" blades="2" direction="ccw">
  <location value="-4.37 -0.13 -0.33" unit="m"/>
  <hub_orientation value="-90 0 0" unit="deg"/>
  <radius value="0.533" unit="m"/>
  <speed value="3348" unit="rpm"/>
  <drive mode="geared" rotor="main"><gear_ratio value="6.409"/></drive>
  <polar_inertia value="0.08" unit="kg*m^2"/>
  <chord value="0.1" unit="m"/>
  <lift_slope value="5.7" unit="1/rad"/>
  <profile_drag value="0.009"/>
  <blade_flap_inertia value="0.03" unit="kg*m^2"/>
  <collective value="5" unit="deg"/>
</bailey_rotor>)";
    k.settings = {
        {"@name", "", "required", "unique among the rotors", "its name: properties rotor/NAME/...; the flight controls' tail_rotor names it"},
        {"@parent", "", "required", "a body part", "the part it is mounted on; its forces act there"},
        {"@blades", "", "required", "1..12", "number of blades"},
        {"@direction", "", "required", "ccw, cw", "rotation seen from the thrust side"},
        {"location", "m", "required", "any", "hub centre in the parent part frame"},
        {"hub_orientation", "rad", "required", "any", "body-fixed x-y-z angles of the hub frame: z along the thrust, x at azimuth 0"},
        {"radius", "m", "required", "> 0", "rotor radius R"},
        {"speed", "rad/s", "required", "> 0", "rated speed (below 1e-3 of it the rotor is at rest: no loads)"},
        {"drive/@mode", "", "required", "geared", "a Bailey rotor is driven by another rotor"},
        {"drive/@rotor", "", "required", "a compact rotor", "the driving rotor: the absorbed torque times gear_ratio acts on its hub, G^2 J is added to it"},
        {"drive/gear_ratio", "", "required", "> 0", "its speed / the driving rotor's"},
        {"polar_inertia", "kg*m^2", "required", "> 0", "J about its shaft"},
        {"chord", "m", "required", "> 0", "blade chord (rectangular blades)"},
        {"twist", "rad", "0", "any", "linear twist, root to tip"},
        {"lift_slope", "1/rad", "required", "> 0", "section lift-curve slope (parameter rotor/NAME/lift_slope_per_rad)"},
        {"profile_drag", "", "required", ">= 0", "section cd0: Glauert-Lock profile torque and H-force (parameter rotor/NAME/profile_drag)"},
        {"tip_loss", "", "1", "(0, 1]", "B: no lift outboard of B R"},
        {"blade_flap_inertia", "kg*m^2", "required", "> 0", "per blade, about the central flap hinge (with rho, a, c, R: the Lock number)"},
        {"flap_spring", "N*m/rad", "0", ">= 0", "centre spring per blade: nu^2 = 1 + K / (I Omega^2); a large value suppresses flapping"},
        {"delta3", "rad", "0", "|delta3| < 1.4 rad (80 deg)", "pitch-flap coupling theta = theta_c - tan(delta3) beta"},
        {"collective", "rad", "0", "any", "root pitch (input rotor/NAME/theta0_rad), unless <flight_controls tail_rotor> owns it"},
        {"blockage/hover", "", "required with blockage", "[0, 1)", "fin blockage: thrust fraction lost in hover"},
        {"blockage/vanish_speed", "m/s", "required with blockage", "> 0", "air speed at which the blockage has decreased linearly to 0"},
        {"rotor_wash", "", "none", "", "the main rotor's wake at the hub, as <aero_body>'s rotor_wash (@rotor, inside, front, behind, downwash_table, inplane_table)"},
    };
    k.read = read;
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
