// <aerodynamics> of a rotor: blade-element aerodynamics on the Simbody tree.
// One Simbody force per rotor computes every station of every blade in one
// pass from the State [first design: BladeSegment accumulates its elements'
// loads] and applies the loads to the segment bodies; the inflow model's
// states are continuous states. The pass's result is a lazy cache entry, so
// the force, the inflow derivatives and every output read one pass per state.
//
// Per station: the air velocity relative to the section (wind, induced inflow
// along the shaft, the section's own motion) in the blade body's axes gives
// UT and UP (aero/BladeElement.h); tip loss as a lift factor (B R cut-off, or
// Prandtl's F, which an annulus inflow takes into its momentum balance instead);
// ground effect on the induced velocity [Cheeseman & Bennett, ARC R&M 3021, 1955].
// Each blade has a settable aerodynamic span (a blade that lost its tip).
#include "components/BladeElementRotor.h"
#include "model/XmlElem.h"

#include "aero/Atmosphere.h"
#include "aero/BladeElement.h"
#include "aero/Inflow.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;
using plugin::BuildContext;

namespace {

std::unique_ptr<aero::Airfoil> makeAirfoil(const AirfoilDesc& d, const RotorDesc& r) {
    if (!d.table) {
        aero::LinearAirfoilParams p;
        p.liftSlope = d.liftSlope;
        p.alphaZeroLift = d.alphaZeroLift;
        p.clMax = d.clMax;
        p.cd0 = d.cd0;
        p.cd1 = d.cd1;
        p.cd2 = d.cd2;
        p.cm0 = d.cm0;
        p.flatPlateCd = d.flatPlateCd;
        return std::make_unique<aero::LinearAirfoil>(p);
    }
    try {
        return std::make_unique<aero::TableAirfoil>(d.alpha, d.mach, d.cl, d.cd, d.cm, d.name);
    } catch (const std::invalid_argument& e) {
        throw ModelError(r.sourceFile, r.sourceLine, "airfoil", "airfoil '" + d.name + "': " + e.what());
    }
}

} // namespace

void calcStationLayout(const RotorAeroDesc& d, std::vector<double>& r, std::vector<double>& w) {
    const double r0 = d.rootCutout;
    const int n = d.stations;
    r.clear();
    w.clear();
    if (d.distribution == StationDistribution::Uniform) {
        const double h = (1 - r0) / n;
        for (int i = 0; i < n; ++i) {
            r.push_back(r0 + (i + 0.5) * h);
            w.push_back(h);
        }
        return;
    }
    // equal annulus areas inboard, a separately sized tip element [NLR, Real-time helicopter simulation using the blade element method, 4.2.1]
    const double re = 1 - d.tipWidth;
    double a = r0;
    for (int i = 1; i < n; ++i) {
        const double b = std::sqrt(r0 * r0 + i * (re * re - r0 * r0) / (n - 1));
        r.push_back(std::sqrt(0.5 * (a * a + b * b)));
        w.push_back(b - a);
        a = b;
    }
    r.push_back(std::sqrt(0.5 * (re * re + 1)));
    w.push_back(1 - re);
}

BladeElementRotor::BladeElementRotor(const RotorDesc& rotor) : ForceComponent("rotor/" + rotor.name), m_rotor(rotor), m_d(rotor.aero) {}

void BladeElementRotor::build(BuildContext& ctx) {
    m_matter = &ctx.updMatter();
    m_structure = ctx.findRotor(m_rotor.name);
    m_radius = m_rotor.radius;
    m_area = kPi * m_radius * m_radius;
    m_blades = m_rotor.bladeCount;
    m_dir = m_rotor.direction;
    for (const auto& af : m_d.airfoils) m_airfoils.push_back(makeAirfoil(af, m_rotor));
    buildStations();
    const plugin::InflowKind* kind = plugin::Registry::global().findInflow(m_d.inflow);
    if (!kind)
        throw ModelError(m_rotor.sourceFile, m_rotor.sourceLine, "inflow", "unknown inflow model '" + m_d.inflow + "'");
    plugin::InflowSetup setup;
    setup.desc = &m_d;
    setup.stationR = m_annulusR;
    setup.stationW = m_annulusW;
    setup.blades = m_blades;
    m_inflow = kind->create(setup);
    std::vector<std::string> names;
    const auto own = m_inflow->getStateNames();
    for (size_t k = 0; k < own.size(); ++k) {
        names.push_back(getPath() + "/inflow/" + own[k]);
        if (own[k] == "lambda_s") m_zs = static_cast<int>(k);
        if (own[k] == "lambda_c") m_zc = static_cast<int>(k);
    }
    if (m_zs < 0 || m_zc < 0) m_zs = m_zc = -1;
    m_z = ctx.addStates(*this, names);
    addForce(ctx);
}

// Stations tile root cut-out .. tip on every blade; each rides on the outermost blade body
// whose frame origin is inboard of it.
void BladeElementRotor::buildStations() {
    const auto& rd = m_rotor;
    std::vector<double> rs, ws;
    calcStationLayout(m_d, rs, ws);
    auto airfoilAt = [&](double rr) -> const aero::Airfoil* {
        for (const auto& sp : m_d.spans)
            if (rr >= sp.from - 1e-12 && rr <= sp.to + 1e-12)
                for (size_t k = 0; k < m_d.airfoils.size(); ++k)
                    if (m_d.airfoils[k].name == sp.airfoil) return m_airfoils[k].get();
        return nullptr;
    };
    for (int k = 0; k < rd.bladeCount; ++k) {
        const auto& bb = m_structure->bladeBodies[k];
        if (bb.empty())
            throw ModelError(rd.sourceFile, rd.sourceLine, "aerodynamics",
                             "rotor '" + rd.name + "' blade " + std::to_string(k) + " has no part with mass to carry its blade elements");
        double inner = m_d.rootCutout;
        for (size_t i = 0; i < rs.size(); ++i) {
            const double r = rs[i] * rd.radius;
            const plugin::BladeBody* owner = &bb.front();
            for (const auto& b : bb)
                if (b.r0 <= r + 1e-12) owner = &b;
            Station st;
            st.body = owner->body.mobod;
            st.p_BS = SimTK::Vec3(r - owner->r0, 0, 0);
            st.r = r;
            st.dr = ws[i] * rd.radius;
            st.rInner = inner * rd.radius;
            inner += ws[i];
            st.chord = m_d.chord.eval(rs[i]);
            st.twist = m_d.twist.eval(rs[i]);
            st.airfoil = airfoilAt(rs[i]);
            st.blade = k;
            st.index = static_cast<int>(i);
            if (!st.airfoil)
                throw ModelError(rd.sourceFile, rd.sourceLine, "aerodynamics", "no airfoil at r/R = " + std::to_string(rs[i]));
            m_stations.push_back(st);
        }
        m_tips.push_back({bb.back().body.mobod, SimTK::Vec3(rd.radius - bb.back().r0, 0, 0)});
    }
    m_stationsPerBlade = static_cast<int>(rs.size());
    m_annulusR = rs;
    m_annulusW = ws;
}

void BladeElementRotor::connect(BuildContext& ctx) {
    m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
    if (!m_atm) throw UsageError("rotor '" + m_rotor.name + "': no atmosphere component");
}

void BladeElementRotor::realizeTopology(State& s, SubsystemIndex sub) const { m_loads.allocate(s, sub); }

const BladeElementRotor::Loads& BladeElementRotor::getLoads(const State& s) const {
    return m_loads.get(s, [&](Loads& L) { calcLoads(s, L); });
}

void BladeElementRotor::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector&) const {
    for (const auto& [body, f] : getLoads(s).bodyLoads) bodyForces[body] += f;
}

// A first-harmonic inflow pair is a state in hub axes (azimuth from the shaft's x axis) and the
// inflow model's equations are in wind axes (azimuth from downwind, Peters & HaQuang, "Dynamic
// inflow for practical applications", J. AHS 33(4), 1988): the pair is turned by the downwind
// azimuth on the way in and its rates turned back. In hover the downwind direction is undefined
// and jumps with the slightest in-plane velocity, but there the equations are axisymmetric, so
// states kept in hub axes stay continuous where wind-axis states would jump.
double BladeElementRotor::readInflowStates(const State& s, double* z, double c, double sn) const {
    if (m_z.size() > 0) {
        const auto& all = m_z.values(s);
        for (int k = 0; k < m_z.size(); ++k) z[k] = m_z.in(all, k);
        if (m_zs >= 0) {
            const double ls = z[m_zs], lc = z[m_zc];
            z[m_zc] = lc * c + ls * sn;
            z[m_zs] = ls * c - lc * sn;
        }
    }
    return m_inflow->calcMean(z);
}

void BladeElementRotor::calcStateDerivatives(const State& s, Vector& zdot) const {
    if (m_z.size() == 0) return;
    const Loads& L = getLoads(s);
    double z[kMaxInflowStates], dz[kMaxInflowStates];
    const double c = std::cos(L.psiDownwind), sn = std::sin(L.psiDownwind);
    readInflowStates(s, z, c, sn);
    plugin::InflowForcing f;
    f.CT = L.CT;
    f.CS = L.CS;
    f.CC = L.CC;
    f.mu = L.mu;
    f.lambdaClimb = L.lambdaClimb;
    f.annulusC = L.annulusC.data();
    f.annulusF = L.annulusF.data();
    m_inflow->calcRates(z, f, dz);
    if (m_zs >= 0) { // wind axes back to hub axes
        const double ds = dz[m_zs], dc = dz[m_zc];
        dz[m_zc] = dc * c - ds * sn;
        dz[m_zs] = ds * c + dc * sn;
    }
    // d/dt = Omega d/dtau
    const double omega = std::max(std::fabs(L.omega), 1e-3);
    for (int k = 0; k < m_z.size(); ++k) plugin::StateBlock::at(zdot, m_z, k) = omega * dz[k];
}

plugin::RotorWake BladeElementRotor::calcWake(const State& s) const {
    plugin::RotorWake w;
    w.radius = m_radius;
    w.direction = m_dir;
    w.X_GS = m_structure->calcShaftFrame(*m_matter, s);
    const double omegaNow = m_structure->hub.getU(*m_matter, s);
    const double omega = std::fabs(omegaNow) > 1e-6 ? std::fabs(omegaNow) : std::max(m_rotor.speed, 1e-6);
    w.omegaR = omega * m_radius;
    const SimTK::Vec3 vHub = m_matter->getMobilizedBody(m_structure->hubParent).findStationVelocityInGround(s, m_structure->X_PJ.p());
    const SimTK::Vec3 vAirS = ~w.X_GS.R() * (m_atm->calcWind(s) - vHub);
    w.mu = std::sqrt(vAirS[0] * vAirS[0] + vAirS[1] * vAirS[1]) / w.omegaR;
    w.lambdaClimb = -vAirS[2] / w.omegaR;
    w.psiDownwind = w.mu > 1e-9 ? std::atan2(m_dir * vAirS[1], vAirS[0]) : 0.0;
    double z[kMaxInflowStates];
    w.lambda0 = readInflowStates(s, z, std::cos(w.psiDownwind), std::sin(w.psiDownwind));
    // wake skew from the shaft: chi = atan(mu / (lambda_c + lambda_0))
    w.skew = std::atan2(w.mu, std::max(w.lambdaClimb + w.lambda0, 1e-9));
    return w;
}

double BladeElementRotor::calcTipFlap(const State& s, int k, double* psiOut) const {
    const Transform X_GS = m_structure->calcShaftFrame(*m_matter, s);
    const auto& tip = m_tips[k];
    const SimTK::Vec3 pG = m_matter->getMobilizedBody(tip.first).getBodyTransform(s) * tip.second;
    const SimTK::Vec3 pS = ~X_GS * pG;
    if (psiOut) *psiOut = std::atan2(m_dir * pS[1], pS[0]);
    return std::atan2(pS[2], std::sqrt(pS[0] * pS[0] + pS[1] * pS[1]));
}

SimTK::Vec3 BladeElementRotor::calcMultiblade(const State& s) const {
    SimTK::Vec3 b(0);
    for (int k = 0; k < m_blades; ++k) {
        double psi = 0;
        const double beta = calcTipFlap(s, k, &psi);
        b += SimTK::Vec3(beta, 2 * beta * std::cos(psi), 2 * beta * std::sin(psi));
    }
    return b / std::max(1, m_blades);
}

RotorLoads BladeElementRotor::calcRotorLoads(const State& s) const {
    const Loads& L = getLoads(s);
    RotorLoads out;
    const double omega = std::max(std::fabs(L.omega), 1e-9);
    const double OR = omega * m_radius;
    const double norm = L.density * m_area * OR * OR;
    out.thrust = L.thrust;
    out.Hforce = L.Hforce;
    out.Yforce = L.Yforce;
    out.torque = L.torque;
    out.power = L.torque * omega;
    out.CT = L.thrust / norm;
    out.CH = L.Hforce / norm;
    out.CY = L.Yforce / norm;
    out.CQ = L.torque / (norm * m_radius);
    out.CP = out.CQ;
    out.mu = L.mu;
    out.lambdaClimb = L.lambdaClimb;
    out.lambda0 = L.lambda0;
    out.groundEffect = L.groundEffect;
    out.lambdaS = L.lambdaS;
    out.lambdaC = L.lambdaC;
    out.omega = L.omega;
    out.psiDownwind = L.psiDownwind;
    for (int k = 0; k < m_blades; ++k) {
        double psi = 0;
        out.tipFlap.push_back(calcTipFlap(s, k, &psi));
        out.tipAzimuth.push_back(psi - L.psiDownwind);
    }
    return out;
}

} // namespace rotorsim::components

namespace rotorsim::components {

using plugin::PropertyBinder;

void BladeElementRotor::bindProperties(PropertyBinder& b) {
    const std::string& n = m_rotor.name;
    auto out = [&](const char* name, const char* unit, const char* what, double Loads::*f, const char* old) {
        b.output(name, unit, what, [this, f](const State& s) { return getLoads(s).*f; });
        if (old) b.alias(n + old, b.fullName(name, unit).substr(b.getPrefix().size() + 1));
    };
    out("thrust", "N", "aerodynamic thrust up the shaft", &Loads::thrust, "_thrust_N");
    out("aero_torque", "N*m", "aerodynamic torque the drive supplies", &Loads::torque, "_aero_torque_N_m");
    out("ct", "", "thrust coefficient T / (rho pi R^2 (Omega R)^2)", &Loads::CT, "_CT_1");
    out("mu", "", "advance ratio at the hub", &Loads::mu, "_mu_1");
    out("h_force", "N", "in-plane aerodynamic force downwind (H)", &Loads::Hforce, nullptr);
    out("y_force", "N", "in-plane aerodynamic force to the advancing side (Y)", &Loads::Yforce, nullptr);
    out("aero_roll", "N*m", "aerodynamic moment about the shaft x axis at the hub centre", &Loads::Mx, nullptr);
    out("aero_pitch", "N*m", "aerodynamic moment about the shaft y axis at the hub centre", &Loads::My, nullptr);
    b.output("aero_power", "W", "aerodynamic power: aero torque times rotor speed",
             [this](const State& s) { const auto& L = getLoads(s); return L.torque * std::fabs(L.omega); });
    if (m_z.size() > 0) out("lambda0", "", "mean induced inflow ratio (inflow model's mean)", &Loads::lambda0, "_lambda0_1");
    const auto names = m_inflow->getStateNames();
    for (int k = 0; k < m_z.size(); ++k) {
        b.output("inflow/" + names[k], "", "inflow state " + names[k] + " (" + m_d.inflow + ")",
                 [this, k](const State& s) { return m_z.get(s, k); }, {false});
        if (names[k] == "lambda_s" || names[k] == "lambda_c") b.alias(n + "_" + names[k] + "_1", "inflow/" + names[k]);
    }
    if (m_d.groundEffect) {
        out("ground_effect", "", "ground-effect factor on the induced velocity at the blades", &Loads::groundEffect, "_ground_effect_1");
        out("height", "m", "hub height above the ground plane", &Loads::height, "_height_m");
    }
    // multiblade coordinates of the tip flap (Johnson, Helicopter Theory, 8.3): beta0 = (1/N) sum
    // beta_k, beta1c = (2/N) sum beta_k cos psi_k, beta1s = (2/N) sum beta_k sin psi_k, psi_k from
    // the shaft's x (aft on a hub built from shaft_tilt) in the sense of rotation; a two-bladed
    // rotor's instantaneous 1c/1s oscillate, their revolution mean is the harmonic
    const char* mbc[] = {"beta0", "beta1c", "beta1s"};
    const char* mbcWhat[] = {"coning: multiblade mean of the tip flap", "longitudinal flapping: multiblade cos psi harmonic, psi from aft (+: tip high over the tail, disc tilted forward)",
                             "lateral flapping: multiblade sin psi harmonic (+: tip high at psi = 90 deg)"};
    for (int h = 0; h < 3; ++h)
        b.output(mbc[h], "deg", mbcWhat[h], [this, h](const State& s) { return calcMultiblade(s)[h] * kRadToDeg; }, {false});
    for (int k = 0; k < m_blades; ++k) {
        PropertyBinder bb = b.child("blade[" + std::to_string(k + 1) + "]");
        bb.output("tip_flap", "deg", "tip elevation above the hub plane",
                  [this, k](const State& s) { return calcTipFlap(s, k, nullptr) * kRadToDeg; });
        b.alias(n + "_b" + std::to_string(k + 1) + "_tip_flap_deg", "blade[" + std::to_string(k + 1) + "]/tip_flap_deg");
        m_span.push_back(bb.parameter("aero_span", "", "aerodynamic span r/R of this blade (less than 1 after a tip loss)", 1.0,
                                      m_d.rootCutout, 1.0));
    }
}

namespace {

void readAerodynamics(xml::Elem& e, plugin::ReadContext& ctx) {
    if (!ctx.rotor) e.fail("<aerodynamics> belongs inside a <rotor> or a hub <part>");
    if (ctx.rotor->aero.enabled) e.fail("duplicate <aerodynamics> in rotor '" + ctx.rotor->name + "'");
    xml::readAero(e, ctx.rotor->aero);
}

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    for (const auto& r : m.rotors)
        if (r.aero.enabled) out.push_back(std::make_unique<BladeElementRotor>(r));
}

} // namespace

plugin::ComponentKind bladeElementRotorKind() {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Rotor;
    k.tag = "aerodynamics";
    k.summary = "blade-element aerodynamics of the rotor's blades, with an inflow model and ground effect";
    k.snippet = R"(<aerodynamics>
  <airfoil name="naca0012" form="equation"><lift_slope value="5.73" unit="1/rad"/><cd0 value="0.01"/></airfoil>
  <chord value="0.3" unit="m"/>
  <twist value="-8" unit="deg"/>
  <root_cutout value="0.2"/>
  <stations count="10" distribution="equal_annulus"><tip_width value="0.05"/></stations>
  <tip_loss model="factor"><factor value="0.97"/></tip_loss>
  <inflow model="pitt_peters"/>
</aerodynamics>)";
    k.settings = {
        {"airfoil/@name", "", "required", "unique in the rotor", "the airfoil's name (span/@airfoil refers to it)"},
        {"airfoil/@form", "", "table", "table, equation", "a coefficient table file, or the linear equation below"},
        {"airfoil/@file", "", "required for a table", "",
         "CSV rows alpha, Mach, cl, cd, cm on a rectangular grid over alpha -180..180 deg, the -180 and +180 deg rows equal (within 1e-6) "
         "in every Mach column, Mach >= 0"},
        {"airfoil/@alpha_unit", "", "rad", "an angle unit", "unit of the table's alpha column"},
        {"airfoil/lift_slope", "1/rad", "required for an equation", "> 0", "lift-curve slope"},
        {"airfoil/alpha_zero_lift", "rad", "0", "any", "angle of zero lift"},
        {"airfoil/cl_max", "", "1e9", "> 0", "|cl| limit of the linear range (stall)"},
        {"airfoil/cd0", "", "required for an equation", ">= 0", "profile drag at zero lift: cd = cd0 + cd1 |alpha| + cd2 alpha^2 in the attached range"},
        {"airfoil/cd1", "1/rad", "0", "any", "linear drag term"},
        {"airfoil/cd2", "1/rad^2", "0", "any", "quadratic drag term"},
        {"airfoil/cm0", "", "0", "any", "pitching-moment coefficient"},
        {"airfoil/flat_plate_cd", "", "2", ">= 0", "beyond stall: cl = cdfp sin a cos a, cd = cd0 + cdfp sin^2 a"},
        {"span/@airfoil", "", "required", "an airfoil of this rotor", "which airfoil between from and to"},
        {"span/from", "", "required", "0 <= from < to", "r/R where it starts"},
        {"span/to", "", "required", "<= 1", "r/R where it ends; the spans cover root_cutout..1 without gaps or overlaps (none needed with one airfoil)"},
        {"chord", "m", "chord or chord_table required", "> 0", "constant chord"},
        {"chord_table", "", "chord or chord_table required", "x over r/R = 0..1",
         "chord vs r/R: @file, @y_unit (length), @x_unit, @x_column 1, @y_column 2, @scale 1"},
        {"twist", "rad", "0", "-pi .. pi", "linear twist theta_tw: twist = theta_tw r/R"},
        {"twist_table", "", "none", "x over r/R = 0..1, y within +/-180 deg", "twist vs r/R: @file, @y_unit (angle), @x_unit, @x_column, @y_column, @scale"},
        {"root_cutout", "", "0", "[0, 1)", "r/R where the aerodynamic blade starts"},
        {"stations/@count", "", "10 (without stations)", "1..200 (equal_annulus: >= 2)", "blade elements per blade"},
        {"stations/@distribution", "", "uniform", "uniform, equal_annulus", "uniform widths, or equal annulus areas with a separately sized tip element"},
        {"stations/tip_width", "", "0.05", "0.001 <= tip_width < 1 - root_cutout (equal_annulus)", "r/R width of the tip element (equal_annulus only)"},
        {"tip_loss/@model", "", "none (without tip_loss)", "none, factor, prandtl", "no tip loss, B R cut-off, or Prandtl's F"},
        {"tip_loss/factor", "", "required for model=\"factor\" (an error for none and prandtl)", "(0, 1], > root_cutout", "B: no lift outboard of B R"},
        {"inflow/@model", "", "uniform", "a registered inflow kind (see the inflow models)", "the inflow model; its own attributes are in its section below"},
        {"ground_effect/@model", "", "off (without ground_effect)", "cheeseman_bennett",
         "the blades see k lambda_i, k = 1 - (R/4z)^2 / (1 + (mu/lambda_i)^2), z the hub height above the ground plane"},
        {"ground_effect/limit", "", "0.5", "(0, 1)", "cap of (R/4z)^2"},
    };
    k.read = readAerodynamics;
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
