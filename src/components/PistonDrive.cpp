// <drive mode="piston">: one reciprocating engine with its own crankshaft inertia behind a sprag
// (overrunning) clutch, a gear train to the rotor, the collective-throttle correlator, the rpm
// governor and a starter (Robinson R22 class: Lycoming O-360). The engine's torque, manifold filling
// and governor are systems::PistonEngine (src/systems/PistonEngine.h lists and cites its equations);
// this component owns their states and the drive train:
//   crankshaft: J_e dw_e/dt = Q_e(p_m, w_e) + Q_st(w_e) - Q_c
//   clutch:     Q_c = c eps ln(1 + exp((w_e - G W)/eps - 4)), eps = 0.05 rad/s at the crankshaft: a smooth
//               max(0, c (w_e - G W - 4 eps)), the turboshaft freewheel's softplus (TurboshaftDrive.cpp)
//               shifted by 4 eps so that it passes c eps ln(1 + e^-4) = 0.018 c eps at zero slip
//               (0.18 N m for the R22) instead of c eps ln 2 with eps = 0.5 rad/s (69 N m: enough to turn a
//               stopped engine backwards and its rotor forwards); it costs 0.2 rad/s of engaged slip. It carries
//               no torque once the rotor overruns the engine (autorotation, engine failure)
//   hub:        Q_hub = G (1 - loss) Q_c - Q_acc tanh(W / 1 rad/s)
//   manifold, governor integral: PistonEngine::calcRates (Hendricks & Sorenson, SAE 900616, manifold
//               pressure state equation; conditional integration, Astrom & Hagglund 1995 sec. 3.5)
//   throttle:   u = clamp(u_corr(theta0) + u_pilot + governor, u_idle, 1) (PistonEngine::calcThrottle),
//               theta0 the rotor's collective pitch from the state (PitchControlled)
//   starter:    Q_st = Q_stall max(0, 1 - w_e / w_free) while engine_mode = 0, through an overrunning
//               (Bendix) drive: the straight torque-speed line of a DC motor at constant voltage,
//               T = (k/R_a)(V - k w) [Hughes, A. and Drury, B., Electric Motors and Drives, 4th ed.,
//               Newnes 2013, ch. 3, steady-state torque-speed characteristic]
// Engine modes (input rotor/NAME/drive/engine_mode, as the lift-off scenario drives them):
//   0 start / ground idle: twist grip closed (the throttle on its idle stop), governor off, starter engaged
//   1 manual: throttle = correlator + twist grip, governor off
//   2 flight: throttle = correlator + twist grip + governor (when its switch is on; the governor acts
//     above its engage speed, PistonEngine). Below the engage speed the pilot's run-up: the twist grip
//     rolled open by the governor's authority A until the governor takes over (the R22's governor is
//     inactive below about 80 % rpm, so the pilot opens the throttle up to there: docs/r22_data.md D 7).
//     At the engage speed the governor's own correction kp (1 - engage) + ki I is at A for the R22's
//     estimates (5 x 0.2 = 1 > 0.5, I >= 0), so the hand-over does not step the throttle.
// The governor senses the crankshaft speed against G x speed_ref (the rotor-speed reference): the
// rotor settles at speed_ref less the clutch slip over G (slip = Q_c / c + 4 eps when engaged). engine[k]/failed: ignition off (friction
// only) and no cranking. Not modelled: the R22's belt-tensioning clutch (engaged after start; here the
// rotor turns with the engine from the first crank), carburettor icing, mixture, magneto checks.
// Engines are numbered across the aircraft in model order with the turboshafts (BuildContext::claimIndex).
#include "components/StepCheck.h"
#include "rotorsim/plugin/Component.h"
#include "rotorsim/plugin/Xml.h"
#include "systems/PistonEngine.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace rotorsim::components {

using namespace SimTK;
using namespace rotorsim::units;

namespace {

constexpr double kClutchSmoothing = 0.05; ///< eps [rad/s] at the crankshaft
constexpr double kClutchShift = 4;       ///< softplus argument shift [eps]
constexpr double kClosedTwistGrip = -1;  ///< pilot offset that puts any correlator throttle (<= 1) on the idle stop
constexpr double kIsaP0 = 101325.0, kIsaT0 = 288.15; ///< air when the model has no atmosphere component
const Dim kPower = dim(1, 2, -3, 0), kPressure = dim(1, -1, -2, 0), kVolume = dim(0, 3, 0, 0);

struct PistonDriveDesc : ComponentDesc {
    systems::PistonEngineParams engine;
    systems::ThrottleGovernorParams governor; ///< speedReference: set from the speed_ref input at run time
    double gearRatio = 1, loss = 0, accessoryTorque = 0, clutchDamping = 0;
    bool startRunning = true;
    int mode = 2;
    bool hasStarter = false;
    double starterStallTorque = 0, starterFreeSpeed = 0; ///< [N m], [rad/s] at the crankshaft
};

double clutchTorque(double c, double slip) {
    const double x = slip / kClutchSmoothing - kClutchShift;
    const double sp = x > 30 ? x : std::log1p(std::exp(x)); // softplus, exact in double far from 0
    return c * kClutchSmoothing * sp;
}

/// What the drive does at one state: computed once per state (a lazy cache entry).
struct Eval {
    double omega = 0, speed = 0;     ///< rotor [rad/s], crankshaft [rad/s]
    double manifoldPressure = 0;     ///< [Pa]
    double shaftTorque = 0;          ///< engine brake torque [N m]
    double starterTorque = 0, clutchTorque = 0, hubTorque = 0; ///< [N m]
    systems::PistonEngineOutputs out;
    systems::PistonEngineRates rates;
};

class PistonDrive : public plugin::ForceComponent, public HubCoupling {
public:
    PistonDrive(const RotorDesc& r, const PistonDriveDesc& d) : ForceComponent("rotor/" + r.name), m_r(r), m_d(d) {}

    void build(plugin::BuildContext& ctx) override {
        m_matter = &ctx.updMatter();
        m_rotor = ctx.findRotor(m_r.name);
        m_model = &ctx.getModel();
        m_engineName = "engine[" + std::to_string(ctx.claimIndex("engine", 1) + 1) + "]";
        m_z = ctx.addStates(*this, {m_engineName + "/speed", m_engineName + "/manifold_pressure", getPath() + "/drive/governor_integral"});
        addForce(ctx);
    }
    void connect(plugin::BuildContext& ctx) override {
        m_pitch = ctx.findInterface<plugin::PitchControlled>(getPath());
        m_atm = ctx.findInterface<plugin::AtmosphereModel>("atmosphere");
    }
    void bindProperties(plugin::PropertyBinder& b) override {
        bindDrive(b);
        bindEngine(b.at(m_engineName));
    }
    void realizeTopology(State& s, SubsystemIndex sub) const override { m_cache.allocate(s, sub); }

    const Eval& eval(const State& s) const { return m_cache.get(s, [&](Eval& v) { calcEval(s, v); }); }

    void calcForce(const State& s, Vector_<SpatialVec>&, Vector& mobilityForces) const override {
        m_rotor->hub.applyTorque(*m_matter, s, eval(s).hubTorque, mobilityForces);
    }
    void calcStateDerivatives(const State& s, Vector& zdot) const override {
        const Eval& v = eval(s);
        plugin::StateBlock::at(zdot, m_z, 0) = (v.shaftTorque + v.starterTorque - v.clutchTorque) / m_d.engine.inertia;
        plugin::StateBlock::at(zdot, m_z, 1) = v.rates.manifoldPressure;
        plugin::StateBlock::at(zdot, m_z, 2) = v.rates.governorIntegral;
    }
    // multi-rate: the manifold filling and the governor's integral slow; the crankshaft speed, coupled
    // to the rotor through the sprag clutch (a stiff coupling), at the model's step
    const char* getSlowGroup() const override { return "engines"; }
    std::vector<int> getFastStateIndices() const override { return {m_z.start()}; }
    void calcFastStateDerivatives(const State& s, Vector& zdot) const override {
        const Eval& v = eval(s);
        plugin::StateBlock::at(zdot, m_z, 0) = (v.shaftTorque + v.starterTorque - v.clutchTorque) / m_d.engine.inertia;
    }
    /// The manifold's filling time constant at the current speed, and at least at the rated speed
    /// (it shortens as the speed rises).
    double getSlowTimeConstant(const State& s) const override {
        const auto& P = m_mode.values(s);
        const systems::PistonEngine e = makeEngine(P);
        return std::min(e.manifoldTimeConstant(m_z.get(s, 0)), e.manifoldTimeConstant(m_d.engine.ratedSpeed));
    }
    void initializeState(State& s) const override;
    void checkStep(double dt, const State& s, std::vector<std::string>& w) const override {
        if (m_model->findPart(m_r.hubPart)->joint.type != JointType::Pin) return;
        const double J = hubAxisInertia(*m_model, m_r.hubPart), G = m_d.gearRatio, c = m_clutch.get(s);
        couplingWarning(m_r.name, "the engine's sprag clutch (clutch damping)", c * (G * G / J + 1 / m_d.engine.inertia), J, dt, w);
    }

private:
    int mode(const std::vector<double>& P) const { return static_cast<int>(std::lround(m_mode.in(P))); }
    systems::PistonEngine makeEngine(const std::vector<double>& P) const;
    systems::PistonEngineInputs makeInputs(const State& s, const std::vector<double>& P, double speed) const;
    void calcEval(const State& s, Eval& v) const;
    void bindDrive(plugin::PropertyBinder& b);
    void bindEngine(plugin::PropertyBinder eb);

    RotorDesc m_r;
    PistonDriveDesc m_d;
    std::string m_engineName;
    const ModelDesc* m_model = nullptr;
    const SimbodyMatterSubsystem* m_matter = nullptr;
    const plugin::RotorStructure* m_rotor = nullptr;
    const plugin::PitchControlled* m_pitch = nullptr;
    const plugin::AtmosphereModel* m_atm = nullptr;
    plugin::StateBlock m_z;
    plugin::Cache<Eval> m_cache;
    plugin::ParamRef m_mode, m_speedRef, m_throttle, m_governorOn, m_failed;
    plugin::ParamRef m_kp, m_ki, m_authority, m_engage, m_idle, m_loss, m_accessory, m_clutch, m_ratedPower;
};

// The engine at the current parameters: the constants of the description with the running values of
// the rated power, the governor's gains, authority, engage speed, idle stop, switch and set point.
systems::PistonEngine PistonDrive::makeEngine(const std::vector<double>& P) const {
    systems::PistonEngineParams e = m_d.engine;
    e.ratedPower = m_ratedPower.in(P);
    systems::ThrottleGovernorParams g = m_d.governor;
    g.speedReference = std::max(m_d.gearRatio * m_speedRef.in(P), 1e-9);
    g.on = mode(P) == 2 && m_governorOn.in(P) != 0;
    g.kp = m_kp.in(P);
    g.ki = m_ki.in(P);
    g.authority = m_authority.in(P);
    g.engageSpeedFraction = m_engage.in(P);
    g.idleThrottle = m_idle.in(P);
    return systems::PistonEngine(e, g);
}

systems::PistonEngineInputs PistonDrive::makeInputs(const State& s, const std::vector<double>& P, double speed) const {
    systems::PistonEngineInputs in;
    in.speed = speed;
    in.collective = m_pitch ? m_pitch->calcControls(s).theta0 : 0.0;
    const plugin::AirState air = m_atm ? m_atm->calcAir(s) : plugin::AirState{0, kIsaP0, kIsaT0, 0};
    in.ambientPressure = air.pressure;
    in.ambientTemperature = air.temperature;
    const bool runUp = mode(P) == 2 && m_governorOn.in(P) != 0 && speed < m_engage.in(P) * m_d.gearRatio * m_speedRef.in(P);
    in.pilotThrottle = mode(P) == 0 ? kClosedTwistGrip : m_throttle.in(P) + (runUp ? m_authority.in(P) : 0.0);
    in.ignition = m_failed.in(P) == 0;
    return in;
}

void PistonDrive::calcEval(const State& s, Eval& v) const {
    const auto& P = m_mode.values(s);
    v.omega = m_rotor->hub.getU(*m_matter, s);
    v.speed = m_z.get(s, 0);
    systems::PistonEngineState st;
    st.manifoldPressure = v.manifoldPressure = m_z.get(s, 1);
    st.governorIntegral = m_z.get(s, 2);
    const systems::PistonEngine engine = makeEngine(P);
    const systems::PistonEngineInputs in = makeInputs(s, P, v.speed);
    v.shaftTorque = engine.calcShaftTorque(st, in);
    v.rates = engine.calcRates(st, in);
    v.out = engine.calcOutputs(st, in);
    const bool cranking = m_d.hasStarter && mode(P) == 0 && in.ignition;
    v.starterTorque = cranking ? m_d.starterStallTorque * std::max(0.0, 1 - v.speed / m_d.starterFreeSpeed) : 0.0;
    v.clutchTorque = clutchTorque(m_clutch.in(P), v.speed - m_d.gearRatio * v.omega);
    v.hubTorque = m_d.gearRatio * (1 - m_loss.in(P)) * v.clutchTorque - m_accessory.in(P) * std::tanh(v.omega / 1.0);
}

// Stopped: crankshaft at rest, manifold at ambient pressure (a stopped engine does not pump it
// down), governor integral 0. Running: crankshaft at G x the rotor's initial speed (clutch engaged),
// manifold at its steady value for the throttle at the initial state, governor integral 0 (the
// correlator carries the load; the flight controls' actuators are initialized after the drives, so
// this throttle may see their pre-initial collective: the 0.02 s manifold lag settles it).
void PistonDrive::initializeState(State& s) const {
    const auto& P = m_mode.values(s);
    const double omega = m_rotor->hub.getU(*m_matter, s);
    // running as the file says, or because the rotor was set turning (an airborne start)
    const bool running = m_d.startRunning || !m_r.drive.startsAtRest;
    const double speed = running ? m_d.gearRatio * omega : 0.0;
    const systems::PistonEngineInputs in = makeInputs(s, P, speed);
    const double pm = running ? makeEngine(P).steadyState(in, 0.0).manifoldPressure : in.ambientPressure;
    m_z.set(s, 0, speed);
    m_z.set(s, 1, pm);
    m_z.set(s, 2, 0.0);
}

void PistonDrive::bindDrive(plugin::PropertyBinder& b) {
    const auto& g = m_d.governor;
    plugin::PropertyBinder db = b.child("drive");
    m_mode = db.input("engine_mode", "", "engine control: 0 start/ground idle (throttle on the idle stop, governor off, starter "
                      "engaged), 1 manual (correlator + twist grip), 2 flight (correlator + twist grip + governor)", m_d.mode, 0, 2);
    m_speedRef = db.input("speed_ref", "rad/s", "governor rotor-speed reference (the crankshaft is governed at gear_ratio x this)",
                          m_r.speed, 0, 1e5);
    m_throttle = db.input("throttle", "", "pilot twist grip: throttle offset added to the correlator (modes 1, 2)", 0, -1, 1);
    m_governorOn = db.inputSwitch("governor", "governor switch (acts in engine_mode 2)", g.on);
    m_kp = db.parameter("governor_kp", "", "governor throttle per unit relative speed error", g.kp, 0, 1e6);
    m_ki = db.parameter("governor_ki", "1/s", "governor integral gain", g.ki, 0, 1e6);
    m_authority = db.parameter("governor_authority", "", "limit of the governor's throttle correction", g.authority, 0, 1);
    m_engage = db.parameter("governor_engage_speed", "", "governor active above this fraction of its set point", g.engageSpeedFraction, 0, 0.999);
    m_idle = db.parameter("idle_throttle", "", "throttle idle stop", g.idleThrottle, 0, 0.999);
    m_loss = db.parameter("loss", "", "transmission loss, fraction of the transmitted torque", m_d.loss, 0, 0.999);
    m_accessory = db.parameter("accessory_torque", "N*m", "accessory load at the rotor shaft", m_d.accessoryTorque, 0, 1e9);
    m_clutch = db.parameter("clutch_damping", "N*m*s/rad", "sprag clutch coupling (smooth one-sided)", m_d.clutchDamping, 1e-9, 1e9);
    db.output("governor_integral", "s", "governor integral of the relative speed error", [this](const State& s) { return m_z.get(s, 2); },
              {false});
    b.output("drive_torque", "N*m", "torque the drive train puts on the hub", [this](const State& s) { return eval(s).hubTorque; });
}

void PistonDrive::bindEngine(plugin::PropertyBinder eb) {
    m_ratedPower = eb.parameter("rated_power", "W", "brake power at wide-open throttle, sea-level ISA, rated speed",
                                m_d.engine.ratedPower, 1, 1e9);
    m_failed = eb.inputSwitch("failed", "engine failure: ignition off (friction only), no cranking", false);
    auto out = [&](const char* name, const char* unit, const char* what, std::function<double(const Eval&)> f, bool csv = true) {
        eb.output(name, unit, what, [this, f](const State& s) { return f(eval(s)); }, {csv});
    };
    out("speed", "rad/s", "crankshaft speed", [](const Eval& v) { return v.speed; });
    out("manifold_pressure", "Pa", "intake manifold pressure", [](const Eval& v) { return v.manifoldPressure; });
    out("throttle", "", "throttle position, 0 closed .. 1 wide open", [](const Eval& v) { return v.out.throttle; });
    out("correlator_throttle", "", "the correlator's throttle for the collective", [](const Eval& v) { return v.out.correlatorThrottle; }, false);
    out("governor_correction", "", "the governor's throttle correction", [](const Eval& v) { return v.out.governorCorrection; }, false);
    out("shaft_torque", "N*m", "engine brake torque at the crankshaft", [](const Eval& v) { return v.shaftTorque; });
    out("starter_torque", "N*m", "starter torque at the crankshaft", [](const Eval& v) { return v.starterTorque; }, false);
    out("clutch_torque", "N*m", "torque through the sprag clutch (crankshaft side)", [](const Eval& v) { return v.clutchTorque; });
    out("power", "W", "engine brake power", [](const Eval& v) { return v.shaftTorque * v.speed; });
}

void instantiate(const ModelDesc&, const RotorDesc& r, plugin::ComponentList& out) {
    const auto d = std::dynamic_pointer_cast<const PistonDriveDesc>(r.drive.custom);
    if (!d) throw ModelError(r.sourceFile, r.sourceLine, "drive", "drive mode 'piston' without its description");
    out.push_back(std::make_unique<PistonDrive>(r, *d));
}

// --- reading <drive mode="piston"> (every value converted to SI once; docs in pistonDriveKind) -------

void readEngine(xml::Elem& e, systems::PistonEngineParams& p) {
    p.ratedPower = e.quantity("rated_power", kPower, std::nullopt,
                              "brake power at wide-open throttle, sea-level ISA, rated speed (W, kW, hp)");
    p.ratedSpeed = e.quantity("rated_speed", kAngularRate, std::nullopt, "crankshaft speed of the rating (rad/s, rpm)");
    p.displacement = e.quantity("displacement", kVolume, std::nullopt, "swept volume (m^3, in^3)");
    p.fmep0 = e.quantity("friction_mep_constant", kPressure, p.fmep0);
    p.fmep1 = e.quantity("friction_mep_linear", kPressure, p.fmep1);
    p.fmep2 = e.quantity("friction_mep_quadratic", kPressure, p.fmep2);
    p.ratedManifoldPressure = e.quantity("rated_manifold_pressure", kPressure, std::nullopt,
                                         "manifold pressure at wide-open throttle, sea-level ISA, rated speed (Pa)");
    p.closedThrottlePressureRatio = e.quantity("closed_throttle_pressure_ratio", kDimless, p.closedThrottlePressureRatio);
    p.manifoldTimeConstant = e.quantity("manifold_time_constant", kTime, p.manifoldTimeConstant);
    p.chargeTemperatureExponent = e.quantity("charge_temperature_exponent", kDimless, p.chargeTemperatureExponent);
    p.inertia = e.quantity("inertia", kInertia, std::nullopt, "rotating inertia at the crankshaft, kg*m^2");
    p.smoothingSpeed = e.quantity("smoothing_speed", kAngularRate, p.smoothingSpeed);
    e.finish();
    if (!(p.ratedPower > 0 && p.ratedSpeed > 0 && p.displacement > 0)) e.fail("rated_power, rated_speed and displacement must be positive");
    if (p.fmep0 < 0 || p.fmep1 < 0 || p.fmep2 < 0) e.fail("the friction mep terms must not be negative");
    if (!(p.ratedManifoldPressure > 0 && p.ratedManifoldPressure <= p.standardPressure))
        e.fail("rated_manifold_pressure must be in (0, 101325 Pa] (at most the sea-level ISA pressure it is rated in)");
    if (!(p.closedThrottlePressureRatio >= 0 && p.closedThrottlePressureRatio < 1)) e.fail("closed_throttle_pressure_ratio must be in [0, 1)");
    if (!(p.manifoldTimeConstant > 0)) e.fail("manifold_time_constant must be positive");
    if (!(p.chargeTemperatureExponent >= 0)) e.fail("charge_temperature_exponent must not be negative (1: Gagg & Farrar, 0.5: SAE J1349)");
    if (!(p.inertia > 0)) e.fail("inertia must be positive (the crankshaft is its own speed state behind the clutch)");
    if (!(p.smoothingSpeed > 0)) e.fail("smoothing_speed must be positive");
}

void readCorrelator(xml::Elem& c, systems::ThrottleGovernorParams& g) {
    const Table1 t = xml::readTable(c, kAngle, kDimless);
    c.finish();
    for (double u : t.y)
        if (!(u >= 0 && u <= 1)) c.fail("correlator throttle " + xml::fmtNum(u) + " outside [0, 1] (0 closed, 1 wide open)");
    g.correlatorCollective = t.x;
    g.correlatorThrottle = t.y;
}

void readGovernor(xml::Elem& e, systems::ThrottleGovernorParams& g) {
    g.on = e.boolAttr("on", true);
    g.idleThrottle = e.quantity("idle_throttle", kDimless, g.idleThrottle);
    g.kp = e.quantity("kp", kDimless, g.kp);
    g.ki = e.quantity("ki", dim(0, 0, -1, 0), g.ki);
    g.authority = e.quantity("authority", kDimless, g.authority);
    g.engageSpeedFraction = e.quantity("engage_speed", kDimless, g.engageSpeedFraction);
    e.finish();
    if (!(g.idleThrottle >= 0 && g.idleThrottle < 1)) e.fail("idle_throttle must be in [0, 1)");
    if (g.kp < 0 || g.ki < 0) e.fail("kp and ki must not be negative");
    if (!(g.authority >= 0 && g.authority <= 1)) e.fail("authority (a throttle correction) must be in [0, 1]");
    if (!(g.engageSpeedFraction >= 0 && g.engageSpeedFraction < 1)) e.fail("engage_speed (a fraction of the set point) must be in [0, 1)");
}

void readStarter(xml::Elem& e, PistonDriveDesc& d) {
    d.hasStarter = true;
    d.starterStallTorque = e.quantity("stall_torque", kTorque, std::nullopt, "starter torque at the crankshaft at rest, N*m");
    d.starterFreeSpeed = e.quantity("free_speed", kAngularRate, std::nullopt, "crankshaft speed at which the starter's torque is 0");
    e.finish();
    if (!(d.starterStallTorque > 0 && d.starterFreeSpeed > 0)) e.fail("stall_torque and free_speed must be positive");
}

void readDriveTrain(xml::Elem& d, PistonDriveDesc& p) {
    p.startRunning = d.choice("engine_start", {"running", "stopped"}, std::string("running")) == "running";
    const std::string mode = d.choice("engine_mode", {"ground_idle", "manual", "flight"}, std::string("flight"));
    p.mode = mode == "ground_idle" ? 0 : mode == "manual" ? 1 : 2;
    p.gearRatio = d.quantity("gear_ratio", kDimless, std::nullopt, "crankshaft speed / rotor speed");
    p.loss = d.quantity("loss", kDimless, 0.0);
    p.accessoryTorque = d.quantity("accessory_torque", kTorque, 0.0);
    p.clutchDamping = d.quantity("clutch_damping", kRotDamping, std::nullopt, "sprag clutch coupling, N*m*s/rad");
    if (!(p.gearRatio > 0)) d.fail("gear_ratio must be positive");
    if (!(p.loss >= 0 && p.loss < 1)) d.fail("loss must be in [0, 1)");
    if (p.accessoryTorque < 0) d.fail("accessory_torque (a load on the drive train) must not be negative");
    if (!(p.clutchDamping > 0)) d.fail("clutch_damping must be positive");
}

void read(xml::Elem& d, plugin::ReadContext& ctx) {
    auto p = std::make_shared<PistonDriveDesc>();
    p->kind = "piston";
    p->owner = ctx.rotor->name;
    p->sourceFile = d.ctx().file;
    p->sourceLine = d.line();
    readDriveTrain(d, *p);
    auto engine = d.requireChild("engine", "the engine's data (rated_power, rated_speed, displacement, ...)");
    readEngine(engine, p->engine);
    auto corr = d.requireChild("correlator", "the collective-to-throttle table (file, x_unit)");
    readCorrelator(corr, p->governor);
    if (auto g = d.child("governor")) readGovernor(*g, p->governor);
    if (auto st = d.child("starter")) readStarter(*st, *p);
    if (!p->startRunning && !p->hasStarter)
        d.fail("engine_start=\"stopped\" needs a <starter> (stall_torque, free_speed): the engine gives no torque at rest");
    try {
        systems::PistonEngine check(p->engine, p->governor);
    } catch (const std::invalid_argument& ex) {
        d.fail(ex.what());
    }
    d.finish();
    ctx.rotor->drive.mode = DriveMode::Custom;
    ctx.rotor->drive.custom = p;
    ctx.rotor->drive.startsAtRest = !p->startRunning;
}

// The vocabulary, as read above (element or @attribute, SI unit, default, range, meaning).
std::vector<plugin::SettingDoc> settingDocs() {
    const systems::PistonEngineParams e;
    const systems::ThrottleGovernorParams g;
    const auto n = [](double v) { return xml::fmtNum(v); };
    return {
        {"@engine_start", "", "running", "running, stopped", "running: crankshaft at gear_ratio x rotor speed, manifold steady; stopped: all at rest (needs <starter>)"},
        {"@engine_mode", "", "flight", "ground_idle, manual, flight", "initial rotor/NAME/drive/engine_mode: 0, 1, 2"},
        {"gear_ratio", "", "required", "> 0", "crankshaft speed / rotor speed"},
        {"loss", "", "0", "[0, 1)", "transmission loss, fraction of the clutch torque"},
        {"accessory_torque", "N*m", "0", ">= 0", "accessory load at the rotor shaft"},
        {"clutch_damping", "N*m*s/rad", "required", "> 0", "sprag clutch: smooth one-sided coupling c softplus(w_e - G W)"},
        {"engine/rated_power", "W", "required", "> 0", "brake power at wide-open throttle, sea-level ISA, rated_speed"},
        {"engine/rated_speed", "rad/s", "required", "> 0", "crankshaft speed of the rating"},
        {"engine/displacement", "m^3", "required", "> 0", "swept volume"},
        {"engine/friction_mep_constant", "Pa", n(e.fmep0), ">= 0", "fmep = f0 + f1 x + f2 x^2, x = w_e / rated_speed: f0"},
        {"engine/friction_mep_linear", "Pa", n(e.fmep1), ">= 0", "f1"},
        {"engine/friction_mep_quadratic", "Pa", n(e.fmep2), ">= 0", "f2"},
        {"engine/rated_manifold_pressure", "Pa", "required", "(0, 101325]", "manifold pressure at wide-open throttle, sea-level ISA, rated speed"},
        {"engine/closed_throttle_pressure_ratio", "", n(e.closedThrottlePressureRatio), "[0, 1)", "steady manifold pressure at closed throttle / wide open"},
        {"engine/manifold_time_constant", "s", n(e.manifoldTimeConstant), "> 0", "manifold filling lag at rated speed (~ rated_speed / w_e)"},
        {"engine/charge_temperature_exponent", "", n(e.chargeTemperatureExponent), ">= 0", "n in (T_std/T)^n: 1 Gagg & Farrar, 0.5 SAE J1349"},
        {"engine/inertia", "kg*m^2", "required", "> 0", "rotating inertia at the crankshaft (its own speed state)"},
        {"engine/smoothing_speed", "rad/s", n(e.smoothingSpeed), "> 0", "below it combustion and friction torque fade (tanh)"},
        {"correlator", "", "required", "x increasing, y in [0, 1]", "@file table: rotor collective theta0 (@x_unit) -> throttle"},
        {"governor/@on", "", "true", "true, false", "initial rotor/NAME/drive/governor"},
        {"governor/idle_throttle", "", n(g.idleThrottle), "[0, 1)", "throttle idle stop"},
        {"governor/kp", "", n(g.kp), ">= 0", "throttle per unit relative speed error"},
        {"governor/ki", "1/s", n(g.ki), ">= 0", "integral gain"},
        {"governor/authority", "", n(g.authority), "[0, 1]", "limit of the governor's throttle correction"},
        {"governor/engage_speed", "", n(g.engageSpeedFraction), "[0, 1)", "governor active above this fraction of its set point"},
        {"starter/stall_torque", "N*m", "required in <starter>", "> 0", "starter torque at the crankshaft at rest"},
        {"starter/free_speed", "rad/s", "required in <starter>", "> 0", "crankshaft speed where the starter's torque reaches 0"},
    };
}

} // namespace

plugin::ComponentKind pistonDriveKind() {
    plugin::ComponentKind k;
    k.scope = plugin::Scope::Drive;
    k.tag = "piston";
    k.summary = "one piston engine (own crankshaft inertia) through a sprag clutch and gearing, with the collective-throttle "
                "correlator, an rpm governor and a starter";
    k.snippet = R"(<drive mode="piston" engine_start="stopped" engine_mode="ground_idle">
  <gear_ratio value="5.006"/><loss value="0.05"/><clutch_damping value="200" unit="N*m*s/rad"/>
  <engine><rated_power value="180" unit="hp"/><rated_speed value="2700" unit="rpm"/><displacement value="361" unit="in^3"/>
    <rated_manifold_pressure value="98205" unit="Pa"/><inertia value="0.8" unit="kg*m^2"/></engine>
  <correlator file="r22_correlator.csv" x_unit="deg"/>
  <governor on="true"><kp value="5"/><ki value="2" unit="1/s"/></governor>
  <starter><stall_torque value="150" unit="N*m"/><free_speed value="300" unit="rpm"/></starter>
</drive>)";
    k.settings = settingDocs();
    k.read = read;
    k.instantiateForRotor = instantiate;
    return k;
}

} // namespace rotorsim::components
