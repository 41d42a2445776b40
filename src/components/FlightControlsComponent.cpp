// <flight_controls>: the flight control system on one rotor [NLR real-time blade-element design, 4.2.6]
// (src/systems/FlightControls.h): pilot positions through the primary maps and mixing, SAS rate
// and attitude feedback with limited authority, CAS couplings, heading hold, and first-order,
// rate-limited actuators whose positions are continuous states. It takes over the rotor's
// swashplate (theta0, theta1s, theta1c) and, with tail_rotor, that rotor's collective.
// Pilot inputs, hold references, switches and gains are settable while running.
#include "model/XmlElem.h"
#include "rotorsim/Error.h"
#include "rotorsim/Math.h"
#include "rotorsim/plugin/Component.h"
#include "systems/FlightControls.h"

namespace rotorsim::components {

using namespace SimTK;
using plugin::BuiltPart;

namespace {

systems::FcsParams makeParams(const FlightControlsDesc& d) {
    systems::FcsParams p;
    p.lateral = {{-1, 1}, {-d.lateralRange, d.lateralRange}};
    p.longitudinal = {{-1, 1}, {d.longMin, d.longMax}};
    p.collective = {{0, 1}, {d.collMin, d.collMax}};
    p.pedal = {{-1, 1}, {d.pedalMin, d.pedalMax}};
    p.collectiveToTail = d.collectiveToTail;
    p.collectiveToLongitudinal = d.collectiveToLongitudinal;
    p.kp = d.kp; p.kq = d.kq; p.kr = d.kr; p.kphi = d.kphi; p.ktheta = d.ktheta; p.kpsi = d.kpsi;
    p.sasAuthority = d.authority;
    p.sasOn = d.sas; p.attitudeHoldOn = d.attitudeHold; p.headingHoldOn = d.headingHold; p.casOn = d.cas;
    p.actuatorTimeConstant = d.actuatorTimeConstant;
    p.actuatorRateLimit = d.actuatorRateLimit;
    return p;
}

class FlightControls : public plugin::Component {
public:
    explicit FlightControls(const FlightControlsDesc& d, const std::string& file)
        : Component("fcs"), m_d(d), m_file(file), m_fcs(makeParams(d)) {}

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        for (const auto& p : ctx.getModel().parts)
            if (p.joint.type == JointType::Free) m_root = ctx.findPart(p.name)->mobod;
        m_z = ctx.addStates(*this, {"fcs/actuator_theta0", "fcs/actuator_theta1s", "fcs/actuator_theta1c", "fcs/actuator_tail"});
    }
    void connect(plugin::BuildContext& ctx) override {
        auto* main = ctx.findInterface<plugin::PitchControlled>("rotor/" + m_d.rotor);
        if (!main) throw ModelError(m_file, m_d.sourceLine, "flight_controls", "flight_controls names unknown rotor '" + m_d.rotor + "'");
        main->takeControls("the flight controls", [this](const State& s) {
            const auto& z = m_z.values(s);
            return SwashplateControls{m_z.in(z, 0), m_z.in(z, 1), m_z.in(z, 2)};
        });
        if (m_d.tailRotor.empty()) return;
        auto* tail = ctx.findInterface<plugin::PitchControlled>("rotor/" + m_d.tailRotor);
        if (!tail)
            throw ModelError(m_file, m_d.sourceLine, "flight_controls", "flight_controls names unknown tail rotor '" + m_d.tailRotor + "'");
        tail->takeControls("the flight controls", [this](const State& s) { return SwashplateControls{m_z.get(s, 3), 0, 0}; });
    }
    void bindProperties(plugin::PropertyBinder& b) override;

    /// Pilot inputs, references and the root's rates and attitudes at a state.
    systems::FcsInputs calcInputs(const State& s, const std::vector<double>& P) const {
        systems::FcsInputs in;
        in.lateral = m_pilot[0].in(P);
        in.longitudinal = m_pilot[1].in(P);
        in.collective = m_pilot[2].in(P);
        in.pedal = m_pilot[3].in(P);
        in.phiRef = m_ref[0].in(P);
        in.thetaRef = m_ref[1].in(P);
        in.psiRef = m_ref[2].in(P);
        if (m_root.isValid()) {
            const auto& mb = m_matter->getMobilizedBody(m_root);
            const Rotation& R = mb.getBodyRotation(s);
            const SimTK::Vec3 w = ~R * mb.getBodyAngularVelocity(s);
            in.p = w[0]; in.q = w[1]; in.r = w[2];
            const SimTK::Vec3 e = R.convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis, YAxis, XAxis);
            in.psi = e[0]; in.theta = e[1]; in.phi = e[2];
        }
        return in;
    }
    systems::FcsSettings calcSettings(const std::vector<double>& P) const {
        systems::FcsSettings set = m_fcs.getParams();
        set.sasOn = m_switch[0].in(P) != 0;
        set.attitudeHoldOn = m_switch[1].in(P) != 0;
        set.headingHoldOn = m_switch[2].in(P) != 0;
        set.casOn = m_switch[3].in(P) != 0;
        set.kp = m_gain[0].in(P); set.kq = m_gain[1].in(P); set.kr = m_gain[2].in(P);
        set.kphi = m_gain[3].in(P); set.ktheta = m_gain[4].in(P); set.kpsi = m_gain[5].in(P);
        set.sasAuthority = m_gain[6].in(P);
        return set;
    }
    void calcStateDerivatives(const State& s, Vector& zdot) const override {
        const auto& P = m_pilot[0].values(s);
        const auto& z = m_z.values(s);
        const systems::FcsOutputs act{m_z.in(z, 0), m_z.in(z, 1), m_z.in(z, 2), m_z.in(z, 3)};
        const auto rates = m_fcs.calcActuatorRates(act, calcInputs(s, P), calcSettings(P));
        for (int i = 0; i < 4; ++i) plugin::StateBlock::at(zdot, m_z, i) = rates[i];
    }
    // multi-rate: the actuators (and the laws that drive them) are all slow; nothing stays fast
    const char* getSlowGroup() const override { return "flight_controls"; }
    double getSlowTimeConstant(const State&) const override { return m_d.actuatorTimeConstant; }
    // the actuators start where the pilot's positions command them, at rest (no rates)
    void initializeState(State& s) const override {
        const auto& P = m_pilot[0].values(s);
        systems::FcsInputs in = calcInputs(s, P);
        in.p = in.q = in.r = 0;
        in.phi = in.theta = in.psi = 0;
        const auto c = m_fcs.clampToRange(m_fcs.calcCommand(in, calcSettings(P)));
        for (int i = 0; i < 4; ++i) m_z.set(s, i, c[i]);
    }

private:
    FlightControlsDesc m_d;
    std::string m_file;
    systems::FlightControls m_fcs;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    MobilizedBodyIndex m_root;
    plugin::StateBlock m_z;
    plugin::ParamRef m_pilot[4], m_ref[3], m_switch[4], m_gain[7];
};

void FlightControls::bindProperties(plugin::PropertyBinder& b) {
    const char* pilot[] = {"lateral", "longitudinal", "collective", "pedal"};
    const double init[] = {m_d.lateral, m_d.longitudinal, m_d.collective, m_d.pedal};
    const char* what[] = {"lateral stick, right positive", "longitudinal stick, aft positive", "collective lever, up positive",
                          "pedals, left positive"};
    for (int i = 0; i < 4; ++i) {
        m_pilot[i] = b.input(pilot[i], "", what[i], init[i], i == 2 ? 0 : -1, 1);
        b.alias(std::string("fcs.") + pilot[i], pilot[i]);
    }
    const char* ref[] = {"phi_ref", "theta_ref", "psi_ref"};
    for (int i = 0; i < 3; ++i) {
        m_ref[i] = b.input(ref[i], "rad", std::string("attitude-hold reference ") + ref[i], 0, -2 * kPi, 2 * kPi);
        b.alias(std::string("fcs.") + ref[i], std::string(ref[i]) + "_rad");
    }
    const char* sw[] = {"sas", "attitude_hold", "heading_hold", "cas"};
    const bool swInit[] = {m_d.sas, m_d.attitudeHold, m_d.headingHold, m_d.cas};
    for (int i = 0; i < 4; ++i) {
        m_switch[i] = b.inputSwitch(sw[i], std::string("switch ") + sw[i], swInit[i]);
        b.alias(std::string("fcs.") + sw[i], sw[i]);
    }
    const char* g[] = {"kp", "kq", "kr", "kphi", "ktheta", "kpsi", "authority"};
    const char* gu[] = {"s", "s", "s", "", "", "", "rad"};
    const double gi[] = {m_d.kp, m_d.kq, m_d.kr, m_d.kphi, m_d.ktheta, m_d.kpsi, m_d.authority};
    const char* gw[] = {"SAS roll-rate gain (rad per rad/s)", "SAS pitch-rate gain", "SAS yaw-rate gain", "roll-attitude gain",
                        "pitch-attitude gain", "heading gain", "SAS authority per axis"};
    for (int i = 0; i < 7; ++i) m_gain[i] = b.parameter(g[i], gu[i], gw[i], gi[i], i == 6 ? 1e-12 : -1e6, 1e9);
    const char* out[] = {"theta0", "theta1s", "theta1c", "tail"};
    for (int i = 0; i < 4; ++i) {
        b.output(out[i], "deg", std::string("actuator position ") + out[i], [this, i](const State& s) { return m_z.get(s, i) * kRadToDeg; });
        b.alias(std::string("fcs_") + out[i] + "_deg", std::string(out[i]) + "_deg");
    }
}

void read(xml::Elem& e, plugin::ReadContext& ctx) { xml::readFlightControls(e, ctx.model); }

void instantiate(const ModelDesc& m, plugin::ComponentList& out) {
    if (m.flightControls.enabled) out.push_back(std::make_unique<FlightControls>(m.flightControls, m.sourceFile));
}

} // namespace

plugin::ComponentKind flightControlsKind() {
    plugin::ComponentKind k;
    k.tag = "flight_controls";
    k.summary = "primary controls, SAS/CAS, attitude and heading holds and actuators on a rotor's swashplate (and a tail rotor)";
    k.snippet = R"(<flight_controls rotor="main" tail_rotor="tail">
  <ranges>
    <lateral value="8" unit="deg"/>
    <longitudinal_forward value="-10" unit="deg"/><longitudinal_aft value="8" unit="deg"/>
    <collective_low value="6" unit="deg"/><collective_high value="20" unit="deg"/>
    <pedal_right value="-8" unit="deg"/><pedal_left value="20" unit="deg"/>
  </ranges>
  <sas><kp value="0.03" unit="s"/><kq value="0.03" unit="s"/><kr value="0.05" unit="s"/></sas>
  <actuators><time_constant value="0.02" unit="s"/></actuators>
  <pilot><collective value="0.3"/></pilot>
</flight_controls>)";
    k.settings = {
        {"@rotor", "", "required", "a compact rotor", "the rotor whose swashplate it owns (theta0, theta1s, theta1c)"},
        {"@tail_rotor", "", "none", "a rotor of the model", "a rotor whose collective follows the pedal channel"},
        {"@preset", "", "none", "none, uh60a", "uh60a: the CR-166309 control ranges (lateral +/-8 deg, longitudinal -12.3 .. 16.5 deg, "
                                            "collective 9.9 .. 25.9 deg, tail 0.1 .. 29.9 deg)"},
        {"ranges/lateral", "rad", "required without a preset", "> 0", "lateral cyclic at full stick (+/-)"},
        {"ranges/longitudinal_forward", "rad", "required without a preset", "< longitudinal_aft", "longitudinal cyclic at full forward stick"},
        {"ranges/longitudinal_aft", "rad", "required without a preset", "> longitudinal_forward", "longitudinal cyclic at full aft stick"},
        {"ranges/collective_low", "rad", "required without a preset", "< collective_high", "collective pitch at the lever's bottom"},
        {"ranges/collective_high", "rad", "required without a preset", "> collective_low", "collective pitch at the lever's top"},
        {"ranges/pedal_right", "rad", "required without a preset", "< pedal_left", "tail-rotor pitch at full right pedal"},
        {"ranges/pedal_left", "rad", "required without a preset", "> pedal_right", "tail-rotor pitch at full left pedal (linear between)"},
        {"sas/@on", "", "true", "true, false", "stability augmentation (switch fcs/sas)"},
        {"sas/@attitude_hold", "", "false", "true, false", "attitude hold (switch fcs/attitude_hold)"},
        {"sas/@heading_hold", "", "false", "true, false", "heading hold (switch fcs/heading_hold)"},
        {"sas/kp", "s", "0", "any", "roll-rate gain, rad of pitch per rad/s (parameter fcs/kp_s)"},
        {"sas/kq", "s", "0", "any", "pitch-rate gain (fcs/kq_s)"},
        {"sas/kr", "s", "0", "any", "yaw-rate gain (fcs/kr_s)"},
        {"sas/kphi", "", "0", "any", "roll-attitude gain (fcs/kphi)"},
        {"sas/ktheta", "", "0", "any", "pitch-attitude gain (fcs/ktheta)"},
        {"sas/kpsi", "", "0", "any", "heading gain (fcs/kpsi)"},
        {"sas/authority", "rad", "unlimited", "> 0", "SAS authority per axis (fcs/authority_rad)"},
        {"cas/@on", "", "true", "true, false", "control augmentation (switch fcs/cas)"},
        {"cas/collective_to_tail", "", "0", "any", "tail pitch per collective pitch, about mid collective"},
        {"cas/collective_to_longitudinal", "", "0", "any", "longitudinal cyclic per collective pitch, about mid collective"},
        {"actuators/time_constant", "s", "0.05", "> 0", "first-order actuator time constant"},
        {"actuators/rate_limit", "rad/s", "unlimited", "> 0", "actuator rate limit"},
        {"pilot/lateral", "", "0", "-1 .. 1", "initial lateral stick, right positive (input fcs/lateral)"},
        {"pilot/longitudinal", "", "0", "-1 .. 1", "initial longitudinal stick, aft positive (fcs/longitudinal)"},
        {"pilot/collective", "", "0.5", "0 .. 1", "initial collective lever, up positive (fcs/collective)"},
        {"pilot/pedal", "", "0", "-1 .. 1", "initial pedals, left positive (fcs/pedal)"},
    };
    k.read = read;
    k.instantiate = instantiate;
    return k;
}

} // namespace rotorsim::components
