// <stabilator surface="NAME" rotor="ROTOR">: an automatic stabilator, the incidence of an <aero_body>
// scheduled with airspeed, collective, pitch rate and lateral acceleration and moved by a rate-limited
// actuator, after the UH-60A's stabilator control system [J. J. Howlett, UH-60A Black Hawk Engineering
// Simulation Program, NASA CR-166309, 1981, stabilator control system; the operating modes in the
// operator's manual, TM 1-1520-237-10: trailing edge down near 40 deg at low speed, moving trailing
// edge up with airspeed, with collective and pitch-rate coupling]. It takes the surface's incidence
// over (IncidenceControlled, SurfaceIncidence.h): airframe/NAME/incidence_rad is then read-only.
// Schedule (every gain a piecewise-linear table over the equivalent airspeed V_e, held beyond its ends):
//   delta_c = base(V_e) - k_c(V_e) max(0, c_ref - c) + k_q(V_e) q + k_ay(V_e) clamp(a_y, -a_lim, a_lim),
//   limited to [lower, upper]; positive trailing edge down (the surface's leading edge up).
//   V_e = |v - wind| sqrt(rho / 1.225 kg/m^3) (equivalent airspeed) with v the velocity of the origin of
//   the surface's part (the fuselage's: the aircraft CG in the shipped models);
//   c the collective, 0 at the lever's bottom and 1 at its top: the rotor's theta0 normalised over
//   collective_low .. collective_high (by default the flight controls' collective range);
//   q that part's pitch rate, a_y the body-y specific force at its origin (what a lateral
//   accelerometer there reads: acceleration less gravity).
// Actuator: d delta/dt = clamp((delta_c - delta) / tau, -rate, +rate) (first order, rate limited).
// Input stabilator/NAME/auto (switch, on): off holds the command at stabilator/NAME/manual_incidence_rad
// (the manual slew mode). The actuator starts at the command for the initial state with a_y = 0.
#include "components/SurfaceIncidence.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Component.h"
#include "rotorsim/plugin/Xml.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace rotorsim::components {

using namespace SimTK;
using namespace rotorsim::units;

namespace {

constexpr double kRho0 = 1.225; ///< ISA sea-level density [kg/m^3]: equivalent airspeed

struct StabilatorDesc : ComponentDesc {
    std::string surface, rotor;
    std::vector<double> speed;                 ///< breakpoints, equivalent airspeed [m/s]
    Table1 base, collectiveGain, pitchRateGain, lateralGain; ///< [rad], [rad], [rad/(rad/s)], [rad/(m/s^2)]
    double collectiveReference = 1;            ///< c_ref
    double lateralLimit = 1e300;               ///< a_lim [m/s^2]
    double lower = -kPi / 2, upper = kPi / 2;  ///< [rad]
    double timeConstant = 0.1, rateLimit = 1e300; ///< [s], [rad/s]
    bool hasCollectiveRange = false;
    double collectiveLow = 0, collectiveHigh = 0; ///< [rad] of theta0
};

double clampD(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

class Stabilator : public plugin::Component {
public:
    Stabilator(const StabilatorDesc& d, const ModelDesc& m) : Component("stabilator/" + d.surface), m_d(d), m_g(m.settings.gravity) {
        for (const auto& p : m.parts)
            for (const auto& a : p.aeroBodies)
                if (a.name == m_d.surface) m_part = p.name;
        if (m_part.empty())
            throw ModelError(m_d.sourceFile, m_d.sourceLine, "stabilator", "stabilator names '" + m_d.surface + "', which is not an <aero_body>");
        if (!m_d.hasCollectiveRange) {
            if (!(m.flightControls.enabled && m.flightControls.rotor == m_d.rotor))
                throw ModelError(m_d.sourceFile, m_d.sourceLine, "stabilator",
                                 "no collective range: give collective_low and collective_high, or flight controls on rotor '" +
                                     m_d.rotor + "'");
            m_d.collectiveLow = m.flightControls.collMin;
            m_d.collectiveHigh = m.flightControls.collMax;
        }
    }

    struct Inputs {
        double airspeed = 0, collective = 0, q = 0, ay = 0; ///< V_e [m/s], c, [rad/s], [m/s^2]
    };

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_body = ctx.findBody(m_part, m_d.sourceFile, m_d.sourceLine, "stabilator");
        m_z = ctx.addStates(*this, {getPath() + "/actuator"});
    }
    void connect(plugin::BuildContext& ctx) override {
        auto* surface = ctx.findInterface<IncidenceControlled>("airframe/" + m_d.surface);
        if (!surface)
            throw ModelError(m_d.sourceFile, m_d.sourceLine, "stabilator", "stabilator names '" + m_d.surface + "', which is not an <aero_body>");
        m_pitch = ctx.findInterface<plugin::PitchControlled>("rotor/" + m_d.rotor);
        if (!m_pitch)
            throw ModelError(m_d.sourceFile, m_d.sourceLine, "stabilator",
                             "stabilator names rotor '" + m_d.rotor + "', which has no collective pitch (a compact rotor or a Bailey rotor)");
        m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
        surface->takeIncidence("the stabilator (" + getPath() + ")", [this](const State& s) { return m_z.get(s, 0); });
    }

    /// What the schedule reads. With \p withAcceleration false (initialisation) a_y is 0.
    Inputs calcInputs(const State& s, bool withAcceleration) const {
        Inputs in;
        const SwashplateControls c = m_pitch->calcControls(s);
        in.collective = (c.theta0 - m_d.collectiveLow) / (m_d.collectiveHigh - m_d.collectiveLow);
        SimTK::Vec3 v(0), wind(0);
        double rho = kRho0;
        if (m_atm) {
            wind = m_atm->calcWind(s);
            rho = m_atm->calcAir(s).density;
        }
        const auto& mb = m_matter->getMobilizedBody(m_body);
        const Rotation& R = mb.getBodyRotation(s);
        v = mb.getBodyOriginVelocity(s);
        in.q = (~R * mb.getBodyAngularVelocity(s))[1];
        if (withAcceleration) in.ay = (~R * (mb.getBodyOriginAcceleration(s) - SimTK::Vec3(0, 0, m_g)))[1];
        in.airspeed = (v - wind).norm() * std::sqrt(rho / kRho0);
        return in;
    }
    double schedule(const Inputs& in) const {
        const double V = in.airspeed;
        const double d = m_d.base.eval(V) - m_d.collectiveGain.eval(V) * std::max(0.0, m_d.collectiveReference - in.collective) +
                         m_d.pitchRateGain.eval(V) * in.q + m_d.lateralGain.eval(V) * clampD(in.ay, -m_d.lateralLimit, m_d.lateralLimit);
        return clampD(d, m_d.lower, m_d.upper);
    }
    double calcCommand(const State& s, bool withAcceleration) const {
        const auto& P = m_auto.values(s);
        if (m_auto.in(P) == 0) return clampD(m_manual.in(P), m_d.lower, m_d.upper);
        return schedule(calcInputs(s, withAcceleration));
    }

    void calcStateDerivatives(const State& s, Vector& zdot) const override {
        const double delta = m_z.get(s, 0);
        const double rate = (calcCommand(s, true) - delta) / m_d.timeConstant;
        plugin::StateBlock::at(zdot, m_z, 0) = clampD(rate, -m_d.rateLimit, m_d.rateLimit);
    }
    // multi-rate: an automatic flight control (GenHel's stabilator control system)
    const char* getSlowGroup() const override { return "flight_controls"; }
    double getSlowTimeConstant(const State&) const override { return m_d.timeConstant; }
    void initializeState(State& s) const override {
        m_matter->getSystem().realize(s, Stage::Velocity); // components before may have moved q, u
        m_z.set(s, 0, calcCommand(s, false));
    }

    void bindProperties(plugin::PropertyBinder& b) override {
        m_auto = b.inputSwitch("auto", "automatic mode: the schedule; off: the manual incidence (slew)", true);
        m_manual = b.input("manual_incidence", "rad", "incidence commanded in manual mode, trailing edge down positive", 0, -kPi / 2, kPi / 2);
        b.output("incidence", "deg", "stabilator incidence (actuator position), trailing edge down positive",
                 [this](const State& s) { return m_z.get(s, 0) * kRadToDeg; });
        const plugin::OutputOptions acc{false, Stage::Acceleration};
        b.output("command", "deg", "scheduled incidence, limited (the actuator's command)",
                 [this](const State& s) { return calcCommand(s, true) * kRadToDeg; }, acc);
        b.output("airspeed", "m/s", "equivalent airspeed the schedule reads", [this](const State& s) { return calcInputs(s, false).airspeed; },
                 {false});
        b.output("collective", "", "collective the schedule reads, 0 at collective_low, 1 at collective_high",
                 [this](const State& s) { return calcInputs(s, false).collective; }, {false});
        b.output("lateral_acceleration", "m/s^2", "body-y specific force the schedule reads",
                 [this](const State& s) { return calcInputs(s, true).ay; }, acc);
    }

private:
    StabilatorDesc m_d;
    double m_g;
    std::string m_part; ///< the part the surface is on: its origin's velocity, rates and specific force
    MobilizedBodyIndex m_body;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::PitchControlled* m_pitch = nullptr;
    const plugin::AtmosphereModel* m_atm = nullptr;
    plugin::StateBlock m_z;
    plugin::ParamRef m_auto, m_manual;
};

Table1 readGainTable(xml::Elem& e, const char* name, const Dim& unitDim, const std::vector<double>& speed, std::optional<double> def) {
    Table1 t;
    t.x = speed;
    auto c = e.child(name);
    if (!c) {
        if (!def) e.fail(std::string("missing required <") + name + ">");
        t.y.assign(speed.size(), *def);
        return t;
    }
    t.y = c->values(unitDim, 0);
    if (t.y.size() == 1) t.y.assign(speed.size(), t.y[0]);
    if (t.y.size() != speed.size())
        c->fail(std::string(name) + " has " + std::to_string(t.y.size()) + " values; expected 1 or one per airspeed breakpoint (" +
                std::to_string(speed.size()) + ")");
    for (double y : t.y)
        if (!std::isfinite(y)) c->fail(std::string(name) + " values must be finite");
    return t;
}

void read(xml::Elem& e, plugin::ReadContext& ctx) {
    auto d = std::make_shared<StabilatorDesc>();
    d->kind = "stabilator";
    d->sourceFile = e.ctx().file;
    d->sourceLine = e.line();
    d->surface = e.nameAttr("surface");
    d->rotor = e.nameAttr("rotor");
    d->name = d->surface;
    for (const auto& o : ctx.model.components)
        if (o->kind == "stabilator" && o->name == d->name) e.fail("a second stabilator on surface '" + d->name + "'");
    auto sp = e.requireChild("airspeed", "the schedule's breakpoints: equivalent airspeeds, increasing");
    d->speed = sp.values(kVelocity, 0);
    if (d->speed.empty()) sp.fail("airspeed needs at least one breakpoint");
    for (size_t i = 1; i < d->speed.size(); ++i)
        if (!(d->speed[i] > d->speed[i - 1])) sp.fail("airspeed breakpoints must be strictly increasing");
    d->base = readGainTable(e, "base", kAngle, d->speed, std::nullopt);
    d->collectiveGain = readGainTable(e, "collective_gain", kAngle, d->speed, 0.0);
    d->pitchRateGain = readGainTable(e, "pitch_rate_gain", kTime, d->speed, 0.0);
    d->lateralGain = readGainTable(e, "lateral_acceleration_gain", dim(0, -1, 2, 1), d->speed, 0.0);
    d->collectiveReference = e.quantity("collective_reference", kDimless, 1.0);
    d->lateralLimit = e.quantity("lateral_acceleration_limit", kAccel, 1e300);
    if (!(d->lateralLimit > 0)) e.fail("lateral_acceleration_limit must be positive");
    d->lower = e.quantity("lower_limit", kAngle, std::nullopt, "incidence limit, trailing edge up (rad, deg)");
    d->upper = e.quantity("upper_limit", kAngle, std::nullopt, "incidence limit, trailing edge down (rad, deg)");
    if (!(d->lower < d->upper)) e.fail("lower_limit must be below upper_limit");
    if (d->lower < -kPi / 2 || d->upper > kPi / 2) e.fail("the limits must lie within +/-90 deg");
    d->timeConstant = e.quantity("time_constant", kTime, 0.1);
    d->rateLimit = e.quantity("rate_limit", kAngularRate, 1e300);
    if (!(d->timeConstant > 0) || !(d->rateLimit > 0)) e.fail("time_constant and rate_limit must be positive");
    const auto lo = e.optQuantity("collective_low", kAngle), hi = e.optQuantity("collective_high", kAngle);
    if (lo.has_value() != hi.has_value()) e.fail("give both collective_low and collective_high, or neither");
    if (lo) {
        d->hasCollectiveRange = true;
        d->collectiveLow = *lo;
        d->collectiveHigh = *hi;
        if (!(*hi > *lo)) e.fail("collective_high must be above collective_low");
    }
    e.finish();
    ctx.model.components.push_back(d);
}

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    for (const auto& c : m.components)
        if (auto d = std::dynamic_pointer_cast<const StabilatorDesc>(c)) out.push_back(std::make_unique<Stabilator>(*d, m));
}

} // namespace

plugin::ComponentKind stabilatorKind() {
    plugin::ComponentKind k;
    k.tag = "stabilator";
    k.summary = "automatic stabilator: an aero_body's incidence scheduled with airspeed, collective, pitch rate and lateral acceleration, "
                "through a rate-limited actuator";
    k.snippet = R"(<!-- surface: the tailplane's <aero_body> in an aircraft; here the minimal aircraft's only one -->
<stabilator surface="fuselage" rotor="main">
  <airspeed value="0 30 80" unit="kt"/>
  <base value="40 40 0" unit="deg"/>
  <collective_gain value="0 0 15" unit="deg"/>
  <collective_reference value="0.7"/>
  <pitch_rate_gain value="0.16" unit="s"/>
  <lower_limit value="-8" unit="deg"/><upper_limit value="39" unit="deg"/>
  <collective_low value="10" unit="deg"/><collective_high value="26" unit="deg"/>
  <time_constant value="0.1" unit="s"/><rate_limit value="10" unit="deg/s"/>
</stabilator>)";
    k.settings = {
        {"@surface", "", "required", "an <aero_body> of the model", "the surface it moves (its incidence airframe/NAME/incidence_rad becomes read-only); "
                                                                    "properties stabilator/NAME/..."},
        {"@rotor", "", "required", "a compact rotor", "the rotor whose collective pitch theta0 the schedule reads"},
        {"airspeed", "m/s", "required", "increasing", "breakpoints of every schedule table: equivalent airspeed |v - wind| sqrt(rho / 1.225 kg/m^3)"},
        {"base", "rad", "required", "one value, or one per breakpoint", "incidence at or above collective_reference, trailing edge down positive"},
        {"collective_gain", "rad", "0", "one value, or one per breakpoint", "k_c: incidence subtracted per unit of collective below collective_reference"},
        {"collective_reference", "", "1", "any", "c_ref: the collective (0 at collective_low, 1 at collective_high) above which the collective term is 0"},
        {"pitch_rate_gain", "s", "0", "one value, or one per breakpoint", "k_q: incidence per body pitch rate (rad per rad/s)"},
        {"lateral_acceleration_gain", "rad*s^2/m", "0", "one value, or one per breakpoint", "k_ay: incidence per body-y specific force"},
        {"lateral_acceleration_limit", "m/s^2", "unlimited", "> 0", "the lateral specific force is clamped to +/- this before the gain"},
        {"lower_limit", "rad", "required", "> -90 deg, < upper_limit", "incidence limit, trailing edge up"},
        {"upper_limit", "rad", "required", "< 90 deg", "incidence limit, trailing edge down"},
        {"collective_low", "rad", "the flight controls' collective_low", "< collective_high", "theta0 at collective 0 (required without flight controls on the rotor)"},
        {"collective_high", "rad", "the flight controls' collective_high", "> collective_low", "theta0 at collective 1"},
        {"time_constant", "s", "0.1", "> 0", "actuator time constant"},
        {"rate_limit", "rad/s", "unlimited", "> 0", "actuator rate limit"},
    };
    k.read = read;
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
