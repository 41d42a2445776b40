// <aero_body> on a part: an airframe aerodynamic surface (fuselage, tailplane, fin) at its own
// point with its own axes, fed the local air velocity (wind, main-rotor wash, minus the point's
// velocity): tables of drag, side force, lift (wind axes) and roll, pitch, yaw moments (surface
// axes) vs alpha or beta, aero/BodyAero.h [tables as GenHel's, NASA CR-166309]. A part force of
// the CAE framework: one Simbody force each; its loads are computed once per state.
// Incidence (input airframe/NAME/incidence_rad, 0 by default): the surface axes turned about their
// own y axis after <orientation> (positive: leading edge up, trailing edge down); a stabilator
// (Stabilator.cpp) takes it over through IncidenceControlled, and it is then read-only.
#include "aero/BodyAero.h"
#include "components/RotorWash.h"
#include "components/SurfaceIncidence.h"
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"

#include <algorithm>
#include <cmath>

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {
/// Half width of the wake edge's ramp, over the rotor radius: our modelling choice (the edge of a
/// real wake is a shear layer of about this thickness a radius below the disc; Leishman, Principles
/// of Helicopter Aerodynamics, 2nd ed., ch. 10 shows the tip vortices' spread); 0 would be a step.
constexpr double kWakeEdge = 0.1;

/// 0 for s <= -1, 1 for s >= 1, C1-smooth between (smoothstep of (s + 1) / 2).
double smoothRamp(double s) {
    const double t = std::clamp(0.5 * (s + 1), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}
} // namespace

SimTK::Vec3 calcWashVelocity(const plugin::RotorWake& w, const AeroBodyDesc::RotorWash& wash, const SimTK::Vec3& p_G,
                             double* factorOut) {
    const SimTK::Vec3 pS = ~w.X_GS * p_G; // the point in shaft axes
    double kz = 0, kx = 0;
    if (!wash.downwashVsSkew.empty() || !wash.inplaneVsSkew.empty()) {
        kz = wash.downwashVsSkew.eval(w.skew);
        kx = wash.inplaneVsSkew.eval(w.skew);
    } else {
        // skewed wake cylinder: follow the point up the wake direction to the rotor plane
        const double R = w.radius, below = -pS[2]; // height below the rotor plane
        const double c = std::cos(w.psiDownwind), sn = std::sin(w.psiDownwind);
        const double xd = c * pS[0] + sn * w.direction * pS[1]; // along the downwind direction
        const double yd = -sn * pS[0] + c * w.direction * pS[1];
        const double x0 = xd - std::max(below, 0.0) * std::tan(w.skew);
        // The wake's edge is a shear layer, not a step: the factor ramps (smoothstep) over
        // kWakeEdge R either side of the cylinder, of the rotor plane and of front/behind, so that
        // trims and derivatives of a surface near the edge are continuous in the flight state.
        const double h = kWakeEdge * R;
        const double outside = wash.front + (wash.behind - wash.front) * smoothRamp(x0 / h);
        const double inside = smoothRamp((R - std::sqrt(x0 * x0 + yd * yd)) / h) * smoothRamp(below / h);
        kz = outside + (wash.inside - outside) * inside;
    }
    if (factorOut) *factorOut = kz;
    const double v = w.lambda0 * w.omegaR;
    const SimTK::Vec3 downS(0, 0, -kz * v);
    const SimTK::Vec3 aftS(kx * v * std::cos(w.psiDownwind), kx * v * std::sin(w.psiDownwind) * w.direction, 0);
    return w.X_GS.R() * (downS + aftS);
}

namespace {

aero::BodyTable toBody(const Table1& t) {
    aero::BodyTable b;
    b.x = t.x;
    b.y = t.y;
    return b;
}

class AirframeSurface : public plugin::ForceComponent, public IncidenceControlled {
public:
    AirframeSurface(const AeroBodyDesc& d, const PartDesc& part)
        : ForceComponent("airframe/" + d.name), m_d(d), m_part(part.name), m_file(part.sourceFile),
          m_model(makeTables(d), d.area, d.length,
                  {toBody(d.interference.qRatioVsAlpha), toBody(d.interference.qRatioVsBeta), toBody(d.interference.downwashVsAlpha),
                   toBody(d.interference.sidewashVsBeta)}) {}

    struct Loads {
        aero::BodyAeroLoads surface;
        SimTK::Vec3 force_G{0}, moment_G{0};
        double washFactor = 0;
    };

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_body = ctx.findBody(m_part, m_file, m_d.sourceLine, "aero_body");
        m_X_BS = Transform(plugin::rotationXYZ(m_d.orientation), plugin::toSimTK(m_d.location));
        addForce(ctx);
    }
    void connect(plugin::BuildContext& ctx) override {
        m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
        if (m_d.wash.rotor.empty()) return;
        m_wash = ctx.findInterface<plugin::WakeSource>("rotor/" + m_d.wash.rotor);
        if (!m_wash)
            throw ModelError(m_file, m_d.sourceLine, "rotor_wash",
                             "rotor_wash names '" + m_d.wash.rotor + "', which is not a rotor with <aerodynamics>");
    }
    void realizeTopology(State& s, SubsystemIndex sub) const override { m_loads.allocate(s, sub); }
    // multi-rate: the airframe's aerodynamic loads may be sampled at the slow rate
    const char* getSlowGroup() const override { return "airframe"; }
    bool hasSlowForce() const override { return true; }

    const Loads& getLoads(const State& s) const { return m_loads.get(s, [&](Loads& L) { calcLoads(s, L); }); }
    double calcIncidence(const State& s) const { return m_source ? m_source(s) : m_incidence.get(s); }
    void takeIncidence(const std::string& owner, std::function<double(const State&)> source) override {
        m_owner = owner;
        m_source = std::move(source);
    }
    void calcLoads(const State& s, Loads& L) const {
        const auto& mb = m_matter->getMobilizedBody(m_body);
        const double incidence = calcIncidence(s);
        const Rotation R_GS = incidence == 0 ? Rotation(mb.getBodyRotation(s) * m_X_BS.R())
                                             : Rotation(mb.getBodyRotation(s) * m_X_BS.R() * Rotation(incidence, YAxis));
        SimTK::Vec3 wind = m_atm->calcWind(s);
        L.washFactor = 0;
        if (m_wash) wind += calcWashVelocity(m_wash->calcWake(s), m_d.wash, mb.getBodyTransform(s) * m_X_BS.p(), &L.washFactor);
        const SimTK::Vec3 vRel = ~R_GS * (mb.findStationVelocityInGround(s, m_X_BS.p()) - wind);
        L.surface = m_model.calc(vRel[0], vRel[1], vRel[2], m_atm->calcAir(s).density);
        L.force_G = R_GS * SimTK::Vec3(L.surface.force[0], L.surface.force[1], L.surface.force[2]);
        L.moment_G = R_GS * SimTK::Vec3(L.surface.moment[0], L.surface.moment[1], L.surface.moment[2]);
    }
    void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector&) const override {
        const Loads& L = getLoads(s);
        const auto& mb = m_matter->getMobilizedBody(m_body);
        mb.applyForceToBodyPoint(s, m_X_BS.p(), L.force_G, bodyForces);
        mb.applyBodyTorque(s, L.moment_G, bodyForces);
    }

    void bindProperties(plugin::PropertyBinder& b) override {
        const std::string old = "aero_" + m_d.name;
        const char* what = "incidence: the surface axes turned about their y axis, leading edge up (trailing edge down) positive";
        if (m_source)
            b.owned("incidence", "rad", std::string(what) + " (from " + m_owner + ")", [this](const State& s) { return calcIncidence(s); },
                    "belongs to " + m_owner + ": it sets the incidence from its schedule");
        else
            m_incidence = b.input("incidence", "rad", what, 0, -kPi / 2, kPi / 2);
        auto out = [&](const char* name, const char* unit, const char* what, std::function<double(const Loads&)> f) {
            b.output(name, unit, what, [this, f](const State& s) { return f(getLoads(s)); });
            b.alias(old + "_" + b.fullName(name, unit).substr(b.getPrefix().size() + 1), b.fullName(name, unit).substr(b.getPrefix().size() + 1));
        };
        out("alpha", "deg", "angle of attack at the surface (after interference)", [](const Loads& L) { return L.surface.alpha * kRadToDeg; });
        out("beta", "deg", "sideslip at the surface (after interference)", [](const Loads& L) { return L.surface.beta * kRadToDeg; });
        out("q", "Pa", "dynamic pressure at the surface", [](const Loads& L) { return L.surface.q; });
        const char* f[] = {"fx", "fy", "fz"};
        const char* m[] = {"mx", "my", "mz"};
        for (int k = 0; k < 3; ++k) {
            out(f[k], "N", "force, surface axes", [k](const Loads& L) { return L.surface.force[k]; });
        }
        for (int k = 0; k < 3; ++k) {
            out(m[k], "N*m", "moment about the reference point, surface axes", [k](const Loads& L) { return L.surface.moment[k]; });
        }
        if (!m_d.wash.rotor.empty()) {
            b.output("wash_factor", "", "main-rotor downwash factor at the surface", [this](const State& s) { return getLoads(s).washFactor; });
            b.alias(old + "_wash_factor_1", "wash_factor");
        }
    }

private:
    static std::vector<aero::BodyTable> makeTables(const AeroBodyDesc& d) {
        std::vector<aero::BodyTable> tables;
        for (const auto& t : d.tables) {
            aero::BodyTable bt;
            bt.coefficient = static_cast<aero::BodyCoefficient>(t.coefficient);
            bt.variable = t.beta ? aero::BodyVariable::Beta : aero::BodyVariable::Alpha;
            bt.x = t.x;
            bt.y = t.y;
            tables.push_back(bt);
        }
        return tables;
    }
    AeroBodyDesc m_d;
    std::string m_part, m_file;
    aero::BodyAero m_model;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::AtmosphereModel* m_atm = nullptr;
    const plugin::WakeSource* m_wash = nullptr;
    MobilizedBodyIndex m_body;
    Transform m_X_BS;
    plugin::Cache<Loads> m_loads;
    plugin::ParamRef m_incidence;
    std::string m_owner;
    std::function<double(const State&)> m_source;
};

void read(xml::Elem& e, plugin::ReadContext& ctx) {
    AeroBodyDesc d = xml::readAeroBody(e);
    for (const auto& p : ctx.model.parts)
        for (const auto& o : p.aeroBodies)
            if (o.name == d.name) e.fail("duplicate aero_body name '" + d.name + "' (also on part '" + p.name + "')");
    for (const auto& o : ctx.part->aeroBodies)
        if (o.name == d.name) e.fail("duplicate aero_body name '" + d.name + "'");
    ctx.part->aeroBodies.push_back(d);
}

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    for (const auto& p : m.parts)
        for (const auto& d : p.aeroBodies) out.push_back(std::make_unique<AirframeSurface>(d, p));
}

} // namespace

plugin::ComponentKind airframeSurfaceKind() {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Part;
    k.tag = "aero_body";
    k.summary = "an airframe aerodynamic surface (fuselage, tailplane, fin) with coefficient tables and main-rotor wash";
    k.snippet = R"(<aero_body name="stabilizer">
  <location value="-4.05 0 -0.25" unit="m"/>
  <reference_area value="0.16" unit="m^2"/>
  <table coefficient="lift" variable="alpha" file="r22_tail_surface.csv" x_unit="deg" y_column="2"/>
  <table coefficient="drag" variable="alpha" file="r22_tail_surface.csv" x_unit="deg" y_column="3"/>
  <rotor_wash rotor="main"><inside value="1"/></rotor_wash>
</aero_body>)";
    k.settings = {
        {"@name", "", "required", "unique in the model", "its name: properties airframe/NAME/..."},
        {"location", "m", "required", "any", "reference point in the part frame (forces act there, moments are about it)"},
        {"orientation", "rad", "0 0 0", "any", "surface axes in the part frame, body-fixed x-y-z rotations (x forward, y right, z down when zero)"},
        {"reference_area", "m^2", "none (required with coefficient tables)", "> 0", "S: force = q S C; omit it (and reference_length) for dimensional \"/q\" tables"},
        {"reference_length", "m", "none (required with moment-coefficient tables)", "> 0", "l: moment = q S l C"},
        {"table", "", "at least one", "", "a coefficient table; each coefficient is the sum of its tables"},
        {"table/@coefficient", "", "required", "drag, side, lift, roll, pitch, yaw", "drag, side, lift in wind axes; roll, pitch, yaw moments in surface axes"},
        {"table/@variable", "", "required", "alpha, beta, yaw_angle", "the table's x: angle of attack, sideslip, or the wind-tunnel yaw angle psi = -beta"},
        {"table/@file", "", "required", "", "CSV relative to the model file; columns @x_column (1) and @y_column (2)"},
        {"table/@x_unit", "", "rad", "an angle unit", "unit of the x column (a table in degrees beyond +/-180 deg read as radians is an error)"},
        {"table/@y_unit", "", "1", "1; m^2 (forces) or m^3 (moments) for a \"/q\" table", "unit of the y column"},
        {"table/@x_column", "", "1", "1..1000", "column of x (from 1)"},
        {"table/@y_column", "", "2", "1..1000", "column of y (from 1)"},
        {"table/@scale", "", "1", "finite", "multiplier of y (e.g. -1 to flip a sign convention)"},
        {"table/@beyond", "", "hold", "hold, mirror",
         "beyond the ends: hold the end values, or mirror an alpha table over -90..90 deg fore and aft to +/-180 deg "
         "(y(180 deg - alpha) = y(alpha), sign turned for lift and pitching moment)"},
        {"rotor_wash/@rotor", "", "none", "a rotor with <aerodynamics>",
         "main-rotor wake at the surface: added velocity k_z lambda0 Omega R down the shaft and k_x lambda0 Omega R downwind"},
        {"rotor_wash/inside", "", "1", "any", "k_z for a point inside the skewed wake cylinder (without tables)"},
        {"rotor_wash/front", "", "0", "any", "k_z for a point upstream of the wake"},
        {"rotor_wash/behind", "", "0", "any", "k_z for a point downstream of the wake"},
        {"rotor_wash/downwash_table", "", "none", "", "k_z vs wake skew chi (x angle, y factor): " "@file (CSV, relative to the model file), @x_unit, @y_unit, @x_column 1, @y_column 2, @scale 1"},
        {"rotor_wash/inplane_table", "", "none", "", "k_x vs wake skew chi (x angle, y factor), the same attributes"},
        {"interference/dynamic_pressure_ratio", "", "none", "one per @variable",
         "q ratio vs the surface's alpha or beta (@variable alpha or beta, required; " "@file (CSV, relative to the model file), @x_unit, @y_unit, @x_column 1, @y_column 2, @scale 1); the alpha and beta ratios multiply"},
        {"interference/downwash_angle", "", "none", "", "epsilon vs alpha, angles both (alpha' = alpha - epsilon); the table attributes as above"},
        {"interference/sidewash_angle", "", "none", "", "sigma vs beta, angles both (beta' = beta - sigma); the table attributes as above"},
    };
    k.read = read;
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
